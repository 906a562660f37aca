"""A link's inertial computed from its geometry: meshes integrated exactly by massprop
(read in any format it reads, with the file's declared unit, the model's scale and
pose), primitives in closed form (:mod:`.rigid`), all added up in the link frame."""

from __future__ import annotations

import os
from dataclasses import replace
from typing import TYPE_CHECKING, Any, Optional, Union

import numpy as np

from .._core import MassPropError
from .._units import density_value
from .model import Link, Shape
from .rigid import Rigid, box, capsule, cylinder, ellipsoid, sphere

if TYPE_CHECKING:
    from .._mesh import Mesh

Density = Union[float, str]


class Geometry:
    """Computes links' inertials, each mesh file read once.

    density : float or str, optional
        kg/m³ or a material name for every shape; ``None``: each shape's own (the
        model's ``<density>`` / MJCF ``density``), else water (1000).
    policies : the keywords of :func:`massprop.mass_properties` for meshes that are not
        closed (``close_holes``, ``hull``, ``weld_tolerance``).
    """

    def __init__(self, density: Optional[Density] = None, **policies: object) -> None:
        self.density = density
        #: MuJoCo's "legacy" mesh inertia computed as MuJoCo does (what MuJoCo loads),
        #: instead of the exact solid
        self.legacy = False
        self.policies = policies
        self._meshes: dict[str, Mesh] = {}
        # each shape integrated once: the doctor asks for a link's collision geometry,
        # its visual geometry and all of it, which share their shapes
        self._done: dict[int, tuple[Shape, Optional[Rigid]]] = {}

    def with_policies(self, **policies: object) -> Geometry:
        """The same density with other policies, sharing the meshes already read."""
        out = Geometry(self.density, **{**self.policies, **policies})
        out.legacy = self.legacy
        out._meshes = self._meshes
        return out

    def link(
        self, link: Link, source: str = "collision", everything: bool = False
    ) -> Optional[Rigid]:
        """The inertial of ``link``'s ``source`` geometry (``collision`` falls back to
        ``visual`` when the link has none), or of every shape with ``everything`` (what
        MuJoCo counts); ``None`` when it has no geometry. Raises MassPropError when a
        shape cannot be integrated (the message names its file)."""
        if everything:
            shapes, used = link.shapes, "every geom"
        else:
            shapes = [s for s in link.shapes if s.role == source]
            used = f"{source} geometry"
            if not shapes and source == "collision":
                shapes = [s for s in link.shapes if s.role == "visual"]
                used = "visual geometry (the link has no collision geometry)"
        total: Optional[Rigid] = None
        names = []
        for s in shapes:
            r = self.shape(s)
            if r is None:
                continue
            total = replace(r, notes=list(r.notes)) if total is None else total + r
            names.append(os.path.basename(s.mesh) if s.mesh else s.kind)
        if total is not None:
            total.source = f"{used}: {', '.join(names)}"
        return total

    def shape(self, s: Shape) -> Optional[Rigid]:
        """One shape's inertial in the link frame (``None``: it weighs nothing); the
        result is shared: do not change it."""
        done = self._done.get(id(s))
        if done is not None and done[0] is s:
            return done[1]
        r = self._integrate(s)
        self._done[id(s)] = (s, r)
        return r

    def _integrate(self, s: Shape) -> Optional[Rigid]:
        if s.mass == 0 or (s.mass is None and s.density == 0 and self.density is None):
            return None
        d = (
            self.density
            if self.density is not None
            else (s.density if s.density is not None else 1000.0)
        )
        if s.kind == "mesh":
            r = self._mesh(s, d)
        else:
            rho = density_value(d)
            r = _primitive(s, rho)
        if s.mass is not None:
            r = r.with_mass(s.mass)
        # sizes out of float range give inf and NaN here: the callers check finite()
        with np.errstate(over="ignore", invalid="ignore"):
            return r.moved(s.rotation, s.translation)

    def _mesh(self, s: Shape, density: Density) -> Rigid:
        from .._mesh import Mesh, load

        path = s.mesh or ""
        try:
            if s.arrays is not None:
                mesh = Mesh(*s.arrays)
            else:
                if path not in self._meshes:
                    self._meshes[path] = load(path)
                mesh = self._meshes[path]
            k = _unit_metres(mesh.unit)
            scale = np.asarray(s.scale, dtype=float) * k
            if self.legacy and s.inertia == "legacy":
                from .mujoco_mesh import legacy

                out = legacy(mesh.vertices, mesh.faces, scale, density_value(density))
                out.source = os.path.basename(path)
                return out
            faces = mesh.faces if np.prod(np.sign(scale)) > 0 else mesh.faces[:, ::-1]
            scaled = getattr(mesh, "scaled", None)
            # a STEP file's model keeps its B-rep's moments, moved with the scale
            placed = scaled(scale) if scaled is not None else Mesh(mesh.vertices * scale, faces)
            options = dict(self.policies)
            if s.inertia == "convex":
                options["hull"] = True
            if s.inertia == "shell":
                options["mode"] = "shell"
                options["areal_density"] = density_value(density)
            else:
                options["density"] = density
            p, welded = _integrated(placed, mesh.storage, options)
        except (MassPropError, OSError) as err:
            reason = "no such file" if isinstance(err, FileNotFoundError) else str(err)
            raise MassPropError(f"{path}: {reason.removeprefix(f'{path}: ')}") from None
        out = Rigid(
            p.mass,
            np.asarray(p.center_of_mass),
            np.asarray(p.inertia),
            p.volume,
            os.path.basename(path),
        )
        out.notes.extend(p.warnings)
        if welded:
            out.notes.append(
                f"{os.path.basename(path)} stores float32 coordinates: its vertices within {welded:.3g} m (one float32 step at its size) are one vertex, which closes it"
            )
        return out


def _integrated(
    mesh: Mesh, storage: Optional[str], options: dict[str, object]
) -> tuple[Any, float]:
    """The mesh's mass properties, and the weld tolerance used (0: none). A float32
    file's mesh that is open only by seams one float32 step wide (two copies of a vertex
    rounded apart) is welded at that step before being called open."""
    from .._props import mass_properties

    try:
        return mass_properties(mesh, unit="m", **options), 0.0  # type: ignore[arg-type]
    except MassPropError as err:
        if (
            storage != "float32"
            or options.get("weld_tolerance")
            or "closed surface" not in str(err)
        ):
            raise
        step = 2.0 * float(np.abs(mesh.vertices).max()) * 2.0**-23
        try:
            return mass_properties(mesh, unit="m", **{**options, "weld_tolerance": step}), step  # type: ignore[arg-type]
        except MassPropError:
            raise err from None


def _primitive(s: Shape, rho: float) -> Rigid:
    """A primitive shape's inertial in its own frame, in closed form."""
    z = s.size
    if s.kind == "box":
        return box((z[0], z[1], z[2]), rho)
    if s.kind == "cylinder":
        return cylinder(z[0], z[1], rho)
    if s.kind == "capsule":
        return capsule(z[0], z[1], rho)
    if s.kind == "sphere":
        return sphere(z[0], rho)
    return ellipsoid((z[0], z[1], z[2]), rho)


def _unit_metres(unit: Optional[str]) -> float:
    if unit is None:
        return 1.0
    from .. import _core

    return _core.unit(unit)[1]
