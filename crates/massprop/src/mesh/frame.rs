//! The local frame the integration runs in.
//!
//! Moments about the mesh origin of a part placed far away are sums of huge terms that
//! cancel (a 1 m part 1 km away loses ~12 of 16 digits). Integrating about a point near
//! the body keeps every term of the size of the body; results are shifted analytically
//! afterwards. The bounding-box centre is used: when the body is far from the origin,
//! every coordinate is then within a factor 2 of the centre's, so `v − o` is exact
//! (Sterbenz's lemma) and the local geometry is the input geometry.
use crate::mesh::{FaceIndex, MeshView};

/// The integration origin of a mesh: the centre of its bounding box.
pub fn local_origin<I: FaceIndex>(mesh: &MeshView<'_, I>) -> [f64; 3] {
    let (lo, hi) = mesh.bounds();
    std::array::from_fn(|k| {
        if lo[k] <= hi[k] {
            lo[k] + 0.5 * (hi[k] - lo[k])
        } else {
            0.0
        }
    })
}

/// An origin about which `v − o` is exact for every vertex, per axis: the centre of
/// the bounding box when the body lies on one side of zero within a factor 2.5 of its
/// near end (`0 < lo ≤ hi ≤ 2.5 lo`, or the mirror: every coordinate is then within a
/// factor 2 of the centre, Sterbenz's lemma), else zero (`v − 0 = v`).
///
/// The double-double reference of the error bounds and of thin walls integrates about
/// it: a rounded shift would move each vertex by up to half an ulp of `v − o`, which
/// costs a thin part many ulps (its faces' determinants are many times its volume). The
/// kernel stays about [`local_origin`], where the coordinates are smallest (about this
/// origin they can be 3× larger, and the second moments lose a bit or two).
pub fn exact_origin<I: FaceIndex>(mesh: &MeshView<'_, I>) -> [f64; 3] {
    let (lo, hi) = mesh.bounds();
    std::array::from_fn(|k| exact_origin_on_axis(lo[k], hi[k]))
}

/// [`exact_origin`] on one axis, for coordinates in `[lo, hi]`.
pub fn exact_origin_on_axis(lo: f64, hi: f64) -> f64 {
    let (near, far) = if lo.is_nan() || hi.is_nan() || lo > hi {
        return 0.0; // no vertices (or not numbers)
    } else if lo > 0.0 {
        (lo, hi)
    } else if hi < 0.0 {
        (-hi, -lo)
    } else {
        return 0.0;
    };
    if far <= 2.5 * near {
        lo + 0.5 * (hi - lo)
    } else {
        0.0
    }
}

/// Half the diagonal of the bounding box: the length scale `L` of the body.
pub fn half_diagonal<I: FaceIndex>(mesh: &MeshView<'_, I>) -> f64 {
    let (lo, hi) = mesh.bounds();
    let d: f64 = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum();
    0.5 * d.sqrt()
}
