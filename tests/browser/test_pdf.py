"""The book as one PDF (``make pdf``: ``book/_ext/print_pdf.py``), opened with pypdf.

It must hold every page of the table of contents (its title), every figure of the web pages
(as many images), all eleven figures of the paper under their numbers and the book's own as
B1, B2, ..., the paper's equation numbers (1)-(17), and internal links that land on a
destination of the document. Run after ``make pdf`` (``make browser`` does it).
"""

from __future__ import annotations

import html
import re
from pathlib import Path

import pytest
import yaml
from pypdf import PdfReader  # a test dependency of the PDF (requirements.in)

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
PDF = ROOT / "_build" / "pdf" / "book.pdf"


def _toc_pages():
    """The built pages of _toc.yml (read here again, not by the printing script)."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    names = [toc["root"]] + [c["file"] for part in toc["parts"] for c in part["chapters"]]
    return [f"{name}.html" for name in names]


@pytest.fixture(scope="module")
def reader():
    if not PDF.is_file():
        pytest.fail(f"no {PDF}: run `make pdf` first")
    return PdfReader(str(PDF))


@pytest.fixture(scope="module")
def text(reader):
    return re.sub(r"\s+", " ", " ".join(page.extract_text() or "" for page in reader.pages))


def _title(page):
    """The words of a built page's title before any formula (MathJax's glyphs do not extract)."""
    source = (HTML / page).read_text(encoding="utf-8")
    # the article's own h1 (with its headerlink), not the theme's print-only title
    h1 = [h for h in re.findall(r"<h1[^>]*>(.*?)</h1>", source, flags=re.S) if "headerlink" in h][0]
    h1 = re.split(r'<span class="math', h1)[0]  # MathJax's glyphs extract as other letters
    words = html.unescape(re.sub(r"<[^>]+>", "", h1)).split("\\(")[0]
    return re.sub(r"\s+", " ", words.replace("#", "")).strip(" :")


def test_every_page_of_the_book_is_in_the_pdf(text):
    pages = _toc_pages()
    assert len(pages) >= 13
    for page in pages:
        title = _title(page)
        assert len(title) >= 5, (page, title)
        # as extracted: the words, with line breaks and spaces where the PDF's layout puts them
        assert re.sub(r"\s+", "", title) in re.sub(r"\s+", "", text), (
            f"{page}: title {title!r} not in the PDF"
        )


def test_every_figure_is_in_the_pdf(reader, text):
    numbers = {int(n) for n in re.findall(r"Fig\. (\d+)\b", text)}
    assert set(range(1, 12)) <= numbers, sorted(set(range(1, 12)) - numbers)
    assert max(numbers) == 11  # the book's own figures are B1, B2, ..., not 12, 13, ...
    assert {"Fig. B1", "Fig. B2"} <= set(re.findall(r"Fig\. B\d+", text))
    # As many images as the web pages show (each figure and each player's first frame).
    shown = sum(
        len(re.findall(r"<img\b", (HTML / page).read_text(encoding="utf-8"))) for page in _toc_pages()
    )
    printed = sum(len(page.images) for page in reader.pages)
    assert printed >= shown > 11, (printed, shown)


def test_the_papers_equation_numbers_are_in_the_pdf(text):
    numbers = {int(n) for n in re.findall(r"\((\d{1,2})\)", text)}
    assert set(range(1, 18)) <= numbers, sorted(set(range(1, 18)) - numbers)


def test_internal_links_land_in_the_document(reader):
    names = set(reader.named_destinations)
    links, dangling = 0, []
    for page in reader.pages:
        for annot in page.get("/Annots") or []:
            annot = annot.get_object()
            if annot.get("/Subtype") != "/Link":
                continue
            dest = annot.get("/Dest")
            action = annot.get("/A")
            if dest is None and action is not None and action.get("/S") == "/GoTo":
                dest = action.get("/D")
            if dest is None:
                continue  # a link to another host: none expected, not an internal link
            links += 1
            if isinstance(dest, str) and dest not in names:
                dangling.append(dest)
    assert links > 100, links
    assert not dangling, dangling[:5]
    assert _outline_size(reader.outline) >= len(_toc_pages())  # an outline of the headings


def _outline_size(outline):
    return sum(_outline_size(item) if isinstance(item, list) else 1 for item in outline)


def test_pages_link_to_the_pdf():
    intro = (HTML / "book" / "intro.html").read_text(encoding="utf-8")
    target = re.search(r'href="([^"]*book\.pdf)"', intro)
    assert target, "intro.html has no link to the PDF"
    assert ((HTML / "book" / target.group(1)).resolve()) == PDF.resolve()
