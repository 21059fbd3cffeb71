"""paper_claims(): the registry (symmetric3rpr.symbolic) against the single module it replaced.

The single module symbolic.py of git commit 2eae9eb is loaded from
`git show 2eae9eb:src/symmetric3rpr/symbolic.py` into a temporary module; both
decide every claim from empty caches (the package's own caches and sympy's are
cleared before each run), interleaved in this one process (the order swapped
every run, after one small warm-up of sympy's lazily imported parts), N_RUNS
times each.
The script prints each run, the medians and the ratio new / old. The registry
decides more claims than the old module (the list is printed).

Run with `make bench` (or set SYMBOLIC_BENCH_RUNS for fewer or more runs).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
import types
from pathlib import Path

import sympy as sp
from sympy.core.cache import clear_cache

from symmetric3rpr import symbolic
from symmetric3rpr.symbolic import _registry, derivations, section_ii, section_iii, section_iv, section_v

OLD_COMMIT = "2eae9eb"
OLD_PATH = "src/symmetric3rpr/symbolic.py"
N_RUNS = int(os.environ.get("SYMBOLIC_BENCH_RUNS", "3"))


def old_source():
    """The source of the old single-module symbolic.py, or None when git or the commit is not at hand."""
    root = Path(__file__).resolve().parents[1]
    try:
        out = subprocess.run(
            ["git", "show", f"{OLD_COMMIT}:{OLD_PATH}"],
            cwd=root,
            capture_output=True,
            text=True,
            check=True,
            timeout=60,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout


def run_old(source):
    """Decide the old module's claims from a fresh module (fresh caches); (seconds, claim names)."""
    clear_cache()
    module = types.ModuleType("symbolic_2eae9eb")
    module.__file__ = f"<{OLD_COMMIT}:{OLD_PATH}>"
    sys.modules[module.__name__] = module  # dataclasses look the module up
    exec(compile(source, module.__file__, "exec"), module.__dict__)
    t0 = time.perf_counter()
    claims = module.paper_claims()
    elapsed = time.perf_counter() - t0
    del sys.modules[module.__name__]
    return elapsed, [c.name for c in claims]


def run_new():
    """Decide the registry's claims with every cache cleared; (seconds, claim names)."""
    clear_cache()
    for mod in (_registry, derivations, section_ii, section_iii, section_iv, section_v):
        for obj in vars(mod).values():
            if callable(getattr(obj, "cache_clear", None)):
                obj.cache_clear()
    t0 = time.perf_counter()
    claims = symbolic.paper_claims()
    return time.perf_counter() - t0, [c.name for c in claims]


def warm_up():
    """Import the lazily loaded parts of sympy (factoring, Groebner bases, LaTeX) before any timed run."""
    x, y = sp.symbols("x y")
    sp.groebner([x**2 - y, x * y - 1], x, y, order="lex")
    sp.latex(sp.factor(sp.discriminant(x**3 - y * x + 1, x)))
    sp.simplify(sp.sqrt(2) * sp.cos(x) ** 2 + sp.sqrt(2) * sp.sin(x) ** 2)


def main():
    source = old_source()
    warm_up()
    if source is None:
        print(f"git show {OLD_COMMIT}:{OLD_PATH} failed: timing the registry only")
    old_times, new_times = [], []
    old_names = new_names = []
    for k in range(N_RUNS):
        if k % 2:
            t_new, new_names = run_new()
        if source is not None:
            t_old, old_names = run_old(source)
            old_times.append(t_old)
        if not k % 2:
            t_new, new_names = run_new()
        new_times.append(t_new)
        old_txt = f"old {old_times[-1]:6.2f} s   " if source is not None else ""
        print(f"run {k + 1}: {old_txt}new {t_new:6.2f} s", flush=True)
    new_med = statistics.median(new_times)
    print(f"registry ({len(new_names)} claims): median {new_med:.2f} s")
    if source is not None:
        old_med = statistics.median(old_times)
        print(f"old module {OLD_COMMIT} ({len(old_names)} claims): median {old_med:.2f} s")
        print(f"ratio new / old: {new_med / old_med:.2f}")
        print("claims only in the registry:", ", ".join(sorted(set(new_names) - set(old_names))) or "none")


if __name__ == "__main__":
    main()
