//! The result's fields, once: the mass properties, each part, the surface check, the
//! error bounds, the input sensitivity and the equivalent primitives as [`Value`]
//! records. Python's `to_dict` (and so every JSON the command line and the batch runs
//! write) and the JavaScript package's answers are these records; the keys are
//! snake_case in both, since the record is a file format that tools exchange.
//!
//! ```
//! use massprop::record::result::properties;
//! use massprop::MassProperties;
//! let cube = massprop::shapes::box_mesh([0.0; 3], [2.0; 3]);
//! let p = MassProperties::from_mesh(&cube.view(), 1.0).unwrap();
//! let d = properties(&p, None);
//! assert_eq!(d.get("volume").and_then(|v| v.as_f64()), Some(8.0));
//! assert_eq!(d.get("inertia_error_bound"), None); // not asked for
//! ```
use crate::body::error_bounds::ErrorBounds;
use crate::body::inertia::MassProperties;
use crate::body::parts::PartProperties;
use crate::body::primitives::{EquivalentPrimitive, Match, Shape};
use crate::body::principal::SignRule;
use crate::body::sensitivity::InputSensitivity;
use crate::kernels::moments::Region;
use crate::numeric::orientation;
use crate::record::value::Value;
use crate::surface::report::CheckReport;
use crate::Error;

fn matrix(m: &[[f64; 3]; 3]) -> Value {
    Value::from(m.map(Value::from))
}

/// The record of a body's mass properties (and of its parts, when it has them); with
/// `check`, the surface check the computation ran, under `mesh`.
pub fn properties(p: &MassProperties, check: Option<&CheckReport>) -> Value {
    let shell = p.region == Region::Surface;
    let axes: Vec<Value> = (0..3).map(|k| p.principal.axis(k).into()).collect();
    let sign_rule: Vec<Value> = p
        .principal
        .sign_rule
        .iter()
        .map(|r| sign_rule(r).into())
        .collect();
    let r = &p.repairs;
    let mut d = Value::map([
        ("mode", Value::from(if shell { "shell" } else { "solid" })),
        ("hull", r.hull.is_some().into()),
        // a shell without a thickness has an area, not a volume
        (
            "volume",
            (!shell || p.volume > 0.0).then_some(p.volume).into(),
        ),
        ("area", p.area.into()),
        ("mass", p.mass.into()),
        ("density", p.density.into()),
        ("center_of_mass", p.center_of_mass.into()),
        ("inertia", matrix(&p.inertia)),
        ("principal_moments", p.principal.moments.into()),
        ("principal_axes", Value::List(axes)),
        // the principal frame as robot descriptions write it
        (
            "principal_rpy",
            orientation::rpy_from_matrix(&p.principal.axes).into(),
        ),
        (
            "principal_quat",
            orientation::quat_from_matrix(&p.principal.axes).into(),
        ),
        ("radii_of_gyration", p.radii_of_gyration().into()),
        ("repeated_moments", p.principal.repeated.into()),
        ("sign_rule", Value::List(sign_rule)),
        ("positive_definite", p.validity().positive_definite.into()),
        (
            "triangle_inequality",
            p.validity().triangle_inequality.into(),
        ),
        ("warnings", p.warnings.clone().into()),
        (
            "repairs",
            Value::map([
                ("holes_closed", r.holes_closed.into()),
                ("faces_added", r.faces_added.into()),
                ("area_added", r.area_added.into()),
                ("faces_reoriented", r.faces_reoriented.into()),
                ("components_flipped", r.components_flipped.into()),
                ("hull", r.hull.map(|(a, b)| [a, b]).into()),
            ]),
        ),
        // results are SI with a unit: "m"; the mesh's own unit beside it
        ("unit", p.unit.map(|_| "m").into()),
        (
            "units",
            Value::map(p.unit_names().map(|(k, u)| (k, u.into()))),
        ),
        ("input_unit", p.unit.map(|u| u.unit.symbol()).into()),
        ("unit_source", p.unit.map(|u| u.source.name()).into()),
        // what a mesh file's coordinates are scaled by in a robot description
        (
            "metres_per_input_unit",
            p.unit.map(|u| u.unit.metres()).into(),
        ),
        ("thickness", p.thickness.into()),
        ("conventions", conventions()),
    ]);
    if let Some(b) = &p.error_bounds {
        extend(&mut d, error_bounds(b));
    }
    if let Some(s) = &p.input_sensitivity {
        extend(&mut d, input_sensitivity(s));
    }
    if !p.parts.is_empty() {
        d.set("parts", parts(&p.parts));
    }
    if let Some(c) = check {
        d.set(
            "mesh",
            Value::map([
                ("vertices", c.vertices.into()),
                ("faces", c.faces.into()),
                ("check", check_report(c)),
            ]),
        );
    }
    d
}

fn extend(d: &mut Value, fields: Value) {
    if let Value::Map(entries) = fields {
        for (k, v) in entries {
            d.set(&k, v);
        }
    }
}

/// How each principal axis's sign was chosen.
pub fn sign_rule(r: &SignRule) -> &'static str {
    match r {
        SignRule::Skewness => "skewness",
        SignRule::LargestComponent => "largest_component",
        SignRule::Handedness => "handedness",
    }
}

/// The conventions every result states.
pub fn conventions() -> Value {
    Value::map([
        (
            "units",
            "see 'units': SI when a length unit is declared, else mesh units".into(),
        ),
        (
            "inertia",
            "I = integral of (|r|^2 E - r r^T) dm about the centre of mass, mesh axes; \
             off-diagonal entries are -integral(x y dm)"
                .into(),
        ),
        (
            "principal",
            "moments ascending; principal_axes lists the three axes, one list each: the \
             columns of a rotation R, det +1, I = R diag(moments) R^T"
                .into(),
        ),
    ])
}

/// The error bounds' fields (`volume_error_bound`, ...), in the result's units; an
/// axis whose moment is not separated has no bound (`null`).
pub fn error_bounds(b: &ErrorBounds) -> Value {
    let axes: Vec<Value> = b
        .principal_axes
        .unwrap_or([f64::INFINITY; 3])
        .iter()
        .map(|&x| x.is_finite().then_some(x).into())
        .collect();
    Value::map([
        ("volume_error_bound", b.volume.into()),
        ("mass_error_bound", b.mass.into()),
        ("center_of_mass_error_bound", b.center_of_mass.into()),
        ("inertia_error_bound", matrix(&b.inertia)),
        ("principal_moments_error_bound", b.principal_moments.into()),
        ("principal_axes_error_bound", Value::List(axes)),
    ])
}

/// The input sensitivity's fields (`volume_input_sensitivity`, ...).
pub fn input_sensitivity(s: &InputSensitivity) -> Value {
    Value::map([
        ("coordinate_precision", s.coordinate.into()),
        ("coordinate_storage", s.storage.map(|x| x.name()).into()),
        ("volume_input_sensitivity", s.volume.into()),
        ("mass_input_sensitivity", s.mass.into()),
        ("center_of_mass_input_sensitivity", s.center_of_mass.into()),
        ("inertia_input_sensitivity", matrix(&s.inertia)),
        (
            "principal_moments_input_sensitivity",
            s.principal_moments.into(),
        ),
    ])
}

/// Each part: its properties' fields (or `error`), then its name, faces, whether it is
/// closed, its bounds, material and the parts it overlaps.
pub fn parts(parts: &[PartProperties]) -> Value {
    Value::List(parts.iter().map(part).collect())
}

/// One part's record: its properties' fields (or `error`), then its name, faces,
/// whether it is closed, its bounds, material and the parts it overlaps.
pub fn part(p: &PartProperties) -> Value {
    let mut d = match &p.properties {
        Ok(q) => properties(q, None),
        Err(why) => Value::map([("error", why.clone().into())]),
    };
    d.set("name", p.name.clone().into());
    d.set("faces", p.faces.into());
    d.set("closed", p.closed.into());
    d.set("bounds", Value::from([p.bounds.0, p.bounds.1]));
    d.set("material", p.material.clone().into());
    d.set("overlaps", p.overlaps.clone().into());
    d
}

/// The surface check: counts, flags, the problems as sentences and a few examples of
/// each defect (vertex index pairs of edges, face indices).
pub fn check_report(r: &CheckReport) -> Value {
    let edges = |v: &[[usize; 2]]| Value::List(v.iter().map(|&e| e.into()).collect());
    Value::map([
        ("vertices", r.vertices.into()),
        ("faces", r.faces.into()),
        ("welded_vertices", r.welded_vertices.into()),
        ("watertight", r.watertight.into()),
        ("consistently_oriented", r.consistently_oriented.into()),
        ("closed", r.closed.into()),
        ("outward", r.outward.into()),
        ("manifold", r.manifold.into()),
        ("boundary_edges", r.boundary_edges.into()),
        ("nonmanifold_edges", r.nonmanifold_edges.into()),
        ("nonmanifold_vertices", r.nonmanifold_vertices.into()),
        ("inconsistent_edges", r.inconsistent_edges.into()),
        ("unbalanced_edges", r.unbalanced_edges.into()),
        ("odd_edges", r.odd_edges.into()),
        ("degenerate_faces", r.degenerate_faces.into()),
        ("components", r.components.into()),
        ("unreferenced_vertices", r.unreferenced_vertices.into()),
        ("signed_volume", r.signed_volume.into()),
        ("weld_gap", r.weld_gap.into()),
        (
            "suggested_weld_tolerance",
            r.suggested_weld_tolerance().into(),
        ),
        ("ok", r.ok().into()),
        ("problems", r.problems().into()),
        ("boundary_edge_examples", edges(&r.boundary_edge_examples)),
        (
            "nonmanifold_edge_examples",
            edges(&r.nonmanifold_edge_examples),
        ),
        (
            "inconsistent_edge_examples",
            edges(&r.inconsistent_edge_examples),
        ),
        (
            "unbalanced_edge_examples",
            edges(&r.unbalanced_edge_examples),
        ),
        (
            "degenerate_face_examples",
            r.degenerate_face_examples.clone().into(),
        ),
    ])
}

/// The equivalent primitive of `shape` (`rotation` as the list of its axes; `size` for
/// a box, `semi_axes` for an ellipsoid), or the error when the body has none.
pub fn primitive(p: &MassProperties, shape: Shape, matched: Match) -> Result<Value, Error> {
    let fit = EquivalentPrimitive::fit(p, shape, matched)?;
    let r = fit.rotation;
    let axes: Vec<Value> = (0..3).map(|k| [r[0][k], r[1][k], r[2][k]].into()).collect();
    let dims = match shape {
        Shape::Box => "size",
        Shape::Ellipsoid => "semi_axes",
    };
    let mut d = Value::map([
        ("shape", shape.name().into()),
        ("match", matched.name().into()),
        ("center", fit.center.into()),
        ("rotation", Value::List(axes)),
        ("mass", fit.mass.into()),
        ("inertia", matrix(&fit.inertia)),
    ]);
    d.set(dims, fit.dims.into());
    Ok(d)
}

/// The kind of an error as every front end names its exception: `MeshFormatError` (a
/// file that cannot be read as a mesh), `MeshError` (a mesh that has no answer),
/// `MassPropError` (a bad value or option).
pub fn error_kind(e: &Error) -> &'static str {
    match e {
        Error::Format { .. } => "MeshFormatError",
        Error::NotASolid { .. }
        | Error::Undefined { .. }
        | Error::InvalidMesh(_)
        | Error::Topology(_) => "MeshError",
        _ => "MassPropError",
    }
}
