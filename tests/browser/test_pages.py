"""Browser test of the built book: every page of _build/html in headless chromium.

Each page is served from 127.0.0.1 and must load with no request to another host,
no console error, no page error, no broken image, all its math typeset by the
local MathJax, no table or code block wider than its box at a 1280 px window, no
broken text: no control character in the visible text (an f-string without ``r`` turns
``\b`` into a backspace) and no visible ``$`` outside code (a ``$`` left on a page is math
that was not parsed, e.g. a ``|`` inside ``$...$`` that split a Markdown table row); no text of
a figure, player or animation below 9 CSS px as shown at that window (from the size of its
smallest text that each figure records in its PNG and each player on its frame, scaled by the
width the page shows the image at), and no formula or table wider than its column. Uses
Debian's chromium (/usr/bin/chromium) through Playwright; skipped
only when chromium is absent and the environment variable CI is not set.

Run after ``make book`` (``make browser`` does both).
"""

from __future__ import annotations

import base64
import functools
import http.server
import io
import os
import re
import threading
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest
from PIL import Image

from symmetric3rpr.plotting.style import MIN_TEXT_KEY, MIN_TEXT_PX

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
HOST = "127.0.0.1"
MATHJAX_TIMEOUT_MS = 30_000
PAGE_TIMEOUT_MS = 30_000

if not CHROMIUM.exists():
    if os.environ.get("CI"):
        raise RuntimeError(f"CI is set but {CHROMIUM} is missing: the browser test must run in CI")
    pytest.skip(f"{CHROMIUM} not found (install chromium to run the browser test)", allow_module_level=True)

from playwright.sync_api import sync_playwright  # noqa: E402 (after the skip: chromium first)

PAGES = (
    sorted(
        p.relative_to(HTML).as_posix()
        for p in HTML.rglob("*.html")
        if "_static" not in p.parts and "_sources" not in p.parts
    )
    if HTML.is_dir()
    else []
)

# In the browser, after MathJax has finished: what is left untypeset on the page.
# MathJax 2 replaces each \( \) or \[ \] of a .math element by a <script type="math/tex">
# and a rendered .MathJax / .MathJax_Display element; an error gives .MathJax_Error or merror.
MATH_PROBLEMS_JS = r"""
() => {
  const problems = [];
  const skip = new Set(["SCRIPT", "STYLE", "PRE", "CODE", "TEXTAREA", "NOSCRIPT"]);
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT, {
    acceptNode(node) {
      for (let el = node.parentElement; el; el = el.parentElement) {
        if (skip.has(el.tagName) || el.classList.contains("highlight")) return NodeFilter.FILTER_REJECT;
      }
      return NodeFilter.FILTER_ACCEPT;
    }
  });
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const text = node.textContent;
    for (const marker of ["\\(", "\\)", "\\[", "\\]", "$$", "\\begin{"]) {
      if (text.includes(marker)) { problems.push("raw " + marker + " in: " + text.trim().slice(0, 80)); break; }
    }
  }
  // Sphinx's math elements (MathJax's own output also has spans of class "math").
  for (const el of document.querySelectorAll("span.math.notranslate, div.math.notranslate")) {
    const typeset = el.querySelector(".MathJax, .MathJax_Display");
    if (!typeset) problems.push("math not typeset: " + el.textContent.trim().slice(0, 80));
  }
  for (const el of document.querySelectorAll(".MathJax_Error, merror, .merror")) {
    problems.push("MathJax error: " + el.textContent.trim().slice(0, 80));
  }
  return problems;
}
"""

# Broken text: a control character other than tab and newlines anywhere in the page (visible
# text, math sources, attributes), and a "$" in the visible text (unparsed math), code, API
# signatures, scripts and MathJax's own elements excluded.
TEXT_PROBLEMS_JS = r"""
() => {
  const problems = [];
  const control = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\u007F]/g;
  const html = document.documentElement.outerHTML;
  for (const match of html.matchAll(control)) {
    const around = html.slice(Math.max(0, match.index - 40), match.index + 40);
    problems.push("control character U+" + match[0].charCodeAt(0).toString(16).padStart(4, "0")
                  + " in: " + JSON.stringify(around));
    if (problems.length >= 5) break;
  }
  const skip = new Set(["SCRIPT", "STYLE", "PRE", "CODE", "KBD", "SAMP", "TEXTAREA", "NOSCRIPT"]);
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT, {
    acceptNode(node) {
      for (let el = node.parentElement; el; el = el.parentElement) {
        if (skip.has(el.tagName) || el.classList.contains("highlight") || el.classList.contains("sig")
            || el.classList.contains("MathJax") || el.classList.contains("MathJax_Display")
            || el.classList.contains("MathJax_Preview")) return NodeFilter.FILTER_REJECT;
      }
      return NodeFilter.FILTER_ACCEPT;
    }
  });
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    if (node.textContent.includes("$")) {
      problems.push("visible $ in: " + JSON.stringify(node.textContent.trim().slice(0, 80)));
    }
  }
  return problems;
}
"""

BROKEN_IMAGES_JS = """
() => Array.from(document.images)
  .filter(img => !img.complete || img.naturalWidth === 0)
  .map(img => img.getAttribute("src").slice(0, 80))
"""


WINDOW = {"width": 1280, "height": 900}

# Elements that would scroll horizontally: wider content than their box (1 px of rounding).
OVERFLOW_JS = """
() => {
  const selectors = ["table", "pre", ".highlight", ".output", ".cell_output", ".MathJax_Display",
                     "div.math", ".pst-scrollable-table-container", ".admonition"];
  const found = [];
  for (const el of document.querySelectorAll(selectors.join(","))) {
    if (el.scrollWidth > el.clientWidth + 1) {
      const name = el.tagName.toLowerCase() + (el.className ? "." + String(el.className).split(" ").join(".") : "");
      const where = el.closest("section[id]");
      found.push(`${name} in #${where ? where.id : "?"}: ${el.scrollWidth} > ${el.clientWidth} px: `
                 + el.textContent.trim().slice(0, 60));
    }
  }
  return found;
}
"""


# Every image of a figure or cell output (not the theme's icons) as shown: its source, natural and displayed widths, and the size of its
# smallest text in pixels of the image where the player records it (data-min-text-px); and the
# computed font size of every text of a player's controls. Formulas and tables whose box is
# wider than their column, or reaches past its right edge (an inline formula cannot scroll).
LEGIBILITY_JS = """
() => {
  const shown = document.querySelectorAll("article .cell_output img, article figure img");
  const images = Array.from(shown).map(img => ({
    src: img.currentSrc || img.src, natural: img.naturalWidth,
    shown: img.getBoundingClientRect().width, recorded: img.dataset.minTextPx || null}));
  const controls = [];
  for (const el of document.querySelectorAll("article .animation *")) {
    const text = Array.from(el.childNodes).filter(n => n.nodeType === 3).map(n => n.textContent).join("").trim();
    if (text && el.getBoundingClientRect().width > 0)
      controls.push([text.slice(0, 30), parseFloat(getComputedStyle(el).fontSize)]);
  }
  const wide = [];
  for (const el of document.querySelectorAll("article .MathJax, article .MathJax_Display, article table")) {
    const column = el.closest("section, article").getBoundingClientRect();
    const box = el.getBoundingClientRect();
    // MathJax clips an inline formula wider than its line to the line: its inner span.math
    // keeps the formula's real width as its scrollWidth.
    const width = Math.max(box.width, el.scrollWidth,
                           ...Array.from(el.querySelectorAll("span.math")).map(m => m.scrollWidth));
    if (box.width > 0 && (width > column.width + 1 || box.right > column.right + 1))
      wide.push(`${el.tagName.toLowerCase()}.${el.className}: ${Math.round(width)} px, right edge `
                + `${Math.round(box.right)} > ${Math.round(column.right)}: ` + el.textContent.trim().slice(0, 40));
  }
  return {images, controls, wide};
}
"""


def _recorded_min_text_px(image, base_url):
    """The smallest text of an image in pixels of the image: ``data-min-text-px`` of the player,
    else the PNG text chunk MIN_TEXT_KEY that the package's figures write; None if neither."""
    if image["recorded"] is not None:
        return float(image["recorded"])
    src = image["src"]
    if src.startswith("data:image/png;base64,"):
        data = base64.b64decode(src.split(",", 1)[1])
    elif src.startswith(base_url):
        path = HTML / unquote(urlparse(src).path).lstrip("/")
        if path.suffix.lower() != ".png":
            return None
        data = path.read_bytes()
    else:
        return None
    value = Image.open(io.BytesIO(data)).info.get(MIN_TEXT_KEY)
    return None if value is None else float(value)


def legibility_problems(found, base_url):
    """Texts of the page's figures, players and animations below MIN_TEXT_PX CSS px as shown
    (for an image: its smallest text in image pixels times shown / natural width), and
    formulas or tables wider than their column. Returns (problems, the smallest text size)."""
    problems, smallest = [], float("inf")
    for image in found["images"]:
        if not image["natural"]:
            continue
        px = _recorded_min_text_px(image, base_url)
        if px is None:
            problems.append(f"image with no recorded text size: {image['src'][:60]}")
            continue
        shown = px * image["shown"] / image["natural"]
        smallest = min(smallest, shown)
        if shown < MIN_TEXT_PX:
            problems.append(
                f"text of {shown:.2f} CSS px in {image['src'][:60]} "
                f"(shown {image['shown']:.0f} of {image['natural']} px)"
            )
    for text, size in found["controls"]:
        smallest = min(smallest, size)
        if size < MIN_TEXT_PX:
            problems.append(f"player text {text!r} at {size} CSS px")
    return problems + [f"wider than its column: {w}" for w in found["wide"]], smallest


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server():
    if not PAGES:
        pytest.fail(f"no pages in {HTML}: run `make book` first")
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    httpd = http.server.ThreadingHTTPServer((HOST, 0), handler)  # a free port
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://{HOST}:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=str(CHROMIUM),
            args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
        )
        yield browser
        browser.close()


def test_pages_were_built():
    assert HTML.is_dir(), "run `make book` first"
    names = set(PAGES)
    for chapter in (
        "intro",
        "coordinates",
        "singularities",
        "cusps",
        "assembly_modes",
        "conclusions",
        "checking",
        "api",
        "references",
    ):
        assert f"book/{chapter}.html" in names, f"book/{chapter}.html was not built"


def _redirect_target(page):
    """The target of a page that is only a redirect (Jupyter Book's index.html), else None."""
    text = (HTML / page).read_text(encoding="utf-8", errors="replace")
    match = re.search(r'http-equiv="refresh"[^>]*url=([^"]+)"', text, flags=re.IGNORECASE)
    return match.group(1) if match else None


@pytest.mark.parametrize("page", PAGES)
def test_page(server, browser, page):
    target = _redirect_target(page)
    if target is not None:
        assert (HTML / page).parent.joinpath(target).is_file(), f"{page} redirects to a missing {target}"
        return
    context = browser.new_context(viewport=WINDOW)
    offsite, failed, console, errors, missing = [], [], [], [], []

    def on_request(request):
        url = urlparse(request.url)
        if url.scheme in ("data", "blob", "about"):
            return
        if url.hostname != HOST:
            offsite.append(request.url)

    def route(route):
        # Nothing leaves the machine: requests to another host are recorded and aborted.
        if urlparse(route.request.url).hostname not in (HOST, None):
            return route.abort()
        return route.continue_()

    context.route("**/*", route)
    tab = context.new_page()
    tab.set_default_timeout(PAGE_TIMEOUT_MS)
    tab.on("request", on_request)
    tab.on(
        "requestfailed",
        lambda r: failed.append(f"{r.url} ({r.failure})") if r.url.startswith("http") else None,
    )
    tab.on("response", lambda r: missing.append(f"{r.url} ({r.status})") if r.status >= 400 else None)
    tab.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
    tab.on("pageerror", lambda e: errors.append(str(e)))
    try:
        tab.goto(f"{server}/{page}", wait_until="load")
        has_math = tab.evaluate("() => document.querySelector('.math.notranslate') !== null")
        if has_math:
            tab.wait_for_function(
                "() => window.MathJax && window.MathJax.isReady === true", timeout=MATHJAX_TIMEOUT_MS
            )
            tab.evaluate("() => new Promise(done => MathJax.Hub.Queue(() => done(true)))")
        tab.wait_for_load_state("networkidle")
        math_problems = tab.evaluate(MATH_PROBLEMS_JS)
        broken = tab.evaluate(BROKEN_IMAGES_JS)
        text_problems = tab.evaluate(TEXT_PROBLEMS_JS)
        overflowing = tab.evaluate(OVERFLOW_JS)
        found = tab.evaluate(LEGIBILITY_JS)
    finally:
        context.close()

    assert not offsite, f"{page} requested other hosts: {offsite[:5]}"
    assert not failed, f"{page}: failed requests: {failed[:5]}"
    assert not missing, f"{page}: missing files: {missing[:5]}"
    assert not errors, f"{page}: JavaScript errors: {errors[:5]}"
    assert not console, f"{page}: console errors: {console[:5]}"
    assert not broken, f"{page}: broken images: {broken[:5]}"
    assert not math_problems, f"{page}: untypeset math: {math_problems[:5]}"
    assert not text_problems, f"{page}: broken text: {text_problems[:5]}"
    assert not overflowing, f"{page}: scrolls horizontally at 1280 px: {overflowing[:5]}"
    legibility, smallest = legibility_problems(found, server)
    assert not legibility, f"{page}: at 1280 px (smallest text {smallest:.2f} CSS px): {legibility[:5]}"
    print(f"{page}: smallest text of a figure or player {smallest:.2f} CSS px")  # seen with -s
