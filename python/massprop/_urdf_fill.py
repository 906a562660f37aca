"""``massprop urdf-fill``: compute each link's inertial from its meshes and write the URDF
back with only the ``<inertial>`` elements filled or replaced.

Each link's collision meshes (or its visual ones when it has no collision mesh) are read
with their ``scale`` and placed by their ``<origin xyz rpy>`` in the link frame; several
meshes on one link add up (parallel-axis theorem). URDF is SI, so the density is kg/m³.
The rest of the file is kept byte for byte: the new element takes the place of the old
one (or goes before ``</link>``), indented like the link's other children.
"""

from __future__ import annotations

import math
import os
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Optional, Union

import numpy as np

from ._core import MassPropError
from ._mesh import Mesh, load
from ._props import MassProperties, mass_properties
from ._sim import urdf_inertial


@dataclass
class LinkResult:
    """What urdf-fill did with one link."""

    name: str
    properties: Optional[MassProperties]
    note: str
    #: the link's meshes could not be used (the note says why)
    failed: bool = False


def rotation_rpy(rpy: tuple[float, float, float]) -> np.ndarray:
    """``R = Rz(yaw) Ry(pitch) Rx(roll)``, URDF's fixed-axis convention."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = (
        math.cos(r),
        math.sin(r),
        math.cos(p),
        math.sin(p),
        math.cos(y),
        math.sin(y),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _floats(text: Optional[str], n: int, default: float, what: str) -> tuple[float, ...]:
    if text is None:
        return (default,) * n
    parts = text.split()
    try:
        values = tuple(float(x) for x in parts)
    except ValueError:
        raise MassPropError(f"{what} '{text}' is not {n} numbers") from None
    if len(values) == 1 and n == 3 and what.endswith("scale"):
        values = values * 3
    if len(values) != n or not all(math.isfinite(x) for x in values):
        raise MassPropError(f"{what} '{text}' is not {n} finite numbers")
    return values


def resolve_mesh(filename: str, urdf_dir: str, packages: dict[str, str]) -> str:
    """The path of a mesh referenced as ``package://NAME/rel``, ``file://abs`` or a path
    relative to the URDF."""
    if filename.startswith("package://"):
        name, _, rel = filename[len("package://") :].partition("/")
        if name == "" and name not in packages:
            # `package:///rel` names no package: the URDF's own folder (or --package-path =DIR)
            return os.path.join(urdf_dir, rel)
        if name not in packages:
            raise MassPropError(
                f"mesh '{filename}' is in package '{name}': say where it is with "
                f"--package-path {name}=DIR"
            )
        return os.path.join(packages[name], rel)
    if filename.startswith("file://"):
        return filename[len("file://") :]
    if "://" in filename:
        raise MassPropError(f"mesh '{filename}': only package:// and file:// URIs are read")
    return os.path.join(urdf_dir, filename)


def _placed(
    mesh: Mesh, scale: tuple[float, ...], xyz: tuple[float, ...], rpy: tuple[float, ...]
) -> Mesh:
    v = mesh.vertices * np.asarray(scale)
    r = rotation_rpy((rpy[0], rpy[1], rpy[2]))
    faces = mesh.faces if np.prod(np.sign(scale)) > 0 else mesh.faces[:, ::-1]
    return Mesh(v @ r.T + np.asarray(xyz), faces)


def link_properties(
    link: ET.Element,
    urdf_dir: str,
    packages: dict[str, str],
    density: Union[float, str],
    **policies: object,
) -> tuple[Optional[MassProperties], str]:
    """The properties of a link's meshes in the link frame, and a note of what was used."""
    name = link.get("name", "?")
    for kind in ("collision", "visual"):
        total: Optional[MassProperties] = None
        used = []
        for elem in link.findall(kind):
            m = elem.find("geometry/mesh")
            if m is None or m.get("filename") is None:
                continue
            filename = m.get("filename", "")
            origin = elem.find("origin")
            xyz = _floats(origin.get("xyz") if origin is not None else None, 3, 0.0, "origin xyz")
            rpy = _floats(origin.get("rpy") if origin is not None else None, 3, 0.0, "origin rpy")
            scale = _floats(m.get("scale"), 3, 1.0, f"link '{name}' mesh scale")
            path = resolve_mesh(filename, urdf_dir, packages)
            try:
                placed = _placed(load(path), scale, xyz, rpy)
                p = mass_properties(placed, density=density, unit="m", **policies)  # type: ignore[arg-type]
            except (MassPropError, OSError) as err:
                reason = "no such file" if isinstance(err, FileNotFoundError) else str(err)
                # a reader's message already starts with the path
                reason = reason.removeprefix(f"{path}: ")
                raise MassPropError(f"{path}: {reason}") from None
            total = p if total is None else total + p
            used.append(os.path.basename(path))
        if total is not None:
            return total, f"{kind} mesh {', '.join(used)}"
    return None, "no mesh geometry; left as it is"


_LINK = re.compile(r"<link\b[^>]*?(/?)>", re.S)
_INERTIAL = re.compile(r"<inertial\b[^>]*?/>|<inertial\b.*?</inertial>", re.S)


def _link_spans(text: str) -> dict[str, tuple[int, int, bool]]:
    """Link name → (start of its content, end of its content, self-closing)."""
    spans = {}
    for m in _LINK.finditer(text):
        tag = m.group(0)
        nm = re.search(r"""\bname\s*=\s*(["'])(.*?)\1""", tag)
        if nm is None:
            continue
        if m.group(1) == "/":
            spans[nm.group(2)] = (m.start(), m.end(), True)
            continue
        end = text.find("</link>", m.end())
        if end < 0:
            raise MassPropError(f"link '{nm.group(2)}' has no </link>")
        spans[nm.group(2)] = (m.end(), end, False)
    return spans


def _indent_of(text: str, start: int, end: int, base: str) -> str:
    m = re.search(r"\n([ \t]*)<", text[start:end])
    return m.group(1) if m else base + "  "


def fill(
    urdf_path: str,
    *,
    density: Union[float, str],
    mass_from_urdf: bool = False,
    packages: Optional[dict[str, str]] = None,
    **policies: object,
) -> tuple[str, list[LinkResult]]:
    """The URDF text with every meshed link's inertial computed, and what was done."""
    with open(urdf_path, encoding="utf-8") as fh:
        text = fh.read()
    try:
        root = ET.fromstring(text)
    except ET.ParseError as err:
        raise MassPropError(f"{urdf_path}: not valid XML: {err}") from None
    if root.tag != "robot":
        raise MassPropError(f"{urdf_path}: the root element is <{root.tag}>, not <robot>")
    urdf_dir = os.path.dirname(os.path.abspath(urdf_path))
    results = []
    replacements: list[tuple[int, int, str]] = []
    spans = _link_spans(text)
    for link in root.findall("link"):
        name = link.get("name", "?")
        try:
            props, note = link_properties(link, urdf_dir, packages or {}, density, **policies)
        except MassPropError as err:
            # one unusable link does not cost the others: it is left as it is
            results.append(LinkResult(name, None, f"left as it is: {err}", failed=True))
            continue
        if props is not None and mass_from_urdf:
            given = link.find("inertial/mass")
            value = given.get("value") if given is not None else None
            if value is None:
                note += ", no <mass> in the URDF to keep: mass from the density"
            else:
                try:
                    props = props.with_mass(float(value))
                except (ValueError, MassPropError):
                    note = f"left as it is: its <mass> '{value}' is not a positive number"
                    results.append(LinkResult(name, None, note, failed=True))
                    continue
                note += f", mass {value} kept from the URDF"
        results.append(LinkResult(name, props, note))
        if props is None or name not in spans:
            continue
        start, end, self_closing = spans[name]
        line_start = text.rfind("\n", 0, start) + 1
        base = re.match(r"[ \t]*", text[line_start:]).group(0)  # type: ignore[union-attr]
        if self_closing:
            tag = text[start:end]
            body = urdf_inertial(props, indent=base + "  ")
            replacements.append((start, end, f"{tag[:-2].rstrip()}>\n{body}\n{base}</link>"))
            continue
        indent = _indent_of(text, start, end, base)
        element = urdf_inertial(props, indent=indent).lstrip()
        old = _INERTIAL.search(text, start, end)
        if old is not None:
            replacements.append((old.start(), old.end(), element))
        else:
            # before the line of </link> when it stands on its own, else right before it
            close = text.rfind("\n", start, end)
            own_line = close >= 0 and text[close:end].strip() == ""
            at = close if own_line else end
            replacements.append((at, at, f"\n{indent}{element}" if own_line else element))
    for a, b, new in sorted(replacements, reverse=True):
        text = text[:a] + new + text[b:]
    return text, results
