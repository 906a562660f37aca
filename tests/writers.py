"""Mesh writers written for the tests, independent of massprop's own: each follows its
format's specification, so reading their files checks the readers against the spec."""

from __future__ import annotations

import base64
import json
import os
import struct
import zipfile
from typing import Any, Optional

import numpy as np


def write_ply(path: os.PathLike, v, f, encoding: str = "ascii") -> None:
    """encoding: ascii, binary_little_endian or binary_big_endian; float64 x y z plus a
    uchar red property, and faces as uchar/int lists (quads where two triangles allow)."""
    v, f = np.asarray(v, dtype=float), np.asarray(f)
    head = (
        f"ply\nformat {encoding} 1.0\ncomment test writer\nelement vertex {len(v)}\n"
        "property double x\nproperty double y\nproperty double z\nproperty uchar red\n"
        f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n"
    )
    with open(path, "wb") as fh:
        fh.write(head.encode())
        if encoding == "ascii":
            for p in v.tolist():
                fh.write(f"{p[0]!r} {p[1]!r} {p[2]!r} 7\n".encode())
            for t in f:
                fh.write(f"3 {t[0]} {t[1]} {t[2]}\n".encode())
            return
        e = "<" if encoding == "binary_little_endian" else ">"
        for p in v.tolist():
            fh.write(struct.pack(f"{e}dddB", *p, 7))
        for t in f:
            fh.write(struct.pack(f"{e}Biii", 3, *(int(i) for i in t)))


def write_off(path: os.PathLike, v, f) -> None:
    with open(path, "w") as fh:
        fh.write(f"OFF\n# test writer\n{len(v)} {len(f)} 0\n")
        for p in np.asarray(v, dtype=float).tolist():
            fh.write(f"{p[0]!r} {p[1]!r} {p[2]!r}\n")
        for t in f:
            fh.write(f"3 {t[0]} {t[1]} {t[2]}\n")


def write_obj_parts(path: os.PathLike, v, parts: list[tuple[str, Any]]) -> None:
    """One vertex list and faces grouped by ``o`` name."""
    with open(path, "w") as fh:
        for p in np.asarray(v, dtype=float).tolist():
            fh.write(f"v {p[0]!r} {p[1]!r} {p[2]!r}\n")
        for name, f in parts:
            fh.write(f"o {name}\n")
            for t in f:
                fh.write("f " + " ".join(str(int(i) + 1) for i in t) + "\n")


def write_ascii_stl_solids(path: os.PathLike, solids: list[tuple[str, Any, Any]]) -> None:
    with open(path, "w") as fh:
        for name, v, f in solids:
            fh.write(f"solid {name}\n")
            for t in f:
                fh.write("facet normal 0 0 0\nouter loop\n")
                for i in t:
                    p = v[i]
                    fh.write(f"vertex {float(p[0])!r} {float(p[1])!r} {float(p[2])!r}\n")
                fh.write("endloop\nendfacet\n")
            fh.write(f"endsolid {name}\n")


def _gltf_doc(v, f, nodes: list[dict[str, Any]], uri: Optional[str]) -> tuple[dict, bytes]:
    pos = np.asarray(v, dtype="<f4")
    idx = np.asarray(f, dtype="<u4").reshape(-1)
    blob = pos.tobytes() + idx.tobytes()
    buffer: dict[str, Any] = {"byteLength": len(blob)}
    if uri is not None:
        buffer["uri"] = uri
    doc = {
        "asset": {"version": "2.0", "generator": "massprop tests"},
        "scene": 0,
        "scenes": [{"nodes": [i for i, n in enumerate(nodes) if not n.pop("_child", False)]}],
        "nodes": nodes,
        "meshes": [{"name": "m", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [buffer],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": pos.nbytes},
            {"buffer": 0, "byteOffset": pos.nbytes, "byteLength": idx.nbytes},
        ],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": 5126,
                "count": len(pos),
                "type": "VEC3",
                "min": pos.min(0).tolist(),
                "max": pos.max(0).tolist(),
            },
            {"bufferView": 1, "componentType": 5125, "count": len(idx), "type": "SCALAR"},
        ],
    }
    return doc, blob


def write_gltf(path: os.PathLike, v, f, nodes=None, embed: bool = False) -> None:
    """A .gltf with its buffer in a .bin beside it (or a data: URI)."""
    nodes = nodes or [{"mesh": 0}]
    base = os.path.splitext(os.fspath(path))[0]
    if embed:
        doc, blob = _gltf_doc(v, f, nodes, None)
        doc["buffers"][0]["uri"] = (
            "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
        )
    else:
        name = os.path.basename(base) + " data.bin"
        doc, blob = _gltf_doc(v, f, nodes, name.replace(" ", "%20"))
        with open(os.path.join(os.path.dirname(os.fspath(path)), name), "wb") as fh:
            fh.write(blob)
    with open(path, "w") as fh:
        json.dump(doc, fh)


def write_glb(path: os.PathLike, v, f, nodes=None) -> None:
    doc, blob = _gltf_doc(v, f, nodes or [{"mesh": 0}], None)
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(js) + 8 + len(blob)
    with open(path, "wb") as fh:
        fh.write(b"glTF" + struct.pack("<II", 2, total))
        fh.write(struct.pack("<I", len(js)) + b"JSON" + js)
        fh.write(struct.pack("<I", len(blob)) + b"BIN\0" + blob)


def write_3mf(path: os.PathLike, objects, items, unit: str = "millimeter") -> None:
    """objects: list of (id, name, vertices, faces) or (id, name, components) with
    components a list of (object id, transform or None); items: (object id, transform or
    None). Transforms are 12 numbers in 3MF's row-vector order."""
    ns = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"

    def tf(t) -> str:
        return "" if t is None else ' transform="' + " ".join(repr(float(x)) for x in t) + '"'

    out = [
        f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="{unit}" xmlns="{ns}">',
        "<resources>",
    ]
    for obj in objects:
        if len(obj) == 4:
            oid, name, v, f = obj
            out.append(f'<object id="{oid}" name="{name}" type="model"><mesh><vertices>')
            out += [
                f'<vertex x="{p[0]!r}" y="{p[1]!r}" z="{p[2]!r}"/>'
                for p in np.asarray(v, float).tolist()
            ]
            out.append("</vertices><triangles>")
            out += [f'<triangle v1="{t[0]}" v2="{t[1]}" v3="{t[2]}"/>' for t in f]
            out.append("</triangles></mesh></object>")
        else:
            oid, name, comps = obj
            out.append(f'<object id="{oid}" name="{name}" type="model"><components>')
            out += [f'<component objectid="{c}"{tf(t)}/>' for c, t in comps]
            out.append("</components></object>")
    out.append("</resources><build>")
    out += [f'<item objectid="{oid}"{tf(t)}/>' for oid, t in items]
    out.append("</build></model>")
    rels = (
        '<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.'
        'openxmlformats.org/package/2006/relationships"><Relationship Target="/3D/model.model" '
        'Id="r0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>'
        "</Relationships>"
    )
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("[Content_Types].xml", "<Types/>")
        z.writestr("_rels/.rels", rels)
        z.writestr("3D/model.model", "\n".join(out))
