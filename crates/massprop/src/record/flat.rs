//! The batch record: one flat row per file (the columns of Parquet, JSON Lines and CSV
//! results), each column a scalar of the result's records ([`super::result`]) under a
//! name of its own: `com_x` is `center_of_mass[0]`, `ixy` is `inertia[0][1]`,
//! `axis_2_z` is `principal_axes[1][2]`. The columns are a published format, so they
//! are listed here once, with their types and where each is read from; the batch
//! runner fills in the file's own columns (`file`, `size`, `mtime`, `error`).
//!
//! ```
//! use massprop::record::flat::{columns, fields};
//! use massprop::record::result::properties;
//! let cube = massprop::shapes::box_mesh([0.0; 3], [2.0; 3]);
//! let p = massprop::MassProperties::from_mesh(&cube.view(), 1.0).unwrap();
//! let row = fields(&columns(None), Some(&properties(&p, None)), None, None);
//! let get = |k: &str| row.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_f64());
//! assert_eq!(get("volume"), Some(Some(8.0)));
//! assert_eq!(get("ixx"), Some(Some(8.0 * 8.0 / 12.0)));
//! assert_eq!(get("com_y"), Some(Some(0.0)));
//! ```
use super::value::Value;
use crate::kernels::monomials::exponents;
use crate::Moments;

/// A column's type, as the results' schemas (Parquet, CSV) name it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Text.
    Str,
    /// A float (`null` where it does not apply).
    Float,
    /// A whole number.
    Int,
    /// True or false.
    Bool,
    /// A list of text (the warnings).
    List,
}

impl Kind {
    /// The type's name: `str`, `float`, `int`, `bool` or `list`.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Str => "str",
            Kind::Float => "float",
            Kind::Int => "int",
            Kind::Bool => "bool",
            Kind::List => "list",
        }
    }
}

/// Where a column's value is read from.
#[derive(Debug, Clone, PartialEq)]
enum Source {
    /// The batch runner's (the file, its size and time, the error).
    Runner,
    /// `ok` or `repaired`, from the warnings and the repairs.
    Status,
    /// A field of the check record.
    Check(&'static str),
    /// A field of the properties record, then indices into its lists.
    Field(String, Vec<usize>),
    /// A count of the properties record's `repairs`.
    Repair(&'static str),
    /// The central moment of this index, in the graded order.
    Moment(usize),
    /// Each part's summary, as JSON text.
    Parts,
}

/// One column of the record: its name, its type and where it is read from.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The column's name (`volume`, `com_x`, `m_2_0_0`...).
    pub name: String,
    /// Its type.
    pub kind: Kind,
    source: Source,
}

/// A finished record's status: `ok` and `repaired` (a computed file, set here),
/// `refused`, `error` and `timeout` (set by the runner). A record written when a file's
/// work begins says `started` until it is replaced; it is not a result, so not listed.
pub const STATUSES: [&str; 5] = ["ok", "repaired", "refused", "error", "timeout"];

/// The check record's fields that are columns, in order.
const CHECK: [(&str, Kind); 15] = [
    ("vertices", Kind::Int),
    ("faces", Kind::Int),
    ("welded_vertices", Kind::Int),
    ("watertight", Kind::Bool),
    ("consistently_oriented", Kind::Bool),
    ("outward", Kind::Bool),
    ("manifold", Kind::Bool),
    ("boundary_edges", Kind::Int),
    ("nonmanifold_edges", Kind::Int),
    ("nonmanifold_vertices", Kind::Int),
    ("inconsistent_edges", Kind::Int),
    ("degenerate_faces", Kind::Int),
    ("components", Kind::Int),
    ("closed", Kind::Bool),
    ("unbalanced_edges", Kind::Int),
];

/// The repairs that are columns (the hull is the `hull` request, not a count).
const REPAIRS: [(&str, Kind); 5] = [
    ("holes_closed", Kind::Int),
    ("faces_added", Kind::Int),
    ("area_added", Kind::Float),
    ("faces_reoriented", Kind::Int),
    ("components_flipped", Kind::Int),
];

const AXES: [&str; 3] = ["x", "y", "z"];
/// The tensor's six entries, with their row and column.
const ENTRIES: [(&str, usize, usize); 6] = [
    ("xx", 0, 0),
    ("yy", 1, 1),
    ("zz", 2, 2),
    ("xy", 0, 1),
    ("xz", 0, 2),
    ("yz", 1, 2),
];

/// The vectors and the tensor of a result as columns: `(name, record key, indices)`,
/// for the centre of mass, the six tensor entries and the principal moments.
fn vectors() -> Vec<(String, &'static str, Vec<usize>)> {
    let mut out = Vec::new();
    for (k, a) in AXES.iter().enumerate() {
        out.push((format!("com_{a}"), "center_of_mass", vec![k]));
    }
    for (e, r, c) in ENTRIES {
        out.push((format!("i{e}"), "inertia", vec![r, c]));
    }
    for k in 0..3 {
        out.push((format!("principal_{}", k + 1), "principal_moments", vec![k]));
    }
    out
}

/// The columns with a certified error bound (`<name>_error_bound`, read from the
/// record's `<key>_error_bound`, same unit): the axes' is one angle per axis, in
/// radians, and null when the moment is repeated.
fn bounded() -> Vec<(String, &'static str, Vec<usize>)> {
    let mut out = vec![
        ("volume".to_string(), "volume", vec![]),
        ("mass".to_string(), "mass", vec![]),
    ];
    out.extend(vectors());
    for k in 0..3 {
        out.push((format!("axis_{}", k + 1), "principal_axes", vec![k]));
    }
    out
}

/// Every column of the record, in order; with `order`, the central moments per unit
/// density `m_p_q_r` up to that order too.
pub fn columns(order: Option<usize>) -> Vec<Column> {
    let mut out = Vec::new();
    let mut add =
        |name: String, kind: Kind, source: Source| out.push(Column { name, kind, source });
    let field = |key: &str, at: &[usize]| Source::Field(key.to_string(), at.to_vec());
    for (name, kind) in [
        ("file", Kind::Str),
        ("size", Kind::Int),
        ("mtime", Kind::Float),
    ] {
        add(name.into(), kind, Source::Runner);
    }
    add("status".into(), Kind::Str, Source::Status);
    add("error".into(), Kind::Str, Source::Runner);
    add("warnings".into(), Kind::List, field("warnings", &[]));
    add("check_ok".into(), Kind::Bool, Source::Check("ok"));
    for (name, kind) in CHECK {
        add(name.into(), kind, Source::Check(name));
    }
    add("unit".into(), Kind::Str, field("unit", &[]));
    for name in ["volume", "area", "mass", "density"] {
        add(name.into(), Kind::Float, field(name, &[]));
    }
    for (name, key, at) in vectors() {
        add(name, Kind::Float, field(key, &at));
    }
    for k in 0..3 {
        for (j, a) in AXES.iter().enumerate() {
            let name = format!("axis_{}_{a}", k + 1);
            add(name, Kind::Float, field("principal_axes", &[k, j]));
        }
    }
    for k in 0..3 {
        let name = format!("radius_{}", k + 1);
        add(name, Kind::Float, field("radii_of_gyration", &[k]));
    }
    for name in ["positive_definite", "triangle_inequality"] {
        add(name.into(), Kind::Bool, field(name, &[]));
    }
    for (name, key, at) in bounded() {
        let source = field(&format!("{key}_error_bound"), &at);
        add(format!("{name}_error_bound"), Kind::Float, source);
    }
    for (name, kind) in REPAIRS {
        add(name.into(), kind, Source::Repair(name));
    }
    if let Some(order) = order {
        for (i, [p, q, r]) in exponents(order).into_iter().enumerate() {
            add(format!("m_{p}_{q}_{r}"), Kind::Float, Source::Moment(i));
        }
    }
    add("parts".into(), Kind::Str, Source::Parts);
    out
}

/// The values of `columns` that `properties` (a [`super::result::properties`] record),
/// `check` (a [`super::result::check_report`] record) and `moments` give, in column
/// order. A column none of them gives is left out: the runner's own, the properties' of
/// a refused file, the bounds of a result without them (a shell), the parts of a body
/// without parts.
pub fn fields(
    columns: &[Column],
    properties: Option<&Value>,
    check: Option<&Value>,
    moments: Option<&Moments>,
) -> Vec<(String, Value)> {
    // in the graded order of `exponents`, as the moment columns are
    let moments: Option<Vec<f64>> = moments.map(|m| m.iter().map(|(_, x)| x).collect());
    let mut out = Vec::new();
    for column in columns {
        let value = match (&column.source, properties) {
            (Source::Runner, _) => None,
            (Source::Check(key), _) => check.map(|c| c.get(key).cloned().unwrap_or(Value::Null)),
            (Source::Moment(i), _) => moments.as_ref().and_then(|m| m.get(*i)).map(|&x| x.into()),
            (_, None) => None,
            (Source::Status, Some(p)) => Some(status(p).into()),
            (Source::Field(key, at), Some(p)) => p.get(key).map(|v| at_path(v, at)),
            (Source::Repair(key), Some(p)) => Some(
                p.get("repairs")
                    .and_then(|r| r.get(key))
                    .cloned()
                    .unwrap_or(Value::Null),
            ),
            (Source::Parts, Some(p)) => parts_summary(p),
        };
        if let Some(v) = value {
            out.push((column.name.clone(), v));
        }
    }
    out
}

/// `ok`, or `repaired` when the result carries a warning (an inside-out mesh turned
/// outward, holes closed...) or a repair count.
fn status(properties: &Value) -> &'static str {
    let warned = matches!(properties.get("warnings"), Some(Value::List(w)) if !w.is_empty());
    let repaired = REPAIRS.iter().any(|(key, _)| {
        properties
            .get("repairs")
            .and_then(|r| r.get(key))
            .and_then(Value::as_f64)
            .is_some_and(|n| n != 0.0)
    });
    if warned || repaired {
        "repaired"
    } else {
        "ok"
    }
}

fn at_path(mut v: &Value, at: &[usize]) -> Value {
    for &i in at {
        v = match v {
            Value::List(items) if i < items.len() => &items[i],
            _ => return Value::Null,
        };
    }
    v.clone()
}

/// The `parts` column: each part's name, faces, closed, material and, when it has
/// properties, its density, volume, mass and centre of mass (else its error), as JSON
/// text; none for a result without parts.
fn parts_summary(properties: &Value) -> Option<Value> {
    let Value::List(parts) = properties.get("parts")? else {
        return None;
    };
    let summary: Vec<Value> = parts
        .iter()
        .map(|part| {
            let field = |k: &str| part.get(k).cloned().unwrap_or(Value::Null);
            let mut d = Value::map([
                ("name", field("name")),
                ("faces", field("faces")),
                ("closed", field("closed")),
                ("material", field("material")),
            ]);
            match part.get("error") {
                Some(error) => d.set("error", error.clone()),
                None => {
                    for k in ["density", "volume", "mass", "center_of_mass"] {
                        d.set(k, field(k));
                    }
                }
            }
            d
        })
        .collect();
    Some(Value::List(summary).to_json().into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::inertia::MassProperties;
    use crate::mesh::shapes::box_mesh;
    use crate::record::result::{check_report, properties};

    fn row(p: &Value, check: Option<&Value>) -> Vec<(String, Value)> {
        fields(&columns(None), Some(p), check, None)
    }

    fn get<'a>(row: &'a [(String, Value)], name: &str) -> Option<&'a Value> {
        row.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    #[test]
    fn each_column_reads_its_entry_of_the_record() {
        // a box of sides 1, 2, 3 at (5, 6, 7): Ixx = m (b² + c²) / 12, and so on
        let b = box_mesh([5.0, 6.0, 7.0], [1.0, 2.0, 3.0]);
        let p = MassProperties::from_mesh(&b.view(), 2.0).unwrap();
        let r = row(&properties(&p, None), None);
        let f = |name: &str| get(&r, name).and_then(Value::as_f64).unwrap();
        assert_eq!(f("mass"), 12.0);
        assert_eq!([f("com_x"), f("com_y"), f("com_z")], p.center_of_mass);
        assert!((f("ixx") - 12.0 * (4.0 + 9.0) / 12.0).abs() < 1e-12);
        assert!((f("izz") - 12.0 * (1.0 + 4.0) / 12.0).abs() < 1e-12);
        assert_eq!(f("ixy"), p.inertia[0][1]);
        for k in 0..3 {
            let axis = p.principal.axis(k);
            for (j, a) in AXES.iter().enumerate() {
                assert_eq!(f(&format!("axis_{}_{a}", k + 1)), axis[j]);
            }
            assert_eq!(f(&format!("principal_{}", k + 1)), p.principal.moments[k]);
        }
        assert_eq!(get(&r, "status").and_then(Value::as_str), Some("ok"));
        // not asked for: the bounds are absent, as the runner's columns are
        assert_eq!(get(&r, "volume_error_bound"), None);
        assert_eq!(get(&r, "parts"), None);
        assert_eq!(get(&r, "file"), None);
        assert_eq!(get(&r, "vertices"), None);
    }

    #[test]
    fn the_check_columns_come_with_the_check_alone() {
        let b = box_mesh([0.0; 3], [1.0; 3]);
        let report = crate::surface::topology::check(&b.view());
        let r = fields(&columns(None), None, Some(&check_report(&report)), None);
        assert_eq!(get(&r, "check_ok"), Some(&Value::Bool(true)));
        assert_eq!(get(&r, "faces").and_then(Value::as_f64), Some(12.0));
        assert_eq!(get(&r, "volume"), None);
        assert_eq!(r.len(), CHECK.len() + 1);
    }

    #[test]
    fn the_moment_columns_name_the_moments_they_hold() {
        let b = box_mesh([0.0; 3], [1.0, 2.0, 4.0]);
        let m = Moments::of_mesh(&b.view(), 2, crate::kernels::moments::Region::Solid).unwrap();
        let r = fields(&columns(Some(2)), None, None, Some(&m));
        assert_eq!(r.len(), m.iter().count());
        for ((name, v), (e, x)) in r.iter().zip(m.iter()) {
            assert_eq!(*name, format!("m_{}_{}_{}", e[0], e[1], e[2]));
            assert_eq!(v.as_f64(), Some(x));
        }
        // the box of sides 1, 2, 4 has volume 8; each column holds its moment
        assert_eq!(get(&r, "m_0_0_0").and_then(Value::as_f64), Some(8.0));
        assert_eq!(
            m.get(0, 0, 2),
            get(&r, "m_0_0_2").and_then(Value::as_f64).unwrap()
        );
    }

    #[test]
    fn moments_and_the_columns_of_an_order() {
        let names: Vec<String> = columns(Some(1)).into_iter().map(|c| c.name).collect();
        let at = names.iter().position(|n| n == "m_0_0_0").unwrap();
        assert_eq!(
            names[at..at + 4],
            ["m_0_0_0", "m_1_0_0", "m_0_1_0", "m_0_0_1"]
        );
        assert_eq!(names.last().map(String::as_str), Some("parts"));
        let mut unique = names.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), names.len(), "a column named twice");
    }

    #[test]
    fn a_warning_or_a_repair_makes_the_status_repaired() {
        let mut p = Value::map([("warnings", Value::List(vec![]))]);
        assert_eq!(status(&p), "ok");
        p.set("repairs", Value::map([("faces_reoriented", 3usize.into())]));
        assert_eq!(status(&p), "repaired");
        let q = Value::map([("warnings", Value::List(vec!["turned outward".into()]))]);
        assert_eq!(status(&q), "repaired");
    }
}
