"""Multi-part meshes: the properties of each file part (OBJ object or group, STL solid,
glTF node, 3MF build item) or, when the file names none, of each solid body (a connected
component with the cavities inside it)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional

import numpy as np

from . import _core
from ._core import MassPropError
from ._mesh import Mesh
from ._props import MassProperties, mass_properties


@dataclass(frozen=True)
class PartProperties:
    """One part: its name, face count, and properties (or why it has none)."""

    name: str
    faces: int
    properties: Optional[MassProperties]
    error: Optional[str] = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        d: dict[str, Any] = {"name": self.name, "faces": self.faces}
        if self.properties is not None:
            d.update(self.properties.to_dict())
        else:
            d["error"] = self.error
        return d


def split_parts(mesh: Mesh, *, weld_tolerance: float = 0.0) -> list[tuple[str, Mesh]]:
    """The parts of a mesh as (name, mesh): the file's parts when it has some, else its
    solid bodies (``body 0``, ``body 1``..., in order of first face; a body is a
    connected component with the cavities nested in it, so a hollow ball is one body)."""
    if mesh.parts:
        return [(p.name, mesh.submesh(slice(p.start, p.end))) for p in mesh.parts]
    labels, n = _core.body_labels(mesh.vertices, mesh.faces, float(weld_tolerance))
    if n <= 1:
        return [("body 0", mesh)]
    order = np.argsort(labels, kind="stable")
    bounds = np.searchsorted(labels[order], np.arange(n + 1))
    return [(f"body {k}", mesh.submesh(order[bounds[k] : bounds[k + 1]])) for k in range(n)]


def mass_properties_per_part(mesh: Mesh, **options: Any) -> list[PartProperties]:
    """:func:`mass_properties` of every part (see :func:`split_parts`), with the same
    options. A part that cannot be integrated (open, say) gets its error message; the
    others are still computed."""
    if "mass" in options and options["mass"] is not None:
        raise MassPropError("mass= sets one body's mass; it does not apply part by part")
    out = []
    for name, part in split_parts(mesh, weld_tolerance=options.get("weld_tolerance", 0.0)):
        try:
            out.append(PartProperties(name, len(part.faces), mass_properties(part, **options)))
        except MassPropError as err:
            out.append(PartProperties(name, len(part.faces), None, str(err)))
    return out
