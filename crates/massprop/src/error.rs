//! The one error type of the core: variants carry data (the check report, the observed
//! value and its limit), and the text for people is rendered from that data. The core
//! never names a command-line flag: [`Error::message_with`] lets each edge (the Python
//! bindings, the CLI) say how its users ask for a [`Remedy`].
use std::fmt;

use crate::surface::report::CheckReport;

/// What can go wrong, with the observed value and the likely cause in the message.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The arrays do not describe a usable mesh (shape, index out of range, NaN...).
    InvalidMesh(String),
    /// The surface is not the closed boundary of a solid, so the volume integral depends
    /// on the origin; `remedies` are the policies that would give a defined answer.
    NotASolid {
        /// The check that found it (after the repairs already applied, see `after`).
        report: Box<CheckReport>,
        /// The policies that would give a defined answer, most specific first.
        remedies: Vec<Remedy>,
        /// The repair after which the surface was still open (`None`: as given).
        after: Option<Remedy>,
    },
    /// The surface was checked and is closed, but bounds no solid (a one-sided surface,
    /// zero volume, too few vertices, coplanar points for a hull).
    Undefined {
        /// Why, as a sentence.
        reason: String,
        /// The check of the input surface.
        report: Box<CheckReport>,
    },
    /// The mesh is valid but its topology or geometry makes the asked quantity undefined
    /// (a one-sided surface, zero volume...).
    Topology(String),
    /// A number out of its domain.
    BadValue {
        /// What it is (`density`, `mass`, `thickness`, `weld_tolerance`...).
        what: &'static str,
        /// The value given.
        value: f64,
        /// The domain it must be in, as words (`positive and finite`).
        limit: &'static str,
    },
    /// A file could not be parsed: names the file, what is wrong and where.
    Format {
        /// The file's path as given.
        path: String,
        /// What is wrong, with the line or byte offset.
        reason: String,
    },
    /// An I/O failure other than a parse error (missing file, permission).
    Io {
        /// The file's path as given.
        path: String,
        /// The operating system's explanation.
        reason: String,
        /// True when the file does not exist.
        not_found: bool,
    },
    /// A material's density is per m³, and the mesh's length unit is not known.
    MaterialNeedsUnit {
        /// The material as given.
        material: String,
        /// Its density, kg/m³.
        density: f64,
    },
    /// An argument out of its domain that is not a number (unknown unit, material,
    /// option...).
    InvalidArgument(String),
    /// An inertia tensor simulators reject, asked to be written into a robot
    /// description.
    InvalidInertia {
        /// Its principal moments, ascending.
        principal_moments: [f64; 3],
        /// Whether they are all positive (if so, they break the triangle inequality).
        positive_definite: bool,
    },
    /// A request key the front end does not take.
    UnknownOption {
        /// The key as given.
        key: String,
        /// The keys it takes, as it spells them.
        known: Vec<&'static str>,
    },
}

/// A policy that gives a defined answer for a surface that does not bound a solid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Remedy {
    /// Split the mesh into its parts and compute each.
    PerPart,
    /// Close each hole by a fan of triangles.
    CloseHoles,
    /// Put the mass on the surface, as a thin shell.
    Shell,
    /// Use the convex hull of the vertices.
    Hull,
    /// Say what length unit the mesh is in.
    DeclareUnit,
    /// Weld vertices closer than the cracks are wide (see
    /// [`CheckReport::suggested_weld_tolerance`]).
    WeldTolerance,
}

impl Remedy {
    /// The remedy as words, without any interface's spelling of it.
    pub fn describe(self) -> &'static str {
        match self {
            Remedy::PerPart => "split the mesh into its parts",
            Remedy::CloseHoles => "close the holes",
            Remedy::Shell => "put the mass on the surface as a thin shell",
            Remedy::Hull => "use the convex hull",
            Remedy::DeclareUnit => "say what unit the mesh is in",
            Remedy::WeldTolerance => "weld the cracks' vertices with the tolerance above",
        }
    }

    /// A stable name for the remedy (`per_part`, `close_holes`, `shell`, `hull`).
    pub fn name(self) -> &'static str {
        match self {
            Remedy::PerPart => "per_part",
            Remedy::CloseHoles => "close_holes",
            Remedy::Shell => "shell",
            Remedy::Hull => "hull",
            Remedy::DeclareUnit => "unit",
            Remedy::WeldTolerance => "weld_tolerance",
        }
    }

    fn after(self) -> &'static str {
        match self {
            Remedy::CloseHoles => " after closing the holes",
            _ => "",
        }
    }
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A [`Error::BadValue`] unless `value` is positive and finite.
    pub fn check_positive(what: &'static str, value: f64) -> Result<f64> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(Error::BadValue {
                what,
                value,
                limit: "positive and finite",
            })
        }
    }

    /// The message, with each remedy followed by how the caller's interface spells it
    /// (`spell(Remedy::Hull)` = `Some("hull / --hull")` gives "use the convex hull (hull /
    /// --hull)"). [`fmt::Display`] is this with no spelling.
    pub fn message_with(&self, spell: &dyn Fn(Remedy) -> Option<String>) -> String {
        match self {
            Error::NotASolid {
                report,
                remedies,
                after,
            } => not_a_solid(report, remedies, *after, spell),
            Error::InvalidInertia {
                principal_moments: m,
                positive_definite,
            } => format!(
                "refusing to write an inertia that {} (principal moments {}, {}, {}): \
                 simulators reject it. It usually comes from an open, self-intersecting or \
                 inside-out mesh: check the mesh, {} or {}",
                if *positive_definite {
                    "breaks the triangle inequality"
                } else {
                    "is not positive definite"
                },
                crate::numeric::decimal::exact(m[0]),
                crate::numeric::decimal::exact(m[1]),
                crate::numeric::decimal::exact(m[2]),
                spelled(Remedy::CloseHoles, spell),
                spelled(Remedy::Hull, spell)
            ),
            Error::MaterialNeedsUnit { material, density } => format!(
                "the density of '{material}' is {density} kg/m^3: {} so it can be applied",
                spelled(Remedy::DeclareUnit, spell)
            ),
            other => other.to_string(),
        }
    }
}

/// The remedy in words, followed by the interface's spelling of it when there is one.
fn spelled(m: Remedy, spell: &dyn Fn(Remedy) -> Option<String>) -> String {
    match spell(m) {
        Some(s) => format!("{} ({s})", m.describe()),
        None => m.describe().to_string(),
    }
}

fn not_a_solid(
    r: &CheckReport,
    remedies: &[Remedy],
    after: Option<Remedy>,
    spell: &dyn Fn(Remedy) -> Option<String>,
) -> String {
    let mut why = r.problems();
    why.retain(|p| {
        !p.contains("non-manifold vertices")
            && !p.contains("degenerate")
            && !p.contains("inside out")
    });
    let options: Vec<String> = remedies.iter().map(|&m| spelled(m, spell)).collect();
    let options = match options.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{}, or {last}", rest.join(", ")),
        None => String::new(),
    };
    let hint = if r.boundary_edges == 0 && r.odd_edges > 0 {
        format!(
            "A fin (an odd number of faces on an edge) cannot be repaired automatically: {options}"
        )
    } else {
        format!("Options: {options}")
    };
    format!(
        "the mesh is not the closed surface of a solid{}: {}. The volume integral over an \
         open surface depends on where the origin is, so its mass properties are \
         undefined. {hint}",
        after.map(Remedy::after).unwrap_or_default(),
        why.join("; ")
    )
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidMesh(m)
            | Error::Topology(m)
            | Error::InvalidArgument(m)
            | Error::Undefined { reason: m, .. } => f.write_str(m),
            Error::NotASolid { .. }
            | Error::MaterialNeedsUnit { .. }
            | Error::InvalidInertia { .. } => f.write_str(&self.message_with(&|_| None)),
            Error::BadValue { what, value, limit } => {
                write!(f, "{what} must be {limit}, got {value}")
            }
            Error::Format { path, reason } => write!(f, "{path}: {reason}"),
            Error::Io { path, reason, .. } => write!(f, "{path}: {reason}"),
            Error::UnknownOption { key, known } => {
                write!(f, "unknown option '{key}' (known: {})", known.join(", "))
            }
        }
    }
}

impl std::error::Error for Error {}
