# Jupyter Book 1 configuration of the nflag book.  It lives at the project root;
# `jupyter-book build book` finds it by walking up from book/.  The chapters are
# executed beforehand by `python -m nflag_book build` (papermill, cached), never
# by Jupyter Book itself.
title: "The N-flagella problem, reproduced"
author: nflag developers
copyright: "the nflag developers"
only_build_toc_files: true
exclude_patterns: [_tools, "**/README.md"]

execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist]
  myst_url_schemes: [mailto, http, https]

# The repository and the published site, empty by default (a local build knows no
# address).  A fork sets them to its own, e.g.
#   repository: {url: https://github.com/OWNER/nflag, branch: main}
#   html: baseurl: https://OWNER.github.io/nflag/
# With repository.url set, every page shows a link to the repository (the button is
# switched on by nflag_book.buttons: html.use_repository_button below stays false)
# and the BibTeX entries carry the URL; with a site address, each figure's entry links
# to the figure on the published Figures page.  The Pages workflow sets the site's
# address itself (NFLAG_SITE_URL, see README "Publishing your own build").
repository:
  url: ""
  path_to_book: book
  branch: main

html:
  baseurl: ""
  # The tab's icon (book/_static): without one every browser asks for /favicon.ico and
  # logs its 404 as an error on the first page it opens.
  favicon: "_static/favicon.svg"
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  home_page_in_navbar: true
  extra_footer: ""

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  deepnote_url: ""
  thebe: false

latex:
  use_jupyterbook_latex: false

# Citations: book/references.bib, listed on the References page (book/references.md);
# how to cite from a chapter is in CONTRIBUTING.md.
bibtex_bibfiles:
  - references.bib

sphinx:
  # Merge the options below into Jupyter Book's own (html_theme_options keeps the
  # repository settings above) instead of replacing them.
  recursive_update: true
  config:
    # The default extension list minus sphinx_thebe (its script is declared twice by
    # JB1 and throws "THEBE_JS_URL has already been declared"; we have no live kernels)
    # and intersphinx (it would fetch inventories over the network).  MathJax 3 is
    # served from the site itself by sphinx-mathjax-offline: no page may load
    # anything from another host.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx_design
      - sphinx_book_theme
      - sphinx-mathjax-offline
      - sphinxcontrib.bibtex
      # {paper}`eq:75` -> (31): the paper's printed numbers (book/_tools/nflag_book).
      - nflag_book.paper_refs
      # A chapter's downloads (.ipynb with outputs, .md source); the repository button.
      - nflag_book.buttons
      # Sphinx on as many cores as the runner has (declares two of JB's extensions safe).
      - nflag_book.parallel_build
      # Figure references, citations and search words without repeating slow lookups.
      - nflag_book.repeated_lookups
    # Figures numbered through the whole book, in reading order (Figure 1, 2, ...), so
    # chapters and the Figures page can {numref} them.
    numfig: true
    numfig_secnum_depth: 0
    numfig_format:
      figure: "Figure %s"
    # The chapters' notebook sources, notebooks/<chapter>.md in the site (written by
    # the runner into _generated/sources).
    html_extra_path: [_generated/sources]
    # Glued markdown (captions, tables) is parsed as MyST, so $...$ in it is math.
    nb_render_markdown_format: myst
    # Citations read "Author (Year)" / "(Author, Year)" (sphinxcontrib-bibtex).
    bibtex_reference_style: author_year
    nb_merge_streams: true
    html_show_sourcelink: false
    # Without a default, a first-time visitor's browser logs "invalid theme mode".
    html_context:
      default_mode: light
    html_theme_options:
      use_download_button: true
      use_fullscreen_button: false
      use_source_button: false
      show_navbar_depth: 1
      search_bar_text: "Search the book..."
