"""A model written to another folder than its own keeps finding its files: every
relative file reference is rewritten relative to the new folder (URDF ``<mesh
filename>``, SDFormat ``<uri>``; MJCF ``<include file>``, ``<model file>``, and a last
``<compiler meshdir texturedir>`` naming the folders MuJoCo used, those of every compiler,
included files' too, in order, or the model's own folder; being last, it wins).
``package://``, ``model://``, ``file://`` and absolute paths stay as they are."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Callable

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
    folders: tuple[str, str] = ("", ""),
) -> list[Edit]:
    """The edits that make ``text`` (the model at ``source``) right at ``target``;
    ``folders``: an MJCF's mesh and texture folders as its compilers name them."""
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
        mesh, texture = folders
        s = spans[id(root)]
        # a last <compiler> wins over the others, those of included files too
        last = f'\n  <compiler meshdir="{moved_dir(mesh, src, dst)}" texturedir="{moved_dir(texture, src, dst)}"/>'
        edits.append((s.close, s.close, last + "\n"))  # type: ignore[attr-defined]
    for e, values in changes.values():
        s = spans[id(e)]
        tag = text[s.start : s.tag_end]  # type: ignore[attr-defined]
        for key, value in values.items():
            tag = set_attr(tag, key, value)
        edits.append((s.start, s.tag_end, tag))  # type: ignore[attr-defined]
    return edits


def moved_dir(folder: str, src: str, dst: str) -> str:
    """``folder`` (relative to ``src``, or absolute) as seen from ``dst``, ending with a
    separator as MuJoCo joins it."""
    if os.path.isabs(folder):
        return folder
    out = os.path.relpath(os.path.join(src, folder), dst)
    return out if out.endswith(os.sep) else out + os.sep
