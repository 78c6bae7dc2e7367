"""Tables copied from a run, included into the documentation pages (a MkDocs hook).

`docs/table.md`, `docs/arms.md`, `docs/landscape.md` and `docs/fidelity.md` are plain copies of
a full run's Markdown tables, so refreshing them is a copy. A page includes one with the line
``<!-- include: table.md -->``: the hook inserts the file's text without its leading
``# title`` line and with its other headings one level lower (the page has its own headings),
and escapes ``*`` (the tables write MD*, SR* for held-out means, which Markdown would read as
emphasis). A missing file fails the build.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from mkdocs.exceptions import PluginError

INCLUDE = re.compile(r"^<!-- include: (?P<name>[\w.-]+\.md) -->$", re.MULTILINE)
UNESCAPED_STAR = re.compile(r"(?<!\\)\*")
HEADING = re.compile(r"^#{1,5} ")


def included_text(path: Path) -> str:
    """The file's Markdown without a leading level-1 heading, the other headings one level
    lower, every ``*`` escaped."""
    lines = path.read_text(encoding="utf-8").splitlines()
    if lines and lines[0].startswith("# "):
        lines = lines[1:]
    lines = ["#" + line if HEADING.match(line) else line for line in lines]
    return UNESCAPED_STAR.sub(r"\\*", "\n".join(lines).strip("\n"))


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    """MkDocs hook: replace each include line by the named file of the docs folder."""
    docs = Path(config["docs_dir"])

    def insert(match: re.Match[str]) -> str:
        path = docs / match["name"]
        if not path.is_file():
            raise PluginError(f"{page.file.src_uri}: included table {path} does not exist")
        return included_text(path)

    return INCLUDE.sub(insert, markdown)
