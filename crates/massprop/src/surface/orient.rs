//! Re-orientation of a closed mesh, component by component (parts touching along
//! non-manifold edges are separate components, see [`crate::surface::pairing`]).
//!
//! Faces are first made consistent with their neighbours inside each connected
//! component (a breadth-first walk across shared edges). Each component is then given
//! the orientation its nesting asks for: a component inside no other is outward; one
//! inside another is a cavity (wound opposite to its container) or, inside a cavity, an
//! island, alternating with depth. So a hollow ball stays hollow. A component that was
//! consistently wound keeps its relation to its container: wound the same way as the
//! container it is an overlapping solid (counted twice, with a warning), and the whole
//! nest is turned outward together when its outermost shell is inside out.
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::vector::{cross, dot, sub};
use crate::surface::boxes::{meeting_pairs, Aabb};
use crate::surface::consistent::make_consistent;
use crate::surface::copies::{exact_copies, wound, Copies};
use crate::surface::half_edges::HalfEdges;
use crate::surface::pairing::balanced;
use crate::surface::winding::{inner_points, volumes_overlap, winding_number};
use crate::Result;

/// How the faces of a mesh must be wound for the divergence theorem.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Orientation {
    /// Faces to reverse.
    pub flip: Vec<bool>,
    /// Faces reversed because they disagreed with their neighbours.
    pub reoriented_faces: usize,
    /// Consistent components turned over as a whole (inside out).
    pub flipped_components: usize,
    /// What was changed or assumed, as sentences.
    pub warnings: Vec<String>,
    /// Solid components whose volumes overlap (so the overlap is counted twice), each
    /// as its number and first face.
    pub overlaps: Vec<[(usize, u32); 2]>,
}

impl Orientation {
    /// True when some face must be reversed.
    pub fn changes(&self) -> bool {
        self.flip.iter().any(|&f| f)
    }
}

/// More point-in-component tests than this and nesting is not analysed.
const MAX_NESTING_WORK: usize = 400_000_000;

pub(crate) struct Component {
    pub(crate) faces: Vec<u32>,
    /// Faces that disagreed with the first face of the component.
    pub(crate) disagreeing: usize,
    /// Signed volume with the faces made consistent (first face's winding kept).
    pub(crate) volume: f64,
    pub(crate) lo: [f64; 3],
    pub(crate) hi: [f64; 3],
}

/// Works out the winding that makes every component consistent and correctly nested.
/// Every edge of the mesh must have an even number of faces (checked by the caller).
///
/// Where parts touch (`nonmanifold`), how the faces around a shared edge pair up
/// depends on which way each part is wound, which is what is being worked out: the
/// first pairing reads every face as the whole mesh is wound (`inside_out`: its signed
/// volume is negative), each later one as the previous orientation found, until the
/// orientation no longer changes.
pub(crate) fn orient<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    inside_out: bool,
    nonmanifold: bool,
) -> Result<Orientation> {
    let mut hint = vec![inside_out; mesh.face_count()];
    let mut o = orient_once(mesh, he, &hint)?;
    if nonmanifold {
        for _ in 0..MAX_ROUNDS {
            if o.flip == hint {
                break;
            }
            hint = o.flip.clone();
            o = orient_once(mesh, he, &hint)?;
        }
    }
    Ok(o)
}

/// Pairings tried at most by [`orient`] after the first (each is a walk of the edges).
const MAX_ROUNDS: usize = 4;

/// One round of [`orient`], pairing faces around non-manifold edges as `hint` says
/// each face is wound.
fn orient_once<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    hint: &[bool],
) -> Result<Orientation> {
    let m = mesh.face_count();
    let (mut flip, mut comps) = make_consistent(mesh, he, hint)?;
    let o = crate::mesh::frame::local_origin(mesh);
    for c in comps.iter_mut() {
        c.volume = component_volume(mesh, &c.faces, &flip, o);
    }
    let repeats = copies(mesh, &comps, &flip);
    let parent = nesting(mesh, &comps, &flip, &repeats);
    // the sign each component must end with, outermost first
    let depth: Vec<usize> = (0..comps.len()).map(|i| depth_of(i, &parent)).collect();
    let mut order: Vec<usize> = (0..comps.len()).collect();
    order.sort_by_key(|&i| depth[i]);
    let mut target = vec![1.0f64; comps.len()];
    let mut warnings = Vec::new();
    let mut flipped_components = 0;
    let sign = |v: f64| if v < 0.0 { -1.0 } else { 1.0 };
    for &i in &order {
        let c = &comps[i];
        target[i] = match parent[i] {
            None => 1.0,
            Some(p) => {
                let both_consistent = c.disagreeing == 0 && comps[p].disagreeing == 0;
                if both_consistent && sign(c.volume) == sign(comps[p].volume) {
                    warnings.push(format!(
                        "component {i} ({} faces) lies inside component {p} and is wound the \
                         same way: the overlap is counted twice (an insert modelled as a \
                         separate solid?)",
                        c.faces.len()
                    ));
                    target[p]
                } else {
                    -target[p]
                }
            }
        };
    }
    let mut reoriented_faces = 0;
    for (i, c) in comps.iter().enumerate() {
        let turn = sign(c.volume) != target[i] && c.volume != 0.0;
        if turn {
            for &f in &c.faces {
                flip[f as usize] = !flip[f as usize];
            }
        }
        let now_flipped = c.faces.iter().filter(|&&f| flip[f as usize]).count();
        if c.disagreeing > 0 {
            reoriented_faces += c.disagreeing.min(c.faces.len() - c.disagreeing);
            let role = match parent[i] {
                None => "outward".to_string(),
                Some(p) if target[i] < 0.0 => format!("as a cavity inside component {p}"),
                Some(p) => format!("as a solid inside the cavity of component {p}"),
            };
            warnings.push(format!(
                "{} of the {} faces of component {i} were wound against their neighbours; \
                 they were re-oriented {role}",
                now_flipped.min(c.faces.len()),
                c.faces.len()
            ));
        } else if turn {
            flipped_components += 1;
            warnings.push(if comps.len() == 1 {
                inside_out_warning(c.volume)
            } else {
                let cancels = match repeats.reversed[i] {
                    Some(j) => format!(
                        " (it is component {j} turned inside out, at the same place: as \
                         given, the two cancel)"
                    ),
                    None => String::new(),
                };
                format!(
                    "component {i} ({} faces) is inside out (signed volume {:e}){cancels}; it \
                     was integrated turned {}",
                    c.faces.len(),
                    c.volume,
                    if target[i] > 0.0 {
                        "outward"
                    } else {
                        "into a cavity"
                    }
                )
            });
        }
    }
    debug_assert_eq!(flip.len(), m);
    let overlaps = overlapping(mesh, &comps, &flip, &parent, &target, &repeats)
        .into_iter()
        .map(|(i, j)| [(i, comps[i].faces[0]), (j, comps[j].faces[0])])
        .collect();
    Ok(Orientation {
        flip,
        reoriented_faces,
        flipped_components,
        warnings,
        overlaps,
    })
}

/// Labels each face with the solid body it bounds: a connected component not inside a
/// cavity, together with the cavities directly inside it (a hollow ball is one body, a
/// ball in a hollow ball two; parts touching along edges or faces are bodies of their
/// own). Falls back to plain connected components when the mesh is not a closed cycle.
/// Returns the labels (numbered by first face) and
/// the number of bodies.
pub fn body_labels<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> (Vec<u32>, usize) {
    let he = HalfEdges::new(mesh, tolerance);
    let closed = he.groups(mesh).all(|g| balanced(mesh, &he, &g));
    let consistent = if closed {
        // the pairing where parts touch follows the orientation that makes them solid
        let inside_out = crate::kernels::moments::signed_volume(mesh) < 0.0;
        let nonmanifold = he.groups(mesh).any(|g| g.len() > 2);
        orient(mesh, &he, inside_out, nonmanifold)
            .and_then(|o| make_consistent(mesh, &he, &o.flip))
            .ok()
    } else {
        None
    };
    let Some((flip, mut comps)) = consistent else {
        return crate::surface::topology::component_labels(mesh, tolerance);
    };
    let o = crate::mesh::frame::local_origin(mesh);
    for c in comps.iter_mut() {
        c.volume = component_volume(mesh, &c.faces, &flip, o);
    }
    let parent = nesting(mesh, &comps, &flip, &copies(mesh, &comps, &flip));
    let mut label = vec![u32::MAX; mesh.face_count()];
    let mut ids = std::collections::HashMap::new();
    let body: Vec<usize> = (0..comps.len())
        .map(|i| match parent[i] {
            Some(p) if depth_of(i, &parent) % 2 == 1 => p,
            _ => i,
        })
        .collect();
    // number bodies by their first face, like components
    let mut first: Vec<(u32, usize)> = comps
        .iter()
        .enumerate()
        .map(|(i, c)| (c.faces[0], i))
        .collect();
    first.sort_unstable();
    for (_, i) in first {
        let n = ids.len() as u32;
        let id = *ids.entry(body[i]).or_insert(n);
        for &f in &comps[i].faces {
            label[f as usize] = id;
        }
    }
    // faces in no component (repeated vertices) go with the first body
    for l in label.iter_mut().filter(|l| **l == u32::MAX) {
        *l = 0;
    }
    (label, ids.len().max(1))
}

fn component_volume<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    faces: &[u32],
    flip: &[bool],
    o: [f64; 3],
) -> f64 {
    faces
        .iter()
        .map(|&f| {
            let d = det_about(&mesh.triangle(f as usize), o);
            if flip[f as usize] {
                -d
            } else {
                d
            }
        })
        .sum::<f64>()
        / 6.0
}

/// Faces of each component whose inner side is probed for the other's volume.
const OVERLAP_PROBES: usize = 8;

/// Pairs of solid components, neither nested in the other, whose volumes overlap: a
/// point just inside one has winding number one about the other. Components that
/// only touch (along faces, edges or corners) have their probes just outside each
/// other. Bounding boxes are compared first, and the work is bounded like nesting.
fn overlapping<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    comps: &[Component],
    flip: &[bool],
    parent: &[Option<usize>],
    target: &[f64],
    repeats: &Copies,
) -> Vec<(usize, usize)> {
    let ancestor = |mut i: usize, a: usize| {
        for _ in 0..parent.len() {
            match parent[i] {
                Some(p) if p == a => return true,
                Some(p) => i = p,
                None => return false,
            }
        }
        false
    };
    let boxes_meet = |i: usize, j: usize| {
        (0..3).all(|k| comps[i].lo[k] < comps[j].hi[k] && comps[j].lo[k] < comps[i].hi[k])
    };
    // a copy overlaps its original entirely; the originals are probed among themselves
    let copies: Vec<(usize, usize)> = repeats
        .pairs()
        .filter(|&(first, i)| target[first] > 0.0 && target[i] > 0.0)
        .collect();
    let candidates: Vec<(usize, usize)> = meeting_pairs(&repeats.firsts_only(&boxes_of(comps)))
        .into_iter()
        .filter(|&(i, j)| {
            target[i] > 0.0
                && target[j] > 0.0
                && !ancestor(i, j)
                && !ancestor(j, i)
                && boxes_meet(i, j)
        })
        .collect();
    let work: usize = candidates
        .iter()
        .map(|&(i, j)| OVERLAP_PROBES * (comps[i].faces.len() + comps[j].faces.len()))
        .sum();
    if work > MAX_NESTING_WORK {
        return copies;
    }
    let mut out: Vec<(usize, usize)> = candidates
        .into_iter()
        .filter(|&(i, j)| {
            volumes_overlap(mesh, &comps[i].faces, &comps[j].faces, flip, OVERLAP_PROBES)
        })
        .chain(copies)
        .collect();
    out.sort_unstable();
    out
}

fn depth_of(mut i: usize, parent: &[Option<usize>]) -> usize {
    let mut d = 0;
    while let Some(p) = parent[i] {
        d += 1;
        i = p;
        if d > parent.len() {
            break;
        }
    }
    d
}

fn boxes_of(comps: &[Component]) -> Vec<Aabb> {
    comps.iter().map(|c| (c.lo, c.hi)).collect()
}

/// [`exact_copies`] of the components.
fn copies<I: FaceIndex>(mesh: &MeshView<'_, I>, comps: &[Component], flip: &[bool]) -> Copies {
    exact_copies(&boxes_of(comps), |i| wound(mesh, &comps[i].faces, flip))
}

pub(crate) fn bounds<I: FaceIndex>(mesh: &MeshView<'_, I>, faces: &[u32]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &f in faces {
        for p in mesh.triangle(f as usize) {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
    }
    (lo, hi)
}

/// The innermost component containing each component, if any.
fn nesting<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    comps: &[Component],
    flip: &[bool],
    repeats: &Copies,
) -> Vec<Option<usize>> {
    let n = comps.len();
    let mut parent = vec![None; n];
    if n < 2 {
        return parent;
    }
    let inside_box = |i: usize, j: usize| {
        (0..3).all(|k| comps[j].lo[k] <= comps[i].lo[k] && comps[i].hi[k] <= comps[j].hi[k])
    };
    // only boxes that meet can contain one another: a sweep finds them
    let mut candidates: Vec<(usize, usize)> = meeting_pairs(&repeats.firsts_only(&boxes_of(comps)))
        .into_iter()
        .flat_map(|(i, j)| [(i, j), (j, i)])
        .filter(|&(i, j)| inside_box(i, j) && comps[j].volume.abs() > comps[i].volume.abs())
        .collect();
    candidates.sort_unstable();
    let work: usize = candidates
        .iter()
        .map(|&(_, j)| 3 * comps[j].faces.len())
        .sum();
    if work > MAX_NESTING_WORK {
        return parent;
    }
    // points just inside each component: inside whatever contains it, even where it
    // touches its container's surface
    let probes: Vec<Vec<[f64; 3]>> = comps
        .iter()
        .map(|c| inner_points(mesh, &c.faces, flip, c.volume < 0.0, 3, false))
        .collect();
    let mut best: Vec<Option<(usize, f64)>> = vec![None; n];
    for (i, j) in candidates {
        // the probe farthest from j's surface (winding ½ on it) decides
        let w = probes[i]
            .iter()
            .map(|&q| winding_number(mesh, &comps[j].faces, flip, q))
            .max_by(|a, b| (a.abs() - 0.5).abs().total_cmp(&(b.abs() - 0.5).abs()))
            .unwrap_or(0.0);
        if w * comps[j].volume.signum() > 0.5 {
            let vj = comps[j].volume.abs();
            if best[i].is_none_or(|(_, v)| vj < v) {
                best[i] = Some((j, vj));
            }
        }
    }
    for i in 0..n {
        parent[i] = best[i].map(|(j, _)| j);
    }
    // a copy is nested where its original is (copies come after their originals)
    for (first, i) in repeats.pairs() {
        parent[i] = parent[first];
    }
    parent
}

fn det_about(t: &[[f64; 3]; 3], o: [f64; 3]) -> f64 {
    let [a, b, c] = t.map(|p| sub(p, o));
    dot(a, cross(b, c))
}

/// The warning given when a closed mesh is integrated turned outward.
pub(crate) fn inside_out_warning(signed_volume: f64) -> String {
    format!("the mesh is inside out (signed volume {signed_volume:e}); it was integrated turned outward")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;
    use crate::Mesh;

    fn join(a: &Mesh, b: &Mesh) -> Mesh {
        let mut out = a.clone();
        let n = (a.vertices.len() / 3) as u32;
        out.vertices.extend(&b.vertices);
        out.faces.extend(b.faces.iter().map(|i| i + n));
        out
    }

    fn run(m: &Mesh) -> Orientation {
        let v = m.view();
        let inside_out = crate::kernels::moments::signed_volume(&v) < 0.0;
        orient(&v, &HalfEdges::new(&v, 0.0), inside_out, true).unwrap()
    }

    #[test]
    fn a_hollow_box_stays_hollow_whichever_way_its_shells_are_wound() {
        let outer = box_mesh([0.0; 3], [4.0; 3]);
        let inner = box_mesh([0.0; 3], [2.0; 3]).flipped();
        let hollow = join(&outer, &inner);
        let o = run(&hollow);
        assert!(!o.changes() && o.warnings.is_empty(), "{o:?}");
        // everything inside out: both shells turned together
        let o = run(&hollow.flipped());
        assert!(o.flip.iter().all(|&f| f), "{o:?}");
        // the cavity's faces scrambled: re-oriented as a cavity
        let mut scrambled = hollow.clone();
        for t in scrambled.faces[36..].chunks_exact_mut(3).step_by(2) {
            t.swap(1, 2);
        }
        let o = run(&scrambled);
        let fixed = Mesh {
            faces: scrambled
                .faces
                .chunks_exact(3)
                .zip(&o.flip)
                .flat_map(|(t, &f)| {
                    if f {
                        [t[0], t[2], t[1]]
                    } else {
                        [t[0], t[1], t[2]]
                    }
                })
                .collect(),
            ..scrambled.clone()
        };
        let v = crate::kernels::moments::signed_volume(&fixed.view());
        assert!((v - 56.0).abs() < 1e-12, "{v}");
        assert!(
            o.warnings[0].contains("as a cavity inside component 0"),
            "{:?}",
            o.warnings
        );
    }

    #[test]
    fn faces_wound_against_their_neighbours_are_exactly_the_ones_turned() {
        let sphere = crate::mesh::shapes::uv_sphere(40, 30);
        let mut bad = sphere.clone();
        let turned: Vec<bool> = (0..bad.faces.len() / 3)
            .map(|f| f > 0 && (f * 7919) % 5 == 0)
            .collect();
        for (t, &turn) in bad.faces.chunks_exact_mut(3).zip(&turned) {
            if turn {
                t.swap(1, 2);
            }
        }
        let o = run(&bad);
        assert_eq!(o.flip, turned);
        assert_eq!(o.reoriented_faces, turned.iter().filter(|&&t| t).count());
        assert_eq!(o.flipped_components, 0);
    }

    #[test]
    fn a_one_sided_surface_is_refused() {
        // the 6-vertex real projective plane: closed, edge-manifold, non-orientable
        let faces: [[u32; 3]; 10] = [
            [0, 1, 2],
            [0, 2, 3],
            [0, 3, 4],
            [0, 4, 5],
            [0, 5, 1],
            [1, 2, 4],
            [2, 3, 5],
            [3, 4, 1],
            [4, 5, 2],
            [5, 1, 3],
        ];
        let vertices: Vec<[f64; 3]> = (0..6)
            .map(|i| {
                let a = i as f64;
                [a.cos() * (1.0 + a), a.sin(), 0.3 * a * a]
            })
            .collect();
        let m = Mesh::from_points(&vertices, &faces);
        let check = crate::surface::topology::check(&m.view());
        assert!(check.watertight && check.boundary_edges == 0, "{check:?}");
        let v = m.view();
        let Err(e) = orient(&v, &HalfEdges::new(&v, 0.0), false, false) else {
            panic!("a one-sided surface was oriented");
        };
        assert!(
            e.to_string().contains("component 0 cannot be oriented"),
            "{e}"
        );
        let e = crate::surface::solid::prepare(&v, &Default::default()).unwrap_err();
        assert!(e.to_string().contains("cannot be oriented"), "{e}");
    }

    #[test]
    fn a_hollow_ball_is_one_body_and_a_ball_inside_it_another() {
        let outer = box_mesh([0.0; 3], [4.0; 3]);
        let cavity = box_mesh([0.0; 3], [3.0; 3]).flipped();
        let core = box_mesh([0.0; 3], [1.0; 3]);
        let far = box_mesh([10.0, 0.0, 0.0], [1.0; 3]);
        let m = join(&join(&join(&outer, &cavity), &core), &far);
        let (labels, n) = body_labels(&m.view(), 0.0);
        assert_eq!(n, 3);
        assert!(labels[..24].iter().all(|&l| l == 0));
        assert!(labels[24..36].iter().all(|&l| l == 1));
        assert!(labels[36..].iter().all(|&l| l == 2));
    }

    #[test]
    fn an_inside_out_part_among_others_is_turned_and_an_overlap_is_reported() {
        let a = box_mesh([0.0; 3], [1.0; 3]);
        let b = box_mesh([5.0, 0.0, 0.0], [1.0; 3]).flipped();
        let o = run(&join(&a, &b));
        assert_eq!(o.flipped_components, 1);
        assert!(o.flip[12..].iter().all(|&f| f) && !o.flip[0]);
        let insert = box_mesh([0.0; 3], [0.5; 3]);
        let o = run(&join(&a, &insert));
        assert!(!o.changes());
        assert!(o.warnings[0].contains("counted twice"), "{:?}", o.warnings);
    }
}
