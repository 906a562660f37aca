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
            let (order, angle) = angular_order(mesh, g, &forward);
            // a stack: faces at one angle running the edge one way (coincident copies of
            // a face), in face order, so that the k-th copy of one face pairs with the
            // k-th copy of its neighbour
            let stack: Vec<(u64, bool)> = angle
                .iter()
                .map(|a| a.to_bits())
                .zip(forward.iter().copied())
                .collect();
            pair_in_order(&order, &forward, &pieces, &stack)
        }
    }
}

/// Pairs faces given in angular order: the two faces of a sheet that has exactly two
/// neighbouring faces on the edge first, then solid wedges (a backward face followed
/// by a forward one), then among the faces left, the wedges of inside-out parts (a
/// forward face followed by a backward one), then neighbours whatever their winding.
/// Consecutive faces with equal `stack` keys (one angle, one direction) are one stack
/// of coincident faces: a wedge between two stacks pairs their faces one to one, in
/// order, however many there are.
fn pair_in_order(
    order: &[usize],
    forward: &[bool],
    pieces: &[u32],
    stack: &[(u64, bool)],
) -> Pairs {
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
    let left: Vec<usize> = (0..n).filter(|&i| !taken[i]).map(|i| order[i]).collect();
    let mut ring = stacks(&left, stack);
    for wedge in [(false, true), (true, false)] {
        ring = take_wedges(ring, forward, wedge, &mut pairs);
    }
    let left: Vec<usize> = ring.into_iter().flatten().collect();
    for two in left.chunks_exact(2) {
        pairs.push((two[0], two[1]));
    }
    pairs
}

/// The faces of `ring` (in angular order) as runs of equal `stack` keys.
fn stacks(ring: &[usize], stack: &[(u64, bool)]) -> Vec<Vec<usize>> {
    let mut out: Vec<Vec<usize>> = Vec::new();
    for &f in ring {
        match out.last_mut() {
            Some(run) if stack[run[0]] == stack[f] => run.push(f),
            _ => out.push(vec![f]),
        }
    }
    out
}

/// Pairs the faces of each stack of the cyclic sequence `ring` whose direction is
/// `wedge.0` with those of the next stack when that one's is `wedge.1`, one to one in
/// order; returns the stacks with faces left, in order.
fn take_wedges(
    ring: Vec<Vec<usize>>,
    forward: &[bool],
    wedge: (bool, bool),
    pairs: &mut Pairs,
) -> Vec<Vec<usize>> {
    let n = ring.len();
    if n < 2 {
        return ring;
    }
    // a stack has one direction, so it is the first of a wedge or the second of one,
    // never both: one count of the faces taken from each
    let mut taken = vec![0usize; n];
    for i in 0..n {
        let j = (i + 1) % n;
        if forward[ring[i][0]] == wedge.0 && forward[ring[j][0]] == wedge.1 {
            let k = ring[i].len().min(ring[j].len());
            for m in 0..k {
                pairs.push((ring[i][m], ring[j][m]));
            }
            taken[i] = k;
            taken[j] = k;
        }
    }
    ring.into_iter()
        .enumerate()
        .map(|(i, s)| s[taken[i]..].to_vec())
        .filter(|s| !s.is_empty())
        .collect()
}

/// The group's faces sorted by the angle of their third vertex about the edge; at
/// equal angles, forward faces first, then in face order. Also the angle of each.
fn angular_order<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    g: &Group<'_>,
    forward: &[bool],
) -> (Vec<usize>, Vec<f64>) {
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
    keyed.sort_by(|x, y| {
        x.0.total_cmp(&y.0)
            .then(x.1.cmp(&y.1))
            .then(g.face(x.2).cmp(&g.face(y.2)))
    });
    let mut angle = vec![0.0; g.len()];
    for &(a, _, i) in &keyed {
        angle[i] = a;
    }
    (keyed.into_iter().map(|(_, _, i)| i).collect(), angle)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each face at an angle of its own (no stacks).
    fn alone(forward: &[bool]) -> Vec<(u64, bool)> {
        (0..forward.len() as u64)
            .zip(forward.iter().copied())
            .collect()
    }

    fn pairs(order: &[usize], forward: &[bool]) -> Pairs {
        let own: Vec<u32> = (0..forward.len() as u32).collect();
        let mut p = pair_in_order(order, forward, &own, &alone(forward));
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
        let fw = [true, true, false, false];
        let p = pair_in_order(&[0, 1, 2, 3], &fw, &[7, 9, 9, 7], &alone(&fw));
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

    #[test]
    fn coincident_copies_pair_copy_by_copy() {
        // three copies of a part: its faces A (forward, one angle) and B (backward,
        // another), each given three times, the copies in face order
        let fw = [true, true, true, false, false, false];
        let stack: Vec<(u64, bool)> = fw.iter().map(|&f| (u64::from(!f), f)).collect();
        let own: Vec<u32> = (0..6).collect();
        let p = pair_in_order(&[0, 1, 2, 3, 4, 5], &fw, &own, &stack);
        assert_eq!(p, [(3, 0), (4, 1), (5, 2)]);
        // one copy inside out: its faces run the edge the other way, at the same angles
        let fw = [true, true, false, true, false, false];
        let stack: Vec<(u64, bool)> = [0, 0, 0, 1, 1, 1]
            .iter()
            .zip(fw)
            .map(|(&a, f)| (a, f))
            .collect();
        let p = pair_in_order(&[0, 1, 2, 3, 4, 5], &fw, &own, &stack);
        // the inside-out copy's faces pair with each other, the outward copies' theirs
        assert_eq!(p, [(2, 3), (4, 0), (5, 1)]);
    }
}
