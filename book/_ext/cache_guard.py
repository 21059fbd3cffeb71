"""Empty the notebook execution cache when the package's source has changed.

jupyter-cache keys a notebook's outputs on its code cells only; the book's outputs
also depend on ``src/symmetric3rpr``. This script hashes the package's Python files
(and the lock file) and removes the cache directory when the hash differs from the
one recorded there by the previous build. Usage::

    python book/_ext/cache_guard.py .jupyter_cache src/symmetric3rpr requirements.lock
"""

from __future__ import annotations

import hashlib
import shutil
import sys
from pathlib import Path

RECORD = "source.sha256"


def source_hash(paths: list[Path]) -> str:
    digest = hashlib.sha256()
    for path in paths:
        files = sorted(path.rglob("*.py")) if path.is_dir() else [path]
        for file in files:
            digest.update(str(file).encode())
            digest.update(file.read_bytes())
    return digest.hexdigest()


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    cache = Path(argv[0])
    wanted = source_hash([Path(p) for p in argv[1:]])
    record = cache / RECORD
    if cache.exists() and not (record.is_file() and record.read_text().strip() == wanted):
        print(f"Package source changed: emptying the execution cache {cache}/")
        shutil.rmtree(cache)
    cache.mkdir(parents=True, exist_ok=True)
    record.write_text(wanted + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
