r"""The paper, checked by sympy: every formula derived again and compared with the one printed.

Each formula of Sections II-V is *derived* (module ``derivations``)
from the definition of the glide reflection (Section II) and from equations
(4)-(6), then compared with the formula as printed in the paper. Each claim is
one small function, in one module per section of the paper, registered by name
(module ``_registry``) with its words, kept in the data file ``claims.toml``: section,
equation, printed statement, method (``"proof"``, ``"exact"``, ``"numeric"``), scope and
what the computation found. :func:`paper_claims` returns one :class:`Claim` per decidable statement;
a claim that does not hold is an erratum, its ``detail`` gives the corrected
form and its ``weight`` says how serious it is.

Derivations and verdicts are cached: a fresh :func:`paper_claims` takes seconds
(``benchmarks/bench_symbolic.py`` measures it; the README gives the figure); later calls are free.
"""

from . import _registry, derivations, section_ii, section_iii, section_iv, section_v  # noqa: F401  (registers claims)
from ._registry import *  # noqa: F403  (Claim, claim, paper_claims, claims_by_name, ...)
from .derivations import *  # noqa: F403  (the derived objects of derivations.__all__)
from .derivations import X, Y, Z, b, c, d, delta2, delta3, g, h, r, s, t  # noqa: F401  (symbols, for substitutions)

_registry.check_complete()  # every table of claims.toml has its function in a section module

__all__ = [*_registry.__all__, *derivations.__all__]
