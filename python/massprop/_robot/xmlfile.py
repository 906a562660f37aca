"""A robot description's XML read from its file: one reading of the text, with the
messages that name the file (or the element that named it) and say what is wrong."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Callable

from .._core import MassPropError


def read_xml(
    path: str, what: str, parse: Callable[[str], ET.Element] = ET.fromstring
) -> tuple[str, ET.Element]:
    """The text at ``path`` and its root, ``parse``d; a MassPropError starting with
    ``what`` (the path, or the ``<include>`` that names it) when it cannot be."""
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except UnicodeDecodeError:
        raise MassPropError(f"{what}: not a text file (a robot description is XML)") from None
    except OSError as err:
        raise MassPropError(f"{what}: {err.strerror or err}") from None
    try:
        return text, parse(text)
    except ET.ParseError as err:
        raise MassPropError(f"{what}: not valid XML: {err}") from None


_PREFIX = re.compile(r"</?([A-Za-z_][\w.-]*):|\s([A-Za-z_][\w.-]*):[\w.-]+\s*=")


def parse_xml(text: str) -> ET.Element:
    """The document's root. Prefixes the document uses without declaring them (Gazebo's
    ``gz:`` elements, as gz-sim reads them) are declared for the parse only: the text
    the writer edits stays as it is, with as many elements."""
    try:
        return ET.fromstring(text)
    except ET.ParseError as err:
        if "unbound prefix" not in str(err):
            raise
    used = {p for m in _PREFIX.finditer(text) for p in m.groups() if p} - {"xml", "xmlns"}
    root = re.search(r"<(?![?!])[^\s/>]+", text)
    if root is None:
        raise ET.ParseError("no root element")
    declared = "".join(f' xmlns:{p}="urn:massprop:undeclared:{p}"' for p in sorted(used))
    return ET.fromstring(text[: root.end()] + declared + text[root.end() :])
