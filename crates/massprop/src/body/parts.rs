//! Assemblies: the parts of a mesh, each with its own density (or known mass), and the
//! whole composed from them exactly.
//!
//! The parts are the file's (OBJ objects and groups, PLY colours, glTF nodes, 3MF
//! objects, STL solids: [`crate::Part`] face ranges), else the solid bodies the surface
//! splits into (`body 0`, `body 1`..., see [`crate::surface::orient::body_labels`]).
//! Each part is checked and integrated on its own, under the request's policies. When
//! the parts share one density the whole is the mesh integrated as one surface, as
//! without parts. When they do not, the whole is the sum of the parts' moments about
//! one origin near them, each weighted by its density, in double-double: the same
//! precision promise as one body, wherever the assembly sits.
use crate::body::given::GivenMoments;
use crate::body::inertia::{from_moments, overlaps_by_component, MassProperties};
use crate::body::materials::Density;
use crate::body::request::{Mode, Request};
use crate::kernels::low_order::low_order_sums;
use crate::kernels::moments::{Moments, Region};
use crate::mesh::units::UnitChoice;
use crate::mesh::{frame, FaceIndex, MeshView, Part};
use crate::numeric::accumulate::Sum2;
use crate::surface::copies::exact_copies;
use crate::surface::orient::body_labels;
use crate::surface::solid::{overlap_warning, prepare, Prepared};
use crate::{Error, Mesh, Result};

/// What a request says about the mesh's parts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PartRequest {
    /// The mesh's named parts (face ranges, as a reader gives them); empty: the solid
    /// bodies its surface splits into.
    pub names: Vec<Part>,
    /// Densities by part name: a number per result unit³ (kg/m³ with a unit), or a
    /// material.
    pub density: Vec<(String, Density)>,
    /// Known masses by part name (kg with a unit); the part's density follows.
    pub mass: Vec<(String, f64)>,
    /// Parts named in neither list take [`Request::density`]; `false`: every part
    /// must be named.
    pub default: bool,
    /// Return each part's properties, also when they share one density.
    pub list: bool,
    /// Moments of order ≤ 2 of some parts from another source (a B-rep), by name: they
    /// take the place of the meshes' (see [`crate::body::given`]), and the whole is
    /// composed from the parts.
    pub given: Vec<GivenMoments>,
}

impl PartRequest {
    /// Whether the request is about parts at all.
    pub fn active(&self) -> bool {
        self.list || self.per_part() || !self.given.is_empty()
    }

    /// Whether the parts may have different densities.
    pub(crate) fn per_part(&self) -> bool {
        !self.density.is_empty() || !self.mass.is_empty()
    }
}

/// One part of an assembly, as integrated on its own.
#[derive(Debug, Clone, PartialEq)]
pub struct PartProperties {
    /// The part's name in the file, or `body k`.
    pub name: String,
    /// Its faces.
    pub faces: usize,
    /// Its surface on its own is a closed cycle (see [`crate::CheckReport::closed`]).
    pub closed: bool,
    /// Lowest and highest corner of its bounding box, mesh frame, result units.
    pub bounds: ([f64; 3], [f64; 3]),
    /// The material its density came from, when it was given by name.
    pub material: Option<String>,
    /// Its properties in the result's units, or why it has none.
    pub properties: std::result::Result<MassProperties, String>,
    /// The other parts whose volumes overlap this one's (the shared volume counts
    /// twice), by their index in the same list, ascending: the full list the one
    /// bounded overlap warning summarises.
    pub overlaps: Vec<usize>,
}

/// A part's faces and its density, before integration.
struct Spec {
    name: String,
    faces: Vec<usize>,
    /// Per result unit³; `None` when its mass is given instead.
    density: Option<f64>,
    mass: Option<f64>,
    material: Option<String>,
}

/// A part integrated per unit density in mesh units, ready for its density.
struct Integrated {
    unit_props: MassProperties,
    /// Its oriented (and repaired) surface's moments of order ≤ 3 about the common
    /// origin, per unit density.
    sums: Vec<Sum2>,
    area: f64,
    surface: Mesh,
    /// Its components whose volumes overlap, by number within the part.
    inner_overlaps: Vec<[usize; 2]>,
}

/// The parts of an assembly, integrated.
pub(crate) struct Assembly {
    /// Each part on its own, in result units.
    pub parts: Vec<PartProperties>,
    /// The whole, when the parts' densities differ (in result units); `None`: they
    /// share one density, and the whole is the mesh integrated as one surface.
    pub whole: Option<MassProperties>,
    /// Parts whose volumes overlap, as warnings.
    pub overlaps: Vec<String>,
    /// The density the parts share, per result unit³, when they do.
    pub common_density: Option<f64>,
}

/// The parts as [`PartRequest::names`] says, each checked and integrated on its own
/// under `req`'s policies and densities (`scale`: mesh units to result units, `unit`
/// the result's unit); and, when `whole` asks, the whole when their densities differ.
pub(crate) fn integrate_parts<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    req: &Request,
    scale: f64,
    unit: Option<UnitChoice>,
    whole: bool,
) -> Result<Assembly> {
    if req.solid.hull && req.parts.per_part() {
        return Err(Error::InvalidArgument(
            "densities per part do not apply to the convex hull of the whole mesh".into(),
        ));
    }
    if req.mode == Mode::Shell && req.parts.per_part() {
        return Err(Error::InvalidArgument(
            "densities per part apply to solids; a shell takes one areal density".into(),
        ));
    }
    if !req.parts.given.is_empty() && (req.solid.hull || req.mode == Mode::Shell) {
        return Err(Error::InvalidArgument(format!(
            "the moments from {} are the solid's: the {} is the mesh's alone",
            req.parts.given[0].source,
            if req.solid.hull {
                "convex hull"
            } else {
                "shell"
            }
        )));
    }
    let specs = assign(split(mesh, req)?, req, unit)?;
    let given = given_by_part(&specs, &req.parts.given)?;
    let o = frame::local_origin(mesh);
    let mut parts = Vec::with_capacity(specs.len());
    let mut integrated = Vec::with_capacity(specs.len());
    for (spec, given) in specs.iter().zip(&given) {
        let own = compact(mesh, &spec.faces);
        let v = own.try_view()?;
        let (lo, hi) = v.bounds();
        let (closed, result) = integrate_one(&v, req, o);
        let result = result.map(|i| match given {
            Some(g) => i.with_given(g, o),
            None => i,
        });
        let properties = result.and_then(|i| {
            let p = in_units(&i.unit_props, scale, spec, unit)?;
            integrated.push((parts.len(), i));
            Ok(p)
        });
        parts.push(PartProperties {
            name: spec.name.clone(),
            faces: spec.faces.len(),
            closed,
            bounds: (lo.map(|x| x * scale), hi.map(|x| x * scale)),
            material: spec.material.clone(),
            properties: properties.map_err(|e| e.to_string()),
            overlaps: Vec::new(),
        });
    }
    let overlaps = overlap_warnings(&mut parts, &integrated);
    // given moments are not the mesh's: the whole is theirs, composed
    let uniform = req.parts.mass.is_empty()
        && req.parts.given.is_empty()
        && specs.windows(2).all(|w| w[0].density == w[1].density);
    if uniform || !whole {
        let common_density = specs.first().and_then(|s| s.density);
        return Ok(Assembly {
            parts,
            whole: None,
            overlaps,
            common_density,
        });
    }
    let mut whole = compose(&parts, &integrated, &specs, o, scale, overlaps)?;
    whole.unit = unit;
    Ok(Assembly {
        parts,
        whole: Some(whole),
        overlaps: Vec::new(),
        common_density: None,
    })
}

/// The parts of the mesh: its named ranges (and the faces none covers), or its bodies.
fn split<I: FaceIndex>(mesh: &MeshView<'_, I>, req: &Request) -> Result<Vec<(String, Vec<usize>)>> {
    let m = mesh.face_count();
    if req.parts.names.is_empty() {
        let (labels, n) = body_labels(mesh, req.solid.weld_tolerance);
        let mut bodies = vec![Vec::new(); n];
        for (f, &l) in labels.iter().enumerate() {
            bodies[l as usize].push(f);
        }
        return Ok(bodies
            .into_iter()
            .enumerate()
            .map(|(k, faces)| (format!("body {k}"), faces))
            .collect());
    }
    let mut covered = vec![false; m];
    let mut out = Vec::new();
    for p in &req.parts.names {
        if p.faces.end > m || p.faces.start > p.faces.end {
            return Err(Error::InvalidArgument(format!(
                "part '{}' covers faces {:?} but the mesh has {m}",
                p.name, p.faces
            )));
        }
        p.faces.clone().for_each(|f| covered[f] = true);
        if !p.faces.is_empty() {
            out.push((p.name.clone(), p.faces.clone().collect()));
        }
    }
    let rest: Vec<usize> = (0..m).filter(|&f| !covered[f]).collect();
    if !rest.is_empty() {
        out.push(("(no part)".to_string(), rest));
    }
    Ok(out)
}

/// Each part's density or mass, every name checked against the parts.
fn assign(
    parts: Vec<(String, Vec<usize>)>,
    req: &Request,
    unit: Option<UnitChoice>,
) -> Result<Vec<Spec>> {
    let names: Vec<&str> = parts.iter().map(|(n, _)| n.as_str()).collect();
    let listed = || {
        let mut shown: Vec<String> = names.iter().take(20).map(|n| format!("'{n}'")).collect();
        if names.len() > 20 {
            shown.push(format!("and {} more", names.len() - 20));
        }
        shown.join(", ")
    };
    let given = req.parts.density.iter().map(|(n, _)| n);
    for name in given.chain(req.parts.mass.iter().map(|(n, _)| n)) {
        if !names.contains(&name.as_str()) {
            return Err(Error::InvalidArgument(format!(
                "no part is named '{name}'; the parts are {}",
                listed()
            )));
        }
    }
    if let Some((name, _)) = req
        .parts
        .mass
        .iter()
        .find(|(n, _)| req.parts.density.iter().any(|(d, _)| d == n))
    {
        return Err(Error::InvalidArgument(format!(
            "part '{name}' is given both a density and a mass; give one"
        )));
    }
    if req.mass.is_some() && req.parts.per_part() {
        return Err(Error::InvalidArgument(
            "mass= sets the whole body's mass; with densities per part, give the parts' \
             masses instead"
                .into(),
        ));
    }
    let mut missing = Vec::new();
    let mut specs = Vec::with_capacity(parts.len());
    for (name, faces) in parts {
        let mass = req
            .parts
            .mass
            .iter()
            .find(|(n, _)| *n == name)
            .map(|&(_, m)| m);
        if let Some(m) = mass.filter(|m| !(m.is_finite() && *m > 0.0)) {
            return Err(Error::InvalidArgument(format!(
                "the mass of part '{name}' must be positive and finite, got {m}"
            )));
        }
        let named = req.parts.density.iter().find(|(n, _)| *n == name);
        let density = match (mass, named) {
            (Some(_), _) => None,
            (None, Some((_, d))) => Some(d),
            (None, None) if req.parts.default || !req.parts.per_part() => Some(&req.density),
            (None, None) => {
                missing.push(format!("'{name}'"));
                None
            }
        };
        let material = density.and_then(material_name);
        let density = density.map(|d| d.resolve(unit)).transpose()?;
        specs.push(Spec {
            name,
            faces,
            density,
            mass,
            material,
        });
    }
    if !missing.is_empty() {
        return Err(Error::InvalidArgument(format!(
            "no density for part{} {}: name each part, or give a default density",
            if missing.len() == 1 { "" } else { "s" },
            missing.join(", ")
        )));
    }
    Ok(specs)
}

/// Each part's given moments, when it has some; every name checked against the parts.
fn given_by_part<'a>(
    specs: &[Spec],
    given: &'a [GivenMoments],
) -> Result<Vec<Option<&'a GivenMoments>>> {
    for g in given {
        g.validate()?;
        let named = specs.iter().filter(|s| s.name == g.name).count();
        if named != 1 || given.iter().filter(|h| h.name == g.name).count() > 1 {
            return Err(Error::InvalidArgument(format!(
                "moments are given for part '{}', but {}",
                g.name,
                match named {
                    0 => "no part has that name".to_string(),
                    1 => "more than once".to_string(),
                    n => format!("{n} parts have that name"),
                }
            )));
        }
    }
    Ok(specs
        .iter()
        .map(|s| given.iter().find(|g| g.name == s.name))
        .collect())
}

/// The material a density names, if it is a name and not a number.
fn material_name(d: &Density) -> Option<String> {
    match d {
        Density::Named(text) if text.trim().parse::<f64>().is_err() => Some(text.clone()),
        _ => None,
    }
}

/// The part as a mesh of its own: its faces, and only the vertices they use (in order
/// of first use, so the part does not carry the whole assembly's vertices).
fn compact<I: FaceIndex>(mesh: &MeshView<'_, I>, faces: &[usize]) -> Mesh {
    let mut new_index = std::collections::HashMap::new();
    let mut out = Mesh::default();
    for &f in faces {
        for i in mesh.face(f) {
            let k = *new_index.entry(i).or_insert_with(|| {
                out.vertices.extend(mesh.vertex(i));
                (out.vertices.len() / 3 - 1) as u32
            });
            out.faces.push(k);
        }
    }
    out
}

/// Checks and integrates one part per unit density; says whether it is closed.
fn integrate_one(
    part: &MeshView<'_, u32>,
    req: &Request,
    o: [f64; 3],
) -> (bool, Result<Integrated>) {
    if req.mode == Mode::Shell {
        let r = crate::surface::topology::check_welded(part, req.solid.weld_tolerance);
        let result = MassProperties::of_shell(part, 1.0).map(|p| Integrated {
            area: p.area,
            unit_props: p,
            sums: Vec::new(),
            surface: Mesh::default(),
            inner_overlaps: Vec::new(),
        });
        return (r.closed, result);
    }
    let prep = match prepare(part, &req.solid) {
        Ok(prep) => prep,
        Err(e) => {
            let closed = match &e {
                Error::NotASolid { report, .. } | Error::Undefined { report, .. } => report.closed,
                _ => false,
            };
            return (closed, Err(e));
        }
    };
    let closed = prep.report.closed;
    (closed, integrate_prepared(part, &prep, o))
}

impl Integrated {
    /// The part with moments of order ≤ 2 from another source in place of its mesh's.
    fn with_given(mut self, g: &GivenMoments, o: [f64; 3]) -> Integrated {
        self.unit_props = g.properties(&self.unit_props);
        g.replace_sums(&mut self.sums, o, &self.unit_props.central_third);
        self.area = g.area;
        self
    }
}

fn integrate_prepared(
    part: &MeshView<'_, u32>,
    prep: &Prepared,
    o: [f64; 3],
) -> Result<Integrated> {
    let mut unit_props = MassProperties::of_prepared(part, prep, 1.0)?;
    unit_props.warnings.extend(overlaps_by_component(prep));
    let surface = prep.surface(part);
    let low = low_order_sums(&surface.try_view()?, o);
    Ok(Integrated {
        unit_props,
        sums: low.moments.to_vec(),
        area: low.area.value(),
        surface,
        inner_overlaps: prep.overlaps.iter().map(|o| o.map(|(i, _)| i)).collect(),
    })
}

/// A part's properties in result units with its density or mass.
fn in_units(
    p: &MassProperties,
    scale: f64,
    spec: &Spec,
    unit: Option<UnitChoice>,
) -> Result<MassProperties> {
    let p = if scale == 1.0 {
        p.clone()
    } else {
        p.scaled(scale)
    };
    let mut p = match (spec.density, spec.mass) {
        (_, Some(m)) => p.with_fresh_frame().with_mass(m)?,
        (Some(d), None) => p.scaled_density(d),
        (None, None) => p,
    };
    p.unit = unit;
    Ok(p)
}

/// More winding-number terms than this and overlaps between parts are not tested.
pub(crate) const MAX_OVERLAP_WORK: usize = 400_000_000;

/// Warnings for parts whose volumes overlap (the overlap counts twice).
fn overlap_warnings(
    parts: &mut [PartProperties],
    integrated: &[(usize, Integrated)],
) -> Vec<String> {
    let meets = |a: &PartProperties, b: &PartProperties| {
        (0..3).all(|k| a.bounds.0[k] < b.bounds.1[k] && b.bounds.0[k] < a.bounds.1[k])
    };
    type Numbered = (usize, Integrated);
    let boxes: Vec<_> = integrated.iter().map(|(i, _)| parts[*i].bounds).collect();
    // exact copies overlap their first entirely; only the firsts are compared pairwise
    let repeats = exact_copies(&boxes, |x| triangles(&integrated[x].1.surface));
    let copies: Vec<[usize; 2]> = repeats
        .pairs()
        .filter(|&(first, _)| !integrated[first].1.sums.is_empty())
        .map(|(first, x)| [integrated[first].0, integrated[x].0])
        .collect();
    let pairs: Vec<(&Numbered, &Numbered)> =
        crate::surface::boxes::meeting_pairs(&repeats.firsts_only(&boxes))
            .into_iter()
            .map(|(x, y)| (&integrated[x], &integrated[y]))
            .filter(|((i, a), (j, _))| !a.sums.is_empty() && meets(&parts[*i], &parts[*j]))
            .collect();
    // each probe point is a pass over the other part's faces: bound the work as the
    // nesting analysis does, and say so when it is skipped
    let faces = |m: &Mesh| m.faces.len() / 3;
    let work: usize = pairs
        .iter()
        .map(|((_, a), (_, b))| 32 * (faces(&a.surface) + faces(&b.surface)))
        .sum();
    if work > MAX_OVERLAP_WORK {
        return vec![format!(
            "{} pairs of parts have overlapping bounding boxes, too many to test whether \
             their volumes overlap",
            pairs.len()
        )];
    }
    let mut overlapping: Vec<[usize; 2]> = pairs
        .into_iter()
        .filter(|((_, a), (_, b))| surfaces_overlap(&a.surface, &b.surface))
        .map(|((i, _), (j, _))| [*i, *j])
        .chain(copies)
        .collect();
    overlapping.sort_unstable();
    record_overlaps(parts, &overlapping);
    let mut overlapping: Vec<[String; 2]> = overlapping
        .into_iter()
        .map(|pair| pair.map(|k| format!("part '{}'", parts[k].name)))
        .collect();
    // and the components that overlap inside one part
    for (i, a) in integrated {
        let name = &parts[*i].name;
        overlapping.extend(
            a.inner_overlaps
                .iter()
                .map(|pair| pair.map(|c| format!("part '{name}' component {c}"))),
        );
    }
    overlap_warning(&overlapping).into_iter().collect()
}

/// Each part's list of the parts it overlaps, from the pairs (ascending, no repeats).
pub(crate) fn record_overlaps(parts: &mut [PartProperties], pairs: &[[usize; 2]]) {
    for &[a, b] in pairs {
        parts[a].overlaps.push(b);
        parts[b].overlaps.push(a);
    }
    for p in parts.iter_mut() {
        p.overlaps.sort_unstable();
        p.overlaps.dedup();
    }
}

/// The triangles of a mesh.
fn triangles(m: &Mesh) -> impl ExactSizeIterator<Item = [[f64; 3]; 3]> + '_ {
    let v = &m.vertices;
    m.faces
        .chunks_exact(3)
        .map(move |t| std::array::from_fn(|c| std::array::from_fn(|k| v[3 * t[c] as usize + k])))
}

/// Whether two closed, outward surfaces enclose volume in common.
pub(crate) fn surfaces_overlap(a: &Mesh, b: &Mesh) -> bool {
    let both = Mesh::joined(&[a, b]);
    let Ok(v) = both.try_view() else {
        return false;
    };
    let na = (a.faces.len() / 3) as u32;
    let fa: Vec<u32> = (0..na).collect();
    let fb: Vec<u32> = (na..v.face_count() as u32).collect();
    let flip = vec![false; v.face_count()];
    crate::surface::winding::volumes_overlap(&v, &fa, &fb, &flip, 8)
}

/// The whole from parts of different densities: the parts' moments about `o`, each
/// times its density, summed in double-double, then the one-body formulas.
fn compose(
    parts: &[PartProperties],
    integrated: &[(usize, Integrated)],
    specs: &[Spec],
    o: [f64; 3],
    scale: f64,
    overlaps: Vec<String>,
) -> Result<MassProperties> {
    if let Some(bad) = parts.iter().find(|p| p.properties.is_err()) {
        let why = bad.properties.as_ref().err().cloned().unwrap_or_default();
        return Err(Error::InvalidArgument(format!(
            "part '{}' cannot have a density of its own: {why}",
            bad.name
        )));
    }
    let mut values = vec![Sum2::default(); integrated[0].1.sums.len()];
    let (mut volume, mut area) = (Sum2::default(), 0.0);
    let mut warnings = Vec::new();
    for (i, part) in integrated {
        // the density per result unit³, applied to mesh-unit geometry: the result's
        // scaling turns the sum into result units (see `MassProperties::scaled`)
        let props = parts[*i]
            .properties
            .as_ref()
            .map_err(|e| Error::InvalidArgument(e.clone()))?;
        let rho = props.density;
        for (t, s) in values.iter_mut().zip(&part.sums) {
            t.merge(s.mul_f64(rho));
        }
        volume.add(part.unit_props.volume);
        area += part.area;
        let name = &specs[*i].name;
        warnings.extend(props.warnings.iter().map(|w| format!("part '{name}': {w}")));
    }
    warnings.extend(overlaps);
    let moments = Moments::from_parts(3, o, Region::Solid, values);
    let mut p = from_moments(&moments, area, 1.0, warnings)?;
    let volume = volume.value();
    let mean = p.mass / volume;
    p.volume = volume;
    p.density = mean;
    p.central_third = p.central_third.map(|x| x / mean);
    let p = p.with_fresh_frame();
    Ok(if scale == 1.0 { p } else { p.scaled(scale) })
}
