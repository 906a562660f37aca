//! Welding a triangle soup of `f32` corners (binary STL) into an indexed mesh: equal
//! corners found by [`crate::mesh::dedup::first_occurrence`] (parallel, cache-sized), then
//! vertices numbered in order of first appearance, which is the same mesh, bit for bit,
//! as welding corner by corner in one map.

/// The bits of a point, with −0 taken as +0 so that the two weld (as `f64` equality
/// would).
#[inline(always)]
fn key(p: [f32; 3]) -> [u32; 3] {
    p.map(|c| (c + 0.0).to_bits())
}

/// Welds `n` corners (`corner(c)` for `c` in `0..n`, three per face, in face order):
/// returns the flat `f64` vertex coordinates, in order of first appearance, and the
/// vertex of each corner.
pub(crate) fn weld_corners(
    n: usize,
    corner: impl Fn(usize) -> [f32; 3] + Sync,
) -> (Vec<f64>, Vec<u32>) {
    let mut rep = crate::mesh::dedup::first_occurrence(n, |c| key(corner(c)));
    // number the points in order of first appearance, in place: `rep[c] ≤ c`, and a
    // first corner's entry is replaced by its number when it is reached, so a later
    // corner finds its first corner's number where its first corner was
    let mut vertices = Vec::with_capacity(3 * (n / 6 + 3));
    for c in 0..n {
        let f = rep[c] as usize;
        rep[c] = if f == c {
            vertices.extend(corner(c).map(f64::from));
            (vertices.len() / 3 - 1) as u32
        } else {
            rep[f]
        };
    }
    (vertices, rep)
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
