//! The policies that turn a real mesh into the boundary of a solid, or refuse it.
//!
//! * A closed cycle (every edge run as often one way as the other), outward:
//!   integrated as given. Parts touching along edges (non-manifold edges) or at
//!   vertices are fine; a warning says where they touch.
//! * Every edge with an even number of faces, but inside out, or with faces wound
//!   against their neighbours, or with some components inside out: re-oriented
//!   component by component (see [`crate::surface::orient`]; touching parts are split
//!   apart first, [`crate::surface::pairing`]), keeping cavities, with a warning for
//!   each change.
//! * With holes: refused, unless [`SolidOptions::close_holes`] asks for each boundary
//!   loop to be closed by a fan around its centroid ([`crate::surface::holes`]).
//! * Fins (an odd number of faces on an edge), one-sided surfaces: refused.
//! * [`SolidOptions::hull`]: the convex hull of the vertices instead, whatever the mesh.
//!
//! A refusal is [`Error::NotASolid`]: the check report and the remedies.
use crate::error::Remedy;
use crate::mesh::{FaceIndex, MeshView};
use crate::surface::half_edges::HalfEdges;
use crate::surface::holes::close_holes;
use crate::surface::hull::convex_hull;
use crate::surface::orient::orient;
use crate::surface::pairing::unbalanced_after;
use crate::surface::topology::{
    check_edges, check_keeping_edges, validate_tolerance, CheckReport, Edges,
};
use crate::{Error, Mesh, Result};

/// How a mesh that is not a perfect closed outward surface is handled.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SolidOptions {
    /// Vertices closer than this (mesh units) count as one for the topology checks
    /// (`0`: exactly equal positions only). The integrated geometry is never moved.
    pub weld_tolerance: f64,
    /// Close each hole by a fan of triangles around its centroid.
    pub close_holes: bool,
    /// Use the convex hull of the vertices.
    pub hull: bool,
}

/// What was done to the mesh before it was integrated.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Repairs {
    /// Holes closed by [`SolidOptions::close_holes`].
    pub holes_closed: usize,
    /// Faces added to close them.
    pub faces_added: usize,
    /// Area added to close them, mesh units².
    pub area_added: f64,
    /// Faces reversed to agree with their neighbours.
    pub faces_reoriented: usize,
    /// Components turned over as a whole (inside out).
    pub components_flipped: usize,
    /// The properties are those of the convex hull (its vertex and face counts).
    pub hull: Option<(usize, usize)>,
}

/// A mesh made ready for the divergence theorem.
#[derive(Debug, Clone, PartialEq)]
pub struct Prepared {
    /// The surface to integrate when it differs from the input (holes closed, faces
    /// re-wound, hull); `None`: the input itself.
    pub mesh: Option<Mesh>,
    /// Integrate the input with every face reversed (cheaper than a copy).
    pub negate: bool,
    /// The check of the input surface.
    pub report: CheckReport,
    /// What was repaired.
    pub repairs: Repairs,
    /// Sentences for the user, one per change or assumption.
    pub warnings: Vec<String>,
    /// Solid components whose volumes overlap, each as its number and first face (see
    /// [`overlap_warning`]).
    pub overlaps: Vec<[(usize, u32); 2]>,
}

impl Prepared {
    /// The surface as integrated, as a mesh of its own: the repaired copy, else the
    /// input (`input`, the mesh this was prepared from), turned over when `negate`.
    pub(crate) fn surface<I: FaceIndex>(&self, input: &MeshView<'_, I>) -> Mesh {
        match &self.mesh {
            Some(m) => m.clone(),
            None if self.negate => input.to_mesh().flipped(),
            None => input.to_mesh(),
        }
    }
}

/// How many pairs an overlap warning names; the rest are counted.
const OVERLAP_EXAMPLES: usize = 3;

/// The one warning for the pairs of parts whose volumes overlap (each part named as the
/// caller names it), or `None` when there are none. However many pairs there are, the
/// text stays short: their number, the parts involved and a few examples.
pub fn overlap_warning(pairs: &[[String; 2]]) -> Option<String> {
    const COUNTED: &str = "the volume they share is counted twice (give the overlap to \
                           one part, or model it as one solid)";
    match pairs {
        [] => None,
        [[a, b]] => Some(format!("{a} and {b} overlap: {COUNTED}")),
        _ => {
            let parts: std::collections::BTreeSet<&String> = pairs.iter().flatten().collect();
            let shown: Vec<String> = pairs
                .iter()
                .take(OVERLAP_EXAMPLES)
                .map(|[a, b]| format!("{a} and {b}"))
                .collect();
            let more = match pairs.len() - shown.len() {
                0 => String::new(),
                n => format!(", and {n} more pairs"),
            };
            Some(format!(
                "{} pairs of parts overlap, among {} parts ({}{more}): {COUNTED}",
                pairs.len(),
                parts.len(),
                shown.join(", ")
            ))
        }
    }
}

/// Checks the mesh and applies the policies. Refuses with [`Error::NotASolid`] (the
/// report and the remedies) when the surface is not closed, and with
/// [`Error::Undefined`] (the reason and the report) when it is closed but bounds no
/// solid (one-sided, zero volume, too few vertices, coplanar hull).
pub fn prepare<I: FaceIndex>(mesh: &MeshView<'_, I>, opts: &SolidOptions) -> Result<Prepared> {
    if mesh.face_count() == 0 {
        return Err(Error::InvalidMesh("the mesh has no faces".into()));
    }
    let tol = validate_tolerance(opts.weld_tolerance)?;
    let (report, edges) = check_keeping_edges(mesh, tol);
    apply(mesh, opts, tol, edges, report.clone()).map_err(|e| match e {
        Error::Topology(reason) | Error::InvalidMesh(reason) => Error::Undefined {
            reason,
            report: Box::new(report),
        },
        other => other,
    })
}

/// The policies, given the check of the input.
fn apply<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    opts: &SolidOptions,
    tol: f64,
    edges: Edges,
    report: CheckReport,
) -> Result<Prepared> {
    let mut prepared = Prepared {
        mesh: None,
        negate: false,
        report,
        repairs: Repairs::default(),
        warnings: Vec::new(),
        overlaps: Vec::new(),
    };
    if opts.hull {
        drop(edges); // not needed for the hull
        let h = convex_hull(mesh)?;
        let (nv, nf) = (h.vertices.len() / 3, h.faces.len() / 3);
        prepared.repairs.hull = Some((nv, nf));
        prepared.warnings.push(format!(
            "these are the properties of the convex hull of the {} vertices ({nv} hull \
             vertices, {nf} faces), not of the mesh itself",
            mesh.vertex_count()
        ));
        prepared.mesh = Some(h);
        return Ok(prepared);
    }
    if mesh.vertex_count() < 4 {
        return Err(Error::InvalidMesh(format!(
            "a solid needs at least 4 vertices, the mesh has {}",
            mesh.vertex_count()
        )));
    }
    let r = &prepared.report;
    if r.boundary_edges > 0 && opts.close_holes {
        let closed = close_holes(mesh, tol);
        let p = &mut prepared;
        p.repairs.holes_closed = closed.holes;
        p.repairs.faces_added = closed.faces_added;
        p.repairs.area_added = closed.area_added;
        p.warnings.push(format!(
            "{} {} closed with {} triangles around their centroids, adding area {:.6e} \
             ({:.3}% of the surface); the largest hole had {} boundary edges",
            closed.holes,
            if closed.holes == 1 {
                "hole was"
            } else {
                "holes were"
            },
            closed.faces_added,
            closed.area_added,
            100.0 * closed.area_added
                / crate::kernels::moments::surface_area(mesh).max(f64::MIN_POSITIVE),
            closed.largest_loops.first().copied().unwrap_or(0)
        ));
        drop(edges); // the input's; the closed mesh has its own
        let view = closed.mesh.try_view()?;
        let edges = HalfEdges::new(&view, tol);
        let after = check_edges(&view, &edges);
        if !after.orientable_to_closed() {
            return Err(refusal(&after, Some(Remedy::CloseHoles)));
        }
        let (fixed, negate) = oriented(&view, &edges, &after, p)?;
        p.warnings.extend(touching(&after));
        p.mesh = Some(match fixed {
            Some(m) => m,
            None if negate => closed.mesh.flipped(),
            None => closed.mesh,
        });
        return check_volume(prepared, crate::mesh::frame::half_diagonal(mesh));
    }
    if !r.orientable_to_closed() {
        return Err(refusal(r, None));
    }
    let p = &mut prepared;
    if !(p.report.ok() && p.report.components == 1) {
        let report = p.report.clone();
        let (fixed, negate) = oriented(mesh, &edges.get(mesh), &report, p)?;
        p.mesh = fixed;
        p.negate = negate;
    }
    p.warnings.extend(touching(&p.report));
    check_volume(prepared, crate::mesh::frame::half_diagonal(mesh))
}

/// The note that parts touch (non-manifold edges or vertices), if they do: the
/// surface is still closed and its parts are integrated together.
pub(crate) fn touching(r: &CheckReport) -> Option<String> {
    let ex = crate::surface::report::edge_list;
    match (r.nonmanifold_edges, r.nonmanifold_vertices) {
        (0, 0) => None,
        (0, v) => Some(format!(
            "parts touch at {v} {} (bow ties); the surface is closed and is integrated as \
             given",
            if v == 1 { "vertex" } else { "vertices" }
        )),
        (e, v) => Some(format!(
            "parts touch along {e} {} (shared by four or more faces, e.g. {}){}; the \
             surface is closed, and each part is integrated with its own volume",
            if e == 1 { "edge" } else { "edges" },
            ex(&r.nonmanifold_edge_examples),
            if v > 0 {
                format!(" and at {v} non-manifold vertices")
            } else {
                String::new()
            }
        )),
    }
}

/// Re-orients a mesh whose edges all have an even number of faces: a re-wound copy,
/// or `negate` when every face is reversed, or neither when it is fine as given.
/// Refuses when faces around non-manifold edges stay unbalanced whichever way the
/// components are wound.
fn oriented<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    report: &CheckReport,
    p: &mut Prepared,
) -> Result<(Option<Mesh>, bool)> {
    let o = orient(
        mesh,
        he,
        report.signed_volume < 0.0,
        report.nonmanifold_edges > 0,
    )?;
    if report.nonmanifold_edges > 0 {
        let left = unbalanced_after(mesh, he, &o.flip);
        if left > 0 {
            return Err(Error::Topology(format!(
                "{left} non-manifold edges stay unbalanced whichever way the faces around \
                 them are wound: faces are wound against their neighbours where parts \
                 meet, or parts cross there"
            )));
        }
    }
    p.repairs.faces_reoriented += o.reoriented_faces;
    p.repairs.components_flipped += o.flipped_components;
    p.warnings.extend(o.warnings.iter().cloned());
    p.overlaps.extend(&o.overlaps);
    if !o.changes() {
        return Ok((None, false));
    }
    if o.flip.iter().all(|&f| f) {
        return Ok((None, true));
    }
    let mut m = mesh.to_mesh();
    for (t, &f) in m.faces.chunks_exact_mut(3).zip(&o.flip) {
        if f {
            t.swap(1, 2);
        }
    }
    Ok((Some(m), false))
}

/// Why a volume is out of double precision's range for a mesh `half_diagonal` in size,
/// if it is: its cube overflows (NaN or ±∞) or underflows to zero.
pub(crate) fn out_of_range(volume: f64, half_diagonal: f64) -> Option<String> {
    let across = 2.0 * half_diagonal;
    if !volume.is_finite() || !across.powi(3).is_finite() {
        return Some(format!(
            "the volume overflows double precision: the mesh is {across:e} units across, and \
             a volume past {:e} cannot be represented; scale the mesh down (a smaller unit \
             of its numbers)",
            f64::MAX
        ));
    }
    if volume == 0.0 && across > 0.0 && across.powi(3) < 1e3 * f64::MIN_POSITIVE {
        return Some(format!(
            "the volume underflows double precision: the mesh is only {across:e} units \
             across, so its volume is below {:e}; scale the mesh up (a larger unit of its \
             numbers)",
            f64::MIN_POSITIVE
        ));
    }
    None
}

fn check_volume(p: Prepared, half_diagonal: f64) -> Result<Prepared> {
    let v = match &p.mesh {
        Some(m) => crate::kernels::moments::signed_volume(&m.try_view()?),
        None => p.report.signed_volume * if p.negate { -1.0 } else { 1.0 },
    };
    if let Some(why) = out_of_range(v, half_diagonal) {
        return Err(Error::InvalidMesh(why));
    }
    if v.is_nan() || v <= 0.0 {
        return Err(Error::Topology(format!(
            "the mesh encloses zero volume ({v:e}): it is flat, or its faces cancel each other"
        )));
    }
    Ok(p)
}

/// The refusal of a surface that is not closed: the report and what would help.
fn refusal(r: &CheckReport, after: Option<Remedy>) -> Error {
    let remedies = if r.boundary_edges == 0 {
        vec![Remedy::PerPart, Remedy::Shell, Remedy::Hull]
    } else if r.weld_gap.is_some() {
        // cracks, not holes: welding closes them without adding any surface
        vec![
            Remedy::WeldTolerance,
            Remedy::CloseHoles,
            Remedy::Shell,
            Remedy::Hull,
        ]
    } else {
        vec![Remedy::CloseHoles, Remedy::Shell, Remedy::Hull]
    };
    Error::NotASolid {
        report: Box::new(r.clone()),
        remedies,
        after,
    }
}
