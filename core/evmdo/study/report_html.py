"""``report.html``: a report's Markdown as one self-contained page that opens offline.

Made from ``report.md`` itself, so it holds every table and figure the Markdown does: each
figure is inlined as a data URI (its SVG when one was written beside the PNG, else the PNG),
the style sheet and the small script are inline, and nothing is fetched from a network. The
script makes tables sortable; it and a ``window.onerror`` hook leave markers on ``<html>``
(``data-report-ready``, ``data-script-errors``, ``data-figures-loaded``) that the browser test
reads from the rendered page.
"""

from __future__ import annotations

import base64
import html
import re
from collections.abc import Sequence
from importlib import resources
from pathlib import Path

from markdown_it import MarkdownIt

from .report_interactive import MARKER as INTERACTIVE_MARKER

MIME_TYPES = {".png": "image/png", ".svg": "image/svg+xml"}
INLINE_PREFERENCE = (".svg", ".png")  # vectors stay sharp when zoomed in a design review
# What a reviewer reads under the core's figures, by the start of the file name (a simulator's
# figures carry their meaning in their own titles).
CAPTIONS = {
    "convergence": "the objective of every evaluation, the best feasible so far and the baseline vehicle's",
    "scores": "points of each event, baseline vehicle beside the optimum",
    "speed_difference": "speed along the course, optimum against baseline, and where the optimum gains or loses",
}
_FIGURE = re.compile(r'<p><img src="([^"]+)" alt="([^"]*)" ?/?></p>')
_HEADING = re.compile(r"<h2>(.*?)</h2>")
_LOCAL_REPORT_LINK = re.compile(r'href="([^":]*?)report\.md"')


def _inline_source(folder: Path, source: str) -> str | None:
    """The figure as a data URI, from the best format on disk; None when no file is there."""
    path = folder / source
    for suffix in INLINE_PREFERENCE:
        candidate = path.with_suffix(suffix)
        if candidate.is_file():
            encoded = base64.b64encode(candidate.read_bytes()).decode("ascii")
            return f"data:{MIME_TYPES[suffix]};base64,{encoded}"
    return None


def _figure(folder: Path, match: re.Match[str], number: int) -> str:
    source, alt = html.unescape(match.group(1)), match.group(2)
    inline = _inline_source(folder, source)
    meaning = next((text for start, text in CAPTIONS.items() if alt.startswith(start)), "")
    caption = f"Figure {number}: " + html.escape(alt.replace("_", " ") + (f": {meaning}" if meaning else ""))
    if inline is None:
        return f'<figure class="figure missing" data-figure="{html.escape(alt)}"><figcaption>{caption}: figure not written</figcaption></figure>'
    return (f'<figure class="figure" data-figure="{html.escape(alt)}"><img src="{inline}" alt="{html.escape(alt)}">'
            f"<figcaption>{caption}</figcaption></figure>")


def _anchored_headings(body: str) -> tuple[str, list[tuple[str, str]]]:
    """Give every section heading an id; returns the body and the table of contents."""
    contents: list[tuple[str, str]] = []

    def anchor(match: re.Match[str]) -> str:
        identifier = f"section-{len(contents) + 1}"
        contents.append((identifier, match.group(1)))
        return f'<h2 id="{identifier}">{match.group(1)}</h2>'

    return _HEADING.sub(anchor, body), contents


def markdown_to_html(markdown: str, folder: Path, title: str, interactive: Sequence[str] = ()) -> str:
    """The page of ``markdown`` whose figures live in ``folder``; ``interactive`` HTML blocks (see
    :mod:`evmdo.study.report_interactive`) take the place of that section's paragraph."""
    parser = MarkdownIt("commonmark", {"html": False}).enable("table")
    body = parser.render(markdown)
    # Links, tables and headings are rewritten while the page is the Markdown's few tens of kB; the
    # figures' data URIs and the interactive blocks (plotly.js alone is 4.8 MB) go in last, so each
    # rewrite does not scan megabytes. The page is the same: none of those patterns is in them (tested).
    body = _LOCAL_REPORT_LINK.sub(lambda match: f'href="{match.group(1)}report.html"', body)
    body = body.replace("<table>", '<div class="table"><table>').replace("</table>", "</table></div>")
    body, contents = _anchored_headings(body)
    numbers = iter(range(1, body.count("<img") + 1))
    body = _FIGURE.sub(lambda match: _figure(folder, match, next(numbers)), body)
    if interactive:
        body = body.replace(f"<p>{html.escape(INTERACTIVE_MARKER)}</p>", "\n".join(interactive))
    navigation = "".join(f'<li><a href="#{identifier}">{text}</a></li>' for identifier, text in contents)
    assets = resources.files("evmdo.study") / "report_assets"
    return (assets / "page.html").read_text().format(
        title=html.escape(title), style=(assets / "report.css").read_text(), script=(assets / "report.js").read_text(),
        navigation=f"<nav><ol>{navigation}</ol></nav>" if navigation else "", body=body)


def write_html(markdown_path: Path, title: str, interactive: Sequence[str] = ()) -> Path:
    """Write ``report.html`` beside ``markdown_path`` (a ``report.md``); returns its path."""
    markdown_path = Path(markdown_path)
    page = markdown_to_html(markdown_path.read_text(), markdown_path.parent, title, interactive)
    path = markdown_path.with_suffix(".html")
    path.write_text(page, encoding="utf-8")
    return path
