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

/// Half the diagonal of the bounding box: the length scale `L` of the body.
pub fn half_diagonal<I: FaceIndex>(mesh: &MeshView<'_, I>) -> f64 {
    let (lo, hi) = mesh.bounds();
    let d: f64 = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum();
    0.5 * d.sqrt()
}
