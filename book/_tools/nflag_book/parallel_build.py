"""Jupyter Book's ``build`` command with Sphinx reading and writing on several cores.

Jupyter Book 1's command line has no ``--jobs``, although the function it calls
(``jupyter_book.sphinx.build_sphinx``) takes one and hands it to Sphinx.  Run as
``python -m nflag_book.parallel_build JOBS build ...`` (arguments after ``JOBS`` as for
``jupyter-book``), it is that command with ``jobs=JOBS``.  Measured here in alternating
runs, the site of the full book took 11.4 s and 13.0 s on one core, 8.6 s and 9.3 s on
two, and the quick book's 16.8 s and 11.5 s; the HTML is byte for byte the same
(``tests/book/test_site_parallel.py``).

Sphinx reads and writes in parallel only when every extension declares it safe.
Two that Jupyter Book loads declare nothing, so Sphinx would warn (an error under
``-W``) and fall back to one core: :func:`setup`, the Sphinx extension of this
module, declares them, after reading what they do.

* ``sphinx-mathjax-offline`` only copies MathJax into ``_static`` and sets
  ``mathjax_path`` (at ``builder-inited``, in the main process).
* ``sphinx_multitoc_numbering`` replaces how section numbers are assigned, which
  Sphinx does once in the main process after every document has been read.
"""

from __future__ import annotations

import functools
import sys
from typing import Any

__all__ = ["DECLARED_SAFE", "main", "setup"]

# Extensions Jupyter Book loads that declare no parallel safety (see the docstring).
DECLARED_SAFE = ("sphinx-mathjax-offline", "sphinx_multitoc_numbering")


def _declare(app: Any) -> None:
    for name in DECLARED_SAFE:
        extension = app.extensions.get(name)
        if extension is not None:
            extension.parallel_read_safe = True
            extension.parallel_write_safe = True


def setup(app: Any) -> dict[str, bool]:
    # builder-inited: after every extension is loaded, before Sphinx asks them.
    app.connect("builder-inited", _declare)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


def main(argv: list[str] | None = None) -> int:
    """``jupyter-book`` with ``argv[0]`` Sphinx jobs; returns its exit status."""
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or not args[0].isdigit() or int(args[0]) < 1:
        print("usage: python -m nflag_book.parallel_build JOBS build ... "
              "(JOBS: a positive integer)", file=sys.stderr)
        return 2
    jobs = int(args.pop(0))
    import jupyter_book.sphinx
    from jupyter_book.cli.main import main as jupyter_book_main

    # The command imports build_sphinx from its module when it runs.
    jupyter_book.sphinx.build_sphinx = functools.partial(
        jupyter_book.sphinx.build_sphinx, jobs=jobs)
    # As the jupyter-book executable: click exits with the command's status, and a
    # failed Sphinx build raises (its traceback names the cause).
    try:
        jupyter_book_main(args)
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
