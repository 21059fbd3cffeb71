"""Print the built book as one PDF: ``python book/_ext/print_pdf.py [HTML_DIR] [PDF]``.

Defaults: ``_build/html`` and ``_build/pdf/book.pdf``; run after the book is built
(``make pdf`` does both). Needs Playwright and Debian's chromium (``/usr/bin/chromium``, or
the environment variable ``CHROMIUM``), the same as the browser test, and nothing else.

The pages are served from 127.0.0.1 and nothing is fetched from another host. Chromium opens
the first page of ``_toc.yml``, then appends the article of every other page in the order of
the table of contents, each starting on a new sheet. Every ``id`` is prefixed with its page
(two chapters both have a "What was checked" section), and every link to a page of the book
becomes a link inside the one document, so internal links work in the PDF; links to pages
outside the table of contents (the highlighted sources) are kept as plain text. The first
frame of each animation player is shown. Then MathJax (the book's local copy) typesets every
formula, and the page is printed with an outline of its headings. The figure and equation
numbers are the web pages' own (``paper_numbers``): the paper's, and B1, B2, ... for the
book's figures.
"""

from __future__ import annotations

import functools
import http.server
import os
import sys
import threading
from pathlib import Path

import yaml
from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
TYPESET_TIMEOUT_MS = 600_000

# In the browser: append the other pages, with ids prefixed and links made internal.
COMBINE_JS = r"""
async ([pages, base]) => {
  const keys = new Map(pages.map(p => [new URL(p.path, base).pathname, p.key]));
  const internal = (href, pageUrl) => {
    const url = new URL(href, pageUrl);
    if (url.origin !== new URL(base).origin) return null;  // another host: kept as it is
    const key = keys.get(url.pathname);
    if (key === undefined) return "";                      // not a page of the book
    return "#" + key + "--" + (url.hash ? decodeURIComponent(url.hash.slice(1)) : "top");
  };
  const rewrite = (root, key, pageUrl) => {
    for (const el of root.querySelectorAll("[id]")) el.id = key + "--" + el.id;
    for (const a of root.querySelectorAll("a[href]")) {
      const target = internal(a.getAttribute("href"), pageUrl);
      if (target === "") a.removeAttribute("href");
      else if (target !== null) a.setAttribute("href", target);
    }
    for (const img of root.querySelectorAll("img[src]")) {
      img.setAttribute("src", new URL(img.getAttribute("src"), pageUrl).href);
      img.setAttribute("loading", "eager");
    }
    // An animation player shows its first frame (its script does not run once moved here).
    for (const player of root.querySelectorAll(".animation")) {
      // matplotlib's player: a script defines the class, the one after the player fills frames[].
      const img = player.querySelector("img");
      const script = Array.from(player.parentElement.querySelectorAll("script"))
        .find(sc => sc.textContent.includes("frames[0]")
                    && (!img || sc.textContent.includes(img.id.split("--").pop())));
      const frame = script && script.textContent.match(/frames\[0\]\s*=\s*"([^"]+)"/);
      if (frame && img) img.setAttribute("src", frame[1].replace(/\\\n/g, ""));
    }
  };
  const article = document.querySelector("article.bd-article");
  const first = document.createElement("div");
  first.id = pages[0].key + "--top";
  article.prepend(first);
  rewrite(article, pages[0].key, new URL(pages[0].path, base).href);
  for (const page of pages.slice(1)) {
    const pageUrl = new URL(page.path, base).href;
    const html = await (await fetch(pageUrl)).text();
    const doc = new DOMParser().parseFromString(html, "text/html");
    const body = doc.querySelector("article.bd-article");
    rewrite(body, page.key, pageUrl);
    const chapter = document.createElement("div");
    chapter.className = "print-chapter";
    chapter.id = page.key + "--top";
    chapter.append(...Array.from(body.childNodes).map(n => document.importNode(n, true)));
    article.append(chapter);
  }
  await new Promise(done => MathJax.Hub.Queue(["Typeset", MathJax.Hub], () => done(true)));
  await Promise.all(Array.from(document.images).map(img => img.complete ? null :
    new Promise(done => { img.onload = img.onerror = done; })));
  const broken = Array.from(document.querySelectorAll("article img"))
    .filter(img => !img.complete || img.naturalWidth === 0).map(img => img.src.slice(0, 60));
  return {chapters: document.querySelectorAll(".print-chapter").length + 1,
          images: document.querySelectorAll("article img").length, broken};
}
"""

PRINT_CSS = """
.bd-header, .bd-header-article, .bd-sidebar-primary, .bd-sidebar-secondary, .bd-footer,
.bd-footer-article, .prev-next-area, .footer-article-items, .headerlink, #pst-back-to-top,
.header-article-items, .bd-search { display: none !important; }
.bd-main, .bd-content, .bd-article-container, .bd-page-width { max-width: 100% !important; }
.print-chapter { break-before: page; }
/* The theme's print style hides each page's first h1 (it prints the title apart): keep the
   chapters' titles. */
.bd-main .bd-content .bd-article .print-chapter h1 { display: block !important; }
figure, img, .MathJax_Display, table { break-inside: avoid; }
"""


def toc_pages(root=ROOT):
    """The pages of ``_toc.yml`` in their order, as paths of built HTML files (``book/intro.html``)."""
    toc = yaml.safe_load((root / "_toc.yml").read_text(encoding="utf-8"))
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [chapter["file"] for chapter in part.get("chapters", [])]
    return [f"{name}.html" for name in files]


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def print_book(html_dir, pdf_path):
    """Print the book of ``html_dir`` as one PDF at ``pdf_path``; returns ``{"chapters": the
    number of pages of the book printed, "images": of images, "broken": []}`` (RuntimeError if
    an image did not load)."""
    html_dir, pdf_path = Path(html_dir), Path(pdf_path)
    pages = toc_pages()
    missing = [p for p in pages if not (html_dir / p).is_file()]
    if missing:
        raise FileNotFoundError(f"not built: {missing} (build the book first)")
    if not CHROMIUM.exists():
        raise FileNotFoundError(f"{CHROMIUM} not found (install Debian's chromium)")
    handler = functools.partial(_QuietHandler, directory=str(html_dir))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}/"
    pdf_path.parent.mkdir(parents=True, exist_ok=True)
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path=str(CHROMIUM),
                args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
            )
            context = browser.new_context(viewport={"width": 1280, "height": 900})
            context.route(
                "**/*",
                lambda route: (
                    route.continue_()
                    if route.request.url.startswith((base, "data:", "blob:", "about:"))
                    else route.abort()
                ),
            )
            tab = context.new_page()
            tab.set_default_timeout(TYPESET_TIMEOUT_MS)
            tab.goto(base + pages[0], wait_until="load")
            tab.wait_for_function("() => window.MathJax && window.MathJax.isReady === true")
            tab.add_style_tag(content=PRINT_CSS)
            keys = [{"path": page, "key": page.removesuffix(".html").replace("/", "-")} for page in pages]
            printed = tab.evaluate(COMBINE_JS, [keys, base])
            if printed["broken"]:
                raise RuntimeError(f"images that did not load: {printed['broken'][:5]}")
            tab.wait_for_load_state("networkidle")
            tab.pdf(
                path=str(pdf_path),
                format="A4",
                print_background=True,
                outline=True,
                tagged=True,
                margin={"top": "15mm", "bottom": "15mm", "left": "12mm", "right": "12mm"},
            )
            browser.close()
    finally:
        httpd.shutdown()
        httpd.server_close()
    return printed


def main(argv):
    html_dir = Path(argv[1]) if len(argv) > 1 else ROOT / "_build" / "html"
    pdf_path = Path(argv[2]) if len(argv) > 2 else ROOT / "_build" / "pdf" / "book.pdf"
    printed = print_book(html_dir, pdf_path)
    print(f"PDF: {pdf_path} ({printed['chapters']} pages of the book, {printed['images']} images)")


if __name__ == "__main__":
    main(sys.argv)
