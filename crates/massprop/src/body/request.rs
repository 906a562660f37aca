//! One request in, one typed result out: the entry point every binding calls.
//!
//! A [`Request`] says how to read the mesh (unit), what the mass is (density, material or
//! mass; solid, or shell with a thickness or an areal density), which repairs are allowed
//! and which moments to return. [`compute`] validates every value once, checks and
//! prepares the surface once, integrates once and applies units and density last.
//!
//! ```
//! use massprop::body::request::{compute, Request};
//! use massprop::body::materials::Density;
//! let cube = massprop::shapes::box_mesh([5.0; 3], [10.0; 3]); // a 10 mm cube
//! let req = Request {
//!     unit: Some("mm".into()),
//!     density: Density::Named("water".into()),
//!     ..Request::default()
//! };
//! let out = compute(&cube.view(), &req).unwrap();
//! let p = out.properties.unwrap();
//! assert!((p.mass - 1e-3).abs() < 1e-18); // 1 cm³ of water: 1 g, in kg
//! assert!(out.report.unwrap().ok());
//! ```
use crate::body::inertia::MassProperties;
use crate::body::materials::Density;
use crate::body::parts::PartRequest;
use crate::kernels::moments::Moments;
use crate::mesh::storage::Storage;
use crate::mesh::units::LengthUnit;
use crate::mesh::units::UnitChoice;
use crate::mesh::weld::validate_tolerance;
use crate::surface::report::CheckReport;
use crate::surface::solid::SolidOptions;
use crate::{Error, Result};

/// The highest moment order [`compute`] takes.
pub const MAX_ORDER: usize = 40;

/// Where the mass is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mode {
    /// In the volume the surface bounds (uniform density per `L³`).
    #[default]
    Solid,
    /// On the surface, as a thin shell (density per `L²`): open meshes are fine.
    Shell,
}

impl Mode {
    /// Every mode, as [`Mode::name`] spells it.
    pub const ALL: [Mode; 2] = [Mode::Solid, Mode::Shell];

    /// `solid` or `shell`.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Solid => "solid",
            Mode::Shell => "shell",
        }
    }

    /// Parses `solid` or `shell`.
    pub fn parse(name: &str) -> Result<Mode> {
        Mode::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                Error::InvalidArgument(format!("mode must be 'solid' or 'shell', got '{name}'"))
            })
    }
}

/// The point moments are taken about.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum About {
    /// The origin of the mesh frame.
    #[default]
    Origin,
    /// The centroid of the region (central moments).
    Centroid,
    /// A point of the mesh frame, `L`.
    Point([f64; 3]),
}

/// What to compute, and how. `Request::default()` is a checked solid of density 1 in
/// mesh units, properties only.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The mesh's length unit as the caller names it (see [`LengthUnit::parse`]); with
    /// a unit (or [`Request::declared_unit`]) results are SI and densities kg/m³.
    pub unit: Option<String>,
    /// The unit the file declares, used when [`Request::unit`] is `None`.
    pub declared_unit: Option<LengthUnit>,
    /// Mass per `L³` (per result unit³), or a material; ignored when `mass` is given.
    pub density: Density,
    /// The body's mass; the density follows.
    pub mass: Option<f64>,
    /// Solid, or a thin shell.
    pub mode: Mode,
    /// A shell's wall thickness, mesh units: areal density = density × thickness.
    pub thickness: Option<f64>,
    /// A shell's mass per area (per result unit²), instead of a thickness.
    pub areal_density: Option<f64>,
    /// Check the surface and apply the policies of [`crate::surface::solid`]; `false`
    /// integrates as given (the caller vouches for a closed, outward surface).
    pub check: bool,
    /// Repairs: hole closing, convex hull, welding tolerance (mesh units).
    pub solid: SolidOptions,
    /// Return the mass properties (`false`: moments only).
    pub properties: bool,
    /// Also return the moments of every order up to this one (mesh units, unscaled).
    pub order: Option<usize>,
    /// The point those moments are about.
    pub about: About,
    /// The mesh's parts and their densities (see [`crate::body::parts`]); inactive by
    /// default.
    pub parts: PartRequest,
    /// Also certify the properties of a solid ([`MassProperties::error_bounds`]): one
    /// more pass over the faces in double-double. Not for shells or assemblies of
    /// several densities.
    pub error_bounds: bool,
    /// Also measure how far each result of a solid can move when the coordinates are
    /// uncertain by this much ([`MassProperties::input_sensitivity`]).
    pub input_precision: Option<InputPrecision>,
    /// How the file stored the coordinates, used by [`InputPrecision::Stored`].
    pub declared_storage: Option<Storage>,
}

/// The uncertainty of each coordinate the input sensitivity is measured against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InputPrecision {
    /// The precision the file stored them with ([`Request::declared_storage`]).
    Stored,
    /// The precision of this storage ([`crate::mesh::storage::coordinate_precision`]).
    Storage(Storage),
    /// The same uncertainty for every coordinate, `L` (mesh units).
    Absolute(f64),
}

impl Default for Request {
    fn default() -> Self {
        Request {
            unit: None,
            declared_unit: None,
            density: Density::default(),
            mass: None,
            mode: Mode::Solid,
            thickness: None,
            areal_density: None,
            check: true,
            solid: SolidOptions::default(),
            properties: true,
            order: None,
            about: About::Origin,
            parts: PartRequest::default(),
            error_bounds: false,
            input_precision: None,
            declared_storage: None,
        }
    }
}

/// What [`compute`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The mass properties (SI when a unit is known), when asked.
    pub properties: Option<MassProperties>,
    /// The moments when an order was asked: `∫ (x − P)^α dV` (`dA` for a shell) in mesh
    /// units, `P` as [`Request::about`] says.
    pub moments: Option<Moments>,
    /// The check of the input surface (`None` when it was not checked).
    pub report: Option<CheckReport>,
    /// What was assumed or repaired, as sentences (also in the properties).
    pub warnings: Vec<String>,
}

/// The request's values, validated, in the units the result is given in.
#[derive(Clone, Copy)]
pub(crate) struct ResolvedRequest {
    pub(crate) unit: Option<UnitChoice>,
    /// Mesh units to result units.
    pub(crate) scale: f64,
    /// The density applied last: per `L³`, or per `L²` for a shell.
    pub(crate) density: f64,
    /// The shell thickness in result units.
    pub(crate) thickness: Option<f64>,
}

pub(crate) fn resolve(req: &Request) -> Result<ResolvedRequest> {
    let unit = UnitChoice::resolve(req.unit.as_deref(), req.declared_unit)?;
    let scale = unit.map_or(1.0, |u| u.unit.metres());
    let rho = req.density.resolve(unit)?;
    if let Some(m) = req.mass {
        Error::check_positive("mass", m)?;
    }
    for (_, d) in &req.parts.density {
        d.resolve(unit)?;
    }
    validate_tolerance(req.solid.weld_tolerance)?;
    if let Some(n) = req.order {
        if n > MAX_ORDER {
            return Err(Error::InvalidArgument(format!(
                "order {n} is above the supported maximum of {MAX_ORDER}"
            )));
        }
    }
    if let About::Point(p) = req.about {
        if p.iter().any(|x| !x.is_finite()) {
            return Err(Error::InvalidArgument(format!(
                "about point must be 3 finite numbers, got {p:?}"
            )));
        }
    }
    let (density, thickness) = match req.mode {
        Mode::Solid => {
            if req.thickness.is_some() || req.areal_density.is_some() {
                return Err(Error::InvalidArgument(
                    "thickness and areal_density apply to mode='shell' only".into(),
                ));
            }
            (rho, None)
        }
        Mode::Shell => match (req.thickness, req.areal_density) {
            (Some(t), _) => {
                let t = Error::check_positive("thickness", t)? * scale;
                (rho * t, Some(t))
            }
            (None, Some(a)) => (Error::check_positive("areal_density", a)?, None),
            (None, None) if req.mass.is_some() => (1.0, None),
            (None, None) => {
                return Err(Error::InvalidArgument(
                    "shell mode needs thickness= (with density) or areal_density= or mass=".into(),
                ))
            }
        },
    };
    Ok(ResolvedRequest {
        unit,
        scale,
        density,
        thickness,
    })
}

impl Request {
    /// Checks every value of the request as [`compute`] will, before any mesh is read: a
    /// command line refuses a bad flag once, not once per file. A material without a
    /// unit passes, since the file may declare one.
    pub fn validate(&self) -> Result<()> {
        let mut req = self.clone();
        req.declared_unit = req.declared_unit.or(Some(LengthUnit::M));
        resolve(&req).map(|_| ())
    }
}

pub use crate::body::compute::{
    compute, compute_arrays, compute_loaded, compute_loaded_parts, compute_parts,
};
