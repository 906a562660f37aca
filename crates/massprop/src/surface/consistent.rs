//! Consistent winding inside each component: a union-find over the faces that keeps
//! each face's winding relative to its set's root, joined across each edge as
//! [`crate::surface::pairing`] pairs the faces, so that each component agrees with its
//! first face (or says that it cannot: a one-sided surface).

use crate::mesh::{FaceIndex, MeshView};
use crate::surface::half_edges::HalfEdges;
use crate::surface::orient::{bounds, Component};
use crate::surface::pairing::{pair_faces, runs_forward};
use crate::{Error, Result};

pub(crate) type Consistent = (Vec<bool>, Vec<Component>);

/// Flips that make each component agree with its first face, and the components (in
/// order of their first face, each listing its faces in order). Faces are joined across
/// each edge as [`crate::surface::pairing`] pairs them, so parts touching along edges
/// are components of their own.
///
/// A union-find over the faces that also keeps each face's winding relative to its
/// parent: joining two faces across an edge fixes their relative winding (they agree
/// when they run the edge opposite ways), and an edge whose two faces are already joined
/// with the other winding closes a cycle that reverses orientation. Each root is the
/// first face of its set, so a face's parity relative to the root is its flip.
pub(crate) fn make_consistent<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    hint: &[bool],
) -> Result<Consistent> {
    let m = mesh.face_count();
    let mut sets = ParityUnionFind::new(m);
    // the sheets of faces joined through manifold edges, which pair up first where
    // they meet other sheets
    let sheets = crate::surface::union_find::UnionFind::new(m);
    for g in he.groups(mesh).filter(|g| g.len() == 2) {
        sheets.union(g.face(0), g.face(1));
    }
    let mut conflict = None;
    for g in he.groups(mesh).filter(|g| g.len() >= 2) {
        let pairs = pair_faces(mesh, he, &g, |f| hint[f as usize], |f| sheets.find(f));
        for (i, j) in pairs {
            let (f, h) = (g.face(i), g.face(j));
            let same_way = runs_forward(mesh, he, &g, i) == runs_forward(mesh, he, &g, j);
            if !sets.join(f, h, same_way) && conflict.is_none() {
                conflict = Some((f, h));
            }
        }
    }
    let mut flip = vec![false; m];
    let mut comp_of_root = vec![u32::MAX; m];
    let mut members: Vec<Vec<u32>> = Vec::new();
    for f in 0..m {
        if he.skipped[f] {
            continue;
        }
        let (root, parity) = sets.find(f as u32);
        flip[f] = parity;
        let k = &mut comp_of_root[root as usize];
        if *k == u32::MAX {
            *k = members.len() as u32;
            members.push(Vec::new());
        }
        members[*k as usize].push(f as u32);
    }
    if let Some((f, h)) = conflict {
        let k = comp_of_root[sets.find(f).0 as usize];
        return Err(Error::Topology(format!(
            "component {k} cannot be oriented (it is one-sided, like a Möbius strip or a \
             Klein bottle: faces {f} and {h} disagree whichever way they are wound), so it \
             bounds no solid"
        )));
    }
    let comps = members
        .into_iter()
        .map(|faces| {
            let disagreeing = faces.iter().filter(|&&f| flip[f as usize]).count();
            let (lo, hi) = bounds(mesh, &faces);
            Component {
                faces,
                disagreeing,
                volume: 0.0,
                lo,
                hi,
            }
        })
        .collect();
    Ok((flip, comps))
}

/// Union-find whose every element keeps its parity relative to its parent; the root of
/// a set is its smallest element.
pub(crate) struct ParityUnionFind {
    parent: Vec<u32>,
    parity: Vec<bool>,
}

impl ParityUnionFind {
    fn new(n: usize) -> Self {
        ParityUnionFind {
            parent: (0..n as u32).collect(),
            parity: vec![false; n],
        }
    }

    /// The root of `x` and the parity of `x` relative to it, compressing the path.
    fn find(&mut self, x: u32) -> (u32, bool) {
        let (mut root, mut total) = (x, false);
        while self.parent[root as usize] != root {
            total ^= self.parity[root as usize];
            root = self.parent[root as usize];
        }
        // every node on the path now points at the root, with its parity to the root
        let (mut y, mut to_root) = (x, total);
        while self.parent[y as usize] != y {
            let next = self.parent[y as usize];
            let next_to_root = to_root ^ self.parity[y as usize];
            self.parent[y as usize] = root;
            self.parity[y as usize] = to_root;
            (y, to_root) = (next, next_to_root);
        }
        (root, total)
    }

    /// Joins `a` and `b` with `parity(b) = parity(a) ^ differ`; false when they are
    /// already in one set with the other relation.
    fn join(&mut self, a: u32, b: u32, differ: bool) -> bool {
        let ((ra, pa), (rb, pb)) = (self.find(a), self.find(b));
        if ra == rb {
            return pa ^ pb == differ;
        }
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        self.parent[hi as usize] = lo;
        self.parity[hi as usize] = pa ^ pb ^ differ;
        true
    }
}
