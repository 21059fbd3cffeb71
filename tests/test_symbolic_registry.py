"""Tests of symmetric3rpr.symbolic._registry: the claim records, their order and the decorator's rules.

Each claim's own verdict and numeric crosscheck are tested in the test module of
its section (tests/test_symbolic_section_*.py).
"""

import re

import pytest

from symmetric3rpr import symbolic as S
from symmetric3rpr.symbolic import section_ii, section_iii, section_iv, section_v

from .symbolic_support import ERRATA, section_claims

SECTION_MODULES = (section_ii, section_iii, section_iv, section_v)


@pytest.fixture(scope="module")
def claims():
    return S.claims_by_name()


def test_every_claim_is_decided_in_a_section_module(claims):
    """With each section's test of its crosschecks, every registered claim has one."""
    registered = S.registered()
    assert set(registered) == set(claims)
    assert len(S.paper_claims()) == len(registered)  # names are unique
    per_module = [section_claims(mod) for mod in SECTION_MODULES]
    assert sorted(n for names in per_module for n in names) == sorted(registered)
    assert ERRATA <= set(registered)


def _outside_math(text):
    """The text with its $...$ math and `code` removed."""
    return re.sub(r"`[^`]*`", "", re.sub(r"\$[^$]*\$", "", text))


def test_records(claims):
    for cl in S.paper_claims():
        assert isinstance(cl, S.Claim) and isinstance(cl.holds, bool)
        assert cl.section in S.SECTIONS and cl.statement and cl.detail and cl.scope
        assert cl.method in S.METHODS
        assert cl.equation is None or (cl.equation.isdigit() and 1 <= int(cl.equation) <= 17)
        assert (cl.weight is None) is cl.holds and (cl.weight is None or cl.weight in S.WEIGHTS)
        assert cl.decided_by == f"symmetric3rpr.symbolic.section_{cl.section.split('-')[0].lower()}.{cl.name}"
        for text in (cl.statement, cl.detail, cl.scope):
            assert text.count("$") % 2 == 0, (cl.name, text)
            # no ASCII mathematics (rho1^2, -b**2*s**2, sqrt(...), [True, True]) outside typeset math
            assert not re.search(r"\^|\w\*\*\w|sqrt\(|\bTrue\b|\bFalse\b|\w_\w", _outside_math(text)), (
                cl.name,
                text,
            )
        with pytest.raises(AttributeError):
            cl.holds = not cl.holds  # frozen
    sections = [cl.section for cl in S.paper_claims()]
    assert sections == sorted(sections, key=S.SECTIONS.index)  # in the order of the paper


def test_verdict_is_the_claim_of_paper_claims(claims):
    for name in ("leg_lengths", "lift_along_111"):
        assert S.verdict(name) == claims[name]


def test_what_the_brief_decided(claims):
    """The cusp-angle formula is proven for all geometries; the errata carry their weights."""
    assert claims["cusp_angle_formula"].method == "proof"
    assert claims["stationary_cubic_discriminant"].method == "proof"
    assert {n: claims[n].weight for n in ERRATA} == {
        "s1_is_cylinder_in_joint_space": "a slip of wording",
        "lift_along_111": "a slip of wording",
        "path_planning_delta_definition": "a wrong formula",
        "path_ends_at_goal": "a rounding-level gap",
    }


def test_the_book_states_one_claim_of_its_own(claims):
    """hypocycloid_condition is the book's statement (the paper shows only b = h = 1, d = 0): the
    paper's claims are the others, and the book's pages count them apart."""
    assert {c.stated_by for c in claims.values()} == set(S.STATED_BY)
    assert [n for n, c in claims.items() if c.stated_by == "book"] == ["hypocycloid_condition"]
    assert "Stated by this book" in claims["hypocycloid_condition"].statement


@pytest.mark.parametrize(
    ("section", "kwargs", "word"),
    [
        ("II", {"method": "guess", "scope": "x"}, "method"),
        ("II", {"method": "proof", "scope": ""}, "scope"),
        ("II", {"method": "proof", "scope": "x", "weight": "a typo"}, "weight"),
        ("II", {"method": "proof", "scope": "x", "stated_by": "referee"}, "stated_by"),
        ("VI", {"method": "proof", "scope": "x"}, "section"),
    ],
)
def test_claim_decorator_rejects_bad_words(section, kwargs, word):
    with pytest.raises(ValueError, match=word):
        S.claim(section, "x", **kwargs)


def test_claim_decorator_rejects_a_second_name():
    def leg_lengths():
        return True, "x"

    with pytest.raises(ValueError, match="unique"):
        S.claim("II", "x", method="proof", scope="x")(leg_lengths)
    with pytest.raises(ValueError, match="registered"):
        S.verdict("no_such_claim")
