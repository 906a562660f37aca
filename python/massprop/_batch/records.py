"""The batch record: one flat row per file, whatever happens to it, and its columns.

The record is a published format (Parquet, JSON Lines, CSV columns), so its columns are
listed here once; the values are read from the core's result types by those names.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any, Optional

from .. import _core
from .._core import MassPropError, MeshError
from .._request import request_of
from .discovery import is_url, read_mesh, stat

STATUSES = ("ok", "repaired", "refused", "error", "timeout")

CHECK_FIELDS = (
    "vertices",
    "faces",
    "welded_vertices",
    "watertight",
    "consistently_oriented",
    "outward",
    "manifold",
    "boundary_edges",
    "nonmanifold_edges",
    "nonmanifold_vertices",
    "inconsistent_edges",
    "degenerate_faces",
    "components",
    "closed",
    "unbalanced_edges",
)
REPAIR_FIELDS = (
    "holes_closed",
    "faces_added",
    "area_added",
    "faces_reoriented",
    "components_flipped",
)
AXES = ("x", "y", "z")


def moment_columns(order: Optional[int]) -> list[str]:
    """The moment columns ``m_p_q_r`` (central moments, per unit density), in the core's
    graded order."""
    if order is None:
        return []
    return [f"m_{p}_{q}_{r}" for p, q, r in _core.exponents(order)]


#: The fields with a certified error bound (``<field>_error_bound``, same unit; the
#: axes' bound is an angle in radians, empty when the moment is repeated).
BOUNDED = (
    ["volume", "mass"]
    + [f"com_{a}" for a in AXES]
    + [f"i{a}{b}" for a, b in ("xx", "yy", "zz", "xy", "xz", "yz")]
    + [f"principal_{k}" for k in (1, 2, 3)]
    + [f"axis_{k}" for k in (1, 2, 3)]
)


def columns(order: Optional[int] = None) -> list[tuple[str, str]]:
    """Every record field and its type (str, float, int, bool, list)."""
    cols = [
        ("file", "str"),
        ("size", "int"),
        ("mtime", "float"),
        ("status", "str"),
        ("error", "str"),
        ("warnings", "list"),
        ("check_ok", "bool"),
    ]
    cols += [
        (
            c,
            "bool"
            if c in ("watertight", "consistently_oriented", "outward", "manifold", "closed")
            else "int",
        )
        for c in CHECK_FIELDS
    ]
    cols += [
        ("unit", "str"),
        ("volume", "float"),
        ("area", "float"),
        ("mass", "float"),
        ("density", "float"),
    ]
    cols += [(f"com_{a}", "float") for a in AXES]
    cols += [(f"i{a}{b}", "float") for a, b in ("xx", "yy", "zz", "xy", "xz", "yz")]
    cols += [(f"principal_{k}", "float") for k in (1, 2, 3)]
    cols += [(f"axis_{k}_{a}", "float") for k in (1, 2, 3) for a in AXES]
    cols += [(f"radius_{k}", "float") for k in (1, 2, 3)]
    cols += [("positive_definite", "bool"), ("triangle_inequality", "bool")]
    cols += [(f"{c}_error_bound", "float") for c in BOUNDED]
    cols += [(r, "float" if r == "area_added" else "int") for r in REPAIR_FIELDS]
    cols += [(m, "float") for m in moment_columns(order)]
    cols += [("parts", "str")]
    return cols


@dataclass(frozen=True)
class Options:
    """What to compute for every file (picklable, sent to the workers): the keywords of
    :func:`massprop.mass_properties`, the moment order and the timeout."""

    request: dict[str, Any] = field(default_factory=dict)
    order: Optional[int] = None
    timeout: float = 60.0


def process_file(path: str, options: Options) -> dict[str, Any]:
    """The record of one file: one read and one call into the core. Never raises: every
    failure is a status and a message."""
    size, mtime = stat(path)
    rec: dict[str, Any] = {"file": path, "size": size, "mtime": mtime, "warnings": []}
    moments: dict[str, Any] = {}
    if options.order is not None:
        moments = {"order": options.order, "about": "centroid"}
    request = {**options.request, "error_bounds": True, **moments}
    try:
        if is_url(path):
            mesh = read_mesh(path)
            p, m, report, _ = _core.compute(
                mesh.vertices, mesh.faces, **request_of(mesh, **request)
            )
        else:
            # read by the core: a scene that places its meshes many times is integrated
            # mesh by mesh, never expanded into arrays
            p, m, report, _ = compute_file(path, request_of(None, **request))
    except MeshError as err:
        # a refusal carries the check that found the problem
        report = getattr(err, "report", None)
        if report is not None:
            rec.update(_check_fields(report))
        return {**rec, "status": "refused", "error": str(err)}
    except (MassPropError, OSError) as err:
        return {**rec, "status": "error", "error": _message(path, err)}
    except Exception as err:  # noqa: BLE001 - a record, never a dead run
        return {**rec, "status": "error", "error": f"{type(err).__name__}: {err}"}
    if report is not None:
        rec.update(_check_fields(report))
    assert p is not None
    rec.update(_props_fields(p))
    if m is not None:
        rec.update({f"m_{a}_{b}_{c}": v for (a, b, c), v in m.to_dict().items()})
    repaired = bool(p.warnings) or any(p.repairs.get(k) for k in REPAIR_FIELDS)
    rec["status"] = "repaired" if repaired else "ok"
    return rec


def compute_file(path: str, request: dict[str, Any]) -> Any:
    """The core's reading and computing of a local file (``file://`` or a path)."""
    return _core.compute_file(path.removeprefix("file://"), **request)


def _message(path: str, err: BaseException) -> str:
    if isinstance(err, FileNotFoundError):
        return f"{path}: no such file"
    if isinstance(err, OSError) and err.strerror:
        return f"{path}: {err.strerror}"
    return str(err)


def _check_fields(r: _core.CheckReport) -> dict[str, Any]:
    d = {k: getattr(r, k) for k in CHECK_FIELDS}
    d["check_ok"] = r.ok
    return d


def _props_fields(p: Any) -> dict[str, Any]:
    d: dict[str, Any] = {
        "unit": p.unit,
        "volume": p.volume,
        "area": p.area,
        "mass": p.mass,
        "density": p.density,
        "warnings": list(p.warnings),
        "positive_definite": p.positive_definite,
        "triangle_inequality": p.triangle_inequality,
    }
    for k, a in enumerate(AXES):
        d[f"com_{a}"] = float(p.center_of_mass[k])
    i = p.inertia
    d.update(ixx=i[0, 0], iyy=i[1, 1], izz=i[2, 2], ixy=i[0, 1], ixz=i[0, 2], iyz=i[1, 2])
    for k in range(3):
        d[f"principal_{k + 1}"] = float(p.principal_moments[k])
        d[f"radius_{k + 1}"] = float(p.radii_of_gyration[k])
        for j, a in enumerate(AXES):
            d[f"axis_{k + 1}_{a}"] = float(p.principal_axes[j, k])
    for r in REPAIR_FIELDS:
        d[r] = p.repairs.get(r)
    d.update(_bound_fields(p.error_bounds))
    if p._parts:
        d["parts"] = json.dumps([part_summary(row) for row in p._parts])
    return {k: (float(v) if hasattr(v, "dtype") else v) for k, v in d.items()}


def _bound_fields(b: Any) -> dict[str, Any]:
    """The ``<field>_error_bound`` columns of a result's bounds (None: all empty)."""
    if b is None:
        return {}
    out: dict[str, Any] = {"volume_error_bound": b.volume, "mass_error_bound": b.mass}
    for k, a in enumerate(AXES):
        out[f"com_{a}_error_bound"] = float(b.center_of_mass[k])
    i = b.inertia
    for (r, c), name in zip(
        [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)], ("xx", "yy", "zz", "xy", "xz", "yz")
    ):
        out[f"i{name}_error_bound"] = float(i[r, c])
    for k in range(3):
        out[f"principal_{k + 1}_error_bound"] = float(b.principal_moments[k])
        angle = float(b.principal_axes[k])
        out[f"axis_{k + 1}_error_bound"] = angle if angle != float("inf") else None
    return out


def part_summary(row: Any) -> dict[str, Any]:
    """A part's line in a record, from the core's row: name, faces, closed, material,
    density, volume, mass, centre of mass (or its error)."""
    name, faces, closed, _, _, material, q, error, _, _ = row
    d: dict[str, Any] = {"name": name, "faces": faces, "closed": closed, "material": material}
    if q is None:
        d["error"] = error
        return d
    d.update(density=q.density, volume=q.volume, mass=q.mass)
    d["center_of_mass"] = [float(x) for x in q.center_of_mass]
    return d


def failure_record(path: str, status: str, error: str) -> dict[str, Any]:
    """The record of a file whose worker gave no result."""
    size, mtime = stat(path)
    return {
        "file": path,
        "size": size,
        "mtime": mtime,
        "warnings": [],
        "status": status,
        "error": error,
    }


def started_record(path: str) -> dict[str, Any]:
    """The record written when a file's work begins: the newest record of a file whose
    run died (a crash, a kill, memory exhausted) stays ``started``, so the file is blamed
    and ``--resume`` retries it in a process of its own."""
    return failure_record(path, "started", "")


def timeout_record(path: str, options: Options, fate: str) -> dict[str, Any]:
    """The record of a file past the timeout; ``fate`` says what became of its work (a
    killed process, an abandoned thread), as it is."""
    return failure_record(
        path,
        "timeout",
        f"no result after {options.timeout:g} s (a hostile or huge file?); {fate}",
    )


def normalized(rec: dict[str, Any], order: Optional[int] = None) -> dict[str, Any]:
    """The record with every column present (None where it does not apply)."""
    return {name: rec.get(name) for name, _ in columns(order)}


def record_key(rec: dict[str, Any]) -> tuple[str, int, float]:
    return (rec["file"], int(rec["size"]), float(rec["mtime"]))


def to_json_line(rec: dict[str, Any]) -> str:
    return json.dumps(rec, allow_nan=True)
