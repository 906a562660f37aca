//! The computation a [`Request`] asks for: resolved once, the surface checked and
//! prepared once, integrated once per unit density in mesh units, then the units and
//! the density (or mass) applied last (`outcome_in_result_units`). The entry points
//! are re-exported by [`crate::body::request`].

use crate::body::error_bounds::Reference;
use crate::body::inertia::{overlaps_by_component, MassProperties};
use crate::body::parts::{integrate_parts, PartProperties};
use crate::body::request::{
    resolve, About, InputPrecision, Mode, Outcome, Request, ResolvedRequest,
};
use crate::body::sensitivity::{input_sensitivity, InputSensitivity};
use crate::kernels::moments::{Moments, Region};
use crate::mesh::storage::coordinate_precision;
use crate::mesh::{FaceIndex, Mesh, MeshView};
use crate::numeric::accumulate::Sum2;
use crate::surface::report::CheckReport;
use crate::surface::solid::prepare;
use crate::surface::topology::check_welded;
use crate::{Error, Result};

/// Computes what `req` asks of the solid bounded by `mesh` (or of its surface).
///
/// The surface is checked once; a closed mesh is re-oriented where needed (with
/// warnings), an open one refused with [`Error::NotASolid`] unless a repair is asked.
/// UnitGeometry is integrated per unit density in mesh units; the unit and the density (or
/// mass) are applied last, so they never round the integrated geometry.
pub fn compute<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request) -> Result<Outcome> {
    let r = resolve(req)?;
    integrate_request(mesh, req, &r)
}

/// As [`compute`], on flat arrays (`3n` coordinates, `3m` indices): the request is
/// validated before the arrays, and the arrays once.
pub fn compute_arrays<I: FaceIndex>(
    vertices: &[f64],
    faces: &[I],
    req: &Request,
) -> Result<Outcome> {
    let r = resolve(req)?;
    integrate_request(&MeshView::new(vertices, faces)?, req, &r)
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
pub(crate) struct UnitGeometry {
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

fn integrate_request<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    req: &Request,
    r: &ResolvedRequest,
) -> Result<Outcome> {
    if req.parts.active() {
        return integrate_assembly(mesh, req, r);
    }
    integrate_one_surface(mesh, req, r)
}

/// The mesh as one surface.
fn integrate_one_surface<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    req: &Request,
    r: &ResolvedRequest,
) -> Result<Outcome> {
    let checked = req.check || req.solid.hull || req.solid.close_holes;
    let g = match req.mode {
        Mode::Shell => integrate_as_given(mesh, req, Region::Surface)?,
        Mode::Solid if checked => integrate_prepared(mesh, req)?,
        Mode::Solid => integrate_as_given(mesh, req, Region::Solid)?,
    };
    outcome_in_result_units(g, req, r)
}

/// An assembly: each part integrated on its own, and the whole composed from them
/// when their densities differ, else integrated as one surface.
fn integrate_assembly<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    req: &Request,
    r: &ResolvedRequest,
) -> Result<Outcome> {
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
            let mut whole = match req.mass {
                // one mass for the whole (parts composed for their given moments)
                Some(m) => whole.with_fresh_frame().with_mass(m)?,
                None => whole,
            };
            whole
                .warnings
                .extend(crate::surface::solid::touching(&report));
            if let Some(g) = req.parts.given.first() {
                // said once for the whole, so that every output (text, JSON, batch
                // records) says where its figures come from
                whole.warnings.push(format!(
                    "volume, area, centre of mass and inertia are {}'s ({} of {} parts); the \
                     mesh's third moments fix the principal axes' signs",
                    g.source,
                    req.parts.given.len(),
                    asm.parts.len()
                ));
            }
            Outcome {
                warnings: whole.warnings.clone(),
                report: Some(report),
                properties: req.properties.then_some(whole),
                moments: None,
            }
        }
        None => {
            let common = ResolvedRequest {
                density: match (req.mode, asm.common_density) {
                    (Mode::Solid, Some(d)) => d,
                    _ => r.density,
                },
                ..*r
            };
            let mut out = integrate_one_surface(mesh, req, &common)?;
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
        // parts active only for their given moments are not listed unless asked
        if req.parts.list || req.parts.per_part() {
            p.parts = parts;
        }
    }
    Ok(out)
}

/// The mesh integrated as given: a shell (checked only to report on), or a solid the
/// caller vouches for.
fn integrate_as_given<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    req: &Request,
    region: Region,
) -> Result<UnitGeometry> {
    let shell = region == Region::Surface;
    // made once: the bounds' reference is also a thin body's integral
    let reference =
        (req.error_bounds && !shell && req.properties).then(|| Reference::of(mesh, false));
    let props = req
        .properties
        .then(|| {
            if shell {
                MassProperties::of_shell(mesh, 1.0)
            } else {
                MassProperties::from_mesh_unchecked_with(mesh, 1.0, reference.as_ref())
            }
        })
        .transpose()?;
    let sensitivity = match (&props, shell) {
        (Some(p), false) => sensitivity(mesh, req, p.volume)?,
        _ => None,
    };
    Ok(UnitGeometry {
        sensitivity,
        reference,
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
fn integrate_prepared<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request) -> Result<UnitGeometry> {
    let prep = prepare(mesh, &req.solid)?;
    // the surface the properties integrate, made once (see `integrate_as_given`)
    let reference = match (req.error_bounds && req.properties, &prep.mesh) {
        (false, _) => None,
        (true, Some(fixed)) => Some(Reference::of(&fixed.try_view()?, false)),
        (true, None) => Some(Reference::of(mesh, prep.negate)),
    };
    let mut props = req
        .properties
        .then(|| MassProperties::of_prepared_with(mesh, &prep, 1.0, reference.as_ref()))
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
    Ok(UnitGeometry {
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
pub(crate) fn outcome_in_result_units(
    g: UnitGeometry,
    req: &Request,
    r: &ResolvedRequest,
) -> Result<Outcome> {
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
fn in_result_units(
    p: MassProperties,
    req: &Request,
    r: &ResolvedRequest,
) -> Result<MassProperties> {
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
