"""Jupyter Book's ``build`` command with Sphinx reading and writing on several cores.

Jupyter Book 1's command line has no ``--jobs``, although the function it calls
(``jupyter_book.sphinx.build_sphinx``) takes one and hands it to Sphinx.  Run as
``python -m nflag_book.parallel_build JOBS build ...`` (arguments after ``JOBS`` as for
``jupyter-book``), it is that command with ``jobs=JOBS``.  Measured here, full builds
of the book's site from its executed chapters took 11.4 s and 13.0 s on one core and
8.6 s and 9.3 s on two (alternating runs); the quick book's site, one full build each
way, 16.8 s on one core and 11.5 s on two.  The HTML is byte for byte the same
(``tests/book/test_sphinx_jobs.py``, on a small book).

Sphinx reads and writes in parallel only when every extension declares it safe.
Two that Jupyter Book loads declare nothing, so Sphinx would warn (an error under
``-W``) and fall back to one core: :func:`setup`, the Sphinx extension of this
module, declares them, after reading what they do (in the versions the lock pins,
sphinx-mathjax-offline 0.0.2 and sphinx-multitoc-numbering 0.1.3); an extension that
declares itself unsafe is left so.

* ``sphinx-mathjax-offline`` sets ``mathjax_path`` in its ``setup`` and copies MathJax
  into ``_static`` at ``build-finished``: both in the main process.
* ``sphinx_multitoc_numbering`` replaces how section numbers are assigned, which
  Sphinx does once in the main process after every document has been read.
"""

from __future__ import annotations

import functools
import os
import sys
from typing import Any

__all__ = ["DECLARED_SAFE", "main", "setup"]

# Extensions Jupyter Book loads that declare no parallel safety (see the docstring).
DECLARED_SAFE = ("sphinx-mathjax-offline", "sphinx_multitoc_numbering")


def _declare(app: Any) -> None:
    for name in DECLARED_SAFE:
        extension = app.extensions.get(name)
        if extension is None:
            continue
        # Only what the extension left undeclared: a newer one may know better.
        for flag in ("parallel_read_safe", "parallel_write_safe"):
            if getattr(extension, flag, None) is None:
                setattr(extension, flag, True)


def setup(app: Any) -> dict[str, bool]:
    """Sphinx extension: declare :data:`DECLARED_SAFE` parallel-safe once all are loaded.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application being set up.

    Returns
    -------
    dict
        This extension's own metadata: safe for parallel reading and writing.
    """
    # builder-inited: after every extension is loaded, before Sphinx asks them.
    app.connect("builder-inited", _declare)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


def main(argv: list[str] | None = None) -> int:
    """Run ``jupyter-book`` with Sphinx on ``argv[0]`` processes.

    Parameters
    ----------
    argv : list of str, optional
        ``JOBS`` (a positive integer) followed by ``jupyter-book``'s own arguments;
        default ``sys.argv[1:]``.

    Returns
    -------
    int
        The command's exit status (0 built; 2 a bad ``JOBS``, with the usage printed).
        A failed Sphinx build raises, as in the ``jupyter-book`` executable, and the
        interpreter exits with status 1 and its traceback.
    """
    args = list(sys.argv[1:] if argv is None else argv)
    try:
        jobs = int(args.pop(0)) if args else 0
    except ValueError:
        jobs = 0
    if jobs < 1:
        print("usage: python -m nflag_book.parallel_build JOBS build ... "
              "(JOBS: a positive integer)", file=sys.stderr)
        return 2
    import jupyter_book.sphinx
    from jupyter_book.cli.main import main as jupyter_book_main

    # The command imports build_sphinx from its module when it runs.
    jupyter_book.sphinx.build_sphinx = functools.partial(
        jupyter_book.sphinx.build_sphinx, jobs=jobs)
    # As the jupyter-book executable: click exits with the command's status, and a
    # failed Sphinx build raises (its traceback names the cause).
    try:
        jupyter_book_main(args, prog_name="python -m nflag_book.parallel_build JOBS")
    except SystemExit as exc:
        if exc.code is None:
            return 0
        return exc.code if isinstance(exc.code, int) else 1
    return 0


if __name__ == "__main__":
    status = main()
    # Without the interpreter's teardown: freeing the build's ~640 000 objects took
    # 1.2 s after the site was written, and the runner waits for this process to end.
    # Sphinx has closed every file it wrote; only the standard streams need flushing.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)
