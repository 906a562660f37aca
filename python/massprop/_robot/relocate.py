"""A model written to another folder than its own keeps finding its files: every
relative file reference is rewritten relative to the new folder (URDF ``<mesh
filename>``, SDFormat ``<uri>``; MJCF ``<include file>``, ``<model file>`` and the asset
folders: ``<compiler meshdir texturedir assetdir>``, or an ``assetdir`` added when the
model names none, since MuJoCo then looks beside the model file). ``package://``,
``model://``, ``file://`` and absolute paths stay as they are."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from typing import Callable

#: an edit: start, end, replacement
Edit = tuple[int, int, str]


def relocate(
    kind: str,
    root: ET.Element,
    text: str,
    spans: dict[int, object],
    source: str,
    target: str,
    set_attr: Callable[[str, str, str], str],
) -> list[Edit]:
    """The edits that make ``text`` (the model at ``source``) right at ``target``."""
    src = os.path.dirname(os.path.abspath(source))
    dst = os.path.dirname(os.path.abspath(target))
    if src == dst:
        return []

    def moved(path: str) -> str:
        if not path or "://" in path or os.path.isabs(path):
            return path
        return os.path.relpath(os.path.join(src, path), dst)

    edits: list[Edit] = []
    # the attributes changed per element, so that an element's tag is edited once
    changes: dict[int, tuple[ET.Element, dict[str, str]]] = {}

    def attr(e: ET.Element, key: str, value: str) -> None:
        changes.setdefault(id(e), (e, {}))[1][key] = value

    if kind == "urdf":
        for m in root.iter("mesh"):
            f = m.get("filename", "")
            if moved(f) != f:
                attr(m, "filename", moved(f))
    elif kind == "sdf":
        for u in root.iter("uri"):
            t = (u.text or "").strip()
            if moved(t) != t:
                s = spans[id(u)]
                edits.append((s.tag_end, s.close, moved(t)))  # type: ignore[attr-defined]
    elif kind == "mjcf":
        for tag in ("include", "model"):
            for e in root.iter(tag):
                f = e.get("file", "")
                if moved(f) != f:
                    attr(e, "file", moved(f))
        compilers = list(root.iter("compiler"))
        named = [
            (c, k)
            for c in compilers
            for k in ("meshdir", "texturedir", "assetdir")
            if k in c.attrib
        ]
        for c, k in named:
            attr(c, k, moved(c.get(k, "")) or os.path.relpath(src, dst))
        if not named:
            here = os.path.relpath(src, dst)
            if compilers:
                attr(compilers[0], "assetdir", here)
            else:
                s = spans[id(root)]
                edits.append((s.tag_end, s.tag_end, f'\n  <compiler assetdir="{here}"/>'))  # type: ignore[attr-defined]
    for e, values in changes.values():
        s = spans[id(e)]
        tag = text[s.start : s.tag_end]  # type: ignore[attr-defined]
        for key, value in values.items():
            tag = set_attr(tag, key, value)
        edits.append((s.start, s.tag_end, tag))  # type: ignore[attr-defined]
    return edits
