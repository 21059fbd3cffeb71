"""Sphinx extension: the bibliography's labels are author and year, as the citations are.

The book cites author-year (``bibtex_reference_style: author_year``: "Hunt and Primrose
[1993]"); pybtex's ``plain`` style would number the list ([1], [2], ...), so that a reader
finds no "Hunt and Primrose 1993" there. The style ``author_year_list`` registered here is
``plain`` (same entries, same order: by author, year, title) with labels "Hunt 1983",
"Hunt and Primrose 1993", "Coste et al. 2016", and "a", "b" after the year where two
entries would have the same label. Set ``bibtex_default_style: author_year_list``.
"""

from __future__ import annotations

from collections import Counter

import pybtex.plugin
from pybtex.richtext import Text
from pybtex.style.formatting.plain import Style as PlainStyle
from pybtex.style.labels import BaseLabelStyle

STYLE_NAME = "author_year_list"


def _family(person):
    return Text.from_latex(" ".join(person.prelast_names + person.last_names)).render_as("text")


def author_year_label(entry):
    """ "Family 1983", "Family and Other 1993", "Family et al. 2016" (editors if no author)."""
    people = entry.persons.get("author") or entry.persons.get("editor") or []
    names = [_family(p) for p in people]
    if not names:
        who = entry.fields.get("key", entry.key)
    elif len(names) == 1:
        who = names[0]
    elif len(names) == 2:
        who = f"{names[0]} and {names[1]}"
    else:
        who = f"{names[0]} et al."
    return f"{who} {entry.fields.get('year', 'n.d.')}"


class AuthorYearLabelStyle(BaseLabelStyle):
    """Labels by author and year, made unique with a, b, ... in the list's order."""

    def format_labels(self, sorted_entries):
        labels = [author_year_label(e) for e in sorted_entries]
        repeated = {label for label, n in Counter(labels).items() if n > 1}
        seen = Counter()
        for label in labels:
            if label in repeated:
                seen[label] += 1
                yield f"{label}{'abcdefghijklmnopqrstuvwxyz'[seen[label] - 1]}"
            else:
                yield label


class AuthorYearListStyle(PlainStyle):
    default_label_style = AuthorYearLabelStyle


def setup(app):
    pybtex.plugin.register_plugin("pybtex.style.formatting", STYLE_NAME, AuthorYearListStyle)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
