"""Tables in docs that a command writes from a committed record: the text between
`<!-- TAG:begin ... -->` and `<!-- TAG:end -->` is the command's rendering, and a test renders the
committed record again and compares (so a doc's figures are the record's).

A doc may hold one tag several times, each rendered from another record: the begin marker names its
command, and `source` (a substring of that marker, e.g. "--matrix docs/results/matrix_hyfydy.json")
picks the section."""
from __future__ import annotations

import re
from pathlib import Path


def _begins(doc_text: str, tag: str):
    """The begin markers of `tag` in the document, as regex matches, in order."""
    return re.finditer(r"<!-- " + re.escape(tag) + r":begin[^>]*-->", doc_text)


def _begin(doc_text: str, tag: str, source: str | None) -> re.Match | None:
    """The first begin marker of `tag` (that names `source`, where given)."""
    return next((m for m in _begins(doc_text, tag) if source is None or source in m.group(0)), None)


def _end(tag: str) -> str:
    return f"<!-- {tag}:end -->"


def begin_markers(doc_text: str, tag: str) -> list[str]:
    """Every begin marker of `tag` in the document, in order (the command each names)."""
    return [m.group(0) for m in _begins(doc_text, tag)]


def _span(doc_text: str, tag: str, source: str | None) -> tuple[int, int]:
    """(start, end) of the text between a tag's markers (those naming `source`, where given);
    ValueError when they are missing."""
    m = _begin(doc_text, tag, source)
    end = doc_text.find(_end(tag), m.end()) if m else -1
    if end < 0:
        which = f" naming {source!r}" if source else ""
        raise ValueError(f"the document lacks the markers <!-- {tag}:begin ... -->{which} ... {_end(tag)}")
    return m.end(), end


def section(doc_text: str, tag: str, source: str | None = None) -> str:
    """The text between a tag's markers (the section whose begin marker names `source`, where given);
    ValueError when they are missing."""
    start, end = _span(doc_text, tag, source)
    return doc_text[start:end].strip("\n")


def write_section(doc_path: str | Path, tag: str, text: str, source: str | None = None) -> None:
    """Replace the text between a tag's markers (those naming `source`, where given) in `doc_path`
    with `text`."""
    path = Path(doc_path)
    doc = path.read_text()
    start, end = _span(doc, tag, source)
    path.write_text(doc[:start] + "\n" + text.strip("\n") + "\n" + doc[end:])
