"""Where each element of an XML document is, in bytes of its text, so a writer can
replace one element and keep every other byte as it was.

:func:`spans` gives, for every element in document order (the order of
``ElementTree.iter()``), the span of its start tag and of the whole element.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from .._core import MassPropError

# comments, CDATA, processing instructions and doctypes hold no elements
_SKIP = re.compile(r"<!--.*?-->|<!\[CDATA\[.*?\]\]>|<\?.*?\?>|<!DOCTYPE[^>[]*(\[.*?\])?\s*>", re.S)
_TAG = re.compile(r"""<(/?)([^\s/>!?]+)((?:[^>"']|"[^"]*"|'[^']*')*?)(/?)>""", re.S)


@dataclass
class Span:
    """``start``–``end``: the whole element; ``tag_end``: the end of its start tag;
    ``close``: where its end tag starts (``end`` when it is self-closing)."""

    start: int
    tag_end: int
    close: int
    end: int


def spans(text: str) -> list[Span]:
    """Every element's span, in document order."""
    out: list[Span] = []
    stack: list[int] = []
    pos = 0
    while True:
        lt = text.find("<", pos)
        if lt < 0:
            break
        skip = _SKIP.match(text, lt)
        if skip:
            pos = skip.end()
            continue
        m = _TAG.match(text, lt)
        if m is None:
            raise MassPropError(f"not well-formed XML at byte {lt}")
        closing, _, _, empty = m.groups()
        if closing:
            if not stack:
                raise MassPropError(f"an end tag without a start tag at byte {lt}")
            s = out[stack.pop()]
            s.close, s.end = m.start(), m.end()
        else:
            out.append(Span(m.start(), m.end(), m.end(), m.end()))
            if not empty:
                stack.append(len(out) - 1)
        pos = m.end()
    return out


def locate(root: ET.Element, text: str) -> dict[int, Span]:
    """``id(element)`` → its span, for every element of ``root`` parsed from ``text``."""
    elements = list(root.iter())
    found = spans(text)
    if len(found) != len(elements):
        raise MassPropError(
            f"could not map the elements to the text ({len(elements)} parsed, "
            f"{len(found)} tags found)"
        )
    return {id(e): s for e, s in zip(elements, found, strict=True)}


def indent_at(text: str, at: int) -> str:
    """The whitespace that starts the line ``at`` is on."""
    line = text.rfind("\n", 0, at) + 1
    m = re.match(r"[ \t]*", text[line:])
    return m.group(0) if m else ""
