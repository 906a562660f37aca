//! Welding a triangle soup of `f32` corners (binary STL) into an indexed mesh, in
//! parallel and cache-sized pieces.
//!
//! One map of every point is far larger than the caches, so each lookup would be a miss
//! to main memory. Instead the corners are partitioned by the top bits of their hash
//! (equal points share a partition), each partition is welded with its own small map,
//! and vertices are then numbered in order of first appearance: the same mesh, bit for
//! bit, as welding corner by corner in one map.
use crate::fasthash::FastHash;
use std::collections::HashMap;

/// Partitions (a power of two): each holds about 1/256 of the points, a map that fits
/// in a core's cache for soups of millions of triangles.
const PARTS: usize = 256;

/// The bits of a point, with −0 taken as +0 so that the two weld (as `f64` equality
/// would).
#[inline(always)]
fn key(p: [f32; 3]) -> [u32; 3] {
    p.map(|c| (c + 0.0).to_bits())
}

#[inline(always)]
fn part_of(k: &[u32; 3]) -> usize {
    use std::hash::BuildHasher;
    (FastHash.hash_one(k) >> 56) as usize & (PARTS - 1)
}

/// Welds `n` corners (`corner(c)` for `c` in `0..n`, three per face, in face order):
/// returns the flat `f64` vertex coordinates, in order of first appearance, and the
/// vertex of each corner.
pub(crate) fn weld_corners(
    n: usize,
    corner: impl Fn(usize) -> [f32; 3] + Sync,
) -> (Vec<f64>, Vec<u32>) {
    let part: Vec<u8> = map_range(n, |c| part_of(&key(corner(c))) as u8);
    // corners grouped by partition, in corner order within each (a counting sort)
    let mut start = [0usize; PARTS + 1];
    for &p in &part {
        start[p as usize + 1] += 1;
    }
    for p in 0..PARTS {
        start[p + 1] += start[p];
    }
    // the points are copied next to their corner number, so that each partition reads
    // its own contiguous run instead of one scattered corner in every few hundred
    let mut next = start;
    let mut order = vec![([0u32; 3], 0u32); n];
    for (c, &p) in part.iter().enumerate() {
        order[next[p as usize]] = (key(corner(c)), c as u32);
        next[p as usize] += 1;
    }
    drop(part);
    // the first corner with the same point, partition by partition
    let first_of = |p: usize| -> Vec<u32> {
        let members = &order[start[p]..start[p + 1]];
        let mut seen: HashMap<[u32; 3], u32, FastHash> =
            HashMap::with_capacity_and_hasher(members.len() / 4 + 1, FastHash);
        members
            .iter()
            .map(|&(k, c)| *seen.entry(k).or_insert(c))
            .collect()
    };
    let firsts: Vec<Vec<u32>> = map_range(PARTS, first_of);
    let mut rep = vec![0u32; n];
    for (p, fs) in firsts.into_iter().enumerate() {
        for (&(_, c), f) in order[start[p]..start[p + 1]].iter().zip(fs) {
            rep[c as usize] = f;
        }
    }
    drop(order);
    // number the points in order of first appearance; `rep[c] ≤ c`, so the number of
    // a corner's first corner is known when the corner is reached
    let mut ids = vec![0u32; n];
    let mut vertices = Vec::with_capacity(3 * (n / 6 + 3));
    for c in 0..n {
        let f = rep[c] as usize;
        if f == c {
            ids[c] = (vertices.len() / 3) as u32;
            vertices.extend(corner(c).map(f64::from));
        }
        rep[c] = ids[f];
    }
    (vertices, rep)
}

/// `(0..n).map(f).collect()`, on all threads when the `parallel` feature is on.
fn map_range<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync + Send) -> Vec<T> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map(f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    (0..n).map(f).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_mesh_as_welding_corner_by_corner() {
        // a soup with repeats near and far, and a −0 that must weld with +0
        let mut pts: Vec<[f32; 3]> = Vec::new();
        let mut state = 12345u64;
        for i in 0..30_000 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let r = (state >> 33) as usize;
            let p = if i > 10 && !r.is_multiple_of(3) {
                pts[r % pts.len()]
            } else {
                [
                    (r % 97) as f32 * 0.25,
                    (r % 89) as f32,
                    (r % 83) as f32 - 40.0,
                ]
            };
            pts.push(p);
        }
        pts[7] = [0.0, 1.0, 2.0];
        pts[8] = [-0.0, 1.0, 2.0];
        let (v, ids) = weld_corners(pts.len(), |c| pts[c]);
        let mut w = super::super::Welder::with_capacity(pts.len() / 3);
        for t in pts.chunks_exact(3) {
            w.face([0, 1, 2].map(|k| t[k].map(f64::from)));
        }
        let want = w.finish();
        assert_eq!(ids, want.faces);
        assert_eq!(v, want.vertices);
        assert_eq!(ids[7], ids[8]);
    }
}
