//! Winding numbers: whether a point is inside a closed surface, from the solid angles
//! of its triangles; and the points just inside a surface that probe other surfaces
//! (nesting, overlaps).
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::vector::{cross, dot, sub};

/// The generalized winding number of a closed surface about `q` (±1 inside, 0 outside),
/// from the solid angles of its triangles (Van Oosterom and Strackee).
pub(crate) fn winding_number<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    faces: &[u32],
    flip: &[bool],
    q: [f64; 3],
) -> f64 {
    let mut total = 0.0;
    for &f in faces {
        let t = mesh.triangle(f as usize);
        let [a, b, c] = t.map(|p| sub(p, q));
        let (b, c) = if flip[f as usize] { (c, b) } else { (b, c) };
        let det = dot(a, cross(b, c));
        let (la, lb, lc) = (dot(a, a).sqrt(), dot(b, b).sqrt(), dot(c, c).sqrt());
        let den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
        total += 2.0 * libm::atan2(det, den);
    }
    total / (4.0 * std::f64::consts::PI)
}

/// Points just behind `count` faces spread over a component (wound as `flip` says,
/// all reversed when `reverse`): a step of 1e-5 of the face's size from its
/// centroid, against its normal; with `corners`, also from a point near each corner
/// (a thousandth of the way to the centroid), where parts that overlap only a little
/// are caught.
pub(crate) fn inner_points<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    faces: &[u32],
    flip: &[bool],
    reverse: bool,
    count: usize,
    corners: bool,
) -> Vec<[f64; 3]> {
    let step = faces.len().div_ceil(count).max(1);
    let mut out = Vec::new();
    for &f in faces.iter().step_by(step) {
        let t = mesh.triangle(f as usize);
        let mut n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        if flip[f as usize] != reverse {
            n = n.map(|x| -x);
        }
        let len = dot(n, n).sqrt();
        if len == 0.0 || !len.is_finite() {
            continue;
        }
        // |n| is twice the area: a step of 1e-5 √area along −n̂
        let h = 1e-5 * (0.5 * len).sqrt() / len;
        let c: [f64; 3] = std::array::from_fn(|k| (t[0][k] + t[1][k] + t[2][k]) / 3.0);
        let behind = |p: [f64; 3]| -> [f64; 3] { std::array::from_fn(|k| p[k] - h * n[k]) };
        out.push(behind(c));
        if corners {
            for v in t {
                out.push(behind(std::array::from_fn(|k| v[k] + 1e-3 * (c[k] - v[k]))));
            }
        }
    }
    out
}

/// Whether two closed, outward surfaces (the faces `a` and `b` of `mesh`, wound as
/// `flip` says) enclose volume in common: a point just inside one, behind one of
/// `probes` faces spread over it, has winding number one about the other. Surfaces
/// that only touch have their probes just outside each other.
pub(crate) fn volumes_overlap<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    a: &[u32],
    b: &[u32],
    flip: &[bool],
    probes: usize,
) -> bool {
    let inside = |x: &[u32], y: &[u32]| {
        inner_points(mesh, x, flip, false, probes, true)
            .into_iter()
            .any(|q| winding_number(mesh, y, flip, q) > 0.5)
    };
    inside(a, b) || inside(b, a)
}
