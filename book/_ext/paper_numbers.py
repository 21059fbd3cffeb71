"""Sphinx extension: the book shows the paper's own equation and figure numbers.

Sphinx numbers labelled equations one after another on each page, and figures
one after another through the book. Here a display equation labelled
``paper-eq-N`` is numbered ``N`` (its number in the paper), in its own
``(N)`` tag and in every ``{eq}`` reference to it; a figure named
``paper-fig-N`` is numbered ``N``, in its caption and in every ``{numref}``.
Figures that are not the paper's are numbered after the paper's eleven, so no
number is shown twice. Only the paper's equations may carry a label (so no
second, conflicting equation number appears), and the build warns (an error
under ``-W``) if any equation (1)-(17) or figure 1-11 of the paper is missing.
It also removes repeated inline scripts from the pages (see ``unique_scripts``).

Needs ``math_numfig = False`` (set in ``_config.yml``), so that Sphinx uses
the equation numbers set here rather than per-page counters.
"""

from __future__ import annotations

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
            logger.warning("equation label %r: the paper has equations (1)-(%d)", label,
                           PAPER_EQUATIONS, location=node)
            continue
        node["number"] = number
        domain.equations[label] = (docname, number)


def number_figures(app, env):
    """Renumber figures after Sphinx has numbered them (env-get-updated, late)."""
    extra = PAPER_FIGURES
    for figtypes in env.toc_fignumbers.values():
        figures = figtypes.get("figure", {})
        for figure_id in figures:
            match = FIGURE.fullmatch(figure_id)
            if match and 1 <= int(match.group(1)) <= PAPER_FIGURES:
                figures[figure_id] = (int(match.group(1)),)
            else:
                extra += 1
                figures[figure_id] = (extra,)
    return []


def check_complete(app, env):
    """Warn if an equation or a figure of the paper is missing from the book."""
    equations = env.get_domain("math").equations
    missing = [n for n in range(1, PAPER_EQUATIONS + 1) if f"paper-eq-{n}" not in equations]
    if missing:
        logger.warning("equations of the paper missing from the book: %s",
                       ", ".join(f"({n})" for n in missing))
    labels = env.get_domain("std").anonlabels
    missing = [n for n in range(1, PAPER_FIGURES + 1) if f"paper-fig-{n}" not in labels]
    if missing:
        logger.warning("figures of the paper missing from the book: %s",
                       ", ".join(str(n) for n in missing))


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


def setup(app):
    app.connect("html-page-context", unique_scripts, priority=900)
    app.connect("doctree-read", number_equations)
    app.connect("env-get-updated", number_figures, priority=900)
    app.connect("env-check-consistency", check_complete)
    return {"version": "1.0", "parallel_read_safe": False, "parallel_write_safe": True}
