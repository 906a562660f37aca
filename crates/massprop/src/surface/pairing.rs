//! How the faces around a non-manifold edge pair up: the split of a surface along the
//! edges it shares between parts.
//!
//! Where two parts touch along an edge, four (or more) faces meet there. Sorted by
//! their angle about the edge, the faces alternate in the direction they run it, and
//! each solid wedge between two neighbours is bounded by a face running the edge one
//! way and the next face running it the other: those two are paired, as the two faces
//! of a manifold edge are. So two boxes sharing an edge or a face come apart into two
//! closed surfaces, each with its own volume (the standard construction of a
//! non-manifold boundary representation).
//!
//! A face that runs the edge `a → b` (welded endpoints, smaller first) has its normal
//! towards increasing angle about `b − a`; the solid lies behind it, so its wedge is
//! the one towards the previous face. Faces at equal angles (a face shared by two
//! parts, given twice) are ordered so the zero-width wedge between them is outside.
//! Faces left over (wound against their neighbours, or around an inside-out part)
//! are paired among themselves, the wedges of inside-out parts first.
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::vector::{cross, dot, sub};
use crate::surface::half_edges::{Group, HalfEdges};

/// Faces on one edge, as positions in its group, paired across the edge.
pub(crate) type Pairs = Vec<(usize, usize)>;

/// Whether the `i`-th face of the group runs the edge from its smaller welded endpoint.
pub(crate) fn runs_forward<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    g: &Group<'_>,
    i: usize,
) -> bool {
    he.start(mesh, g.face(i), g.corner(i)) == g.key[0]
}

/// Whether as many faces run the edge one way as the other (the closed-cycle
/// condition, edge by edge).
pub(crate) fn balanced<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    g: &Group<'_>,
) -> bool {
    let forward = (0..g.len())
        .filter(|&i| runs_forward(mesh, he, g, i))
        .count();
    2 * forward == g.len()
}

/// Non-manifold edges still run more often one way than the other once the faces
/// marked in `flip` are reversed.
pub(crate) fn unbalanced_after<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    flip: &[bool],
) -> usize {
    he.groups(mesh)
        .filter(|g| g.len() > 2)
        .filter(|g| {
            let forward = (0..g.len())
                .filter(|&i| runs_forward(mesh, he, g, i) != flip[g.face(i) as usize])
                .count();
            2 * forward != g.len()
        })
        .count()
}

/// The pairs of faces across the edge of `g`. A group of two is its own pair; a face
/// of a group of one, and a face no neighbour can take, is unpaired. `reversed(f)`:
/// face `f` is taken to be wound inward (its part is inside out, as far as the caller
/// knows), so its wedge is read the other way.
///
/// `piece(f)` names the sheet of faces joined to `f` through manifold edges, when the
/// caller knows it: two faces of one sheet, the only two of it at this edge and
/// neighbours around it, are one part's wedge whatever their winding.
pub(crate) fn pair_faces<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    he: &HalfEdges,
    g: &Group<'_>,
    reversed: impl Fn(u32) -> bool,
    piece: impl Fn(u32) -> u32,
) -> Pairs {
    match g.len() {
        0 | 1 => Vec::new(),
        2 => vec![(0, 1)],
        n => {
            let forward: Vec<bool> = (0..n)
                .map(|i| runs_forward(mesh, he, g, i) != reversed(g.face(i)))
                .collect();
            let pieces: Vec<u32> = (0..n).map(|i| piece(g.face(i))).collect();
            let order = angular_order(mesh, g, &forward);
            pair_in_order(&order, &forward, &pieces)
        }
    }
}

/// Pairs faces given in angular order: the two faces of a sheet that has exactly two
/// neighbouring faces on the edge first, then solid wedges (a backward face followed
/// by a forward one), then among the faces left, the wedges of inside-out parts (a
/// forward face followed by a backward one), then neighbours whatever their winding.
fn pair_in_order(order: &[usize], forward: &[bool], pieces: &[u32]) -> Pairs {
    let mut pairs = Vec::new();
    let n = order.len();
    let on_edge = |p: u32| pieces.iter().filter(|&&q| q == p).count();
    let mut taken = vec![false; n];
    for i in 0..n {
        let j = (i + 1) % n;
        let (a, b) = (order[i], order[j]);
        if pieces[a] == pieces[b] && on_edge(pieces[a]) == 2 && !taken[i] && !taken[j] {
            taken[i] = true;
            taken[j] = true;
            pairs.push((a, b));
        }
    }
    let mut left: Vec<usize> = (0..n).filter(|&i| !taken[i]).map(|i| order[i]).collect();
    for wedge in [(false, true), (true, false)] {
        left = take_wedges(&left, forward, wedge, &mut pairs);
    }
    for two in left.chunks_exact(2) {
        pairs.push((two[0], two[1]));
    }
    pairs
}

/// Pairs each face of the cyclic sequence `ring` whose direction is `wedge.0` with
/// the next one when that one's is `wedge.1`; returns the faces left, in order.
fn take_wedges(
    ring: &[usize],
    forward: &[bool],
    wedge: (bool, bool),
    pairs: &mut Pairs,
) -> Vec<usize> {
    let n = ring.len();
    if n < 2 {
        return ring.to_vec();
    }
    let mut taken = vec![false; n];
    for i in 0..n {
        let j = (i + 1) % n;
        let fits = forward[ring[i]] == wedge.0 && forward[ring[j]] == wedge.1;
        if fits && !taken[i] && !taken[j] {
            taken[i] = true;
            taken[j] = true;
            pairs.push((ring[i], ring[j]));
        }
    }
    (0..n).filter(|&i| !taken[i]).map(|i| ring[i]).collect()
}

/// The group's faces sorted by the angle of their third vertex about the edge; at
/// equal angles, forward faces first.
fn angular_order<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    g: &Group<'_>,
    forward: &[bool],
) -> Vec<usize> {
    let corner = |i: usize, k: u8| {
        let t = mesh.face(g.face(i) as usize);
        mesh.vertex(t[((g.corner(i) + k) % 3) as usize])
    };
    // the edge from the first face, from its smaller welded endpoint
    let (a, b) = if forward[0] {
        (corner(0, 0), corner(0, 1))
    } else {
        (corner(0, 1), corner(0, 0))
    };
    let d = sub(b, a);
    let dd = dot(d, d);
    let across = |i: usize| {
        let u = sub(corner(i, 2), a);
        let s = dot(u, d) / dd;
        [u[0] - s * d[0], u[1] - s * d[1], u[2] - s * d[2]]
    };
    let e1 = across(0);
    let e2 = cross(d, e1);
    let mut keyed: Vec<(f64, bool, usize)> = (0..g.len())
        .map(|i| {
            let u = across(i);
            (libm::atan2(dot(u, e2), dot(u, e1)), !forward[i], i)
        })
        .collect();
    keyed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    keyed.into_iter().map(|(_, _, i)| i).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pairs(order: &[usize], forward: &[bool]) -> Pairs {
        let own: Vec<u32> = (0..forward.len() as u32).collect();
        let mut p = pair_in_order(order, forward, &own);
        for x in p.iter_mut() {
            *x = (x.0.min(x.1), x.0.max(x.1));
        }
        p.sort_unstable();
        p
    }

    #[test]
    fn touching_parts_pair_by_wedge() {
        // around the edge: part A's faces at 0 (back) and 1 (fwd), part B's at 2, 3
        assert_eq!(
            pairs(&[0, 1, 2, 3], &[false, true, false, true]),
            [(0, 1), (2, 3)]
        );
        // faces of one sheet go together whatever their winding
        let p = pair_in_order(&[0, 1, 2, 3], &[true, true, false, false], &[7, 9, 9, 7]);
        assert_eq!(p, [(1, 2), (3, 0)]);
        // the wedge can wrap around the cut of the angles
        assert_eq!(
            pairs(&[0, 1, 2, 3], &[true, false, true, false]),
            [(0, 3), (1, 2)]
        );
    }

    #[test]
    fn an_inside_out_part_is_paired_after_the_solid_ones() {
        // B (faces 2, 3) is wound inward: its wedge is read the other way
        assert_eq!(
            pairs(&[0, 1, 2, 3], &[false, true, true, false]),
            [(0, 1), (2, 3)]
        );
        // a fin: three faces, the odd one out is left unpaired
        assert_eq!(pairs(&[0, 1, 2], &[false, true, true]), [(0, 1)]);
    }
}
