# The project's verbs. `make book` and `make test` do all the set-up themselves.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
MD_NOTEBOOKS := $(wildcard book/*.md notebooks/*.md)
JB_FLAGS := -n -W --keep-going

.PHONY: all setup book book-rebuild pdf test lint doctest unit nbmake book-strict browser bench notebooks lab lock clean

all: test

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $(STAMP)

setup: $(STAMP)

# The book: MathJax 2 copied from jupyter-server-mathjax (offline math); the execution
# cache (.jupyter_cache, keyed on code cells) is emptied when src/ or the lock changes.
BOOK_CACHE := .jupyter_cache
BOOK_INPUTS := src/symmetric3rpr requirements.lock

book: $(STAMP)
	$(BIN)/python book/_ext/copy_mathjax.py book/_static/mathjax
	$(BIN)/python book/_ext/cache_guard.py $(BOOK_CACHE) $(BOOK_INPUTS)
	$(BIN)/jupyter-book build . $(JB_FLAGS)
	@echo "Book: $(CURDIR)/_build/html/index.html"

# The whole book as one PDF, printed by the chromium of the browser test (offline): the pages
# in the order of _toc.yml, internal links kept, MathJax typeset, the web pages' numbers.
pdf: book
	$(BIN)/python book/_ext/print_pdf.py _build/html _build/pdf/book.pdf

# A user's sequence: build, then touch every page (as a git checkout or pull that changes them
# does) and build again, so the pages are read back with their notebooks from the execution cache
# (another code path than a first build: it once crashed in myst-nb on a rendered thematic break).
book-rebuild: book
	touch $(MD_NOTEBOOKS)
	$(MAKE) --no-print-directory book

lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks tools book/_ext
	$(BIN)/ruff format --check src tests benchmarks tools book/_ext
	$(BIN)/python tools/check_structure.py src

unit: $(STAMP)
	$(BIN)/python -m pytest -q tests --ignore=tests/browser

# The Examples sections of the package's docstrings, their printed output checked.
doctest: $(STAMP)
	$(BIN)/python -m pytest -q --doctest-modules src/symmetric3rpr

# Execute every notebook (chapters and explorers) from its MyST source.
nbmake: notebooks
	SYMMETRIC3RPR_UNDER_TEST=1 $(BIN)/python -m pytest -q --nbmake -p no:cacheprovider \
	    $(MD_NOTEBOOKS:.md=.ipynb)

# Every page of _build/html in headless chromium (/usr/bin/chromium): no request off
# 127.0.0.1, no console error, no broken image, all math typeset, no text below 9 px; and
# the PDF (tests/browser/test_pdf.py).
browser: pdf
	$(BIN)/python -m pytest -q -p no:cacheprovider tests/browser

test: lint doctest unit nbmake book-rebuild browser

notebooks: $(STAMP)
	$(BIN)/jupytext --quiet --to ipynb $(MD_NOTEBOOKS)

lab: notebooks
	$(BIN)/jupyter lab notebooks

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_direct_kinematics.py
	@for f in benchmarks/bench_*.py; do \
	    [ "$$f" = benchmarks/bench_direct_kinematics.py ] || $(BIN)/python $$f || exit 1; done

lock:
	$(BIN)/python -m pip install --quiet uv
	$(BIN)/uv pip compile requirements.in -o requirements.lock --python-version 3.11

clean:
	rm -rf _build book/_static/mathjax .jupyter_cache
	find book notebooks -name "*.ipynb" -delete
	rm -rf book/.ipynb_checkpoints notebooks/.ipynb_checkpoints

# The four explorers live in JupyterLab, driven in headless chromium (/usr/bin/chromium):
# Run All, move a slider, press Play; screenshots in /tmp/labshots/.
.PHONY: lab-check
lab-check: notebooks
	$(BIN)/python tools/check_lab.py --no-make
