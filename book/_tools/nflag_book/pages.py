"""The pages the runner writes: the Figures page, the execution report, the citation.

All three are markdown generated from data the build already has (the figures'
sidecars, the chapters' run records, ``CITATION.cff``), so none of them can drift
from what was actually built.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml


@dataclass(frozen=True)
class Citation:
    """The parts of ``CITATION.cff`` the book needs."""

    title: str
    authors: str  # BibTeX form: "Last, First and Last, First"
    url: str | None
    paper: dict[str, Any] | None

    @classmethod
    def load(cls, path: Path) -> Citation:
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise FileNotFoundError(
                f"{path} is missing; the book's citations are made from it"
            ) from None
        if not isinstance(data, dict) or "title" not in data or not data.get("authors"):
            raise ValueError(f"{path}: needs at least 'title' and 'authors'")
        paper = None
        for ref in data.get("references") or []:
            if ref.get("type") == "article":
                paper = ref
                break
        return cls(
            title=str(data["title"]),
            authors=_bib_authors(data["authors"]),
            url=data.get("repository-code") or data.get("url"),
            paper=paper,
        )


def _bib_authors(authors: list[dict[str, Any]]) -> str:
    names = []
    for a in authors:
        if "family-names" in a:
            names.append(f"{a['family-names']}, {a.get('given-names', '')}".strip(", "))
        elif "name" in a:
            names.append("{" + str(a["name"]) + "}")  # an entity: protect from name parsing
    return " and ".join(names)


def short_commit(commit: str) -> str:
    """``abc123def456`` or ``abc123def456-dirty`` from a full commit (``-dirty`` kept)."""
    head, _, rest = commit.partition("-")
    return head[:12] + (f"-{rest}" if rest else "")


_MATH_RE = re.compile(r"(\$[^$]*\$)")


def bib_escape(text: str) -> str:
    r"""MyST caption text as BibTeX/LaTeX: specials escaped, ``*x*`` as ``\textit{x}``,
    ``$...$`` math kept as it is."""
    parts = _MATH_RE.split(text)
    out = []
    for i, part in enumerate(parts):
        if i % 2 == 1:
            out.append(part)
            continue
        part = part.replace("\\", r"\textbackslash{}")
        for ch in "&%#_{}":
            part = part.replace(ch, "\\" + ch)
        part = part.replace("µ", r"\textmu{}").replace("~", r"\textasciitilde{}")
        part = re.sub(r"\*\*(.+?)\*\*", r"\\textbf{\1}", part)
        part = re.sub(r"\*(.+?)\*", r"\\textit{\1}", part)
        part = re.sub(r"`(.+?)`", r"\\texttt{\1}", part)
        out.append(part)
    return "".join(out)


# Words after which a full stop does not end a sentence.
_ABBREVIATIONS = {"e.g", "i.e", "cf", "fig", "figs", "eq", "eqs", "sec", "al", "vs", "ref", "refs"}


def first_sentence(caption: str) -> str:
    """The caption up to its first sentence end outside math (the figure's title).

    A sentence ends at a full stop followed by a capital letter (or the end), unless
    the stop closes an abbreviation such as "eq." or a single letter ("*E. coli*").
    """
    in_math = False
    for i, ch in enumerate(caption):
        if ch == "$":
            in_math = not in_math
        if ch != "." or in_math:
            continue
        rest = caption[i + 1 :]
        if rest and not rest[0].isspace():
            continue
        following = rest.lstrip()
        if following and not (following[0].isupper() or following[0] == "$"):
            continue
        word = re.split(r"[\s(*_]", caption[:i])[-1].lower()
        if word in _ABBREVIATIONS or len(word) == 1:
            continue
        return caption[: i + 1].strip()
    return caption.strip()


# TeX in captions, as a reader would type it in plain text: letters and symbols as
# Unicode, operators with a space either side, font and accent commands dropped.
_LETTERS = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε",
    "varepsilon": "ε", "zeta": "ζ", "eta": "η", "theta": "θ", "vartheta": "ϑ",
    "kappa": "κ", "lambda": "λ", "mu": "μ", "nu": "ν", "xi": "ξ", "pi": "π", "rho": "ρ",
    "sigma": "σ", "tau": "τ", "phi": "φ", "varphi": "φ", "chi": "χ", "psi": "ψ",
    "omega": "ω", "Gamma": "Γ", "Delta": "Δ", "Theta": "Θ", "Lambda": "Λ",
    "Xi": "Ξ", "Pi": "Π", "Sigma": "Σ", "Phi": "Φ", "Psi": "Ψ", "Omega": "Ω",
    "infty": "∞", "partial": "∂", "circ": "°", "ast": "*", "prime": "′", "ell": "ℓ",
}
_OPERATORS = {
    "times": "×", "cdot": "·", "pm": "±", "mp": "∓", "le": "≤", "leq": "≤",
    "ge": "≥", "geq": "≥", "ne": "≠", "neq": "≠", "approx": "≈", "sim": "~",
    "to": "→", "rightarrow": "→", "propto": "∝", "ll": "≪", "gg": "≫",
}
_MARKUP = {
    "mathrm", "mathbf", "mathit", "mathsf", "mathcal", "boldsymbol", "bm", "text",
    "textrm", "operatorname", "hat", "bar", "tilde", "vec", "dot", "ddot", "overline",
}
_SUPERSCRIPTS = str.maketrans("0123456789-+", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺")


def _grouped(part: str) -> str:
    """A numerator or denominator, in parentheses when it is a sum or product."""
    part = part.strip()
    return f"({part})" if re.search(r"[\s+-]", part) else part


def _command(m: re.Match[str]) -> str:
    word = m.group(1)
    if word in _OPERATORS:
        return f" {_OPERATORS[word]} "
    # Any other command (\max, \log) is read as its name.
    return _LETTERS.get(word) or ("" if word in _MARKUP else word)


def plain_math(tex: str) -> str:
    r"""Inline TeX as plain text: ``\omega_{0T}`` -> ``ω0T``, ``10^{-3}`` -> ``10⁻³``.

    Subscripts are run in (plain text has no lowering); digit exponents are raised with
    Unicode superscripts, a star exponent kept as ``*``, other exponents kept after
    ``^``.  The one converter for alt text, titles and search snippets, where no TeX
    may show.
    """
    text = re.sub(r"\\(?:left|right|big|Big|bigl|bigr|displaystyle)\b", "", tex)
    text = re.sub(r"\\[,;:! ]|\\q?quad\b|~", " ", text)
    text = re.sub(r"\\[dt]?frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}",
                  lambda m: f"{_grouped(m.group(1))}/{_grouped(m.group(2))}", text)
    text = re.sub(r"\^\{?(?:\*|\\ast)\}?", "*", text)
    # A command swallows the space after it, as in TeX (\delta k_F is δkF).
    text = re.sub(r"\\([A-Za-z]+)\s*", _command, text)
    text = re.sub(r"\^\{?([0-9+-]+)\}?", lambda m: m.group(1).translate(_SUPERSCRIPTS), text)
    text = re.sub(r"_\{([^{}]*)\}|_(.)", lambda m: m.group(1) or m.group(2) or "", text)
    text = text.replace("{", "").replace("}", "").replace("\\", "")
    return re.sub(r"\s+", " ", text).strip()


_ROLE_RE = re.compile(r"\{([a-z:]+)\}`([^`]*)`")


def plain_text(markdown: str) -> str:
    """MyST caption text as plain text: math via :func:`plain_math`, ``{paper}`` roles
    as the paper prints them, other roles as their text, links as their text, emphasis
    and code marks gone (in pairs: a lone ``*``, as in a plain title, stays).  Plain
    text comes back unchanged, so a title may pass through twice."""
    from nflag.paper import numbering

    def role(m: re.Match[str]) -> str:
        name, body = m.group(1), m.group(2)
        if name == "paper":
            try:
                return numbering.name(body.strip())
            except KeyError:
                return body
        return re.sub(r"\s*<[^>]*>$", "", body)  # {doc}`text <target>` -> text

    parts = _MATH_RE.split(_ROLE_RE.sub(role, markdown))
    out = []
    for i, part in enumerate(parts):
        if i % 2 == 1:
            out.append(plain_math(part[1:-1]))
        else:
            part = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", numbering.cite(part))
            out.append(re.sub(r"(\*\*|\*|__|`)(.+?)\1", r"\2", part))
    return re.sub(r"\s+", " ", "".join(out)).strip()


TITLE_LIMIT = 120


def figure_title(fig: dict[str, Any]) -> str:
    """The figure's title in plain text, at most :data:`TITLE_LIMIT` characters: the
    sidecar's ``title``, plain text already (:func:`nflag.plot.figures.save`), else the
    caption's first sentence converted."""
    title = str(fig.get("title") or plain_text(first_sentence(fig["caption"])))
    return shorten(title.rstrip("."), TITLE_LIMIT)


def shorten(text: str, limit: int) -> str:
    """``text`` cut to at most ``limit`` characters: at the last clause boundary (a
    comma, colon, semicolon or dash outside parentheses) that keeps at
    least a third of it, else at a word, with an ellipsis."""
    if len(text) <= limit:
        return text
    depth, cuts = 0, []
    for i, ch in enumerate(text[: limit + 1]):
        depth += (ch == "(") - (ch == ")")
        if depth == 0 and (ch in ",;:" or (ch == "–" and text[i - 1 : i] == " ")):
            cuts.append(i)
    cuts = [c for c in cuts if limit // 3 <= c <= limit]
    if cuts:
        return text[: cuts[-1]].rstrip(" ,;:.–")
    return text[: limit - 1].rsplit(" ", 1)[0].rstrip(",;:.–- ") + "…"


def reproduces(fig: dict[str, Any]) -> str | None:
    """The paper's name for the figure a sidecar says this one reproduces (its
    ``paper_figure``, :func:`nflag.plot.figures.save`): ``"Fig. 4"``, ``"Fig. 2(a)"``."""
    from nflag.plot.provenance import paper_figure_name
    from nflag.validation import ParameterError

    paper = fig.get("paper_figure")
    if not isinstance(paper, dict) or not paper.get("label"):
        return None
    try:
        return paper_figure_name(paper["label"], paper.get("panel"))
    except ParameterError:
        return None


def bibtex_for_figure(
    fig: dict[str, Any],
    cite: Citation,
    version: str,
    commit: str,
    year: str | None,
    url: str | None = None,
) -> str:
    """The figure's BibTeX entry: its plain title (no TeX, at most 120 characters), the
    label, version and commit in the note, and ``url`` (where the figure is published)."""
    key = "nflag-fig-" + fig["label"]
    title = figure_title(fig)
    note = (
        f"Figure \\texttt{{{bib_escape(fig['label'])}}}, nflag version {bib_escape(version)}, "
        f"git commit {bib_escape(short_commit(commit))}, "
        f"chapter \\texttt{{{bib_escape(fig['chapter'])}}}, "
        f"parameters sha256 {fig['params_sha256'][:16]}"
    )
    fields = [
        ("author", cite.authors),
        ("title", "{" + bib_escape(title) + "}"),
        ("howpublished", "{" + bib_escape(cite.title) + "}"),
        ("version", version),
        ("note", note),
    ]
    if year:
        fields.append(("year", year))
    url = url or cite.url
    if url:
        fields.append(("url", url))
    return _bib_entry("misc", key, fields)


def bibtex_for_book(cite: Citation, version: str, commit: str, year: str | None) -> str:
    fields = [
        ("author", cite.authors),
        ("title", "{" + bib_escape(cite.title) + "}"),
        ("version", version),
        ("note", f"git commit {short_commit(commit)}"),
    ]
    if year:
        fields.append(("year", year))
    if cite.url:
        fields.append(("url", cite.url))
    # @misc, not biblatex's @software: classic BibTeX styles would drop the entry.
    fields.insert(2, ("howpublished", "Python package and Jupyter Book"))
    return _bib_entry("misc", "nflag", fields)


def bibtex_for_paper(cite: Citation) -> str | None:
    p = cite.paper
    if not p:
        return None
    authors = _bib_authors(p.get("authors", []))
    fields = [("author", authors), ("title", "{" + bib_escape(str(p["title"])) + "}")]
    for cff, bib in (
        ("journal", "journal"),
        ("year", "year"),
        ("volume", "volume"),
        ("doi", "doi"),
        ("url", "url"),
    ):
        if p.get(cff):
            fields.append((bib, str(p[cff])))
    if p.get("identifiers"):
        for ident in p["identifiers"]:
            if ident.get("type") == "other" and str(ident.get("value", "")).startswith("arXiv:"):
                fields.append(("eprint", str(ident["value"]).removeprefix("arXiv:")))
                fields.append(("archiveprefix", "arXiv"))
    return _bib_entry("article" if p.get("journal") else "misc", "ishimoto-lauga-nflagella", fields)


def _bib_entry(kind: str, key: str, fields: list[tuple[str, str]]) -> str:
    width = max(len(name) for name, _ in fields)
    body = ",\n".join(f"  {name.ljust(width)} = {{{value}}}" for name, value in fields)
    return f"@{kind}{{{key},\n{body}\n}}"


def citation_include(cite: Citation, version: str, commit: str, year: str | None) -> str:
    """Markdown included by the landing page: how to cite the book and the paper."""
    out = [
        "Cite the book (this version) as",
        "",
        "```bibtex",
        bibtex_for_book(cite, version, commit, year),
        "```",
        "",
    ]
    paper = bibtex_for_paper(cite)
    if paper:
        out += ["and the paper it reproduces as", "", "```bibtex", paper, "```", ""]
    out += [
        "Each figure has its own entry, naming its label and version, on the "
        "{doc}`/figure-index` page.",
        "",
    ]
    return "\n".join(out)


# Pages that a reader searches for physics would only clutter the results: Sphinx
# indexes a page whose file-wide metadata has ``nosearch`` under no word.
_NOSEARCH = "---\nnosearch: true\n---\n\n"


_FIGURE_DIRECTIVE = re.compile(
    r"^[`:]{3,}\{(glue:figure|figure)\}\s*(\S*)\s*\n((?::[^\n]*\n)*)", re.M)


def figure_names(notebook_text: str) -> dict[str, str]:
    """``{label: target}`` for every ``{glue:figure}`` of a chapter with a ``:name:``,
    in the order they appear."""
    return {label: name for label, name in _named_figures(notebook_text) if label}


def _named_figures(text: str) -> list[tuple[str | None, str]]:
    """(glued label or None, target) of every figure directive with a ``:name:``."""
    out = []
    for m in _FIGURE_DIRECTIVE.finditer(text):
        name = re.search(r"^:name:\s*(\S+)", m.group(3), re.M)
        if name:
            out.append((m.group(2) if m.group(1) == "glue:figure" else None, name.group(1)))
    return out


def figure_numbers(notebook_texts: list[str]) -> dict[str, int]:
    """The book's number of each glued figure: Sphinx numbers every named figure in
    reading order, through the whole book (``numfig_secnum_depth: 0``), so the n-th
    named figure of the chapters, in manifest order, is Figure n.  The browser checks
    compare these with the numbers the chapters' captions show."""
    out: dict[str, int] = {}
    n = 0
    for text in notebook_texts:
        for label, _ in _named_figures(text):
            n += 1
            if label:
                out[label] = n
    return out


def figure_url(site_url: str | None, label: str) -> str | None:
    """Where the published book shows the figure (its entry on the Figures page)."""
    if not site_url:
        return None
    return f"{site_url.rstrip('/')}/figure-index.html#figure-{label}"


def figure_index(
    figures: list[dict[str, Any]],
    titles: dict[str, str],
    cite: Citation,
    year: str | None,
    names: dict[str, str] | None = None,
    site_url: str | None = None,
    numbers: dict[str, int] | None = None,
) -> tuple[str, str]:
    """The Figures page (markdown) and all figures' BibTeX entries (``figures.bib``).

    Each figure is headed by its book number (``numbers``, linked to the figure in its
    chapter when ``names`` has its target), its title and the paper's figure it
    reproduces (the sidecar's ``title`` and ``paper_figure``, else the caption's first
    sentence).
    """
    names, numbers = names or {}, numbers or {}
    out = [
        _NOSEARCH + "# Figures",
        "",
        "Every figure of the book, in the order of the chapters that draw it.  Each is "
        "available as PDF, SVG and PNG; every file carries its provenance in its own "
        "metadata (nflag version, git commit, chapter, hash of the chapter's parameters), "
        "and two builds of the same commit give byte-identical files.  The BibTeX entry "
        "names the figure by its stable label.",
        "",
    ]
    if figures:
        out += [
            "All the entries below in one file: {download}`figures.bib <_generated/figures.bib>`.",
            "",
        ]
    else:
        out += ["No chapter has saved a figure yet.", ""]
    all_bib = []
    for fig in figures:
        label = fig["label"]
        files = {fmt: info["name"] for fmt, info in fig["files"].items()}
        bib = bibtex_for_figure(
            fig, cite, version=fig["nflag_version"], commit=fig["git_commit"], year=year,
            url=figure_url(site_url, label),
        )
        all_bib.append(bib)
        title = figure_title(fig)
        # The heading is the title; the line under it, the book's number (linked to the
        # figure in its chapter) and the paper's figure it reproduces.  A heading
        # "Figure 7: ..." would give the section an anchor "figure-7-..." beside the
        # figure's own "figure-LABEL"; a {numref} in it would show its raw target in
        # the page's contents.
        out += [f"(figure-{label})=", f"## {_md_escape(title)}", ""]
        about = []
        if label in numbers:
            number = f"Figure {numbers[label]}"
            about.append(f"{{ref}}`{number} <{names[label]}>`" if label in names else number)
        paper = reproduces(fig)
        if paper:
            about.append(f"reproduces the paper's {paper}")
        if about:
            about[0] = f"**{about[0]}**"
            out += [" · ".join(about), ""]
        out += [
            f"```{{image}} figures/{files['png']}",
            f":alt: {title}",
            "```",
            "",
            fig["caption"],
            "",
            # Link text cannot hold markup: the chapter's title as plain text.
            f"Drawn in {{doc}}`{plain_text(titles.get(fig['chapter'], fig['chapter']))} "
            f"<chapters/{fig['chapter']}>`.  Download: "
            + " · ".join(
                f"{{download}}`{fmt.upper()} <figures/{files[fmt]}>`"
                for fmt in ("pdf", "svg", "png")
                if fmt in files
            ),
            "",
            # Provenance and the citation are for whoever reuses the figure: folded, so
            # that the page reads as figures and captions.
            ":::{admonition} Provenance and BibTeX",
            ":class: dropdown",
            "",
            f"Label `{label}`; nflag {fig['nflag_version']}, "
            f"commit `{short_commit(fig['git_commit'])}`, "
            f"parameters `sha256:{fig['params_sha256'][:16]}`.",
            "",
            "```bibtex",
            bib,
            "```",
            ":::",
            "",
        ]
    return "\n".join(out), "\n\n".join(all_bib) + ("\n" if all_bib else "")


def _md_escape(text: str) -> str:
    """Plain text safe inside markdown (file names such as __init__.py included)."""
    return re.sub(r"([\\`*_{}\[\]<>|])", r"\\\1", text)


def execution_report(rows: list[dict[str, Any]], profile: str, commit: str) -> str:
    """The execution report: what ran, with what, how long, against which code."""
    out = [
        _NOSEARCH + "# Execution report",
        "",
        f"How the chapters of this build (profile `{profile}`, built from commit "
        f"`{short_commit(commit)}`) were produced.  A chapter is executed again only when its "
        "source, its parameters, a file of the `nflag` package, `environment.lock` or "
        "the book tooling changed; otherwise its earlier output is reused, and the run "
        "time, version and commit shown are those of the run that produced it.",
        "",
        "| Chapter | Status | Run time | nflag | Commit |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        out.append(
            f"| {{doc}}`chapters/{r['chapter']}` | {r['status']} | {r['seconds']:.1f} s | "
            f"{r['nflag_version']} | `{short_commit(r['git_commit'])}` |"
        )
    out.append("")
    for r in rows:
        params = ", ".join(f"`{k} = {json.dumps(v)}`" for k, v in sorted(r["params"].items()))
        out += [
            f"## `{r['chapter']}`",
            "",
            f"- Chapter: {{doc}}`chapters/{r['chapter']}`",
            f"- Status: **{r['status']}**"
            + (f", because {_md_escape(r['reason'])}" if r.get("reason") else ""),
            f"- Run time: {r['seconds']:.1f} s, with nflag {r['nflag_version']} at commit "
            f"`{r['git_commit']}`",
            f"- Cache key: `{r['cache_key']}`",
            f"- Parameters: {params or '(none)'}",
            "",
        ]
    return "\n".join(out)


def read_sidecar(path: Path) -> dict[str, Any]:
    return json.loads(path.read_text(encoding="utf-8"))
