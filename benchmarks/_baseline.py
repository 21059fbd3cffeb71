"""The package of another src tree (an older checkout's), loaded beside this one, for the benchmarks'
side-by-side comparisons (bench_cells, bench_widgets, bench_explorer_plans)."""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys

NAME = "baseline_symmetric3rpr"


def load_baseline(path, *submodules):
    """The package of the src directory ``path`` as ``baseline_symmetric3rpr`` (its ``submodules``
    imported too, e.g. ``"cells"``), loaded once."""
    if NAME not in sys.modules:
        root = os.path.join(path, "symmetric3rpr")
        spec = importlib.util.spec_from_file_location(
            NAME, os.path.join(root, "__init__.py"), submodule_search_locations=[root]
        )
        module = importlib.util.module_from_spec(spec)
        sys.modules[NAME] = module
        spec.loader.exec_module(module)
    for name in submodules:
        importlib.import_module(f"{NAME}.{name}")
    return sys.modules[NAME]
