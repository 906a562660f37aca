//! Closing holes: each boundary loop gets a fan of triangles around the centroid of its
//! vertices, wound to continue the surrounding faces' orientation. The result is the
//! unique surface that definition gives, whatever the origin or vertex order, so the
//! mass properties of a scan with holes become well defined (and close to the truth
//! when the holes are small or flat).
use std::collections::HashMap;

use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::vector::{dot, triangle_normal};
use crate::surface::half_edges::HalfEdges;
use crate::Mesh;

/// What [`close_holes`] added.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ClosedHoles {
    /// The input with one centroid vertex and a fan of faces per hole (input vertices
    /// and faces first, unchanged).
    pub mesh: Mesh,
    /// Boundary loops closed.
    pub holes: usize,
    /// Faces added.
    pub faces_added: usize,
    /// Total area of the added faces, mesh units².
    pub area_added: f64,
    /// Boundary edges in each closed loop (largest first, at most 10).
    pub largest_loops: Vec<usize>,
}

/// Closes every boundary loop of the mesh (after welding within `tolerance`).
/// Boundary edges are followed in the direction their face runs them; where several
/// loops touch at a vertex they are separated by taking the edges in order.
pub fn close_holes<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> ClosedHoles {
    let he = HalfEdges::new(mesh, tolerance);
    // boundary half-edges a -> b (welded ids), as their face runs them
    let mut next: HashMap<u32, Vec<u32>> = HashMap::new();
    let mut starts = Vec::new();
    for g in he.groups(mesh) {
        if g.len() == 1 {
            let (f, k) = (g.face(0), g.corner(0));
            let a = he.start(mesh, f, k);
            let b = he.start(mesh, f, (k + 1) % 3);
            next.entry(a).or_default().push(b);
            starts.push(a);
        }
    }
    starts.sort_unstable();
    let mut out = mesh.to_mesh();
    let mut loops: Vec<usize> = Vec::new();
    let mut area_added = 0.0;
    let mut faces_added = 0;
    for s in starts {
        let mut lp = vec![s];
        let mut at = s;
        let mut closed = false;
        while let Some(b) = next.get_mut(&at).and_then(|v| v.pop()) {
            if b == s {
                closed = true;
                break;
            }
            lp.push(b);
            at = b;
        }
        // an unfinished chain (boundary edges run against each other, from inconsistent
        // winding) is left open for the check to report
        if !closed || lp.len() < 3 {
            continue;
        }
        let c = centroid(mesh, &lp);
        let ci = (out.vertices.len() / 3) as u32;
        out.vertices.extend_from_slice(&c);
        for k in 0..lp.len() {
            let (a, b) = (lp[k], lp[(k + 1) % lp.len()]);
            // the existing face runs a -> b; the new one runs b -> a
            out.faces.extend_from_slice(&[b, a, ci]);
            area_added += area(mesh.vertex(b as usize), mesh.vertex(a as usize), c);
            faces_added += 1;
        }
        loops.push(lp.len());
    }
    let holes = loops.len();
    loops.sort_unstable_by(|a, b| b.cmp(a));
    loops.truncate(10);
    ClosedHoles {
        mesh: out,
        holes,
        faces_added,
        area_added,
        largest_loops: loops,
    }
}

/// The mean of the loop's vertices, summed relative to the first one so the rounding
/// does not depend on where the part sits.
fn centroid<I: FaceIndex>(mesh: &MeshView<'_, I>, lp: &[u32]) -> [f64; 3] {
    let p0 = mesh.vertex(lp[0] as usize);
    let mut s = [0.0; 3];
    for &i in lp {
        let p = mesh.vertex(i as usize);
        for k in 0..3 {
            s[k] += p[k] - p0[k];
        }
    }
    std::array::from_fn(|k| p0[k] + s[k] / lp.len() as f64)
}

fn area(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    let n = triangle_normal(a, b, c);
    0.5 * dot(n, n).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn an_open_box_is_closed_into_the_box() {
        let b = box_mesh([0.0; 3], [2.0, 2.0, 2.0]);
        // drop the two triangles of one side and the two of the opposite side
        let open = Mesh {
            vertices: b.vertices.clone(),
            faces: b.faces[12..].to_vec(),
            ..Mesh::default()
        };
        let c = close_holes(&open.view(), 0.0);
        assert_eq!((c.holes, c.faces_added), (2, 8));
        assert!((c.area_added - 8.0).abs() < 1e-12, "{}", c.area_added);
        let r = crate::surface::topology::check(&c.mesh.view());
        assert!(r.ok(), "{r:?}");
        assert!((r.signed_volume - 8.0).abs() < 1e-12);
    }
}
