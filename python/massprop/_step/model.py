"""A STEP file as massprop reads it: its solids' tessellation as one mesh with a part
per solid, and beside it each solid's B-rep mass properties, its material and what the
file declares of it."""

from __future__ import annotations

import dataclasses
import functools
import os
from dataclasses import dataclass
from typing import Any, Optional

import numpy as np
import numpy.typing as npt

from .._core import MassPropError, MeshFormatError, Part
from . import ANGULAR, DEFLECTION, SOURCES
from .solid import Brep

#: the memory OpenCASCADE takes per byte of a STEP file, with its tessellation
MEMORY_PER_BYTE = 10
#: the densities of solids, kg/m³ (foams and aerogels to osmium): a material density
#: read outside this range is a unit OpenCASCADE did not convert (it keeps g/mm³, but
#: not from every file: an Inventor export's 1 g/cm³ reads as 1), and is not used
PLAUSIBLE_DENSITY = (1.0, 25_000.0)


def _plausible(g_per_mm3: Optional[float]) -> Optional[float]:
    """A material density OpenCASCADE read (g/mm³) in kg/m³, None when it is none or not
    plausible."""
    if g_per_mm3 is None:
        return None
    rho = g_per_mm3 * 1e6
    lo, hi = PLAUSIBLE_DENSITY
    return rho if lo <= rho <= hi else None


@dataclass
class StepSolid:
    """One solid of the file, in the file's unit ``L`` and frame.

    name : str
        Its part name (unique in the file).
    path : str
        The assembly path of instance and product names above it.
    faces : slice
        Its triangles in the model's mesh.
    brep : Brep
        OpenCASCADE's mass properties of the B-rep per unit density.
    deflection : float
        The tessellation's linear deflection, ``L``.
    """

    name: str
    path: str
    faces: slice
    brep: Brep
    deflection: float
    size: float
    color: Optional[str] = None
    material: Optional[str] = None
    #: kg/m³, from the file's material, when it is a plausible density
    density: Optional[float] = None
    #: kg/m³ as OpenCASCADE read it (None: no material density in the file)
    density_read: Optional[float] = None
    declared: Any = None
    unmeshed: int = 0
    #: False for faces that bound no solid in the file (a sheet, an open shell): its
    #: mesh alone is checked, and refused as open
    solid: bool = True
    #: its mesh has cracks at every deflection tried (OpenCASCADE's mesher), though
    #: every face was triangulated
    cracked: bool = False


class StepModel:
    """A STEP file's solids: their tessellation as a mesh (``vertices`` (n, 3) float,
    mm; ``faces`` (m, 3) uint32; a part each in ``parts``; every function taking a mesh
    takes it), with each solid's B-rep properties in :attr:`solids`.

    ``source`` says which integral :func:`massprop.mass_properties` returns for the
    volume, area, centre of mass and inertia: ``"brep"`` (OpenCASCADE's, of the solid
    the file models; the default) or ``"mesh"`` (massprop's exact one of the
    tessellation). Moments of order 3 and more, derivatives, bounds and pictures are
    always the mesh's.
    """

    __slots__ = (
        "vertices",
        "faces",
        "parts",
        "unit",
        "storage",
        "path",
        "solids",
        "source",
        "deflection",
        "angular",
        "file_unit",
    )

    vertices: npt.NDArray[np.float64]
    faces: npt.NDArray[np.uint32]
    parts: list[Part]
    unit: Optional[str]
    storage: Optional[str]

    path: str
    solids: list[StepSolid]
    source: str
    deflection: float
    angular: float
    #: the length unit the file declares (its lengths are read in millimetres)
    file_unit: Optional[str]

    def brep_applies(self, options: dict[str, Any]) -> bool:
        """Whether the B-rep's figures are the result of record for these options: it is
        the source, and neither the convex hull nor a shell (which are the mesh's alone)
        is asked."""
        hull = bool(options.get("hull"))
        return self.source == "brep" and not hull and options.get("mode") != "shell"

    def file_densities(self) -> dict[str, float]:
        """{part name: kg/m³} of the solids whose material the file gives."""
        return {s.name: s.density for s in self.solids if s.density is not None}

    def with_file_options(self, options: dict[str, Any]) -> dict[str, Any]:
        """``mass_properties``' options with what the file adds: its materials (see
        :meth:`with_file_materials`), and, when the B-rep is the source and
        OpenCASCADE's mesher left faces untriangulated, ``close_holes`` (the mesh then
        gives only the axes' signs; the core's warning names the part and the hole)."""
        options = self.with_file_materials(options)
        if not self.brep_applies(options):
            return options
        moments = [(s.name, "the B-rep", s.brep.moments()) for s in self.solids if s.solid]
        options = {**options, "part_moments": moments}
        # the mesh of a B-rep solid only fixes the axes' signs: its mesher's holes are
        # closed; not with a sheet in the file, whose holes are its shape
        sheets = any(not s.solid for s in self.solids)
        if not sheets and any(s.unmeshed or s.cracked for s in self.solids):
            options["close_holes"] = True
        return options

    def with_file_materials(self, options: dict[str, Any]) -> dict[str, Any]:
        """``mass_properties``' options with the file's material densities for the parts
        the options give none: one density or mass for the whole (``--density 7850``)
        overrides them all, a density or mass by part name overrides that part's. With
        no density given, the parts without a material take the default (1)."""
        given = self.file_densities()
        density, mass = options.get("density"), options.get("mass")
        if not given or not isinstance(density, (dict, type(None))):
            return options
        if not isinstance(mass, (dict, type(None))):
            return options
        by_mass = set(mass or {})
        merged = {k: v for k, v in given.items() if k not in by_mass}
        merged.update(density or {})
        out = {**options, "density": merged}
        if density is None and options.get("default") is None:
            out["default"] = 1.0
        return out

    def scaled(self, scale: Any) -> StepModel:
        """The model under ``p ↦ diag(scale) p`` (three factors, or one; a negative
        one mirrors, and the faces are turned to stay outward): what a robot
        description's ``<mesh scale>`` and the unit to metres make of it, the B-rep's
        moments moved with it exactly, in the scaled unit (``unit`` None)."""
        import copy

        s = np.broadcast_to(np.asarray(scale, dtype=np.float64), (3,)).copy()
        out = copy.copy(self)
        out.vertices = self.vertices * s
        out.faces = self.faces if np.prod(np.sign(s)) > 0 else self.faces[:, ::-1].copy()
        out.unit = None
        ratios = _area_ratios(self.vertices, out.vertices, self.faces, self.solids)
        k = float(np.max(np.abs(s)))
        out.solids = [
            dataclasses.replace(
                x, brep=x.brep.scaled(s, r), size=x.size * k, deflection=x.deflection * k
            )
            for x, r in zip(self.solids, ratios, strict=True)
        ]
        return out

    def __repr__(self) -> str:
        return f"StepModel({self.path!r}, {len(self.solids)} solids, {len(self.faces)} faces)"


def _area_ratios(
    before: npt.NDArray[np.float64],
    after: npt.NDArray[np.float64],
    faces: npt.NDArray[np.uint32],
    solids: list[StepSolid],
) -> list[float]:
    """Each solid's tessellated area after over before."""

    def area(v: npt.NDArray[np.float64], f: npt.NDArray[np.uint32]) -> float:
        t = v[f.astype(np.int64)]
        return float(np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum())

    out = []
    for s in solids:
        f = faces[s.faces]
        a = area(before, f)
        out.append(area(after, f) / a if a > 0 else 1.0)
    return out


def read_step(
    path: str | os.PathLike[str],
    *,
    source: str = "brep",
    deflection: float = DEFLECTION,
    angular_deflection: float = ANGULAR,
) -> StepModel:
    """Reads a STEP file (AP203, AP214, AP242; ``.step`` or ``.stp``) through
    OpenCASCADE (``pip install 'massprop[step]'``).

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    source : {"brep", "mesh"}
        What :func:`massprop.mass_properties` returns for this model's volume, area,
        centre of mass and inertia: the B-rep's integral (OpenCASCADE, relative
        tolerance 1e-9) or the tessellation's (exact).
    deflection : float
        The tessellation's linear deflection as a fraction of each solid's size (the
        diagonal of its bounding box): the mesh's volume is short of the B-rep's by
        about this fraction for curved solids, and exact for flat ones.
    angular_deflection : float
        The largest angle (rad) between neighbouring triangles along a curved face.

    Returns
    -------
    StepModel
        A mesh in millimetres (OpenCASCADE converts the file's unit) with one part per
        solid (product names, made distinct for repeated instances; colours where names
        are missing).

    Raises
    ------
    MeshFormatError
        When OpenCASCADE is not installed (the message names the extra), cannot read
        the file, or the file has no solid.
    """
    import copy

    from . import occt

    name = os.fspath(path)
    if source not in SOURCES:
        raise MassPropError(f"source must be 'brep' or 'mesh', got {source!r}")
    for what, x in (("deflection", deflection), ("angular_deflection", angular_deflection)):
        if not (isinstance(x, (int, float)) and np.isfinite(x) and x > 0):
            raise MassPropError(f"{what} must be a positive number, got {x!r}")
    key = (_identity(name), source, float(deflection), float(angular_deflection))
    last = _LAST[0] if _LAST else None
    if last is not None and last[0] == key:
        # a copy, so that setting an attribute of one does not change the next
        return copy.copy(last[1])
    occt.require(name)
    model = _read(name, source, float(deflection), float(angular_deflection))
    _LAST[:] = [(key, model)]
    return copy.copy(model)


#: the last file read, as one (key, model) pair, so that a command asking for it twice
#: reads it once (its arrays are read-only)
_LAST: list[tuple[Any, StepModel]] = []


def _identity(path: str) -> tuple[Any, ...]:
    """What tells one version of a file from another: its real path, device, inode,
    size and modification time in nanoseconds."""
    try:
        st = os.stat(path)
    except OSError:
        return (path,)
    return (os.path.realpath(path), st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns)


def _rigid(location: Any) -> Optional[tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]]:
    """The rotation and translation of a placement, None when it scales or mirrors."""
    t = location.Transformation()
    r = np.array([[t.Value(i, j) for j in (1, 2, 3)] for i in (1, 2, 3)])
    shift = np.array([t.Value(i, 4) for i in (1, 2, 3)])
    if not np.allclose(r @ r.T, np.eye(3), atol=1e-12) or np.linalg.det(r) < 0:
        return None
    return r, shift


def _meshed_and_moved(
    s: Any, deflection: float, angular: float, prototypes: dict[str, tuple[Any, ...]]
) -> tuple[Any, ...]:
    """The tessellation, its unmeshed faces, the B-rep's figures and the size of a
    placed solid: a product's solid is meshed and integrated once, and each of its
    instances gets them moved by its placement (``c' = R c + t``, ``S' = R S Rᵀ``)."""
    from . import occt
    from .solid import Brep, brep, closed_tessellation, size

    motion = _rigid(s.location)
    if motion is None or s.key not in prototypes:
        shape = s.prototype if motion is not None else s.shape
        d = size(shape)
        with occt.quiet():
            mesh = closed_tessellation(shape, max(deflection * d, 1e-300), angular)
        own = (mesh, brep(shape), d)
        if motion is None:
            return own  # integrated where it is placed
        prototypes[s.key] = own
    mesh, b, d = prototypes[s.key]
    r, t = motion
    moved = Brep(
        b.volume, b.area, tuple(r @ np.asarray(b.centroid) + t), r @ b.second @ r.T, b.error
    )
    return dataclasses.replace(mesh, vertices=mesh.vertices @ r.T + t), moved, d


def _why_no_shape(path: str) -> str:
    """Why a file may hold no shape: the part files an assembly refers to that are not
    beside it (``DOCUMENT_FILE``), else no solid geometry at all."""
    import re

    with open(path, "rb") as fh:
        text = fh.read(64 << 20).decode("latin-1")
    names = list(dict.fromkeys(re.findall(r"DOCUMENT_FILE\s*\(\s*'([^']+)'", text)))
    here = os.path.dirname(os.path.abspath(path))
    missing = [n for n in names if not os.path.exists(os.path.join(here, n))]
    if missing:
        shown = ", ".join(missing[:5]) + (
            f" and {len(missing) - 5} more" if len(missing) > 5 else ""
        )
        return f": it is an assembly whose parts are in other files, not found beside it ({shown})"
    return " (no product with geometry: an analysis model, a drawing, or empty)"


def _read(path: str, source: str, deflection: float, angular: float) -> StepModel:
    from . import occt
    from .tree import solids

    if os.path.isdir(path):
        raise IsADirectoryError(21, "Is a directory", path)
    if not os.path.exists(path):
        raise FileNotFoundError(2, "No such file or directory", path)
    n = os.path.getsize(path)
    if n == 0:
        raise MeshFormatError(f"{path}: the file is empty")
    from .. import _core

    # measured: a 9 MB file of 400 solids took 80 MiB to read, mesh and integrate
    _core.reserve_memory(
        MEMORY_PER_BYTE * n,
        f"{path}: its {n} bytes of STEP, which OpenCASCADE reads in about "
        f"{MEMORY_PER_BYTE} times their size,",
    )
    doc, file_unit = occt.read_document(path)
    found = occt.guarded(path, "walking its assembly tree", lambda: solids(doc))
    if not found:
        raise MeshFormatError(f"{path}: the STEP file has no shape{_why_no_shape(path)}")
    verts, tris, parts, out = [], [], [], []
    base = start = 0
    prototypes: dict[str, tuple[Any, ...]] = {}
    for s in found:
        mesh, b, d = occt.guarded(
            path,
            f"meshing and integrating part '{s.name}'",
            functools.partial(_meshed_and_moved, s, deflection, angular, prototypes),
        )
        v, f, unmeshed = mesh.vertices, mesh.faces, mesh.unmeshed
        if len(f) == 0:
            raise MeshFormatError(
                f"{path}: part '{s.name}': OpenCASCADE's mesher triangulated none of its "
                f"{unmeshed} faces, so massprop cannot check or integrate it"
            )
        verts.append(v)
        tris.append(f + base)
        base += len(v)
        parts.append(Part(s.name, start, start + len(f)))
        out.append(
            StepSolid(
                name=s.name,
                path=s.path,
                faces=slice(start, start + len(f)),
                brep=b,
                deflection=mesh.deflection,
                size=d,
                color=s.color,
                material=s.material,
                density=_plausible(s.density),
                density_read=None if s.density is None else s.density * 1e6,
                declared=s.declared,
                unmeshed=unmeshed,
                solid=s.solid,
                cracked=mesh.cracked and not unmeshed,
            )
        )
        start += len(f)
    v = np.concatenate(verts) if verts else np.zeros((0, 3))
    f = np.concatenate(tris) if tris else np.zeros((0, 3), dtype=np.int64)
    model = StepModel.__new__(StepModel)
    model.vertices = np.ascontiguousarray(v)
    model.faces = np.ascontiguousarray(f, dtype=np.uint32)
    # shared by the copies read_step returns: read-only, as the core's readers' are
    model.vertices.setflags(write=False)
    model.faces.setflags(write=False)
    model.parts, model.unit, model.storage = parts, occt.READ_UNIT, None
    model.path, model.solids, model.source = path, out, source
    model.deflection, model.angular = deflection, angular
    model.file_unit = file_unit
    return model
