//! The answers as JSON: the keys and values of the Python package's `to_dict`, numbers
//! written to round-trip exactly (so JavaScript reads the same doubles).
use massprop::body::parts::PartProperties;
use massprop::body::request::Outcome;
use massprop::numeric::orientation;
use massprop::{CheckReport, EquivalentPrimitive, Error, MassProperties, Match, Remedy, Shape};
use serde_json::{json, Value};

/// A remedy as the JavaScript options spell it.
fn spelling(r: Remedy) -> Option<String> {
    let s = match r {
        Remedy::PerPart => "perPart: true",
        Remedy::CloseHoles => "closeHoles: true",
        Remedy::Shell => "mode: 'shell'",
        Remedy::Hull => "hull: true",
        Remedy::DeclareUnit => "unit: 'mm'",
        Remedy::WeldTolerance => "weldTolerance: D",
        _ => return None,
    };
    Some(s.to_string())
}

/// The error's kind (`MeshFormatError`, `MeshError`, `MassPropError`, as the Python
/// exceptions are named) and message, and the check of the input surface when the
/// refusal made one.
pub(crate) fn error(e: &Error) -> Value {
    let kind = match e {
        Error::Format { .. } => "MeshFormatError",
        Error::NotASolid { .. }
        | Error::Undefined { .. }
        | Error::InvalidMesh(_)
        | Error::Topology(_) => "MeshError",
        _ => "MassPropError",
    };
    let mut d = json!({ "kind": kind, "message": e.message_with(&spelling) });
    // the check of the surface as given, which a refusal already made
    let input = match e {
        Error::NotASolid {
            report,
            after: None,
            ..
        }
        | Error::Undefined { report, .. } => Some(report),
        _ => None,
    };
    if let Some(r) = input {
        d["report"] = report(r);
    }
    d
}

/// The outcome: the properties, the check report when there is one, the warnings.
pub(crate) fn outcome(out: &Outcome, with_check: bool) -> Value {
    json!({
        "properties": out.properties.as_ref().map(properties),
        "check": if with_check { out.report.as_ref().map(report) } else { None },
        "warnings": out.warnings,
    })
}

/// Each part as the Python `PartProperties.to_dict`: name, faces, closed, material,
/// bounds, overlaps, and its properties' keys (or `error`).
pub(crate) fn parts(parts: &[PartProperties]) -> Value {
    let rows: Vec<Value> = parts
        .iter()
        .map(|part| {
            let (lo, hi) = part.bounds;
            let mut d = match &part.properties {
                Ok(p) => properties(p),
                Err(why) => json!({ "error": why }),
            };
            d["name"] = json!(part.name);
            d["faces"] = json!(part.faces);
            d["closed"] = json!(part.closed);
            d["material"] = json!(part.material);
            d["bounds"] = json!([lo, hi]);
            d["overlaps"] = json!(part.overlaps);
            d
        })
        .collect();
    Value::Array(rows)
}

fn properties(p: &MassProperties) -> Value {
    let shell = p.region == massprop::Region::Surface;
    let axes: Vec<[f64; 3]> = (0..3).map(|k| p.principal.axis(k)).collect();
    let v = p.validity();
    let mut d = json!({
        "mode": if shell { "shell" } else { "solid" },
        "volume": (!shell || p.volume > 0.0).then_some(p.volume),
        "area": p.area,
        "mass": p.mass,
        "density": p.density,
        "center_of_mass": p.center_of_mass,
        "inertia": p.inertia,
        "principal_moments": p.principal.moments,
        "principal_axes": axes,
        // the principal frame as robot descriptions write it (the core's angles, so the
        // snippets have the Python package's digits)
        "principal_rpy": orientation::rpy_from_matrix(&p.principal.axes),
        "principal_quat": orientation::quat_from_matrix(&p.principal.axes),
        "radii_of_gyration": p.radii_of_gyration(),
        "repeated_moments": p.principal.repeated,
        "positive_definite": v.positive_definite,
        "triangle_inequality": v.triangle_inequality,
        "warnings": p.warnings,
        // results are SI with a unit: "m"; the mesh's own unit beside it
        "unit": p.unit.map(|_| "m"),
        "input_unit": p.unit.map(|u| u.unit.symbol()),
        // what a mesh file's coordinates are scaled by in a robot description
        "metres_per_input_unit": p.unit.map(|u| u.unit.metres()),
        "thickness": p.thickness,
        "units": p
            .unit_names()
            .into_iter()
            .map(|(k, u)| (k.to_string(), json!(u)))
            .collect::<serde_json::Map<_, _>>(),
    });
    if let Some(b) = &p.error_bounds {
        let axes: Vec<Option<f64>> = b
            .principal_axes
            .iter()
            .map(|&x| x.is_finite().then_some(x))
            .collect();
        d["error_bounds"] = json!({
            "volume": b.volume,
            "mass": b.mass,
            "center_of_mass": b.center_of_mass,
            "inertia": b.inertia,
            "principal_moments": b.principal_moments,
            "principal_axes": axes,
        });
    }
    d
}

/// The check report: counts, flags and the problems as sentences.
pub(crate) fn report(r: &CheckReport) -> Value {
    json!({
        "vertices": r.vertices,
        "faces": r.faces,
        "closed": r.closed,
        "watertight": r.watertight,
        "consistently_oriented": r.consistently_oriented,
        "outward": r.outward,
        "manifold": r.manifold,
        "boundary_edges": r.boundary_edges,
        "nonmanifold_edges": r.nonmanifold_edges,
        "inconsistent_edges": r.inconsistent_edges,
        "degenerate_faces": r.degenerate_faces,
        "components": r.components,
        "ok": r.ok(),
        "problems": r.problems(),
    })
}

/// The equivalent primitive with the keys of the Python `to_dict` (`rotation` as the list
/// of the primitive's axes; `size` for a box, `semi_axes` for an ellipsoid), or
/// `{"error": ...}` when the body has none.
pub(crate) fn primitive(p: &MassProperties, shape: Shape, matched: Match) -> Value {
    let fit = match EquivalentPrimitive::fit(p, shape, matched) {
        Ok(fit) => fit,
        Err(e) => return json!({ "error": error(&e) }),
    };
    let r = fit.rotation;
    let axes: Vec<[f64; 3]> = (0..3).map(|k| [r[0][k], r[1][k], r[2][k]]).collect();
    let (shape, dims) = match shape {
        Shape::Box => ("box", "size"),
        Shape::Ellipsoid => ("ellipsoid", "semi_axes"),
    };
    let mut d = json!({
        "shape": shape,
        "match": if matched == Match::Mass { "mass" } else { "density" },
        "center": fit.center,
        "rotation": axes,
        "mass": fit.mass,
        "inertia": fit.inertia,
    });
    d[dims] = json!(fit.dims);
    d
}
