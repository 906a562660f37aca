//! Surface checks: is the mesh the closed, consistently oriented, outward boundary of a
//! solid, as the divergence theorem needs?
//!
//! Vertices at exactly the same position are welded first (STL repeats every vertex,
//! textured OBJ files split along seams), so the checks see the surface, not the file's
//! indexing. Welding never changes the geometry that is integrated.
use std::collections::HashMap;

use crate::mesh::weld::Weld;
pub use crate::mesh::weld::{validate_tolerance, weld, weld_exact};
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::accumulate::map_range;
use crate::surface::half_edges::{next_corner, HalfEdges};
use crate::surface::pairing::{balanced, pair_faces};
pub use crate::surface::report::CheckReport;
use crate::surface::union_find::UnionFind;
use std::sync::atomic::{AtomicU8, Ordering::Relaxed};

/// At most this many examples of each problem are kept.
pub(crate) const EXAMPLES: usize = 5;

/// Every boundary edge (an edge with one face, after welding within `tolerance`), as the
/// pair of input vertices the face runs it from and to, in face order.
pub fn boundary_edges<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> Vec<[u32; 2]> {
    let he = HalfEdges::new(mesh, tolerance);
    let mut out: Vec<(u32, u8)> = he
        .groups(mesh)
        .filter(|g| g.len() == 1)
        .map(|g| (g.face(0), g.corner(0)))
        .collect();
    out.sort_unstable();
    out.into_iter()
        .map(|(f, k)| {
            let t = mesh.face(f as usize);
            [t[k as usize] as u32, t[(k as usize + 1) % 3] as u32]
        })
        .collect()
}

/// Labels each face with its connected component (faces joined through shared edges
/// after welding within `tolerance`), numbered by first face. Returns the labels and
/// the number of components.
pub fn component_labels<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> (Vec<u32>, usize) {
    let he = HalfEdges::new(mesh, tolerance);
    let uf = UnionFind::new(mesh.face_count());
    for g in he.groups(mesh) {
        for i in 1..g.len() {
            uf.union(g.face(0), g.face(i));
        }
    }
    let mut label = vec![u32::MAX; mesh.face_count()];
    let mut next = HashMap::new();
    for f in 0..mesh.face_count() {
        let root = uf.find(f as u32);
        let n = next.len() as u32;
        label[f] = *next.entry(root).or_insert(n);
    }
    (label, next.len())
}

/// Checks the surface, welding exactly equal positions. A clean surface (every edge
/// run once each way, one fan of faces at every vertex) is checked from the corners at
/// each vertex (`surface/clean.rs`: a hash of the vertices, a counting sort of
/// the 3m corners, a union-find of the vertices); any other goes through the half-edge
/// table (a counting sort of the 3m half-edges and two union-finds), which says what
/// is wrong. Both give the same report.
pub fn check<I: FaceIndex>(mesh: &MeshView<'_, I>) -> CheckReport {
    check_welded(mesh, 0.0)
}

/// Checks the surface after welding vertices within `tolerance` (mesh units; `0`
/// welds exactly equal positions only). Welding is for the topology only: the
/// integrated geometry is never moved.
pub fn check_welded<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> CheckReport {
    check_keeping_edges(mesh, tolerance).0
}

/// The half-edge table of a checked mesh: built when the full check ran, else built
/// only if a repair walks it (a clean surface is checked without one).
pub(crate) enum Edges {
    Built(HalfEdges),
    Later(Weld),
}

impl Edges {
    /// The table, built now if the check did not need it.
    pub(crate) fn get<I: FaceIndex>(self, mesh: &MeshView<'_, I>) -> HalfEdges {
        match self {
            Edges::Built(edges) => edges,
            Edges::Later(weld) => HalfEdges::from_weld(mesh, weld),
        }
    }
}

/// [`check_welded`], keeping what it built for the repairs: the clean check first
/// ([`crate::surface::clean`]), the half-edge table when that gives up.
pub(crate) fn check_keeping_edges<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    tolerance: f64,
) -> (CheckReport, Edges) {
    let weld = Weld::of(mesh, tolerance);
    match crate::surface::clean::check_clean(mesh, &weld) {
        Some(report) => (report, Edges::Later(weld)),
        None => {
            let edges = HalfEdges::from_weld(mesh, weld);
            (check_edges(mesh, &edges), Edges::Built(edges))
        }
    }
}

/// [`check_welded`] from the half-edges already built (so a caller that goes on to
/// re-orient the mesh builds them once).
pub(crate) fn check_edges<I: FaceIndex>(mesh: &MeshView<'_, I>, he: &HalfEdges) -> CheckReport {
    let m = mesh.face_count();
    let faces = face_pass(mesh, |f| he.skipped[f]);
    // two walks over the edges, so the face and the corner union-finds are never
    // allocated together (the check's peak memory)
    let signed_volume = faces.volume;
    let (r, components) = classify_edges(mesh, he, signed_volume < 0.0);
    let nonmanifold_vertices = bow_ties(mesh, he);
    let degenerate = faces.degenerate;
    let watertight = r.boundary.count == 0 && r.nonmanifold.count == 0 && m > 0;
    let closed = r.unbalanced.count == 0 && m > degenerate.len();
    let weld_gap = if r.boundary.count > 0 {
        crack_width(mesh, he)
    } else {
        None
    };
    CheckReport {
        vertices: mesh.vertex_count(),
        faces: m,
        welded_vertices: he.distinct,
        watertight,
        consistently_oriented: r.inconsistent.count == 0,
        closed,
        outward: closed && signed_volume > 0.0,
        manifold: r.nonmanifold.count == 0 && nonmanifold_vertices == 0,
        boundary_edges: r.boundary.count,
        nonmanifold_edges: r.nonmanifold.count,
        nonmanifold_vertices,
        inconsistent_edges: r.inconsistent.count,
        unbalanced_edges: r.unbalanced.count,
        odd_edges: r.odd,
        degenerate_faces: degenerate.len(),
        components,
        unreferenced_vertices: unreferenced_vertices(mesh),
        signed_volume,
        weld_gap,
        boundary_edge_examples: r.boundary.examples,
        nonmanifold_edge_examples: r.nonmanifold.examples,
        inconsistent_edge_examples: r.inconsistent.examples,
        unbalanced_edge_examples: r.unbalanced.examples,
        degenerate_face_examples: degenerate.into_iter().take(EXAMPLES).collect(),
    }
}

/// Tallies boundary, non-manifold, inconsistent and unbalanced edges, and counts the
/// components (faces joined through shared edges, split along non-manifold edges as
/// [`crate::surface::pairing`] pairs them; `inside_out` says how to read the wedges).
/// The pieces of the edge table run on all threads; their tallies are merged in piece
/// order, so the examples are the first ones in edge order whatever the thread count.
fn classify_edges<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    inside_out: bool,
) -> (Report, usize) {
    let faces_uf = UnionFind::new(mesh.face_count());
    let pieces = he.pieces();
    let parts = map_range(pieces.len(), |k| {
        let mut r = Report::default();
        for group in he.groups_in(mesh, pieces[k].clone()) {
            let edge = group.key.map(|v| v as usize);
            let same_way = group.len() == 2 && he.runs_same_way(mesh, &group);
            if group.len() == 2 {
                faces_uf.union(group.face(0), group.face(1));
            } else {
                for (i, j) in pair_faces(mesh, he, &group, |_| inside_out, |f| f) {
                    faces_uf.union(group.face(i), group.face(j));
                }
            }
            match group.len() {
                1 => r.boundary.note(edge),
                2 if same_way => r.inconsistent.note(edge),
                2 => {}
                n => {
                    r.nonmanifold.note(edge);
                    r.odd += n % 2;
                }
            }
            let unbalanced = match group.len() {
                1 => true,
                2 => same_way,
                _ => !balanced(mesh, he, &group),
            };
            if unbalanced {
                r.unbalanced.note(edge);
            }
        }
        r
    });
    let mut r = Report::default();
    for part in parts {
        r.merge(part);
    }
    let components = (0..mesh.face_count())
        .filter(|&f| !he.skipped[f] && faces_uf.is_root(f as u32))
        .count();
    (r, components)
}

/// Welded vertices whose faces form more than one fan (bow ties): the corners at a
/// vertex are joined across each two-face edge (on all threads), and a vertex with
/// corners in two or more sets is counted.
fn bow_ties<I: FaceIndex>(mesh: &MeshView<'_, I>, he: &HalfEdges) -> usize {
    let corners_uf = UnionFind::new(3 * mesh.face_count());
    let pieces = he.pieces();
    map_range(pieces.len(), |k| {
        for group in he.groups_in(mesh, pieces[k].clone()) {
            if group.len() != 2 {
                continue;
            }
            // the corners (3·face + corner) where each face's run starts and ends
            let (a, b) = (group.slot(0), group.slot(1));
            if he.runs_same_way(mesh, &group) {
                // the fans still join across the edge: same vertex at the same corner
                corners_uf.union(a, b);
                corners_uf.union(next_corner(a), next_corner(b));
            } else {
                corners_uf.union(a, next_corner(b));
                corners_uf.union(next_corner(a), b);
            }
        }
    });
    // each set of corners is a fan and has one root (its smallest slot): count the
    // roots at each welded vertex (one byte each; counting stops mattering past 2)
    let fans: Vec<AtomicU8> = (0..mesh.vertex_count()).map(|_| AtomicU8::new(0)).collect();
    crate::numeric::accumulate::reduce_chunks(
        mesh.face_count(),
        (),
        |range| {
            for f in range.filter(|&f| !he.skipped[f]) {
                for (k, &v) in mesh.face(f).iter().enumerate() {
                    let n = &fans[he.weld[v] as usize];
                    if corners_uf.is_root((3 * f + k) as u32) && n.load(Relaxed) < 2 {
                        n.fetch_add(1, Relaxed);
                    }
                }
            }
        },
        |_, _| {},
    );
    fans.iter().filter(|n| n.load(Relaxed) > 1).count()
}

/// Boundary edges this much closer than the mesh's half-diagonal count as a crack.
const CRACK: f64 = 1e-6;

/// The widest crack, when every boundary edge has a partner run the other way with
/// both ends within `CRACK` of the mesh's size (so the "holes" are seams between
/// vertices that should be one, see [`CheckReport::weld_gap`]); `None` when some
/// boundary edge has none, so the holes are real. A hash grid of cells that size over
/// the edges' midpoints finds each one's partners among the 27 cells around it.
fn crack_width<I: FaceIndex>(mesh: &MeshView<'_, I>, he: &HalfEdges) -> Option<f64> {
    let reach = CRACK * crate::mesh::frame::half_diagonal(mesh);
    if !(reach > 0.0 && reach.is_finite()) {
        return None;
    }
    // each boundary edge as its face runs it: (from, to) positions
    let edges: Vec<[[f64; 3]; 2]> = he
        .groups(mesh)
        .filter(|g| g.len() == 1)
        .map(|g| {
            let (f, k) = (g.face(0) as usize, g.corner(0) as usize);
            let t = mesh.face(f);
            [mesh.vertex(t[k]), mesh.vertex(t[(k + 1) % 3])]
        })
        .collect();
    let cell = |e: &[[f64; 3]; 2]| {
        std::array::from_fn::<i64, 3, _>(|k| (0.5 * (e[0][k] + e[1][k]) / reach).floor() as i64)
    };
    let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (i, e) in edges.iter().enumerate() {
        grid.entry(cell(e)).or_default().push(i);
    }
    let dist = |p: [f64; 3], q: [f64; 3]| {
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    };
    let mut widest: f64 = 0.0;
    for (i, e) in edges.iter().enumerate() {
        let c = cell(e);
        let mut nearest = f64::INFINITY;
        for d in 0..27i64 {
            let at = [c[0] + d % 3 - 1, c[1] + d / 3 % 3 - 1, c[2] + d / 9 - 1];
            for &j in grid.get(&at).into_iter().flatten().filter(|&&j| j != i) {
                let o = &edges[j];
                // the partner runs the other way: its end meets our start
                nearest = nearest.min(dist(e[0], o[1]).max(dist(e[1], o[0])));
            }
        }
        if nearest > reach {
            return None;
        }
        widest = widest.max(nearest);
    }
    Some(widest)
}

/// What one parallel pass over the faces finds.
pub(crate) struct FacePass {
    /// Faces of zero area or with a repeated welded vertex, in face order.
    pub degenerate: Vec<usize>,
    /// `Σ det / 6` about the local origin: the same sum, in the same order, as
    /// [`crate::kernels::moments::signed_volume`].
    pub volume: f64,
}

/// The degenerate faces (`skipped`, or of zero area) and the signed volume.
pub(crate) fn face_pass<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    skipped: impl Fn(usize) -> bool + Sync + Send,
) -> FacePass {
    use crate::kernels::moments::{det3, relative_to};
    use crate::numeric::accumulate::{reduce_chunks, Sum2};
    let o = crate::mesh::frame::local_origin(mesh);
    let (degenerate, volume) = reduce_chunks(
        mesh.face_count(),
        (Vec::new(), Sum2::default()),
        |range| {
            let (mut degenerate, mut volume) = (Vec::new(), Sum2::default());
            for f in range {
                let t = mesh.triangle(f);
                if skipped(f) || zero_area(&t) {
                    degenerate.push(f);
                }
                volume.add(det3(&relative_to(&t, o)));
            }
            (degenerate, volume)
        },
        |(all, total), (part, volume)| {
            all.extend(part);
            total.merge(volume);
        },
    );
    FacePass {
        degenerate,
        volume: volume.value() / 6.0,
    }
}

/// Vertices no face refers to.
pub(crate) fn unreferenced_vertices<I: FaceIndex>(mesh: &MeshView<'_, I>) -> usize {
    let mut referenced = vec![false; mesh.vertex_count()];
    for &i in mesh.faces() {
        referenced[i.to_index().unwrap_or(0)] = true;
    }
    referenced.iter().filter(|&&r| !r).count()
}

#[derive(Default)]
struct Tally {
    count: usize,
    examples: Vec<[usize; 2]>,
}

impl Tally {
    fn note(&mut self, edge: [usize; 2]) {
        self.count += 1;
        if self.examples.len() < EXAMPLES {
            self.examples.push(edge);
        }
    }

    /// Adds the tally of the edges after these.
    fn merge(&mut self, later: Tally) {
        self.count += later.count;
        let room = EXAMPLES - self.examples.len();
        self.examples.extend(later.examples.into_iter().take(room));
    }
}

#[derive(Default)]
struct Report {
    boundary: Tally,
    nonmanifold: Tally,
    inconsistent: Tally,
    unbalanced: Tally,
    /// Edges with an odd number of faces.
    odd: usize,
}

impl Report {
    /// Adds the report of the edges after these.
    fn merge(&mut self, later: Report) {
        self.boundary.merge(later.boundary);
        self.nonmanifold.merge(later.nonmanifold);
        self.inconsistent.merge(later.inconsistent);
        self.unbalanced.merge(later.unbalanced);
        self.odd += later.odd;
    }
}

#[inline(always)]
fn zero_area(t: &[[f64; 3]; 3]) -> bool {
    crate::numeric::vector::triangle_normal(t[0], t[1], t[2]) == [0.0; 3]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::{box_mesh, soup};
    use crate::Mesh;

    #[test]
    fn closed_box_is_ok() {
        let b = box_mesh([0.0; 3], [1.0, 2.0, 3.0]);
        let r = check(&b.view());
        assert!(r.ok() && r.manifold, "{r:?}");
        assert_eq!((r.components, r.boundary_edges, r.faces), (1, 0, 12));
        assert!((r.signed_volume - 6.0).abs() < 1e-14);
    }

    #[test]
    fn open_box_reports_its_hole() {
        let b = box_mesh([0.0; 3], [1.0, 1.0, 1.0]);
        let open = Mesh {
            vertices: b.vertices.clone(),
            faces: b.faces[6..].to_vec(),
            ..Mesh::default()
        };
        let r = check(&open.view());
        assert!(!r.watertight && !r.ok());
        assert_eq!(r.boundary_edges, 4);
        assert!(r.problems()[0].starts_with("4 boundary edges"));
    }

    #[test]
    fn boundary_edges_are_listed_as_their_faces_run_them() {
        let b = box_mesh([0.0; 3], [1.0; 3]);
        let open = Mesh {
            faces: b.faces[6..].to_vec(),
            ..b.clone()
        };
        let e = boundary_edges(&open.view(), 0.0);
        assert_eq!(e.len(), 4);
        // the removed side was the quad 0-2-3-1: its edges, run the other way round
        let mut undirected: Vec<[u32; 2]> = e.iter().map(|&[a, b]| [a.min(b), a.max(b)]).collect();
        undirected.sort_unstable();
        assert_eq!(undirected, [[0, 1], [0, 2], [1, 3], [2, 3]]);
    }

    #[test]
    fn one_flipped_face_is_inconsistent_and_inside_out_is_not_outward() {
        let b = box_mesh([0.0; 3], [1.0, 1.0, 1.0]);
        let mut bad = b.clone();
        bad.faces.swap(0, 1);
        let r = check(&bad.view());
        assert!(r.watertight && !r.consistently_oriented);
        assert_eq!(r.inconsistent_edges, 3);
        let r = check(&b.flipped().view());
        assert!(r.closed && !r.outward && !r.ok());
    }

    #[test]
    fn split_vertices_are_welded_and_bow_ties_found() {
        // Every face with its own three vertices, as in STL.
        let b = box_mesh([0.0; 3], [1.0, 1.0, 1.0]);
        let r = check(&soup(&b).view());
        assert!(r.ok() && r.manifold);
        assert_eq!(r.welded_vertices, 8);
        // Two cubes sharing one corner: closed, but that corner is a bow tie.
        let c = b.map_vertices(|p| [p[0] + 1.0, p[1] + 1.0, p[2] + 1.0]);
        let r = check(&Mesh::joined(&[&b, &c]).view());
        assert!(r.ok() && !r.manifold);
        assert_eq!((r.components, r.nonmanifold_vertices), (2, 1));
    }

    /// 300 unit boxes in a diagonal chain, each touching the next at one corner; of
    /// every ten, one misses a face, one has a face turned and one a face doubled.
    fn chain_of_faulty_boxes() -> (Mesh, [usize; 3]) {
        let (mut chain, mut faults) = (Mesh::default(), [0usize; 3]);
        for i in 0..300 {
            let b = box_mesh([i as f64 + 0.5; 3], [1.0; 3]);
            let base = chain.vertices.len() as u32 / 3;
            let mut faces = b.faces.clone();
            match i % 10 {
                1 => {
                    faces.drain(0..3);
                    faults[0] += 1;
                }
                4 => {
                    faces.swap(3, 4);
                    faults[1] += 1;
                }
                7 => {
                    faces.extend_from_within(0..3);
                    faults[2] += 1;
                }
                _ => {}
            }
            chain.vertices.extend(&b.vertices);
            chain.faces.extend(faces.iter().map(|&k| k + base));
        }
        (chain, faults)
    }

    #[test]
    fn faults_are_counted_edge_by_edge() {
        let (chain, [missing, turned, doubled]) = chain_of_faulty_boxes();
        let r = check(&chain.view());
        // a missing triangle opens its 3 edges, a turned one runs its 3 edges the
        // same way as its neighbours, a doubled one puts 3 faces on its 3 edges
        assert_eq!(r.boundary_edges, 3 * missing);
        assert_eq!(r.inconsistent_edges, 3 * turned);
        assert_eq!(r.nonmanifold_edges, 3 * doubled);
        // the boxes touch at single corners only: 300 components, 299 bow ties at
        // least (a missing or doubled face can split more fans); a doubled triangle's
        // two copies are a stack on each of its edges, whose first copy pairs with the
        // box's neighbouring face every time, so the second is a sheet of its own
        assert_eq!(r.components, 300 + doubled);
        assert!(r.nonmanifold_vertices >= 299, "{r:?}");
        assert_eq!(r.boundary_edge_examples.len(), EXAMPLES);
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn the_check_does_not_depend_on_the_thread_count() {
        let (chain, _) = chain_of_faulty_boxes();
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| check(&chain.view()))
        };
        let one = run(1);
        for threads in [2, 3, 7] {
            assert_eq!(run(threads), one, "{threads} threads");
        }
    }
}
