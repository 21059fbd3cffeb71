r"""The registry of the paper's claims: one small decision function per claim, its words in a data file.

The words of every claim live in ``claims.toml`` (next to this module, shipped with the
package), one table ``[claims.<name>]`` per claim, keyed by the name of the function that
decides it: the paper's ``section``, the ``equation``, the ``statement`` as printed (Markdown
with LaTeX between ``$``), how it is decided (``method``) and for which geometries
(``scope``), for an erratum the ``weight`` of the error, ``stated_by`` for a statement the
book adds, and the ``found`` text: what the computation found (the correction, for an
erratum). A referee reads the file against the paper; the deciding functions hold no prose.

The deciding function is registered by a bare :func:`claim` (``@claim``), which finds its
table by the function's name. It takes no argument and returns ``holds`` (whether the claim
holds as printed), or ``(holds, fields)`` when the ``found`` text has fields: a dict of the
values it computed, each a str (LaTeX from ``tex``, a formatted number). A claim the data
file does not hold can still be registered with its words, ``@claim(section, statement,
method=..., scope=...)``; its function returns ``(holds, found)``, the text itself.

Fields are written ``<<name>>`` (a lowercase identifier), not ``{name}``: the texts are LaTeX,
full of braces, which ``str.format`` would make doubled everywhere, and ``$`` (the
``string.Template`` marker) delimits the math. ``<<`` and ``>>`` occur in no text
otherwise, and a stray one is an error. In ``scope``, ``<<NAME>>`` (uppercase) stands for
the words of ``NAME`` in the table ``[scopes]`` (``SCOPES``; a scope there may use those
above it): each geometry's words are written once. A line break in a text, with the spaces around it, reads as one space.

Checked when the package is imported: every table is well formed (known keys, allowed
words, fields and scope names spelled right), every registered function has a table, and
every table a function (``check_complete``, called by the package after it has imported
its section modules). When a claim is decided, the fields it returns must be exactly those
of its text. :func:`paper_claims` runs every registered function once and returns the
:class:`Claim` records in the order of the paper.
"""

from __future__ import annotations

import functools
import re
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from importlib import resources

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
    "SCOPES",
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

DATA_FILE = "claims.toml"
_MARKER = re.compile(r"<<([^<>]*)>>")
_FIELD = re.compile(r"[a-z][a-z0-9_]*")
_SCOPE_NAME = re.compile(r"[A-Z][A-Z0-9_]*")
_REQUIRED = ("section", "statement", "method", "scope", "found")
_OPTIONAL = ("equation", "weight", "stated_by")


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
    decide: Callable[[], object]
    stated_by: str = "paper"
    found: str | None = None  # the template of the data file; None: the function returns the text
    fields: frozenset[str] = frozenset()


def _check_words(section, method, scope, weight, stated_by, where=""):
    """Raise ValueError unless the words are allowed (``where`` names the claim's table)."""
    if section not in SECTIONS:
        raise ValueError(f"{where}section must be one of {SECTIONS}, got {section!r}")
    if method not in METHODS:
        raise ValueError(f"{where}method must be one of {tuple(METHODS)}, got {method!r}")
    if weight is not None and weight not in WEIGHTS:
        raise ValueError(f"{where}weight must be None or one of {WEIGHTS}, got {weight!r}")
    if stated_by not in STATED_BY:
        raise ValueError(f"{where}stated_by must be one of {STATED_BY}, got {stated_by!r}")
    if not scope:
        raise ValueError(f"{where}scope must say in words for which geometries the claim is decided")


def _fold(text):
    """A text of the data file as one line: a line break and the spaces around it read as one space."""
    return re.sub(r"[ \t]*\n[ \t]*", " ", text.strip())


def _markers(text, rule, where, key):
    """The names of the ``<<name>>`` markers of ``text``, each matching ``rule`` (None: no marker allowed).

    Raises ValueError on a name that does not match, on a stray ``<<`` or ``>>``, and on any
    marker where none is allowed.
    """
    names = _MARKER.findall(text)
    rest = _MARKER.sub("", text)
    if rule is None and names:
        raise ValueError(
            f"{where}{key} must hold no <<...>> marker (they are for found and scope), got {names}"
        )
    bad = [n for n in names if not rule.fullmatch(n)] if rule is not None else []
    if bad or "<<" in rest or ">>" in rest:
        what = "fields" if rule is _FIELD else "scope names"
        raise ValueError(
            f"{where}{key} must write its {what} as <<name>> with name matching {rule and rule.pattern}, "
            f"got {bad or 'an unpaired << or >>'}"
        )
    return names


def _resolve(scope, scopes, where):
    """``scope`` with each ``<<NAME>>`` replaced by the words of ``scopes[NAME]``."""
    unknown = [n for n in _markers(scope, _SCOPE_NAME, where, "scope") if n not in scopes]
    if unknown:
        raise ValueError(f"{where}scope names {unknown}, which [scopes] does not define (above it)")
    return _MARKER.sub(lambda m: scopes[m.group(1)], scope)


def read_claims(text):
    """The scopes and the claims' tables of the text of a ``claims.toml``, checked.

    Parameters
    ----------
    text : str
        The TOML text: a table ``[scopes]`` of named words and one table ``[claims.<name>]`` per claim.

    Returns
    -------
    (dict of str to str, dict of str to dict)
        The scopes' words by name, and each claim's table (its texts folded, its scope resolved,
        ``fields`` the frozenset of the names of its ``found`` text), in the order of the file.

    Raises
    ------
    ValueError
        If a table has an unknown or a missing key, a word that is not allowed, a scope name
        that is not in ``[scopes]``, or a malformed ``<<...>>`` marker; the message names the claim.
    """
    data = tomllib.loads(text)
    extra = set(data) - {"scopes", "claims"}
    if extra:
        raise ValueError(f"{DATA_FILE} must hold only the tables scopes and claims, got {sorted(extra)}")
    scopes = {}
    for name, words in data.get("scopes", {}).items():
        if not _SCOPE_NAME.fullmatch(name):
            raise ValueError(f"scope names must match {_SCOPE_NAME.pattern}, got {name!r}")
        scopes[name] = _resolve(_fold(words), scopes, f"scope {name!r} of {DATA_FILE}: ")
    return scopes, {name: _read_table(name, table, scopes) for name, table in data.get("claims", {}).items()}


def _read_table(name, table, scopes):
    where = f"claim {name!r} of {DATA_FILE}: "
    if not (name.isidentifier() and _FIELD.fullmatch(name)):
        raise ValueError(f"{where}a claim's name must be a snake_case function name")
    unknown = set(table) - set(_REQUIRED) - set(_OPTIONAL)
    missing = set(_REQUIRED) - set(table)
    if unknown or missing:
        raise ValueError(
            f"{where}keys must be {_REQUIRED} and optionally {_OPTIONAL}, "
            f"unknown {sorted(unknown)}, missing {sorted(missing)}"
        )
    if not all(isinstance(v, str) for v in table.values()):
        raise ValueError(f'{where}every value must be a string (equation too, e.g. "9")')
    entry = {k: _fold(v) for k, v in table.items()}
    entry.setdefault("equation", None)
    entry.setdefault("weight", None)
    entry.setdefault("stated_by", "paper")
    entry["scope"] = _resolve(entry["scope"], scopes, where)
    _check_words(
        entry["section"], entry["method"], entry["scope"], entry["weight"], entry["stated_by"], where
    )
    for key in ("statement", "equation", "weight", "stated_by"):
        if entry[key] is not None:
            _markers(entry[key], None, where, key)
    entry["fields"] = frozenset(_markers(entry["found"], _FIELD, where, "found"))
    return entry


_READ = read_claims(resources.files(__package__).joinpath(DATA_FILE).read_text(encoding="utf-8"))
#: The named scopes' words, keyed by name, that ``<<NAME>>`` stands for in a claim's scope (the table [scopes] of claims.toml).
SCOPES = _READ[0]
_DATA = _READ[1]

_REGISTRY: dict[str, _Entry] = {}


def scope_names(*names):
    """A module ``__getattr__`` (PEP 562) that serves the words of these scopes of ``SCOPES``.

    The section modules held them as constants (``section_iii.ADMISSIBLE``, ...) before the words
    moved to claims.toml; their names keep working through this.
    """

    def __getattr__(name):
        if name in names:
            return SCOPES[name]
        raise AttributeError(f"module has no attribute {name!r}")

    return __getattr__


def claim(
    section=None, statement=None, *, method=None, scope=None, equation=None, weight=None, stated_by="paper"
):
    """Register the decorated function as the decision of one claim (its name is the claim's name).

    Used bare, ``@claim`` (or ``@claim()``): the claim's words are the table ``[claims.<name>]``
    of ``claims.toml``, and the function returns ``holds``, or ``(holds, fields)`` with ``fields``
    the dict of the ``<<name>>`` values of its ``found`` text (module docstring).

    With the words given, ``@claim(section, statement, method=..., scope=...)`` registers a claim
    the data file does not hold; the function then returns
    ``(holds, found)`` with ``found`` the text itself.

    Parameters
    ----------
    section : str or callable, optional
        One of ``SECTIONS``; or, used bare, the decorated function.
    statement : str, optional
        The claim as printed, Markdown with LaTeX math between ``$``.
    method : str, optional
        One of the keys of ``METHODS``.
    scope : str, optional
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
        ``scope`` is empty, the name is registered already, or (used bare) ``claims.toml`` has no
        table of that name.
    """
    if callable(section) and statement is None and method is None and scope is None:
        return _register_from_data(section)
    if section is None and statement is None and method is None and scope is None:
        return _register_from_data
    _check_words(section, method, scope, weight, stated_by)

    def register(fn):
        _add(_Entry(fn.__name__, section, statement, equation, method, scope, weight, fn, stated_by))
        return fn

    return register


def _add(entry):
    if entry.name in _REGISTRY:
        raise ValueError(f"claim names must be unique, {entry.name!r} is registered already")
    _REGISTRY[entry.name] = entry


def _register_from_data(fn):
    name = fn.__name__
    if name not in _DATA:
        raise ValueError(f"claim {name!r} must have a table [claims.{name}] in {DATA_FILE}, and it has none")
    t = _DATA[name]
    _add(
        _Entry(
            name,
            t["section"],
            t["statement"],
            t["equation"],
            t["method"],
            t["scope"],
            t["weight"],
            fn,
            t["stated_by"],
            t["found"],
            t["fields"],
        )
    )
    return fn


def check_complete():
    """Raise ValueError if a table of ``claims.toml`` has no registered function (the package calls it on import)."""
    orphans = [name for name in _DATA if name not in _REGISTRY]
    if orphans:
        raise ValueError(
            f"every table of {DATA_FILE} must have a function registered with @claim, {orphans} have none"
        )


def _found(entry, result):
    """(holds, found text) of a deciding function's ``result``, its fields put into its template."""
    if entry.found is None:
        return result
    holds, fields = result if isinstance(result, tuple) else (result, {})
    if not isinstance(fields, dict):
        raise TypeError(
            f"claim {entry.name!r} must return holds or (holds, dict of fields), got {type(fields).__name__}"
        )
    if set(fields) != entry.fields:
        raise ValueError(
            f"claim {entry.name!r} must return exactly the fields of its found text in {DATA_FILE}, "
            f"{sorted(entry.fields)}; missing {sorted(entry.fields - set(fields))}, "
            f"extra {sorted(set(fields) - entry.fields)}"
        )
    wrong = sorted(k for k, v in fields.items() if not isinstance(v, str))
    if wrong:
        raise TypeError(
            f"claim {entry.name!r} must return its fields as str (LaTeX, formatted numbers), {wrong} are not"
        )
    return holds, _MARKER.sub(lambda m: fields[m.group(1)], entry.found)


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
    holds, found = _found(entry, entry.decide())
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
