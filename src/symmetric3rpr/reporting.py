r"""Numbers, formulas and tables as text for the book's pages: the presentation of results.

Presentation only, beside :mod:`symmetric3rpr.plotting`: the chapters compute with the
mathematics modules and show what they return through these functions, written once.

* :func:`sci`: a number as LaTeX in scientific notation, :math:`5.6 \times 10^{-17}` (never ``5.6e-17``);
* :func:`markdown_table` and :func:`table`: a Markdown table whose cells cannot break their row
  (a ``|`` inside a cell, e.g. in :math:`|A_iB_i|^2`, is escaped);
* :func:`equations`: aligned equations from LaTeX strings or sympy expressions;
* :func:`glue_math` and :func:`glue_sci`: glue a formula or a number, shown in the prose by the MyST
  role ``glue:md`` with the format ``myst``;
* :func:`claim_cards`: the claims of :func:`symmetric3rpr.symbolic.paper_claims` as Markdown cards.

Every text these functions build is refused (ValueError) if it holds a control character: a
LaTeX string written without ``r`` turns ``\b`` and ``\a`` into backspace and bell, and the page
would show ``eta`` and ``pprox`` with box glyphs.
"""

from __future__ import annotations

import math
import numbers
import unicodedata

import sympy as sp
from IPython.display import Markdown, Math

try:  # the book's builder: only the glue_* functions need it
    from myst_nb import glue
except ImportError:  # pragma: no cover - myst_nb ships with jupyter-book
    glue = None

__all__ = [
    "sci",
    "math_text",
    "markdown_table",
    "table",
    "equations",
    "glue_math",
    "glue_sci",
    "check_text",
    "claim_cards",
]


def check_text(name, text):
    """Return ``text`` if it is a string free of control characters (a newline allowed), else raise.

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    text : str

    Raises
    ------
    TypeError
        If ``text`` is not a string.
    ValueError
        If it holds a control character other than a newline.
    """
    if not isinstance(text, str):
        raise TypeError(f"{name} must be a string, got {type(text).__name__}")
    bad = [(i, ch) for i, ch in enumerate(text) if unicodedata.category(ch) == "Cc" and ch != "\n"]
    if bad:
        i, ch = bad[0]
        raise ValueError(
            f"{name} must hold no control character, found {ch!r} at {i} in {text!r} "
            r"(a LaTeX string needs an r prefix: f'\beta' is a backspace and 'eta')"
        )
    return text


def sci(x, digits=1):
    r"""``x`` as LaTeX in scientific notation: ``5.6 \times 10^{-17}``, ``0`` for zero.

    Parameters
    ----------
    x : float
        A real number (int, float or numpy scalar).
    digits : int, optional
        Digits after the decimal point of the mantissa (0 to 15).

    Returns
    -------
    str
        LaTeX without the ``$``; the exponent 0 is left out (``3.2``).

    Raises
    ------
    TypeError
        If ``x`` is not a real number or ``digits`` not an integer.
    ValueError
        If ``x`` is not finite or ``digits`` is out of range.

    Examples
    --------
    >>> sci(5.6e-17)
    '5.6 \\times 10^{-17}'
    >>> sci(-1234.5, digits=2)
    '-1.23 \\times 10^{3}'
    >>> sci(0.0)
    '0'
    """
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        raise TypeError(f"x must be a real number, got {type(x).__name__}")
    if isinstance(digits, bool) or not isinstance(digits, numbers.Integral):
        raise TypeError(f"digits must be an integer, got {type(digits).__name__}")
    if not 0 <= digits <= 15:
        raise ValueError(f"digits must be between 0 and 15, got {digits}")
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"x must be finite, got {x}")
    if x == 0:
        return "0"
    mantissa, exponent = f"{x:.{digits}e}".split("e")
    return mantissa if int(exponent) == 0 else rf"{mantissa} \times 10^{{{int(exponent)}}}"


def math_text(latex):
    """``latex`` as inline math of Markdown, ``$latex$`` (checked by :func:`check_text`)."""
    check_text("latex", latex)
    if "$" in latex:
        raise ValueError(f"latex must not contain '$' (it is put between two), got {latex!r}")
    return f"${latex.strip()}$"


def _cell(value):
    """One table cell: a string with every ``|`` escaped, so that it cannot end the cell."""
    text = check_text("a table cell", value if isinstance(value, str) else str(value))
    if "\n" in text:
        raise ValueError(f"a table cell must be one line, got {text!r}")
    if r"\|" in text:
        raise ValueError(rf"a table cell must not contain '\|' (write \Vert in LaTeX), got {text!r}")
    return text.replace("|", r"\|")


def markdown_table(header, rows):
    r"""A Markdown table (MyST's pipe table) whose cells cannot break their row.

    Parameters
    ----------
    header : list
        The column titles.
    rows : list
        The cells, each converted with :class:`str`; every row has as many cells as ``header``.
        A ``|`` in a cell (e.g. ``$|A_iB_i|^2$``) is escaped as ``\|``.

    Returns
    -------
    str

    Raises
    ------
    ValueError
        If a row has another number of cells than ``header``, ``header`` is empty, or a cell
        holds a newline, a control character or ``\|``.

    Examples
    --------
    >>> print(markdown_table(["check", "error"], [("$|A_iB_i|^2$", 0)]))
    | check | error |
    |---|---|
    | $\|A_iB_i\|^2$ | 0 |
    """
    header = [_cell(h) for h in header]
    if not header:
        raise ValueError("header must name at least one column")
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for k, row in enumerate(rows):
        cells = [_cell(v) for v in row]
        if len(cells) != len(header):
            raise ValueError(f"rows must have {len(header)} cells like the header, row {k} has {len(cells)}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def table(header, rows):
    """:func:`markdown_table`, displayed as Markdown (rendered by MyST in the book).

    Returns
    -------
    IPython.display.Markdown
    """
    return Markdown(markdown_table(header, rows))


def equations(*rows):
    r"""Aligned equations ``left = right``, one per row, as displayed math.

    Parameters
    ----------
    *rows : tuple
        Pairs ``(left, right)``, each side a LaTeX string or a sympy expression (written with ``sympy.latex``).

    Returns
    -------
    IPython.display.Math
        ``\begin{aligned} left &= right,\\ ... \end{aligned}``.
    """
    tex = []
    for k, row in enumerate(rows):
        if len(row) != 2:
            raise ValueError(f"rows must be pairs (left, right), row {k} has {len(row)} items")
        left, right = (
            check_text("an equation's side", v) if isinstance(v, str) else sp.latex(v) for v in row
        )
        tex.append(f"{left} &= {right}")
    return Math(r"\begin{aligned}" + r",\\ ".join(tex) + r"\end{aligned}")


def _glue():
    if glue is None:  # pragma: no cover - myst_nb ships with jupyter-book
        raise ImportError("glue_math and glue_sci need myst_nb, installed with jupyter-book")
    return glue


def glue_math(name, latex):
    """Glue ``$latex$`` as Markdown under ``name``, shown in the prose by the role ``glue:md`` (format ``myst``).

    Parameters
    ----------
    name : str
    latex : str
        Inline LaTeX, checked by :func:`check_text`.
    """
    _glue()(check_text("name", name), Markdown(math_text(latex)), display=False)


def glue_sci(name, x, digits=1):
    r"""Glue the number ``x`` as :math:`5.6 \times 10^{-17}` (:func:`sci`), shown by the role ``glue:md`` (format ``myst``)."""
    glue_math(name, sci(x, digits))


_CLAIM_FIELDS = (
    "name",
    "section",
    "statement",
    "holds",
    "detail",
    "equation",
    "method",
    "scope",
    "decided_by",
)


def _claim_card(c):
    """One claim as a Markdown block: statement, verdict, method and scope, links, what was found."""
    verdict = "holds" if c.holds else f"**does not hold as printed** ({c.weight})"
    eq = f" · equation {{eq}}`paper-eq-{c.equation}`" if c.equation else ""
    test = f"tests/test_symbolic_{c.decided_by.split('.')[-2]}.py::test_claim[{c.name}]"
    return "\n".join(
        [
            f"**`{c.name}`** — {verdict}{eq}",
            "",
            f"> {c.statement}",
            "",
            f"*Method:* {c.method} · *scope:* {c.scope}  ",
            f"*Decided by* `{c.decided_by}` · *tested by* `{test}`",
            "",
            f"*Found:* {c.detail}",
            "",
        ]
    )


def claim_cards(claims, section=None):
    """The claims as Markdown cards, one after another (those of one ``section`` of the paper, or all).

    Each card: the claim's name and verdict (and equation), its statement as a quotation, its method
    and scope, the function that decides it and its test, and what the computation found. No
    thematic break (``---``) separates the cards: read back from the execution cache, a rendered
    output's transition node lands inside myst-nb's mime bundle and breaks the build
    (``KeyError: 'mime_type'``, issue 18); each card starts with its bold name line instead.

    Parameters
    ----------
    claims : list of symmetric3rpr.symbolic.Claim
    section : str, optional
        Keep the claims of this section (e.g. ``"III-A"``).

    Returns
    -------
    IPython.display.Markdown
    """
    claims = list(claims)
    for k, c in enumerate(claims):
        missing = [f for f in _CLAIM_FIELDS if not hasattr(c, f)]
        if missing:
            raise TypeError(
                f"claims must be Claim objects (symbolic.paper_claims()), item {k} has no {missing[0]}"
            )
    if section is not None and not isinstance(section, str):
        raise TypeError(f"section must be a str such as 'III-A' or None, got {type(section).__name__}")
    text = "\n".join(_claim_card(c) for c in claims if section is None or c.section == section)
    return Markdown(check_text("claim_cards", text))
