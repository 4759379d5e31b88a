"""Command line: ``python -m nflag_book {build,toc,params}``.

``build``   execute the chapters (cached) and build the site -- ``make book``/``make test``
``toc``     regenerate ``book/_toc.yml`` from the manifest and validate it
``params``  print each chapter's parameters for a profile as JSON
"""

from __future__ import annotations

import argparse
import json
import sys

from nflag_book.project import PROFILES


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m nflag_book",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="execute chapters and build the site")
    b.add_argument(
        "--profile",
        choices=PROFILES,
        default="full",
        help="full: the book (book/_build/html); quick: the test build (book/_build/quick)",
    )
    b.add_argument("--jobs", type=int, default=None,
                   help="chapters executed at once (default: one more than the cores)")
    b.add_argument("--force", action="store_true", help="execute every chapter, ignoring the cache")
    b.add_argument("--verbose", action="store_true", help="show Jupyter Book's own output")
    b.add_argument(
        "--no-site", action="store_true", help="execute the chapters and stop before Jupyter Book"
    )
    sub.add_parser("toc", help="regenerate book/_toc.yml from book/manifest.yml")
    p = sub.add_parser("params", help="print the chapters' parameters as JSON")
    p.add_argument("--profile", choices=PROFILES, default="full")
    args = parser.parse_args(argv)

    from nflag_book import manifest
    from nflag_book.project import Project

    project = Project.locate()
    if args.command == "build":
        if args.jobs is not None and args.jobs < 1:
            parser.error("--jobs must be at least 1")
        from nflag_book.runner import build_book

        return build_book(
            args.profile,
            jobs=args.jobs,
            force=args.force,
            verbose=args.verbose,
            site_build=not args.no_site,
            project=project,
        )
    try:
        book = manifest.load(project)
    except manifest.ManifestError as exc:
        print(f"ERROR: {exc}", file=sys.stderr)
        return 2
    if args.command == "toc":
        from nflag_book.site import write_if_changed

        changed = write_if_changed(project.tree("full").toc, book.toc_yaml())
        print(f"book/_toc.yml {'written' if changed else 'already up to date'}")
        return 0
    print(json.dumps({ch.id: ch.params(args.profile) for ch in book.chapters}, indent=2))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:  # Ctrl-C before the build installed its own handling
        print("INTERRUPTED by SIGINT", file=sys.stderr)
        sys.exit(130)
