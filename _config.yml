# Jupyter Book 1 configuration. Build with `make book`
# (= copy MathJax, then `jupyter-book build . -n -W --keep-going`).
title: "Singular surfaces and cusps in symmetric planar 3-RPR manipulators"
author: "symmetric3rpr contributors, after M. Coste, P. Wenger and D. Chablat"
copyright: "2026"
logo: ""
# The book root is the repository root: only the files listed in _toc.yml are pages.
only_build_toc_files: true
exclude_patterns: [_build, .venv, .jupyter_cache, .git, .ci, .pytest_cache, .ruff_cache, .hypothesis, "**.ipynb_checkpoints", "**.ipynb", README.md, notes, benchmarks, tests, src]

execute:
  # Outputs are cached (in .jupyter_cache/, git-ignored) keyed on the code cells:
  # a rebuild after an edit re-executes only the notebooks whose code changed.
  # `make book` empties the cache when the package's source changes.
  execute_notebooks: cache
  cache: .jupyter_cache
  timeout: 600  # per cell: the claims take about 7 s on a quiet machine, 90 s on a loaded one
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions:
    - colon_fence
    - dollarmath
    - substitution
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - book/references.bib

html:
  favicon: book/_static/favicon.svg
  use_edit_page_button: false
  use_repository_button: false
  use_issues_button: false
  use_multitoc_numbering: false
  home_page_in_navbar: true
  baseurl: ""
  analytics:
    plausible_analytics_domain: ""
    google_analytics_id: ""
  comments:
    hypothesis: false
    utterances: false

# No launch buttons: nothing on a page points to or loads from another host.
launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""
  deepnote_url: ""

repository:
  url: ""
  path_to_book: ""
  branch: main

sphinx:
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
    - sphinx.ext.viewcode
    - sphinxcontrib.bibtex
    # Exercises with folded solutions executed at build time (works offline).
    - sphinx_exercise
  local_extensions:
    paper_numbers: book/_ext
    # The bibliography labelled by author and year, as the citations are.
    author_year_labels: book/_ext
  config:
    # A cell that raises fails the build.
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    # Markdown outputs of cells (small tables, sentences with math) are parsed as MyST.
    nb_render_markdown_format: myst
    # Live widgets need JavaScript from a CDN: none in the static book.
    nb_ipywidgets_js: {}
    html_static_path: [book/_static]
    html_css_files: [offline.css]
    html_last_updated_fmt: ""
    # pydata-sphinx-theme reads the colour mode from the context; left empty it logs
    # a console error ("Got invalid theme mode").
    html_context: {default_mode: light}
    html_theme_options:
      search_bar_text: "Search this book..."
      home_page_in_toc: true
      use_download_button: true
      use_fullscreen_button: true
      use_repository_button: false
      use_issues_button: false
      use_edit_page_button: false
      use_source_button: false
      launch_buttons: {}
      show_toc_level: 2
    # The paper's own equation numbers (book/_ext/paper_numbers.py): no per-page counters.
    math_numfig: false
    math_eqref_format: "({number})"
    numfig: true
    numfig_format:
      figure: "Fig. %s"
    # MathJax 2 from a local copy (book/_ext/copy_mathjax.py), STIX-Web fonts.
    mathjax_path: mathjax/MathJax.js
    mathjax3_config: null
    myst_update_mathjax: false
    # The combined configuration file holds the TeX input and the HTML-CSS output
    # (jupyter-server-mathjax ships those only in this combined form).
    mathjax2_config:
      config: ["TeX-AMS-MML_HTMLorMML-full.js"]
      TeX:
        equationNumbers: {autoNumber: "none"}
      tex2jax:
        inlineMath: [["\\(", "\\)"]]
        displayMath: [["\\[", "\\]"]]
        processEscapes: true
        processEnvironments: true
        ignoreClass: "document"
        processClass: "math|output_area|tex2jax_process|mathjax_process"
      "HTML-CSS":
        availableFonts: []
        preferredFont: null
        imageFont: null
        webFont: "STIX-Web"
        # MathJax's placeholder font is url('about:blank'), a console error in chromium.
        styles:
          "@font-face": {"font-family": "MathJax_Blank", src: "local('MathJax_Blank')"}
      MMLorHTML: {prefer: "HTML"}
      # No fast preview: it would ask for the TeX fonts, which are not shipped.
      "fast-preview": {disabled: true}
      menuSettings: {CHTMLpreview: false, FastPreview: false}
      MathMenu:
        showFontMenu: false
        showRenderer: false
      showMathMenu: true
      messageStyle: "none"
    bibtex_reference_style: author_year
    bibtex_default_style: author_year_list
    autodoc_member_order: bysource
    autodoc_typehints: none
    autodoc_default_options:
      members: true
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_rtype: false
    napoleon_use_param: true
    napoleon_preprocess_types: false
    add_module_names: false
    suppress_warnings: ["myst.domains"]
