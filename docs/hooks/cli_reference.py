"""MkDocs hook: the command-line reference page is generated from the Typer app at build time, so it cannot
drift from `llmastar --help` (a renamed flag changes the page; a broken command fails the strict build)."""

from __future__ import annotations

import re
from typing import Any

MARKER = "<!-- the command line, generated -->"


def on_page_markdown(markdown: str, page: Any, **_: Any) -> str:
    if MARKER not in markdown:
        return markdown
    import typer
    from typer.cli import get_docs_for_click

    from llmastar.cli import app

    command = typer.main.get_command(app)
    text = get_docs_for_click(obj=command, ctx=typer.Context(command), name="llmastar")
    nested = re.sub(r"(?m)^(#{1,5}) ", r"#\1 ", text)  # under the page's own title
    return markdown.replace(MARKER, nested)
