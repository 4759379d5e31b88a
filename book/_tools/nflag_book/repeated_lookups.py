"""Lookups the site build repeated, made once a build.

Profiled on the book's full site (one process), Sphinx spent 3.0 s of about 18 s
resolving cross-references, most of it in two lookups that give the same answer every
time they are made, and 1.2 s stemming the words of the search index:

* **Figure references.**  For each ``{numref}``, Sphinx 7.4's standard domain
  un-pickles the whole doctree of the page that holds the figure, to find the figure's
  node (29 references, 1.1 s): an executed chapter's doctree is 0.1-0.5 MB.  Sphinx
  has un-pickled every page's doctree once already, to number the figures (0.96 s).
* **Citations.**  For each citation, sphinxcontrib-bibtex asks pybtex for its
  plain-text backend by name, and pybtex searches the entry points of every installed
  distribution for it (63 citations, 0.64 s).
* **Search words.**  Sphinx remembers a word's stem within one page only, and stems
  16701 words for 26 pages with the pure-Python Porter stemmer.

:func:`setup`, a Sphinx extension, makes each once: figure numbering and figure
references share one reading of each page's doctree a build (both only read it; the
doctree a page is written from is read afresh, as Sphinx changes it; the other listeners
of the numbering's event see the shared reading too, and none of the book's extensions
changes a doctree there), the plain-text backend is
registered with pybtex (``pybtex.plugin.register_plugin``: pybtex looks among what is
registered before the entry points) as the class the entry points give, and the search
index remembers stems across pages (a stem depends on the word alone).  The site is
byte for byte the same: on a small book (``tests/book/test_repeated_lookups.py``), and
by hand on the full one (all 440 files).  All three happen in Sphinx's main process
while it writes, which is the part of the build the second core cannot share; the
profiled time resolving references fell from 2.0 s to 0.56 s.
"""

from __future__ import annotations

import functools
import weakref
from typing import Any

__all__ = ["setup"]

# The doctrees figure references have read, for each build environment.
_DOCTREES: weakref.WeakKeyDictionary[Any, dict[str, Any]] = weakref.WeakKeyDictionary()


def _read_once(env: Any) -> None:
    """Make ``env.get_doctree`` return the doctree it read before, until :func:`_read_anew`."""
    read = type(env).get_doctree.__get__(env)
    cache = _DOCTREES.setdefault(env, {})

    def get_doctree(docname: str) -> Any:
        if docname not in cache:
            cache[docname] = read(docname)
        return cache[docname]

    env.get_doctree = get_doctree


def _read_anew(env: Any) -> None:
    # Nothing of this may stay on the environment: Sphinx pickles it.
    vars(env).pop("get_doctree", None)


def _numbering_starts(app: Any, env: Any) -> list[str]:
    _read_once(env)
    return []


def _numbering_ends(app: Any, env: Any) -> list[str]:
    _read_anew(env)
    return []


def _standard_domain(base: type) -> type:
    """``base`` (Sphinx's standard domain) with figure references reading each doctree once."""

    class StandardDomain(base):  # type: ignore[misc, valid-type]
        def _resolve_numref_xref(self, env, fromdocname, builder, typ, target, node, contnode):
            _read_once(env)
            try:
                return super()._resolve_numref_xref(env, fromdocname, builder, typ, target,
                                                    node, contnode)
            finally:
                _read_anew(env)

    StandardDomain.__doc__ = base.__doc__
    return StandardDomain


def _stems_once(app: Any, doctree: Any, docname: str) -> None:
    """Remember the search index's stems for the whole build (at the first page resolved,
    the index exists: the HTML builder makes it as it prepares to write)."""
    indexer = getattr(app.builder, "indexer", None)
    if indexer is None or getattr(indexer.lang, "_nflag_stems", False):
        return
    indexer.lang.stem = functools.cache(indexer.lang.stem)
    indexer.lang._nflag_stems = True


def _register_plaintext_backend() -> None:
    import pybtex.plugin

    backend = pybtex.plugin.find_plugin("pybtex.backends", "plaintext")
    # force: without it pybtex declines a name its entry points already have.
    pybtex.plugin.register_plugin("pybtex.backends", "plaintext", backend, force=True)


def setup(app: Any) -> dict[str, bool]:
    """Sphinx extension: make the lookups of the module docstring once a build.

    The standard domain is replaced only where it is still Sphinx's own (another
    extension's replacement is left alone).

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application whose standard domain, listeners and pybtex plugins are set.

    Returns
    -------
    dict
        Safe for parallel reading and writing: what is remembered lives in the process
        that resolves references and writes the search index, and is never pickled.
    """
    from sphinx.domains.std import StandardDomain

    if app.registry.domains.get("std") is StandardDomain:
        app.add_domain(_standard_domain(StandardDomain), override=True)
    # Figures are numbered by an env-get-updated listener of Sphinx's (priority 500),
    # which reads every page's doctree: the reads are shared with figure references.
    app.connect("env-get-updated", _numbering_starts, priority=1)
    app.connect("env-get-updated", _numbering_ends, priority=999)
    _register_plaintext_backend()
    app.connect("doctree-resolved", _stems_once)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
