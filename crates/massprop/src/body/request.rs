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
use crate::body::error_bounds::Reference;
use crate::body::inertia::{overlaps_by_component, MassProperties};
use crate::body::materials::Density;
use crate::body::parts::{integrate_parts, PartProperties, PartRequest};
use crate::body::sensitivity::{input_sensitivity, InputSensitivity};
use crate::kernels::moments::{Moments, Region};
use crate::mesh::storage::{coordinate_precision, Storage};
use crate::mesh::units::LengthUnit;
use crate::mesh::units::UnitChoice;
use crate::mesh::weld::validate_tolerance;
use crate::mesh::{FaceIndex, Mesh, MeshView};
use crate::numeric::accumulate::Sum2;
use crate::surface::report::CheckReport;
use crate::surface::solid::{prepare, SolidOptions};
use crate::surface::topology::check_welded;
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
pub(crate) struct Resolved {
    pub(crate) unit: Option<UnitChoice>,
    /// Mesh units to result units.
    pub(crate) scale: f64,
    /// The density applied last: per `L³`, or per `L²` for a shell.
    density: f64,
    /// The shell thickness in result units.
    thickness: Option<f64>,
}

pub(crate) fn resolve(req: &Request) -> Result<Resolved> {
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
    Ok(Resolved {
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

/// Computes what `req` asks of the solid bounded by `mesh` (or of its surface).
///
/// The surface is checked once; a closed mesh is re-oriented where needed (with
/// warnings), an open one refused with [`Error::NotASolid`] unless a repair is asked.
/// Geometry is integrated per unit density in mesh units; the unit and the density (or
/// mass) are applied last, so they never round the integrated geometry.
pub fn compute<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request) -> Result<Outcome> {
    let r = resolve(req)?;
    run(mesh, req, &r)
}

/// As [`compute`], on flat arrays (`3n` coordinates, `3m` indices): the request is
/// validated before the arrays, and the arrays once.
pub fn compute_arrays<I: FaceIndex>(
    vertices: &[f64],
    faces: &[I],
    req: &Request,
) -> Result<Outcome> {
    let r = resolve(req)?;
    run(&MeshView::new(vertices, faces)?, req, &r)
}

/// As [`compute`], of a mesh read from a file: the file's parts and the unit it
/// declares stand in for the request's when the request gives none (as they do when
/// the mesh is handed over as arrays with its parts and unit).
///
/// ```
/// use massprop::{body::request::compute_loaded, shapes::box_mesh, LengthUnit, Request};
/// let mut part = box_mesh([0.0; 3], [10.0, 20.0, 30.0]); // millimetres, as a 3MF says
/// part.unit = Some(LengthUnit::Mm);
/// let out = compute_loaded(&part, &Request::default()).unwrap();
/// let volume = out.properties.unwrap().volume;
/// assert!((volume - 6e-6).abs() < 1e-20, "{volume}"); // m³
/// ```
pub fn compute_loaded(mesh: &Mesh, req: &Request) -> Result<Outcome> {
    compute(&mesh.try_view()?, &with_file(mesh, req))
}

/// Each part of a loaded mesh on its own, as [`compute_parts`], with what the file
/// declared standing in for the request's (as [`compute_loaded`]).
pub fn compute_loaded_parts(mesh: &Mesh, req: &Request) -> Result<Vec<PartProperties>> {
    compute_parts(&mesh.vertices, &mesh.faces, &with_file(mesh, req))
}

/// The request with the file's parts, unit and storage where it names none.
fn with_file(mesh: &Mesh, req: &Request) -> Request {
    let mut req = req.clone();
    if req.parts.names.is_empty() {
        req.parts.names = mesh.parts.clone();
    }
    req.declared_unit = req.declared_unit.or(mesh.unit);
    req.declared_storage = req.declared_storage.or(mesh.storage);
    req
}

/// Each part of the mesh on its own (see [`crate::body::parts`]), as [`compute`]
/// would list them, on flat arrays: also when the whole has no answer (a part that
/// has none says why).
pub fn compute_parts<I: FaceIndex>(
    vertices: &[f64],
    faces: &[I],
    req: &Request,
) -> Result<Vec<PartProperties>> {
    let r = resolve(req)?;
    let mesh = MeshView::new(vertices, faces)?;
    Ok(integrate_parts(&mesh, req, r.scale, r.unit, false)?.parts)
}

/// The geometry per unit density in mesh units, as the request's mode and policies say.
pub(crate) struct Geometry {
    pub(crate) props: Option<MassProperties>,
    /// The reference integrals the error bounds compare with, when asked for.
    pub(crate) reference: Option<Reference>,
    /// The input sensitivity at unit density in mesh units, with the volume it is
    /// relative to, when asked for.
    pub(crate) sensitivity: Option<(InputSensitivity, f64)>,
    pub(crate) moments: Option<Moments>,
    pub(crate) report: Option<CheckReport>,
    pub(crate) warnings: Vec<String>,
}

fn run<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request, r: &Resolved) -> Result<Outcome> {
    if req.parts.active() {
        return assembly(mesh, req, r);
    }
    run_whole(mesh, req, r)
}

/// The mesh as one surface.
fn run_whole<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request, r: &Resolved) -> Result<Outcome> {
    let checked = req.check || req.solid.hull || req.solid.close_holes;
    let g = match req.mode {
        Mode::Shell => as_given(mesh, req, Region::Surface)?,
        Mode::Solid if checked => prepared(mesh, req)?,
        Mode::Solid => as_given(mesh, req, Region::Solid)?,
    };
    finish(g, req, r)
}

/// An assembly: each part integrated on its own, and the whole composed from them
/// when their densities differ, else integrated as one surface.
fn assembly<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request, r: &Resolved) -> Result<Outcome> {
    let asm = integrate_parts(mesh, req, r.scale, r.unit, true)?;
    let mut out = match asm.whole {
        Some(whole) => {
            if req.order.is_some() {
                return Err(Error::InvalidArgument(
                    "moments are per unit density: with densities per part, ask them of \
                     each part"
                        .into(),
                ));
            }
            let report = check_welded(mesh, req.solid.weld_tolerance);
            let mut whole = whole;
            whole
                .warnings
                .extend(crate::surface::solid::touching(&report));
            Outcome {
                warnings: whole.warnings.clone(),
                report: Some(report),
                properties: req.properties.then_some(whole),
                moments: None,
            }
        }
        None => {
            let common = Resolved {
                density: match (req.mode, asm.common_density) {
                    (Mode::Solid, Some(d)) => d,
                    _ => r.density,
                },
                ..*r
            };
            let mut out = run_whole(mesh, req, &common)?;
            if let Some(p) = out.properties.as_mut() {
                p.warnings.extend(asm.overlaps.iter().cloned());
            }
            out.warnings.extend(asm.overlaps);
            out
        }
    };
    if let Some(p) = out.properties.as_mut() {
        let mut parts = asm.parts;
        if req.mass.is_some() || req.mode == Mode::Shell {
            // one density for all: the one the whole ended with
            for part in parts.iter_mut() {
                if let Ok(q) = part.properties.as_mut() {
                    *q = q.scaled_density(p.density);
                }
            }
        }
        p.parts = parts;
    }
    Ok(out)
}

/// The mesh integrated as given: a shell (checked only to report on), or a solid the
/// caller vouches for.
fn as_given<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    req: &Request,
    region: Region,
) -> Result<Geometry> {
    let shell = region == Region::Surface;
    let props = req
        .properties
        .then(|| {
            if shell {
                MassProperties::of_shell(mesh, 1.0)
            } else {
                MassProperties::from_mesh_unchecked(mesh, 1.0)
            }
        })
        .transpose()?;
    let sensitivity = match (&props, shell) {
        (Some(p), false) => sensitivity(mesh, req, p.volume)?,
        _ => None,
    };
    Ok(Geometry {
        sensitivity,
        reference: (req.error_bounds && !shell && req.properties)
            .then(|| Reference::of(mesh, false)),
        report: shell.then(|| check_welded(mesh, req.solid.weld_tolerance)),
        props,
        moments: req
            .order
            .map(|n| Moments::of_mesh(mesh, n, region))
            .transpose()?,
        warnings: Vec::new(),
    })
}

/// A solid under the surface policies: checked and prepared once, then integrated.
fn prepared<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request) -> Result<Geometry> {
    let prep = prepare(mesh, &req.solid)?;
    let mut props = req
        .properties
        .then(|| MassProperties::of_prepared(mesh, &prep, 1.0))
        .transpose()?;
    // an assembly names its overlapping parts itself
    let overlaps = if req.parts.active() {
        Vec::new()
    } else {
        overlaps_by_component(&prep)
    };
    if let Some(p) = props.as_mut() {
        p.warnings.extend(overlaps.iter().cloned());
    }
    // the same surface as the properties: the repaired copy, or the input (turned over)
    let moments = match (req.order, &prep.mesh) {
        (None, _) => None,
        (Some(n), Some(fixed)) => Some(Moments::of_mesh(&fixed.try_view()?, n, Region::Solid)?),
        (Some(n), None) => {
            let m = Moments::of_mesh(mesh, n, Region::Solid)?;
            Some(if prep.negate { m.flipped() } else { m })
        }
    };
    let reference = match (req.error_bounds && req.properties, &prep.mesh) {
        (false, _) => None,
        (true, Some(fixed)) => Some(Reference::of(&fixed.try_view()?, false)),
        (true, None) => Some(Reference::of(mesh, prep.negate)),
    };
    let sensitivity = match (&props, &prep.mesh, req.input_precision) {
        (_, _, None) | (None, _, _) => None,
        (Some(_), Some(_), Some(_)) => {
            return Err(Error::InvalidArgument(
                "the input sensitivity is measured on the surface as stored; this one was \
                 repaired (holes closed or hull taken), and its new vertices were not stored"
                    .into(),
            ))
        }
        (Some(p), None, Some(_)) if prep.negate => {
            sensitivity(&mesh.to_mesh().flipped().try_view()?, req, p.volume)?
        }
        (Some(p), None, Some(_)) => sensitivity(mesh, req, p.volume)?,
    };
    let mut warnings = prep.warnings;
    warnings.extend(overlaps);
    Ok(Geometry {
        sensitivity,
        reference,
        props,
        moments,
        report: Some(prep.report),
        warnings,
    })
}

/// The input sensitivity of the solid `mesh` (of mesh-unit volume `volume`), when the
/// request asks for it.
fn sensitivity<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    req: &Request,
    volume: f64,
) -> Result<Option<(InputSensitivity, f64)>> {
    let storage = match req.input_precision {
        None => return Ok(None),
        Some(InputPrecision::Absolute(d)) => {
            Error::check_positive("input precision", d)?;
            let mut s = input_sensitivity(mesh, &vec![d; mesh.vertices().len()])?;
            s.storage = None;
            return Ok(Some((s, volume)));
        }
        Some(InputPrecision::Storage(s)) => s,
        Some(InputPrecision::Stored) => match req.declared_storage {
            Some(s) => s,
            None => {
                return Err(Error::InvalidArgument(
                    "the precision the coordinates were stored with is known only for a \
                     mesh read from a file: give it (\"float32\", \"float64\", \"text\" or \
                     an uncertainty in mesh units)"
                        .into(),
                ))
            }
        },
    };
    let mut s = input_sensitivity(mesh, &coordinate_precision(mesh.vertices(), storage))?;
    s.storage = Some(storage);
    Ok(Some((s, volume)))
}

/// Units, density or mass applied last, and the moments moved to their point.
pub(crate) fn finish(g: Geometry, req: &Request, r: &Resolved) -> Result<Outcome> {
    let mut properties = g.props.map(|p| in_result_units(p, req, r)).transpose()?;
    if let (Some(p), Some(reference)) = (properties.as_mut(), &g.reference) {
        let scale = r.unit.map_or(Sum2::new(1.0), |u| u.unit.metres_exact());
        p.error_bounds = reference.bounds(p, scale, req.mass);
    }
    if let (Some(p), Some((s, volume))) = (properties.as_mut(), &g.sensitivity) {
        p.input_sensitivity =
            Some(s.in_units(r.scale, p.density, req.mass.is_some(), *volume, &p.inertia));
    }
    let moments = g
        .moments
        .map(|m| match req.about {
            About::Origin => Ok(m.about_point([0.0; 3])),
            About::Centroid => m.central(),
            About::Point(p) => Ok(m.about_point(p)),
        })
        .transpose()?;
    Ok(Outcome {
        properties,
        moments,
        report: g.report,
        warnings: g.warnings,
    })
}

/// The properties per unit density in mesh units, in the request's units, density
/// (or mass) and thickness. The order of the operations is the one every earlier
/// release used (scale, density, then mass), so the bits are too.
fn in_result_units(p: MassProperties, req: &Request, r: &Resolved) -> Result<MassProperties> {
    let p = if r.scale == 1.0 { p } else { p.scaled(r.scale) };
    let mut p = p.scaled_density(r.density);
    p.unit = r.unit;
    if let Some(t) = r.thickness {
        p = p.with_thickness(t);
    }
    match req.mass {
        Some(m) => p.with_fresh_frame().with_mass(m),
        None => Ok(p),
    }
}
