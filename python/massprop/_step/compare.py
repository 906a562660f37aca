"""The two integrals of a STEP file's solids side by side (the B-rep's by OpenCASCADE,
the tessellation's by massprop), and the file's own validation properties against the
B-rep: relative differences, unit-free, one row a solid."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional

import numpy as np

from .model import StepModel, StepSolid
from .occt import READ_UNIT
from .solid import BREP_TOLERANCE

#: how far the exporting system's validation properties may be from OpenCASCADE's
#: B-rep integral (relative; the centroid relative to the solid's size) before ``check``
#: fails. Both integrate the same surfaces, each to its own tolerance: over 27 real files
#: with validation properties (the CAx-IF test models among them) Pro/ENGINEER's and
#: I-DEAS' agree to 1.2e-5, and the least precise exporters' (Datakit's as1-oc, the
#: -tu- files) to 1.35e-3; a figure 1 % off is a corrupt file or a bad translation.
VALIDATION_TOLERANCE = 2e-3


@dataclass
class Difference:
    """Relative differences of one solid: volume and area (|a − b| / |b|), centroid
    (distance / the solid's size) and inertia (largest entry of the difference / the
    largest principal moment); None where one side has no figure."""

    name: str
    volume: Optional[float]
    area: Optional[float]
    centroid: Optional[float]
    inertia: Optional[float] = None

    def worst(self) -> float:
        return max(x for x in (self.volume, self.area, self.centroid, 0.0) if x is not None)


def _rel(a: Optional[float], b: float) -> Optional[float]:
    return None if a is None else abs(a - b) / abs(b) if b else abs(a - b)


def mesh_against_brep(model: StepModel) -> list[Difference]:
    """Each solid's tessellation (integrated exactly) against its B-rep."""
    from .._mesh import Mesh
    from .._parts import mass_properties_per_part

    # the tessellation alone, per unit density in mm, as the B-rep's figures are
    mesh = Mesh._of_core(model.vertices, model.faces, parts=model.parts)
    rows = []
    parts = {p.name: p for p in mass_properties_per_part(mesh, check=True)}
    for s in model.solids:
        p = parts.get(s.name)
        q = p.properties if p is not None else None
        if q is None or q.volume is None:
            rows.append(Difference(s.name, None, None, None))
            continue
        b = s.brep
        brep_inertia = np.trace(b.second) * np.eye(3) - b.second
        scale = float(np.max(np.abs(np.linalg.eigvalsh(brep_inertia))))
        rows.append(
            Difference(
                s.name,
                _rel(q.volume, b.volume),
                _rel(q.area, b.area),
                float(np.linalg.norm(np.asarray(q.center_of_mass) - b.centroid)) / s.size,
                float(np.max(np.abs(np.asarray(q.inertia) - brep_inertia))) / scale,
            )
        )
    return rows


def declared_against_brep(s: StepSolid) -> Optional[Difference]:
    """What the file says of a solid against its B-rep (None: it says nothing)."""
    d = s.declared
    if d is None:
        return None
    b = s.brep
    centroid = None
    if d.centroid is not None:
        centroid = float(np.linalg.norm(np.subtract(d.centroid, b.centroid))) / s.size
    return Difference(s.name, _rel(d.volume, b.volume), _rel(d.area, b.area), centroid)


def _pct(x: Optional[float]) -> str:
    return "-" if x is None else f"{x:.1e}"


def text(model: StepModel, options: dict[str, Any]) -> str:
    """The lines ``props`` prints under a STEP file's figures, for ``mass_properties``'
    ``options`` (which say whether the B-rep applies, and whether a density was given,
    so that a missing material needs no remedy)."""
    brep = model.brep_applies(options)
    record = "the B-rep" if brep else "the mesh"
    other = "mesh" if brep else "B-rep"
    why = "" if brep or model.source == "mesh" else " (the hull and shells are the mesh's)"
    unit = model.file_unit or "not stated"
    density_given = bool(options.get("density") or options.get("mass"))
    lines = [
        f"  STEP: the figures are {record}'s (--from {model.source}{why}): "
        + (
            f"OpenCASCADE's integral of the solids, relative tolerance {BREP_TOLERANCE:g}"
            if brep
            else "massprop's exact integral of the tessellation"
        ),
        f"  file unit {unit}, read in {READ_UNIT}; tessellation {len(model.faces)} triangles "
        f"at deflection {model.deflection:g} of each solid's size",
        f"  {other} against {record}, relative (centre: of the solid's size; inertia: of "
        "its largest principal moment):",
        f"    {'solid':24} {'volume':>9} {'area':>9} {'centre':>9} {'inertia':>9}",
    ]
    for r in mesh_against_brep(model):
        lines.append(
            f"    {r.name[:24]:24} {_pct(r.volume):>9} {_pct(r.area):>9} "
            f"{_pct(r.centroid):>9} {_pct(r.inertia):>9}"
        )
    declared = [(s, declared_against_brep(s)) for s in model.solids]
    shown = [(s, d) for s, d in declared if d is not None]
    if shown:
        lines.append(
            "  the file's validation properties against the B-rep, relative "
            f"(check fails beyond {VALIDATION_TOLERANCE:g}):"
        )
        for s, d in shown:
            assert d is not None
            lines.append(
                f"    {s.name[:24]:24} {_pct(d.volume):>9} {_pct(d.area):>9} {_pct(d.centroid):>9}"
            )
    for s in model.solids:
        if not s.solid:
            lines.append(
                f"  part '{s.name}': faces that bound no solid in the file (a sheet or an "
                "open shell): only its mesh is checked"
            )
        if s.deflection > model.deflection * s.size * (1 + 1e-9):
            lines.append(
                f"  part '{s.name}': tessellated at deflection "
                f"{s.deflection / s.size:g} of its size: OpenCASCADE's mesher left cracks "
                "at the finer ones"
            )
        if s.cracked:
            lines.append(
                f"  part '{s.name}': OpenCASCADE's mesher left cracks at every deflection "
                "tried: the mesh is open"
                + (
                    " (its holes closed for the axes' signs; the figures are the B-rep's)"
                    if brep
                    else " (--from brep gives the B-rep's figures)"
                )
            )
        if s.unmeshed:
            lines.append(
                f"  part '{s.name}': OpenCASCADE's mesher left {s.unmeshed} face(s) "
                "untriangulated: the mesh is open"
                + (
                    " (its hole closed for the axes' signs; the figures are the B-rep's)"
                    if brep
                    else " (--from brep gives the B-rep's figures)"
                )
            )
    for s in model.solids:
        if s.density is None and s.density_read is not None:
            lines.append(
                f"  part '{s.name}': the file's material '{s.material or 'unnamed'}' reads as "
                f"{s.density_read:g} kg/m^3, not a solid's density (its unit was not "
                "converted): not used"
            )
    materials = [s for s in model.solids if s.density is not None]
    for s in materials:
        lines.append(
            f"  part '{s.name}': density {s.density:g} kg/m^3 from the file's material "
            f"'{s.material or 'unnamed'}'"
        )
    if len(materials) < len(model.solids) and not density_given:
        lines.append(
            f"  {len(model.solids) - len(materials)} of {len(model.solids)} solids have no "
            "material in the file: give --density VALUE|MATERIAL, --density NAME=VALUE, "
            "--density-file or --mass NAME=KG"
        )
    return "\n".join(lines)


def validation(model: StepModel) -> list[dict[str, object]]:
    """Each solid's validation properties (the file's, in mm) beside the B-rep's, with
    their relative differences and whether they agree within VALIDATION_TOLERANCE."""
    out: list[dict[str, object]] = []
    for s in model.solids:
        d = declared_against_brep(s)
        if d is None:
            continue
        out.append(
            {
                "part": s.name,
                "file": {
                    "volume": s.declared.volume,
                    "area": s.declared.area,
                    "centroid": s.declared.centroid,
                },
                "brep": {"volume": s.brep.volume, "area": s.brep.area, "centroid": s.brep.centroid},
                "difference": {"volume": d.volume, "area": d.area, "centroid": d.centroid},
                "ok": d.worst() <= VALIDATION_TOLERANCE,
            }
        )
    return out


def validation_failures(model: StepModel) -> list[str]:
    """One sentence a solid whose validation properties disagree with its B-rep."""
    lines = []
    for row in validation(model):
        if row["ok"]:
            continue
        diff, mine, theirs = row["difference"], row["brep"], row["file"]
        assert isinstance(diff, dict) and isinstance(mine, dict) and isinstance(theirs, dict)
        bad = [
            f"{k} {theirs[k]} in the file, {mine[k]} in the B-rep (relative {diff[k]:.1e})"
            for k in ("volume", "area", "centroid")
            if diff[k] is not None and diff[k] > VALIDATION_TOLERANCE
        ]
        lines.append(
            f"part '{row['part']}': the file's validation properties disagree with its "
            f"geometry beyond {VALIDATION_TOLERANCE:g}: "
            + "; ".join(bad)
            + " (a corrupt file, or a bad translation)"
        )
    return lines


def record(model: StepModel, options: dict[str, Any]) -> dict[str, object]:
    """The ``step`` key of ``props --format json``: the source of the figures (for
    ``mass_properties``' ``options``), how the file was read and, per solid, its B-rep
    figures (mm, per unit density), the mesh's relative differences and the file's
    validation properties."""
    diffs = {d.name: d for d in mesh_against_brep(model)}
    checked = {str(r["part"]): r for r in validation(model)}
    solids = []
    for s in model.solids:
        d = diffs[s.name]
        solids.append(
            {
                "part": s.name,
                "path": s.path,
                "color": s.color,
                "material": s.material,
                "density": s.density,
                "density_read": s.density_read,
                "brep": {
                    "volume": s.brep.volume,
                    "area": s.brep.area,
                    "centroid": list(s.brep.centroid),
                    "second_moments": s.brep.second.tolist(),
                    "tolerance": BREP_TOLERANCE,
                },
                "mesh_difference": {
                    "volume": d.volume,
                    "area": d.area,
                    "centroid": d.centroid,
                    "inertia": d.inertia,
                },
                "deflection": s.deflection,
                "untriangulated_faces": s.unmeshed,
                "cracked": s.cracked,
                "validation": checked.get(s.name),
            }
        )
    return {
        "source": "brep" if model.brep_applies(options) else "mesh",
        "asked": model.source,
        "file_unit": model.file_unit,
        "read_unit": READ_UNIT,
        "deflection": model.deflection,
        "angular_deflection": model.angular,
        "solids": solids,
    }
