"""Copy MathJax 2 into the book's static files, so math typesets with no network.

The files come from the installed ``jupyter_server_mathjax`` package (pinned in
requirements.lock), which ships MathJax 2.7 with the STIX-Web fonts only: the
book's MathJax configuration (``mathjax2_config`` in ``_config.yml``) selects
those fonts. Usage::

    python book/_ext/copy_mathjax.py book/_static/mathjax

The copy is skipped when the destination already holds the same version.
"""

from __future__ import annotations

import shutil
import sys
from importlib.metadata import version
from pathlib import Path

import jupyter_server_mathjax

# What the book uses: TeX input, HTML-CSS output, STIX-Web fonts, the extensions
# MathJax loads on demand (menu, zoom, AMS, ...) and the menu's translations
# (loaded for a reader whose browser is not in English). The SVG output is left out.
KEEP = (
    "MathJax.js",
    "LICENSE",
    "config",
    "extensions",
    "fonts",
    "localization",
    "jax/input",
    "jax/element",
    "jax/output/HTML-CSS",
)


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    dest = Path(argv[0])
    source = Path(jupyter_server_mathjax.__file__).parent / "static"
    stamp = dest / ".version"
    wanted = version("jupyter-server-mathjax")
    if stamp.is_file() and stamp.read_text().strip() == wanted:
        return 0
    if dest.exists():
        shutil.rmtree(dest)
    for item in KEEP:
        src = source / item
        if src.is_dir():
            shutil.copytree(src, dest / item)
        else:
            (dest / item).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / item)
    stamp.write_text(wanted + "\n")
    print(f"MathJax {wanted} (jupyter-server-mathjax) copied to {dest}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
