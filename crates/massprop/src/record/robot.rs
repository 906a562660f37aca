//! Inertials for robot and simulation descriptions: URDF, SDFormat and MJCF, written
//! once for the Python package, its command line and the JavaScript page.
//!
//! All three are SI (m, kg, kg·m²) and store the inertia tensor about the centre of
//! mass, in the axes of an inertial frame placed at the centre of mass, with the
//! products of inertia as tensor entries: `ixy = −∫ x y dm` (see `docs/conventions.md`
//! for each format's reference). The link (body) frame is the mesh frame. Numbers are
//! the shortest text that reads back as the same double ([`crate::numeric::decimal::exact`]), never a
//! fixed number of places.
//!
//! ```
//! use massprop::record::robot::{element, Described, Format};
//! let cube = massprop::shapes::box_mesh([0.0; 3], [1.0; 3]);
//! let p = massprop::MassProperties::from_mesh(&cube.view(), 6.0).unwrap();
//! let b = Described::of(&p);
//! let mjcf = element(Format::Mjcf, b.mass, b.center_of_mass, &b.inertia, [0.0; 3], "");
//! assert_eq!(mjcf, r#"<inertial pos="0.0 0.0 0.0" mass="6.0" fullinertia="1.0 1.0 1.0 0.0 0.0 0.0"/>"#);
//! ```
use crate::body::inertia::MassProperties;
use crate::body::primitives::{EquivalentPrimitive, Match, PrincipalBody, Shape};
use crate::numeric::decimal::{exact, significant};
use crate::numeric::orientation::{quat_from_matrix, rpy_from_matrix};
use crate::record::value::Value;
use crate::{Error, Result};

/// A description format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// URDF (ROS, Gazebo, PyBullet, Drake).
    Urdf,
    /// SDFormat (Gazebo).
    Sdf,
    /// MJCF (MuJoCo).
    Mjcf,
}

impl Format {
    /// Every format, as [`Format::name`] spells it.
    pub const ALL: [Format; 3] = [Format::Urdf, Format::Sdf, Format::Mjcf];

    /// `urdf`, `sdf` or `mjcf`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Urdf => "urdf",
            Format::Sdf => "sdf",
            Format::Mjcf => "mjcf",
        }
    }

    /// Parses `urdf`, `sdf` or `mjcf`.
    pub fn parse(name: &str) -> Result<Format> {
        Format::ALL
            .into_iter()
            .find(|f| f.name() == name)
            .ok_or_else(|| {
                bad(format!(
                    "format must be one of urdf, sdf, mjcf, got '{name}'"
                ))
            })
    }

    /// The mesh files the format's simulators load (URDF as ROS, Gazebo, PyBullet and
    /// Drake read it, SDF as Gazebo, MJCF as MuJoCo).
    pub fn mesh_extensions(self) -> &'static [&'static str] {
        match self {
            Format::Urdf | Format::Sdf => &[".stl", ".obj", ".dae"],
            Format::Mjcf => &[".stl", ".obj", ".msh"],
        }
    }
}

fn bad(message: String) -> Error {
    Error::InvalidArgument(message)
}

/// The inertial frame's axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Frame {
    /// The mesh axes: the full tensor, no rotation.
    #[default]
    Mesh,
    /// The principal axes: their rotation, and the principal moments on the diagonal.
    Principal,
}

impl Frame {
    /// Parses `mesh` or `principal`.
    pub fn parse(name: &str) -> Result<Frame> {
        match name {
            "mesh" => Ok(Frame::Mesh),
            "principal" => Ok(Frame::Principal),
            other => Err(bad(format!(
                "frame must be 'mesh' or 'principal', got '{other}'"
            ))),
        }
    }
}

/// The collision geometry of a one-link file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Collision {
    /// The mesh itself.
    #[default]
    Mesh,
    /// The equivalent box (same mass and principal moments).
    Box,
    /// The equivalent ellipsoid (MJCF only).
    Ellipsoid,
}

impl Collision {
    /// Parses `mesh`, `box` or `ellipsoid`.
    pub fn parse(name: &str) -> Result<Collision> {
        match name {
            "mesh" => Ok(Collision::Mesh),
            "box" => Ok(Collision::Box),
            "ellipsoid" => Ok(Collision::Ellipsoid),
            other => Err(bad(format!(
                "collision must be 'mesh', 'box' or 'ellipsoid', got '{other}'"
            ))),
        }
    }
}

/// One part of an assembly, as the note above its one inertial lists it.
#[derive(Debug, Clone, PartialEq)]
pub struct PartLine {
    /// Its name.
    pub name: String,
    /// Its face count.
    pub faces: usize,
    /// Its material, when one was named.
    pub material: Option<String>,
    /// Its density, mass and centre of mass, or why it has none.
    pub body: std::result::Result<(f64, f64, [f64; 3]), String>,
}

/// What the writers read of a body: its mass properties, the validity of its tensor,
/// its unit and its parts. [`Described::of`] takes them from a result, and
/// [`Described::from_record`] from a result's record (what the JavaScript page holds).
#[derive(Debug, Clone, PartialEq)]
pub struct Described {
    /// Mass, kg (M without a unit).
    pub mass: f64,
    /// Density (mass per volume).
    pub density: f64,
    /// Centre of mass, mesh frame, m (L).
    pub center_of_mass: [f64; 3],
    /// Inertia tensor about the centre of mass, mesh axes.
    pub inertia: [[f64; 3]; 3],
    /// Principal moments, ascending.
    pub principal_moments: [f64; 3],
    /// The principal axes as the columns of a rotation.
    pub principal_axes: [[f64; 3]; 3],
    /// That rotation as roll, pitch, yaw (fixed axes x, y, z), radians.
    pub principal_rpy: [f64; 3],
    /// That rotation as a unit quaternion (w, x, y, z), w ≥ 0.
    pub principal_quat: [f64; 4],
    /// The radii of gyration about the principal axes.
    pub radii_of_gyration: [f64; 3],
    /// All principal moments are positive.
    pub positive_definite: bool,
    /// Each principal moment is at most the sum of the other two.
    pub triangle_inequality: bool,
    /// What the mesh file's coordinates are multiplied by to give metres; `None` when no
    /// unit is known (the mesh units are then written as metres).
    pub metres_per_input_unit: Option<f64>,
    /// An assembly's parts (empty for one body).
    pub parts: Vec<PartLine>,
}

impl Described {
    /// The body of a result.
    pub fn of(p: &MassProperties) -> Described {
        let v = p.validity();
        Described {
            mass: p.mass,
            density: p.density,
            center_of_mass: p.center_of_mass,
            inertia: p.inertia,
            principal_moments: p.principal.moments,
            principal_axes: p.principal.axes,
            principal_rpy: rpy_from_matrix(&p.principal.axes),
            principal_quat: quat_from_matrix(&p.principal.axes),
            radii_of_gyration: p.radii_of_gyration(),
            positive_definite: v.positive_definite,
            triangle_inequality: v.triangle_inequality,
            metres_per_input_unit: p.unit.map(|u| u.unit.metres()),
            parts: p
                .parts
                .iter()
                .map(|part| PartLine {
                    name: part.name.clone(),
                    faces: part.faces,
                    material: part.material.clone(),
                    body: part
                        .properties
                        .as_ref()
                        .map(|q| (q.density, q.mass, q.center_of_mass))
                        .map_err(Clone::clone),
                })
                .collect(),
        }
    }

    /// The equivalent primitive of `shape` (see [`EquivalentPrimitive::fit`]), from the
    /// principal data, which a record holds too.
    pub fn fit(&self, shape: Shape, matched: Match) -> Result<EquivalentPrimitive> {
        let body = PrincipalBody {
            moments: self.principal_moments,
            axes: self.principal_axes,
            center: self.center_of_mass,
            mass: self.mass,
            density: self.density,
        };
        EquivalentPrimitive::fit_principal(&body, shape, matched)
    }

    /// The body of a result's record ([`crate::record::result::properties`]).
    pub fn from_record(d: &Value) -> Result<Described> {
        let axes = matrix(d, "principal_axes")?;
        let parts = match d.get("parts") {
            Some(Value::List(items)) => items.iter().map(part_line).collect::<Result<_>>()?,
            _ => Vec::new(),
        };
        Ok(Described {
            mass: number(d, "mass")?,
            density: number(d, "density")?,
            center_of_mass: vector(d, "center_of_mass")?,
            inertia: matrix(d, "inertia")?,
            principal_moments: vector(d, "principal_moments")?,
            // the record lists the axes, one list each: the rotation's columns
            principal_axes: std::array::from_fn(|r| std::array::from_fn(|k| axes[k][r])),
            // the record's angles, not the axes' again: JSON drops the sign of a zero,
            // which can turn an angle of π into −π
            principal_rpy: vector(d, "principal_rpy")?,
            principal_quat: four(field(d, "principal_quat")?)?,
            radii_of_gyration: vector(d, "radii_of_gyration")?,
            positive_definite: flag(d, "positive_definite")?,
            triangle_inequality: flag(d, "triangle_inequality")?,
            metres_per_input_unit: d.get("metres_per_input_unit").and_then(Value::as_f64),
            parts,
        })
    }
}

fn field<'a>(d: &'a Value, key: &str) -> Result<&'a Value> {
    d.get(key)
        .ok_or_else(|| bad(format!("not a result of massprop: no '{key}'")))
}

fn number(d: &Value, key: &str) -> Result<f64> {
    field(d, key)?
        .as_f64()
        .ok_or_else(|| bad(format!("'{key}' must be a number")))
}

fn flag(d: &Value, key: &str) -> Result<bool> {
    match field(d, key)? {
        Value::Bool(b) => Ok(*b),
        _ => Err(bad(format!("'{key}' must be true or false"))),
    }
}

fn three(v: &Value, key: &str) -> Result<[f64; 3]> {
    let Value::List(items) = v else {
        return Err(bad(format!("'{key}' must be three numbers")));
    };
    let xs: Vec<f64> = items.iter().filter_map(Value::as_f64).collect();
    <[f64; 3]>::try_from(xs.as_slice()).map_err(|_| bad(format!("'{key}' must be three numbers")))
}

fn four(v: &Value) -> Result<[f64; 4]> {
    let xs: Vec<f64> = match v {
        Value::List(items) => items.iter().filter_map(Value::as_f64).collect(),
        _ => Vec::new(),
    };
    <[f64; 4]>::try_from(xs.as_slice())
        .map_err(|_| bad("'principal_quat' must be four numbers".into()))
}

fn vector(d: &Value, key: &str) -> Result<[f64; 3]> {
    three(field(d, key)?, key)
}

fn matrix(d: &Value, key: &str) -> Result<[[f64; 3]; 3]> {
    let Value::List(rows) = field(d, key)? else {
        return Err(bad(format!("'{key}' must be three rows of three numbers")));
    };
    let rows: Vec<[f64; 3]> = rows.iter().map(|r| three(r, key)).collect::<Result<_>>()?;
    <[[f64; 3]; 3]>::try_from(rows.as_slice())
        .map_err(|_| bad(format!("'{key}' must be three rows of three numbers")))
}

fn part_line(d: &Value) -> Result<PartLine> {
    let body = match d.get("error").and_then(Value::as_str) {
        Some(why) => Err(why.to_string()),
        None => Ok((
            number(d, "density")?,
            number(d, "mass")?,
            vector(d, "center_of_mass")?,
        )),
    };
    Ok(PartLine {
        name: field(d, "name")?.as_str().unwrap_or_default().to_string(),
        faces: number(d, "faces")? as usize,
        material: d
            .get("material")
            .and_then(Value::as_str)
            .map(str::to_string),
        body,
    })
}

/// What a one-link (one-body) file and its inertial are written with.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Document {
    /// The format.
    pub format: Option<Format>,
    /// The inertial frame (MJCF: principal writes `quat` and `diaginertia`).
    pub frame: Frame,
    /// The whole one-link file, not only the inertial element.
    pub full: bool,
    /// The collision geometry of the full file.
    pub collision: Collision,
    /// The link's (body's, model's) name.
    pub name: String,
    /// The mesh file the full file refers to, written as given.
    pub mesh_file: Option<String>,
}

/// An XML attribute value with its quotes (`"..."`, or `'...'` around a value with a
/// double quote), `&`, `<`, `>` and line breaks escaped: `xml.sax.saxutils.quoteattr`.
pub fn quote_attr(value: &str) -> String {
    let mut v = String::with_capacity(value.len() + 2);
    for c in value.chars() {
        match c {
            '&' => v.push_str("&amp;"),
            '<' => v.push_str("&lt;"),
            '>' => v.push_str("&gt;"),
            '\n' => v.push_str("&#10;"),
            '\r' => v.push_str("&#13;"),
            '\t' => v.push_str("&#9;"),
            c => v.push(c),
        }
    }
    if v.contains('"') {
        if v.contains('\'') {
            return format!("\"{}\"", v.replace('"', "&quot;"));
        }
        return format!("'{v}'");
    }
    format!("\"{v}\"")
}

fn join(xs: &[f64]) -> String {
    xs.iter().map(|&x| exact(x)).collect::<Vec<_>>().join(" ")
}

/// The `<inertial>` element of these numbers in `format`: `i` the tensor in the axes
/// `rpy` turns the link frame to (roll, pitch, yaw about fixed x, y, z; MJCF writes the
/// tensor in the body axes and takes no rotation here), about the centre of mass `com`.
pub fn element(
    format: Format,
    mass: f64,
    com: [f64; 3],
    i: &[[f64; 3]; 3],
    rpy: [f64; 3],
    indent: &str,
) -> String {
    match format {
        Format::Urdf => format!(
            "{indent}<inertial>\n\
             {indent}  <origin xyz=\"{}\" rpy=\"{}\"/>\n\
             {indent}  <mass value=\"{}\"/>\n\
             {indent}  <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n\
             {indent}</inertial>",
            join(&com),
            join(&rpy),
            exact(mass),
            exact(i[0][0]),
            exact(i[0][1]),
            exact(i[0][2]),
            exact(i[1][1]),
            exact(i[1][2]),
            exact(i[2][2]),
        ),
        Format::Sdf => {
            let rows = [
                ("ixx", i[0][0]),
                ("ixy", i[0][1]),
                ("ixz", i[0][2]),
                ("iyy", i[1][1]),
                ("iyz", i[1][2]),
                ("izz", i[2][2]),
            ];
            let body: Vec<String> = rows
                .iter()
                .map(|(k, v)| format!("{indent}    <{k}>{}</{k}>", exact(*v)))
                .collect();
            format!(
                "{indent}<inertial>\n\
                 {indent}  <pose>{} {}</pose>\n\
                 {indent}  <mass>{}</mass>\n\
                 {indent}  <inertia>\n{}\n{indent}  </inertia>\n\
                 {indent}</inertial>",
                join(&com),
                join(&rpy),
                exact(mass),
                body.join("\n"),
            )
        }
        Format::Mjcf => format!(
            "{indent}<inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{}\"/>",
            join(&com),
            exact(mass),
            join(&[i[0][0], i[1][1], i[2][2], i[0][1], i[0][2], i[1][2]]),
        ),
    }
}

/// Refuses a tensor simulators reject ([`Error::InvalidInertia`]).
pub fn require_valid(b: &Described) -> Result<()> {
    if b.positive_definite && b.triangle_inequality {
        return Ok(());
    }
    Err(Error::InvalidInertia {
        principal_moments: b.principal_moments,
        positive_definite: b.positive_definite,
    })
}

/// The inertial element of `b` in `format` and `frame`.
pub fn inertial(b: &Described, format: Format, frame: Frame, indent: &str) -> Result<String> {
    require_valid(b)?;
    let diagonal = |m: [f64; 3]| [[m[0], 0.0, 0.0], [0.0, m[1], 0.0], [0.0, 0.0, m[2]]];
    Ok(match (format, frame) {
        (_, Frame::Mesh) => element(
            format,
            b.mass,
            b.center_of_mass,
            &b.inertia,
            [0.0; 3],
            indent,
        ),
        (Format::Mjcf, Frame::Principal) => format!(
            "{indent}<inertial pos=\"{}\" quat=\"{}\" mass=\"{}\" diaginertia=\"{}\"/>",
            join(&b.center_of_mass),
            join(&b.principal_quat),
            exact(b.mass),
            join(&b.principal_moments),
        ),
        (_, Frame::Principal) => element(
            format,
            b.mass,
            b.center_of_mass,
            &diagonal(b.principal_moments),
            b.principal_rpy,
            indent,
        ),
    })
}

/// The XML comments above the inertial: that the mesh units were taken as metres, and
/// an assembly's parts (one link, one inertial for them all).
pub fn notes(b: &Described) -> String {
    let mut out = String::new();
    if b.metres_per_input_unit.is_none() {
        out.push_str(
            "<!-- massprop: no length unit was given, so the mesh units are taken as metres \
             and the density as kg/m^3; pass --unit (unit=) if they are not -->\n",
        );
    }
    if b.parts.is_empty() {
        return out;
    }
    let mut lines = vec![format!(
        "massprop: one inertial for {} parts (SI when a unit was given):",
        b.parts.len()
    )];
    for part in &b.parts {
        let what = match &part.material {
            Some(m) => format!("{} ({} faces, {m})", part.name, part.faces),
            None => format!("{} ({} faces)", part.name, part.faces),
        };
        lines.push(match &part.body {
            Err(why) => format!("  {what}: not integrated: {why}"),
            Ok((density, mass, com)) => format!(
                "  {what}: density {}, mass {}, centre of mass {}",
                significant(*density, 9),
                significant(*mass, 9),
                com.map(|x| significant(x, 9)).join(" ")
            ),
        });
    }
    // "--" may not appear inside an XML comment
    let body = lines.join("\n").replace("--", "- -");
    out.push_str(&format!("<!-- {body} -->\n"));
    out
}

/// The inertial element with its notes, or with [`Document::full`] the whole one-link
/// file (the mesh as visual and collision geometry, or the equivalent box or ellipsoid
/// with the same mass and principal moments as the collision shape).
pub fn document(b: &Described, d: &Document) -> Result<String> {
    let format = d.format.unwrap_or(Format::Urdf);
    if !d.full {
        return Ok(notes(b) + &inertial(b, format, d.frame, "")? + "\n");
    }
    let file = d
        .mesh_file
        .as_deref()
        .filter(|f| !f.is_empty())
        .ok_or_else(|| bad("a full file needs the mesh's file name".into()))?;
    if d.collision == Collision::Ellipsoid && format != Format::Mjcf {
        return Err(bad(format!(
            "{} collision must be 'mesh' or 'box', got 'ellipsoid'",
            format.name().to_uppercase()
        )));
    }
    let s = b.metres_per_input_unit.unwrap_or(1.0);
    let scale = join(&[s, s, s]);
    let name = quote_attr(&d.name);
    let fit = |shape| b.fit(shape, Match::Mass);
    Ok(match format {
        Format::Urdf => {
            let mesh = format!("<mesh filename={} scale=\"{scale}\"/>", quote_attr(file));
            let collision = match d.collision {
                Collision::Box => {
                    let f = fit(Shape::Box)?;
                    format!(
                        "      <origin xyz=\"{}\" rpy=\"{}\"/>\n      <geometry>\n        <box size=\"{}\"/>\n      </geometry>",
                        join(&f.center),
                        join(&rpy_from_matrix(&f.rotation)),
                        join(&f.dims)
                    )
                }
                _ => format!("      <geometry>\n        {mesh}\n      </geometry>"),
            };
            format!(
                "<?xml version=\"1.0\"?>\n{}<robot name={name}>\n  <link name={name}>\n{}\n    \
                 <visual>\n      <geometry>\n        {mesh}\n      </geometry>\n    </visual>\n    \
                 <collision>\n{collision}\n    </collision>\n  </link>\n</robot>\n",
                notes(b),
                inertial(b, format, d.frame, "    ")?
            )
        }
        Format::Sdf => {
            let mesh = format!("<mesh><uri>{file}</uri><scale>{scale}</scale></mesh>");
            let collision = match d.collision {
                Collision::Box => {
                    let f = fit(Shape::Box)?;
                    format!(
                        "        <pose>{} {}</pose>\n        <geometry><box><size>{}</size></box></geometry>",
                        join(&f.center),
                        join(&rpy_from_matrix(&f.rotation)),
                        join(&f.dims)
                    )
                }
                _ => format!("        <geometry>{mesh}</geometry>"),
            };
            format!(
                "<?xml version=\"1.0\"?>\n{}<sdf version=\"1.9\">\n  <model name={name}>\n    \
                 <link name={name}>\n{}\n      <visual name=\"visual\">\n        \
                 <geometry>{mesh}</geometry>\n      </visual>\n      \
                 <collision name=\"collision\">\n{collision}\n      </collision>\n    \
                 </link>\n  </model>\n</sdf>\n",
                notes(b),
                inertial(b, format, d.frame, "      ")?
            )
        }
        Format::Mjcf => {
            let collision = match d.collision {
                Collision::Mesh => {
                    format!(
                        "      <geom name=\"collision\" type=\"mesh\" mesh={name} group=\"3\"/>"
                    )
                }
                shape => {
                    let (shape, kind) = match shape {
                        Collision::Box => (Shape::Box, "box"),
                        _ => (Shape::Ellipsoid, "ellipsoid"),
                    };
                    let f = fit(shape)?;
                    // MJCF sizes a box by its half edges
                    let half = match shape {
                        Shape::Box => f.dims.map(|x| x / 2.0),
                        Shape::Ellipsoid => f.dims,
                    };
                    format!(
                        "      <geom name=\"collision\" type=\"{kind}\" size=\"{}\" pos=\"{}\" quat=\"{}\" group=\"3\"/>",
                        join(&half),
                        join(&f.center),
                        join(&quat_from_matrix(&f.rotation))
                    )
                }
            };
            format!(
                "{}<mujoco model={name}>\n  <asset>\n    <mesh name={name} file={} \
                 scale=\"{scale}\"/>\n  </asset>\n  <worldbody>\n    <body name={name}>\n      \
                 <freejoint/>\n{}\n      <geom name=\"visual\" type=\"mesh\" mesh={name} \
                 contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n{collision}\n    </body>\n  \
                 </worldbody>\n</mujoco>\n",
                notes(b),
                quote_attr(file),
                inertial(b, format, d.frame, "      ")?
            )
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attributes_are_quoted_as_saxutils() {
        assert_eq!(quote_attr("part"), "\"part\"");
        assert_eq!(quote_attr("a<b>&c"), "\"a&lt;b&gt;&amp;c\"");
        assert_eq!(quote_attr("it's \"x\""), "\"it's &quot;x&quot;\"");
        assert_eq!(quote_attr("line\nbreak\t"), "\"line&#10;break&#9;\"");
    }
}
