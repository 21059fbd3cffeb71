"""Tests of symmetric3rpr.reporting: numbers as LaTeX, tables that keep their rows, glue."""

from decimal import Decimal

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st
from markdown_it import MarkdownIt
from mdit_py_plugins.dollarmath import dollarmath_plugin

from symmetric3rpr import reporting, symbolic

# The parser of the book: MyST reads Markdown with markdown-it-py, pipe tables and dollar math.
PARSER = MarkdownIt("commonmark").enable("table").use(dollarmath_plugin)


def _cells(markdown):
    """The rows of the first table of ``markdown`` as lists of their inline tokens (parsed independently)."""
    rows, row = [], None
    for token in PARSER.parse(markdown):
        if token.type == "tr_open":
            row = []
        elif token.type == "tr_close":
            rows.append(row)
        elif token.type == "inline" and row is not None:
            row.append(token)
    return rows


@given(st.floats(allow_nan=False, allow_infinity=False).filter(lambda x: x != 0), st.integers(0, 6))
def test_sci_reads_back_the_number(x, digits):
    text = reporting.sci(x, digits)
    assert "e" not in text.replace(r"\times", "")
    mantissa, _, exponent = text.partition(r" \times 10^")
    value = Decimal(mantissa).scaleb(int(exponent.strip("{}") or 0))  # exact: no overflow near 1e308
    # the mantissa, in [1, 10), is rounded to `digits` decimals: at most half a unit of its last place
    assert abs(value - Decimal(x)) <= Decimal(5).scaleb(-digits - 1) * abs(value) / abs(Decimal(mantissa))
    assert 1 <= abs(float(mantissa)) < 10


def test_sci_examples_and_zero():
    assert reporting.sci(5.6e-17) == r"5.6 \times 10^{-17}"
    assert reporting.sci(np.float64(3.21)) == "3.2"
    assert reporting.sci(0.0) == "0"
    assert reporting.sci(-2e5, digits=0) == r"-2 \times 10^{5}"


@pytest.mark.parametrize("x", [float("nan"), float("inf"), -float("inf")])
def test_sci_refuses_non_finite(x):
    with pytest.raises(ValueError, match=r"\bx\b must be finite"):
        reporting.sci(x)


@pytest.mark.parametrize("x", ["1e-3", None, True, 1j])
def test_sci_refuses_non_numbers(x):
    with pytest.raises(TypeError, match=r"\bx\b must be a real number"):
        reporting.sci(x)


def test_sci_refuses_bad_digits():
    with pytest.raises(ValueError, match=r"\bdigits\b must be between"):
        reporting.sci(1.0, digits=16)
    with pytest.raises(TypeError, match=r"\bdigits\b must be an integer"):
        reporting.sci(1.0, digits=1.5)


def test_table_cells_with_a_bar_keep_their_row():
    """The check table of Section II: the bars of |A_iB_i|^2 must not split the row."""
    text = reporting.markdown_table(
        ["Check", "Largest error"],
        [
            ("(4)-(6) against the measured $|A_iB_i|^2$", f"${reporting.sci(3e-15)}$"),
            ("the norm $|x|$", "|a|b|"),
        ],
    )
    rows = _cells(text)
    assert [len(row) for row in rows] == [2, 2, 2]
    maths = [child.content for token in rows[1] for child in token.children if child.type == "math_inline"]
    assert maths == ["|A_iB_i|^2", r"3.0 \times 10^{-15}"]
    assert rows[2][1].content == "|a|b|"


@given(
    st.lists(st.text(st.characters(blacklist_categories=("Cc", "Cs")), max_size=12), min_size=1, max_size=4),
    st.integers(0, 3),
)
def test_any_text_stays_in_its_cell(header, n_rows):
    header = [h.replace("\\", "") for h in header]  # a backslash before a bar is refused, see below
    rows = [[f"{h}|{k}" for h in header] for k in range(n_rows)]
    assert [len(row) for row in _cells(reporting.markdown_table(header, rows))] == [len(header)] * (
        n_rows + 1
    )


def test_table_refusals():
    with pytest.raises(ValueError, match="row 1 has 1"):
        reporting.markdown_table(["a", "b"], [(1, 2), (3,)])
    with pytest.raises(ValueError, match="one line"):
        reporting.markdown_table(["a"], [("x\ny",)])
    with pytest.raises(ValueError, match="control character"):
        reporting.markdown_table(["a"], [("\beta",)])
    with pytest.raises(ValueError, match=r"\\Vert"):
        reporting.markdown_table(["a"], [(r"$\|x\|$",)])
    with pytest.raises(ValueError, match="at least one column"):
        reporting.markdown_table([], [])
    assert reporting.table(["a"], [(1,)]).data == reporting.markdown_table(["a"], [(1,)])


def test_control_characters_are_refused_everywhere():
    """The bug of Section IV's cells: f"\beta" (no r) is a backspace followed by 'eta'."""
    with pytest.raises(ValueError, match=r"\\x08"):
        reporting.math_text(f"\beta_1 \approx {0.391:.3g}")  # the broken string, on purpose
    assert reporting.math_text(rf"\beta_1 \approx {0.391:.3g}") == r"$\beta_1 \approx 0.391$"
    with pytest.raises(TypeError, match="latex must be a string"):
        reporting.math_text(3)
    with pytest.raises(ValueError, match=r"'\$'"):
        reporting.math_text("$x$")


def test_equations_aligns_strings_and_sympy():
    x = sp.Symbol("x")
    shown = reporting.equations(("f", x**2), (r"\det A", "0")).data
    assert shown == r"\begin{aligned}f &= x^{2},\\ \det A &= 0\end{aligned}"
    with pytest.raises(ValueError, match="pairs"):
        reporting.equations(("f",))
    with pytest.raises(ValueError, match="control character"):
        reporting.equations(("\beta", "0"))


def test_glue_math_and_sci_glue_markdown(monkeypatch):
    glued = []
    monkeypatch.setattr(reporting, "glue", lambda name, obj, display: glued.append((name, obj.data, display)))
    reporting.glue_math("ii-goal", r"\rho_1 = 2.34")
    reporting.glue_sci("iii-err", 5.6e-17)
    assert glued == [("ii-goal", r"$\rho_1 = 2.34$", False), ("iii-err", r"$5.6 \times 10^{-17}$", False)]
    with pytest.raises(ValueError, match="control character"):
        reporting.glue_math("x", "\x07pprox")


# ------------------------------------------------------------------ claim cards
def test_claim_cards_show_every_claim_of_a_section_and_no_thematic_break():
    """One card per claim of the section, in order, with its name, statement, verdict and test;
    no thematic break (an hr token) anywhere: it broke the rebuild from the cache (issue 18)."""
    claims = symbolic.paper_claims()
    for section in sorted({c.section for c in claims}):
        mine = [c for c in claims if c.section == section]
        text = reporting.claim_cards(claims, section).data
        assert [line for line in text.splitlines() if line.startswith("**`")] == [
            line
            for c in mine
            for line in reporting.claim_cards([c]).data.splitlines()
            if line.startswith("**`")
        ]
        for c in mine:
            assert f"**`{c.name}`**" in text and c.statement in text
            assert ("does not hold as printed" in reporting.claim_cards([c]).data) == (not c.holds)
            assert f"test_claim[{c.name}]" in text
        tokens = MarkdownIt().use(dollarmath_plugin).parse(text)
        assert not [t for t in tokens if t.type == "hr"]
    assert reporting.claim_cards(claims).data.count("**`") == len(claims)


def test_claim_cards_refuse_what_is_not_a_claim():
    with pytest.raises(TypeError, match="^claims must be Claim objects"):
        reporting.claim_cards(["not a claim"])
    with pytest.raises(TypeError, match="^section must be a str"):
        reporting.claim_cards([], section=3)
