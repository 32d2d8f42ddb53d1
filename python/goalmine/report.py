"""Small helpers for self-contained HTML reports: a page, tables, figures, notes.

Generic on purpose (the model evaluation and the experiment report both use them): the
page is one HTML file with inline CSS that links PNG files written next to it.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["CSS", "esc", "figure", "html_page", "html_table", "note", "save_figure", "section"]

CSS = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 72em; color: #222; line-height: 1.45; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ddd; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.95em; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.7em; text-align: right; }
th { background: #f3f3f3; } td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0; } figcaption { color: #555; font-size: 0.9em; }
img { max-width: 100%; } .note { background: #fff8e1; border-left: 4px solid #f0c000; padding: 0.5em 1em; }
code { background: #f4f4f4; padding: 0 0.2em; }
"""


def esc(text: Any) -> str:
    """HTML-escaped ``str(text)``."""
    return html.escape(str(text))


def _cell(value: Any, digits: int) -> str:
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return esc(value)


def html_table(columns: Sequence[str], rows: Sequence[Sequence[Any]], *, caption: str | None = None,
               digits: int = 3) -> str:
    """A table; floats are shown with ``digits`` decimals, everything else escaped."""
    head = "".join(f"<th>{esc(c)}</th>" for c in columns)
    body = "".join("<tr>" + "".join(f"<td>{_cell(v, digits)}</td>" for v in row) + "</tr>" for row in rows)
    cap = f"<caption>{esc(caption)}</caption>" if caption else ""
    return f"<table>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def figure(src: str, caption: str) -> str:
    """An image (path relative to the page) with a caption."""
    return f'<figure><img src="{esc(src)}" alt="{esc(caption)}"><figcaption>{esc(caption)}</figcaption></figure>'


def note(text: str) -> str:
    """A highlighted paragraph (text is escaped)."""
    return f'<p class="note">{esc(text)}</p>'


def section(title: str, *parts: str) -> str:
    """A titled section made of already-rendered HTML parts."""
    return f"<h2>{esc(title)}</h2>" + "".join(parts)


def html_page(title: str, parts: Sequence[str]) -> str:
    """A whole HTML document from rendered parts."""
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{esc(title)}</title><style>{CSS}</style>"
            f"</head><body><h1>{esc(title)}</h1>{''.join(parts)}</body></html>\n")


def save_figure(fig: Any, path: str | Path) -> Path:
    """Saves a matplotlib figure as PNG (110 dpi) and closes it."""
    import matplotlib.pyplot as plt

    p = Path(path)
    fig.savefig(p, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return p
