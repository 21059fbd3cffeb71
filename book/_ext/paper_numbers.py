"""Sphinx extension: the book shows the paper's own equation and figure numbers.

Sphinx numbers labelled equations one after another on each page, and figures
one after another through the book. Here a display equation labelled
``paper-eq-N`` is numbered ``N`` (its number in the paper), in its own
``(N)`` tag and in every ``{eq}`` reference to it; a figure named
``paper-fig-N`` is numbered ``N``, in its caption and in every ``{numref}``.
Figures that are not the paper's have a series of their own, B1, B2, ... in the
order of the book ("Fig. B1"), so that "Fig. N" always means the paper's Fig. N. Only the paper's equations may carry a label (so no
second, conflicting equation number appears), and the build warns (an error
under ``-W``) if any equation (1)-(17) or figure 1-11 of the paper is missing.
It also loads MathJax on every page (the navigation shows titles with math), removes
repeated inline scripts from the pages (see ``unique_scripts``) and
resolves, for the API reference, the short names that docstrings use
(``Manipulator.platform``), re-exported names (``symmetric3rpr.plan_path``), and the
words of numpydoc type specifications (``ndarray, shape (N, 3)``); references to other
libraries are shown as text, since the book has no network for their pages, and so are
references to private names (``_Explorer.update``), which have no page.

Needs ``math_numfig = False`` (set in ``_config.yml``), so that Sphinx uses
the equation numbers set here rather than per-page counters.
"""

from __future__ import annotations

import importlib
import inspect
import re

from docutils import nodes
from sphinx.util import logging

logger = logging.getLogger(__name__)

EQUATION = re.compile(r"paper-eq-(\d+)")
FIGURE = re.compile(r"paper-fig-(\d+)")
PAPER_EQUATIONS = 17
PAPER_FIGURES = 11


def number_equations(app, doctree):
    """Give each ``paper-eq-N`` block the number N (doctree-read)."""
    domain = app.env.get_domain("math")
    docname = app.env.docname
    for node in doctree.findall(nodes.math_block):
        label = node.get("label")
        if not label:
            continue
        match = EQUATION.fullmatch(label)
        if match is None:
            logger.warning(
                "equation label %r: only the paper's equations are numbered, and their "
                "labels are paper-eq-N with N their number in the paper",
                label,
                location=node,
            )
            continue
        number = int(match.group(1))
        if not 1 <= number <= PAPER_EQUATIONS:
            logger.warning(
                "equation label %r: the paper has equations (1)-(%d)", label, PAPER_EQUATIONS, location=node
            )
            continue
        node["number"] = number
        domain.equations[label] = (docname, number)


BOOK_SERIES = "B"  # the book's own figures: Fig. B1, B2, ...


def number_figures(app, env):
    """Renumber figures after Sphinx has numbered them (env-get-updated, late): the paper's
    by their number in the paper, the book's own as B1, B2, ... in the order of the book
    (Sphinx joins the parts of a number with dots, so a one-part string prints as is)."""
    extra = 0
    for figtypes in env.toc_fignumbers.values():
        figures = figtypes.get("figure", {})
        for figure_id in figures:
            match = FIGURE.fullmatch(figure_id)
            if match and 1 <= int(match.group(1)) <= PAPER_FIGURES:
                figures[figure_id] = (int(match.group(1)),)
            else:
                extra += 1
                figures[figure_id] = (f"{BOOK_SERIES}{extra}",)
    return []


def check_complete(app, env):
    """Warn if an equation or a figure of the paper is missing from the book."""
    equations = env.get_domain("math").equations
    missing = [n for n in range(1, PAPER_EQUATIONS + 1) if f"paper-eq-{n}" not in equations]
    if missing:
        logger.warning(
            "equations of the paper missing from the book: %s", ", ".join(f"({n})" for n in missing)
        )
    labels = env.get_domain("std").anonlabels
    missing = [n for n in range(1, PAPER_FIGURES + 1) if f"paper-fig-{n}" not in labels]
    if missing:
        logger.warning("figures of the paper missing from the book: %s", ", ".join(str(n) for n in missing))


def unique_scripts(app, pagename, templatename, context, doctree):
    """Drop repeated inline scripts (sphinx-thebe's configuration is added twice).

    A second ``const THEBE_JS_URL = ...`` is a JavaScript error on every page.
    """
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, kept = set(), []
    for script in scripts:
        # an inline script's filename is None or "", depending on who added it
        name = getattr(script, "filename", script) or ""
        key = (str(name), tuple(sorted((k, str(v)) for k, v in getattr(script, "attributes", {}).items())))
        if key not in seen:
            seen.add(key)
            kept.append(script)
    context["script_files"] = kept


# References the API pages cannot resolve to a page of this book.
PACKAGE = "symmetric3rpr"
# Other libraries have no pages here (no intersphinx: the book builds offline).
EXTERNAL = (
    "matplotlib",
    "mpl_toolkits",
    "numpy",
    "np",
    "sympy",
    "ipywidgets",
    "IPython",
    "functools",
    "dataclasses",
    "typing",
    "collections",
)
# Words of numpydoc type specifications ("ndarray, shape (N, 3)", "{0, 1, 2, 3}", "int or
# ndarray of int", "color", "optional"): napoleon turns each into a class reference.
TYPE_WORDS = re.compile(
    r"(array_like|array-like|ndarray|array|scalar|optional|default|shape|"
    r"color|callable|of|or|and|\W.*|.*\W|[A-Za-z]|[0-9]+|[a-z]+_like)"
)


def _lookup(path):
    """The object at a dotted path (modules imported as needed), or None."""
    parts = path.split(".")
    for split in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:split]))
        except ImportError:
            continue
        for part in parts[split:]:
            obj = getattr(obj, part, None)
            if obj is None:
                return None
        return obj
    return None


def _canonical(target, module):
    """Full documented name of ``target``, written short in a docstring or re-exported.

    ``Manipulator.platform`` in a docstring of ``symmetric3rpr.plotting`` is
    ``symmetric3rpr.kinematics.Manipulator.platform``; ``symmetric3rpr.plan_path``
    is ``symmetric3rpr.planning.plan_path``. A last part that is not an attribute
    of its class (a dataclass field) is kept as written.
    """
    modules = [module] if module else []
    modules += [PACKAGE] + [
        f"{PACKAGE}.{name}"
        for name in (
            "kinematics",
            "coordinates",
            "singularities",
            "cusps",
            "surfaces",
            "assembly_modes",
            "planning",
            "symbolic",
            "plotting",
            "widgets",
        )
    ]
    parts = target.split(".")
    for prefix in [""] + [m + "." for m in modules]:
        for keep in (len(parts), len(parts) - 1):
            if keep < 1:
                continue
            obj = _lookup(prefix + ".".join(parts[:keep]))
            if obj is None:
                continue
            if inspect.ismodule(obj):
                name = obj.__name__
            elif getattr(obj, "__module__", None) and getattr(obj, "__qualname__", None):
                name = f"{obj.__module__}.{obj.__qualname__}"
            else:
                continue
            if not name.startswith(PACKAGE):
                continue
            return ".".join([name] + parts[keep:])
    return None


def resolve_references(app, env, node, contnode):
    """missing-reference: short names of the package, other libraries, numpydoc types."""
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    if target.split(".")[0] in EXTERNAL:
        return contnode
    if node.get("reftype") in ("class", "obj") and TYPE_WORDS.fullmatch(target):
        return contnode
    if any(part.startswith("_") and not part.startswith("__") for part in target.split(".")):
        return contnode  # a private name has no page in the API reference
    canonical = _canonical(target, node.get("py:module"))
    if canonical is None or canonical == target:
        return None
    domain = env.get_domain("py")
    if canonical not in domain.objects:
        return None
    return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], canonical, node, contnode)


def setup(app):
    # MathJax on every page: the navigation bar shows chapter titles with math ($C$,
    # $\rho_1^2$) on pages that have none of their own (search, index, sources).
    app.set_html_assets_policy("always")
    app.connect("missing-reference", resolve_references)
    app.connect("html-page-context", unique_scripts, priority=900)
    app.connect("doctree-read", number_equations)
    app.connect("env-get-updated", number_figures, priority=900)
    app.connect("env-check-consistency", check_complete)
    return {"version": "1.0", "parallel_read_safe": False, "parallel_write_safe": True}
