"""Tests of symmetric3rpr.symbolic._registry: the claim records, their order and the decorator's rules.

Each claim's own verdict and numeric crosscheck are tested in the test module of
its section (tests/test_symbolic_section_*.py).
"""

import pathlib
import re
import tomllib

import pytest

from symmetric3rpr import symbolic as S
from symmetric3rpr.symbolic import _registry, section_ii, section_iii, section_iv, section_v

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


# ------------------------------------------------------------------ the data file claims.toml
TABLE = """
[scopes]
ALL = '''all $b, d, h$'''

[claims.probe]
section = "II"
statement = '''A statement with $\\psi$.'''
method = "proof"
scope = '''<<ALL>> (and a note)'''
found = '''
Found $<<value>> \\ne 0$
and <<count>> more.'''
"""


def _raises(exc, call, *words):
    """``call()`` raises exactly ``exc``, with each of ``words`` in its message."""
    with pytest.raises(exc) as info:
        call()
    assert info.type is exc
    for word in words:
        assert word in str(info.value), (word, str(info.value))
    return info


def test_read_claims_folds_lines_resolves_scopes_and_finds_the_fields():
    scopes, tables = _registry.read_claims(TABLE)
    assert scopes == {"ALL": "all $b, d, h$"}
    (probe,) = tables.values()
    assert probe["scope"] == "all $b, d, h$ (and a note)"
    assert probe["found"] == r"Found $<<value>> \ne 0$ and <<count>> more."  # backslashes verbatim
    assert probe["fields"] == {"value", "count"}
    assert (probe["equation"], probe["weight"], probe["stated_by"]) == (None, None, "paper")


@pytest.mark.parametrize(
    ("old", "new", "words"),
    [
        ('method = "proof"', 'method = "guess"', ("'probe'", "method", "'guess'")),
        ('section = "II"', 'section = "VI"', ("'probe'", "section", "'VI'")),
        ('method = "proof"', 'method = "proof"\nweight = "a typo"', ("'probe'", "weight")),
        ('method = "proof"', 'method = "proof"\nstated_by = "referee"', ("'probe'", "stated_by")),
        ('method = "proof"', 'method = "proof"\nequation = 9', ("'probe'", "string")),
        ('method = "proof"', 'method = "proof"\nverdict = "yes"', ("'probe'", "unknown ['verdict']")),
        ('method = "proof"\n', "", ("'probe'", "missing ['method']")),
        ("<<ALL>>", "<<EVERY>>", ("'probe'", "scope", "['EVERY']")),
        ("<<value>>", "<<Value>>", ("'probe'", "found", "['Value']")),
        ("<<count>>", "<<count>", ("'probe'", "found", "unpaired")),
        ("with $\\psi$", "with <<psi>>", ("'probe'", "statement")),
    ],
)
def test_read_claims_rejects_a_bad_table_naming_the_claim(old, new, words):
    assert old in TABLE
    _raises(ValueError, lambda: _registry.read_claims(TABLE.replace(old, new, 1)), *words)


def test_a_function_without_a_table_is_refused_by_name():
    def no_such_claim():
        return True

    _raises(ValueError, lambda: S.claim(no_such_claim), "'no_such_claim'", "claims.toml")
    _raises(ValueError, lambda: S.claim()(no_such_claim), "'no_such_claim'", "claims.toml")
    assert "no_such_claim" not in S.registered()


def test_a_table_without_a_function_is_refused_by_name(monkeypatch):
    _registry.check_complete()  # the package's own data file is complete
    _, tables = _registry.read_claims(TABLE)
    monkeypatch.setitem(_registry._DATA, "probe", tables["probe"])
    _raises(ValueError, _registry.check_complete, "['probe']", "claims.toml")


@pytest.fixture
def probe_table(monkeypatch):
    """The table ``probe`` of TABLE in the data, and a registry of its own (both restored after the test)."""
    _, tables = _registry.read_claims(TABLE)
    monkeypatch.setitem(_registry._DATA, "probe", tables["probe"])
    monkeypatch.setattr(_registry, "_REGISTRY", dict(_registry._REGISTRY))


@pytest.mark.parametrize(
    ("result", "exc", "words"),
    [
        ((True, {"value": "1"}), ValueError, ("'probe'", "missing ['count']", "extra []")),
        ((True, {"value": "1", "count": "2", "more": "3"}), ValueError, ("'probe'", "extra ['more']")),
        (True, ValueError, ("'probe'", "missing ['count', 'value']")),
        ((True, {"value": 1, "count": "2"}), TypeError, ("'probe'", "['value']", "str")),
        ((True, "Found 1 and 2 more."), TypeError, ("'probe'", "str")),
    ],
)
def test_the_fields_a_claim_returns_must_be_those_of_its_text(probe_table, result, exc, words):
    def probe():
        return result

    S.claim(probe)
    _raises(exc, lambda: S.verdict("probe"), *words)


def test_a_claim_of_the_data_file_is_filled_in(probe_table):
    @S.claim
    def probe():
        return 1 > 0, {"value": r"\frac{1}{2}", "count": "{3}"}

    cl = S.verdict("probe")
    assert cl.holds is True and cl.section == "II" and cl.scope == "all $b, d, h$ (and a note)"
    assert cl.detail == r"Found $\frac{1}{2} \ne 0$ and {3} more."  # values are put in verbatim
    assert cl.decided_by == f"{__name__}.probe"


def test_the_scopes_are_named_once_and_used():
    """In claims.toml a named scope's words are written once, in [scopes]; a claim's scope (or
    another scope) that means them says <<NAME>>, and some claim does."""
    raw = tomllib.loads((pathlib.Path(_registry.__file__).parent / _registry.DATA_FILE).read_text("utf-8"))
    claim_scopes = [table["scope"] for table in raw["claims"].values()]
    for name, words in S.SCOPES.items():
        others = claim_scopes + [text for other, text in raw["scopes"].items() if other != name]
        assert not any(words in text for text in others), name
        assert any(f"<<{name}>>" in text for text in others), name
    assert all(any(words in cl.scope for cl in S.paper_claims()) for words in S.SCOPES.values())


def test_the_section_modules_scope_names_still_work():
    """Before the words moved to claims.toml the section modules held them as constants."""
    from symmetric3rpr.symbolic import SCOPES, section_ii, section_iii, section_iv, section_v

    held = {
        section_ii: ("ALL", "ADMISSIBLE"),
        section_iii: ("ALL", "ADMISSIBLE", "GENERIC", "PAPER_EXAMPLE"),
        section_iv: ("ADMISSIBLE",),
        section_v: ("ADMISSIBLE", "GOAL"),
    }
    for module, names in held.items():
        assert all(getattr(module, name) == SCOPES[name] for name in names)
    with pytest.raises(AttributeError, match="GOAL"):
        section_iv.GOAL  # noqa: B018
