"""report.html rewrites links, tables and headings before the figures and interactive blocks go in:
the same page as rewriting the whole page after them (the former order, kept here as the reference)."""

from __future__ import annotations

import html

import pytest

from evmdo.study import report_html
from evmdo.study.report_html import markdown_to_html
from evmdo.study.report_interactive import MARKER
from evmdo_test_support.report_pages import toy_report


def former_markdown_to_html(markdown, folder, title, interactive=()):
    """markdown_to_html as it was: every rewrite over the page with its data URIs and blocks in."""
    from importlib import resources

    parser = report_html.MarkdownIt("commonmark", {"html": False}).enable("table")
    body = parser.render(markdown)
    numbers = iter(range(1, body.count("<img") + 1))
    body = report_html._FIGURE.sub(lambda match: report_html._figure(folder, match, next(numbers)), body)
    body = report_html._LOCAL_REPORT_LINK.sub(lambda match: f'href="{match.group(1)}report.html"', body)
    body = body.replace("<table>", '<div class="table"><table>').replace("</table>", "</table></div>")
    if interactive:
        body = body.replace(f"<p>{html.escape(MARKER)}</p>", "\n".join(interactive))
    body, contents = report_html._anchored_headings(body)
    navigation = "".join(f'<li><a href="#{identifier}">{text}</a></li>' for identifier, text in contents)
    assets = resources.files("evmdo.study") / "report_assets"
    return (assets / "page.html").read_text().format(
        title=html.escape(title), style=(assets / "report.css").read_text(), script=(assets / "report.js").read_text(),
        navigation=f"<nav><ol>{navigation}</ol></nav>" if navigation else "", body=body)


@pytest.mark.parametrize("formats", [("png",), ("png", "svg")])
def test_the_page_is_the_one_the_former_order_wrote(tmp_path, formats):
    plotly = pytest.importorskip("plotly.offline")
    markdown_path = toy_report(tmp_path / "run", formats=formats)
    markdown = markdown_path.read_text() + "\n\nSee [the other run](../other/report.md).\n"
    assert MARKER in markdown and "![" in markdown and "|---|" in markdown
    interactive = [f"<script>{plotly.get_plotlyjs()}</script>",
                   '<div class="interactive" data-interactive="convergence"><div id="x"></div></div>']
    page = markdown_to_html(markdown, markdown_path.parent, "toy", interactive)
    assert page == former_markdown_to_html(markdown, markdown_path.parent, "toy", interactive)
    assert 'href="../other/report.html"' in page and 'id="section-1"' in page and "data:image/" in page
