"""What the browser checks of the built site share: the server, the browser session,
the measurements made on every page, and the page helpers.

The fixtures that open the site (``site_dir``, ``pages``, ``browser_report``) are in
``tests/conftest.py``, so that every browser test module uses the same session: each
page is opened and measured once per run.
"""

from __future__ import annotations

import contextlib
import functools
import html.parser
import http.server
import os
import re
import socketserver
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
QUICK_SITE = ROOT / "book" / "_build" / "quick" / "_build" / "html"
CHROMIUM = Path(os.environ.get("NFLAG_CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-dev-shm-usage",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-default-apps",
    "--disable-extensions",
    "--disable-quic",
    "--disable-features=Translate,OptimizationHints,MediaRouter",
    # No name but the loopback address resolves: a request to another host fails without
    # leaving the machine (and is recorded).  Intercepting every request instead would turn
    # off the browser's cache.
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
    # ... and no proxy from the environment carries it elsewhere.
    "--no-proxy-server",
]
# Sphinx's own pages besides the book's, which must work offline too (index.html is
# Jupyter Book's redirect to the landing chapter).
SPHINX_PAGES = {"genindex.html", "search.html", "index.html"}


def _toc(site_dir: Path) -> dict:
    src = site_dir.parents[1] / "src" / "_toc.yml"
    return yaml.safe_load((src if src.exists() else ROOT / "book" / "_toc.yml").read_text())


def landing_page(site_dir: Path) -> str:
    """The landing page (the toc's root) relative to the site, e.g. chapters/00_findings.html."""
    return f"{_toc(site_dir)['root']}.html"


@contextlib.contextmanager
def serve(directory: Path):
    """Serve ``directory`` on 127.0.0.1 (a free port) for the duration of the block."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    httpd = socketserver.ThreadingTCPServer(("127.0.0.1", 0), handler)
    httpd.daemon_threads = True
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # keep pytest's output readable
        pass

    def end_headers(self):
        # As a static host does: the browser keeps the theme's scripts and MathJax from one
        # page to the next, as a reader's would, instead of fetching and compiling them anew.
        self.send_header("Cache-Control", "max-age=3600")
        super().end_headers()


def open_pages(server: str, pages: list[str], workers: int = 2,
               search: str | None = None) -> dict:
    """Open each page in chromium; return what each did and every off-site request.

    The pages are shared round-robin among ``workers`` browsers, each driven from a thread
    of its own (Playwright's sync API allows one instance per thread): typesetting a
    page's math keeps one core busy, and the checks run beside other tests on a
    two-core machine whose other core is idle once those finish.  With ``search``, the
    first browser then searches the site for it: ``report["search"]``, the results.
    """
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} not found: install Debian's chromium (apt-get install chromium)")
    shares = [pages[i::workers] for i in range(workers) if pages[i::workers]]
    reports: list[dict] = [{} for _ in shares]
    errors: list[BaseException] = []

    def work(index: int) -> None:
        try:
            reports[index] = _open_share(server, shares[index],
                                         search if index == 0 else None)
        except BaseException as exc:  # re-raised in the calling thread below
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(shares))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        raise errors[0]
    merged = {"offsite": [u for r in reports for u in r["offsite"]],
              "pages": {name: r["pages"][name] for r in reports for name in r["pages"]}}
    merged["pages"] = {name: merged["pages"][name] for name in pages}
    merged["search"] = reports[0].get("search") if reports else None
    return merged


def _open_share(server: str, pages: list[str], search: str | None = None) -> dict:
    """One browser's part of :func:`open_pages`."""
    from playwright.sync_api import sync_playwright

    origin = urlsplit(server).netloc
    report = {"offsite": [], "pages": {}}
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        context = browser.new_context(viewport={"width": WIDTHS[0], "height": 900})
        context.add_init_script(_TIME_MATHJAX)

        def offsite(request):
            url = urlsplit(request.url)
            if url.scheme in {"http", "https", "ws", "wss"} and url.netloc != origin:
                report["offsite"].append(request.url)

        context.on("request", offsite)
        # One tab for every page, navigated from page to page: a new tab for each page
        # cost a renderer's start-up and about 2 core-seconds more a page.  Each page
        # is still a fresh document (its own JavaScript realm); only the cache is shared,
        # as a reader's browser shares it.
        page = context.new_page()
        page.on("websocket", offsite)  # WebSockets are not requests
        seen: dict[str, list[str]] = {"errors": [], "requests": []}
        page.on("console", lambda m: (seen["errors"].append(f"console.{m.type}: {m.text}")
                                      if m.type == "error" else None))
        page.on("pageerror", lambda exc: seen["errors"].append(f"uncaught: {exc}"))
        page.on("requestfailed", lambda req: seen["errors"].append(f"request failed: {req.url}"))
        page.on("request", lambda req: seen["requests"].append(req.url))
        for i, name in enumerate(pages):
            if i:
                # What leaving the last page aborts is nobody's error: not recorded.
                seen.update(errors=[], requests=[])
                page.goto("about:blank")
                page.set_viewport_size({"width": WIDTHS[0], "height": 900})
            errors: list[str] = []
            requests: list[str] = []
            seen.update(errors=errors, requests=requests)
            page.goto(server + name, wait_until="load", timeout=120_000)
            page.evaluate("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
            has_mathjax = page.evaluate("() => !!document.querySelector('script[src*=mathjax]')")
            if has_mathjax:
                page.wait_for_function("() => window.__nflagTypeset !== undefined",
                                       timeout=60_000)
            page.evaluate(_LOAD_IMAGES)
            # Everything but the narrow layout is read at the first width; the narrow one
            # comes last, because each resize re-lays out the typeset math (~0.3 s a page).
            record = {
                "errors": errors,
                "requests": requests,
                "typeset_ms": page.evaluate("() => window.__nflagTypeset ?? null")
                if has_mathjax else None,
                "inner_text": page.evaluate(
                    "() => (document.querySelector('main') || document.body).innerText"),
                "figures": page.evaluate(_FIGURES),
                "layout": {WIDTHS[0]: page.evaluate(_MEASURE)},
                **page.evaluate(_INSPECT),
            }
            for width in WIDTHS[1:]:
                page.set_viewport_size({"width": width, "height": 900})
                record["layout"][width] = page.evaluate(_MEASURE)
            report["pages"][name] = record
        # Neither the search nor closing the tab is any page's doing.
        seen.update(errors=[], requests=[])
        if search:
            try:
                report["search"] = _search(page, server, search)
            except Exception as exc:  # the search test reports it; the others go on
                report["search"] = {"error": f"{type(exc).__name__}: {exc}"}
        page.close()
        context.close()
        browser.close()
    return report


def _search(page, server: str, query: str) -> dict:
    """The search page's results for ``query``: result links and snippets, in order."""
    page.set_viewport_size({"width": WIDTHS[0], "height": 900})
    page.goto(f"{server}search.html?q={query}", wait_until="load")
    page.wait_for_function(
        "() => { const s = document.querySelector('#search-results .search-summary, "
        "#search-results p'); return s && /found|did not match/i.test(s.textContent); }",
        timeout=20000,
    )
    # Summaries are fetched one result after the other: wait until each has its own.
    page.wait_for_function(
        "() => Array.from(document.querySelectorAll('#search-results ul.search li'))"
        ".every(li => li.querySelector('p.context') || li.dataset.nosummary)",
        timeout=20000,
    )
    return page.evaluate("""() => ({
      results: Array.from(document.querySelectorAll('#search-results ul.search li')).map(
        li => ({href: li.querySelector('a').getAttribute('href'),
                summary: (li.querySelector('p.context') || {textContent: ''}).textContent})),
      hooked: typeof Search !== 'undefined' && Search.nflagPlain === true,
      plain: window.nflagPlainText
        ? nflagPlainText(String.raw`\\(k_{D}\\), \\(\\omega_{0T}\\)`) : null,
    })""")


# The widths every page is measured at: a 1366-px laptop screen and a 390-px phone.
WIDTHS = (1366, 390)

# Records when MathJax has finished its first typeset (startup.promise), relative to
# the navigation's start: MathJax is configured by the page, so poll until it exists.
_TIME_MATHJAX = """(() => {
  const t = setInterval(() => {
    const mj = window.MathJax;
    if (mj && mj.startup && mj.startup.promise) {
      clearInterval(t);
      mj.startup.promise.then(() => { window.__nflagTypeset = performance.now(); });
    }
  }, 5);
})();"""

_MEASURE = """() => {
  const s = document.scrollingElement;
  const main = document.querySelector('main') || document.body;
  const wide = [];
  // Which elements stick out is only worth finding when the page does scroll sideways
  // (a scan of every element costs seconds on a page of typeset math).
  if (s.scrollWidth <= s.clientWidth) return {scrollWidth: s.scrollWidth,
                                              clientWidth: s.clientWidth, wide: wide};
  for (const el of main.querySelectorAll('*')) {
    const r = el.getBoundingClientRect();
    const boxed = '.pst-scrollable-table-container, .highlight, mjx-container, .table-wrapper';
    if (r.right > s.clientWidth + 1 && r.width > 0 && !el.closest(boxed)) {
      const cls = typeof el.className === 'string' && el.className
        ? '.' + el.className.split(' ')[0] : '';
      wide.push(el.tagName.toLowerCase() + cls + ' ' + (el.textContent || '').trim().slice(0, 40));
      if (wide.length >= 3) break;
    }
  }
  return {scrollWidth: s.scrollWidth, clientWidth: s.clientWidth, wide: wide};
}"""


def is_redirect(path: Path) -> bool:
    """Whether ``path`` is a page that only sends the browser elsewhere."""
    return 'http-equiv="Refresh"' in path.read_text(encoding="utf-8")[:500]


# Lazy images would report naturalWidth 0 without having failed: load them all.
_LOAD_IMAGES = """async () => {
  const imgs = Array.from(document.images);
  imgs.forEach(i => { i.loading = 'eager'; });
  await Promise.all(imgs.map(i => i.complete ? null :
    new Promise(res => { i.onload = res; i.onerror = res; setTimeout(res, 5000); })));
}"""

# Each figure of the page: its image as shown (at the width the page is measured at) and
# as a file, its link, alt text and caption with the caption's links.
_FIGURES = """() => Array.from(document.querySelectorAll('main figure')).map(f => {
  const img = f.querySelector('img');
  if (!img) return null;
  const link = img.closest('a');
  const cap = f.querySelector('figcaption');
  return {
    src: img.getAttribute('src'),
    shown: img.getBoundingClientRect().width,
    natural: img.naturalWidth,
    alt: img.getAttribute('alt'),
    href: link ? link.getAttribute('href') : null,
    caption: cap ? cap.innerText : '',
    files: cap ? Array.from(cap.querySelectorAll('a[href]')).map(a => a.getAttribute('href')) : [],
  };
}).filter(x => x)"""


_INSPECT = """() => {
  const math = Array.from(document.querySelectorAll('.math'));
  const skip = 'pre, code, script, style, mjx-container, .highlight, textarea, noscript';
  const walker = document.createTreeWalker(document.querySelector('main') || document.body,
                                           NodeFilter.SHOW_TEXT);
  let text = '';
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (!n.parentElement.closest(skip)) text += n.textContent + ' ';
  }
  return {
    math: math.length,
    typeset: math.filter(m => m.querySelector('mjx-container')).length,
    mjx: document.querySelectorAll('mjx-container').length,
    images: Array.from(document.images).map(i => ({src: i.currentSrc || i.src,
                                                  ok: i.complete && i.naturalWidth > 0})),
    text: text,
    title: document.title,
  };
}"""


_RAW_TEX = re.compile(r"\$[^$\s][^$]*\$|\$\$|\\\(|\\\)|\\\[|\\\]|\\[a-zA-Z]{2,}")


class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids: set[str] = set()
        self.hrefs: list[str] = []
        self.loads: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and a.get("href"):
            self.hrefs.append(a["href"])
        for attr in ("src", "href"):
            if a.get(attr) and (
                tag in {"script", "img", "iframe", "source", "video", "audio"}
                or (tag == "link" and attr == "href")
            ):
                self.loads.append(a[attr])


def _parse(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8"))
    return p
