r"""The registry of the paper's claims: one small decision function per claim.

A claim is registered with :func:`claim`, which records the paper's section,
the equation, the statement as printed (Markdown with LaTeX between ``$``), how
it is decided (``method``) and for which geometries (``scope``), and for an
erratum the weight of the error. The decorated function takes no argument and
returns ``(holds, found)``: whether the claim holds as printed and what the
computation found (Markdown with LaTeX), the correction for an erratum.
:func:`paper_claims` runs every registered function once and returns the
:class:`Claim` records in the order of the paper.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

__all__ = [
    "Claim",
    "claim",
    "registered",
    "verdict",
    "paper_claims",
    "claims_by_name",
    "METHODS",
    "SECTIONS",
    "WEIGHTS",
    "STATED_BY",
]

#: How a claim is decided, from the strongest to the weakest.
METHODS = {
    "proof": "an identity or a derivation valid for every admissible geometry (b > 0, h ≠ 0 unless said)",
    "exact": "exact arithmetic (rationals, algebraic numbers, Gröbner bases) on the named geometries",
    "numeric": "floating-point computation on the named geometries",
}
#: The weight of an erratum, in words.
WEIGHTS = ("a wrong formula", "a slip of wording", "a rounding-level gap")
SECTIONS = ("II", "III-A", "III-B", "III-C", "IV", "V")
#: Who states a claim, the paper or this book (a statement the paper does not make, decided the same way).
STATED_BY = ("paper", "book")


@dataclass(frozen=True)
class Claim:
    """One decidable claim of the paper and what the computation found.

    Attributes
    ----------
    name : str
        Stable snake_case identifier.
    section : str
        The paper's section, e.g. ``"III-A"``.
    statement : str
        The claim as printed (transcribed), Markdown with LaTeX math between ``$``.
    holds : bool
        Whether the computation confirms it as printed.
    detail : str
        What the computation found (Markdown with LaTeX); for a claim that does
        not hold, the corrected form.
    equation : str or None
        The paper's equation number (e.g. ``"9"``), if the claim is about one.
    method : str
        ``"proof"``, ``"exact"`` or ``"numeric"`` (see ``METHODS``).
    scope : str
        The geometries for which it was decided, in words.
    weight : str or None
        For an erratum, one of ``WEIGHTS``; None for a claim that holds.
    decided_by : str
        The dotted name of the function that decides it.
    stated_by : str
        ``"paper"`` for a claim of the paper, ``"book"`` for one this book adds (see ``STATED_BY``).
    """

    name: str
    section: str
    statement: str
    holds: bool
    detail: str
    equation: str | None = None
    method: str = "proof"
    scope: str = ""
    weight: str | None = None
    decided_by: str = ""
    stated_by: str = "paper"


@dataclass(frozen=True)
class _Entry:
    name: str
    section: str
    statement: str
    equation: str | None
    method: str
    scope: str
    weight: str | None
    decide: Callable[[], tuple[bool, str]]
    stated_by: str = "paper"


_REGISTRY: dict[str, _Entry] = {}


def claim(section, statement, *, method, scope, equation=None, weight=None, stated_by="paper"):
    """Register the decorated function as the decision of one claim (its name is the claim's name).

    Parameters
    ----------
    section : str
        One of ``SECTIONS``.
    statement : str
        The claim as printed, Markdown with LaTeX math between ``$``.
    method : str
        One of the keys of ``METHODS``.
    scope : str
        The geometries covered, in words.
    equation : str, optional
        The paper's equation number.
    weight : str, optional
        For an erratum, one of ``WEIGHTS``.
    stated_by : str, optional
        ``"paper"`` (the default) or ``"book"``, for a statement this book adds.

    Raises
    ------
    ValueError
        If ``section``, ``method``, ``weight`` or ``stated_by`` is not one of the allowed words,
        ``scope`` is empty, or the name is registered already.
    """
    if section not in SECTIONS:
        raise ValueError(f"section must be one of {SECTIONS}, got {section!r}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {tuple(METHODS)}, got {method!r}")
    if weight is not None and weight not in WEIGHTS:
        raise ValueError(f"weight must be None or one of {WEIGHTS}, got {weight!r}")
    if stated_by not in STATED_BY:
        raise ValueError(f"stated_by must be one of {STATED_BY}, got {stated_by!r}")
    if not scope:
        raise ValueError("scope must say in words for which geometries the claim is decided")

    def register(fn):
        if fn.__name__ in _REGISTRY:
            raise ValueError(f"claim names must be unique, {fn.__name__!r} is registered already")
        _REGISTRY[fn.__name__] = _Entry(
            fn.__name__, section, statement, equation, method, scope, weight, fn, stated_by
        )
        return fn

    return register


def registered():
    """The names of the registered claims, in the order of the paper.

    Returns
    -------
    list of str
    """
    return list(_REGISTRY)


@functools.lru_cache(maxsize=None)
def _decide(name):
    entry = _REGISTRY[name]
    holds, found = entry.decide()
    return Claim(
        entry.name,
        entry.section,
        entry.statement,
        bool(holds),
        found,
        entry.equation,
        entry.method,
        entry.scope,
        entry.weight,
        f"{entry.decide.__module__}.{entry.name}",
        entry.stated_by,
    )


def verdict(name):
    """The decided :class:`Claim` of one registered name (cached), for claims that rest on another.

    Raises
    ------
    ValueError
        If no claim of that name is registered.
    """
    if name not in _REGISTRY:
        raise ValueError(f"name must be a registered claim, got {name!r}")
    return _decide(name)


def paper_claims():
    r"""Every decidable claim of Sections II-V of the paper, and those the book adds, decided by sympy (and numerics where said).

    Each formula is derived from the glide reflection and equations (4)-(6)
    and compared with the printed one (equations (1)-(17), the constant term
    and discriminant of the bifurcation cubic of Section IV, the
    characteristic curves and the example's numbers of Section V).

    A fresh call takes seconds (``benchmarks/bench_symbolic.py`` measures it); the result is cached.

    Returns
    -------
    list of Claim
        In the order of the paper. A claim with ``holds=False`` is an erratum;
        its ``detail`` gives the corrected form and its ``weight`` how serious it is.
        ``stated_by`` tells the paper's claims from the book's own.
    """
    return [_decide(name) for name in _REGISTRY]


def claims_by_name():
    """The claims of :func:`paper_claims` keyed by their ``name``.

    Returns
    -------
    dict of str to Claim
    """
    return {cl.name: cl for cl in paper_claims()}
