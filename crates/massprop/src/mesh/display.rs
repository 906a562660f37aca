//! The mesh as a viewer draws it: the faces as given with only the vertices they use,
//! or, past a face budget, a vertex-clustered simplification (vertices snapped to a
//! grid, each cluster at the mean of its vertices, collapsed and repeated faces
//! dropped). Only for display: nothing is integrated on it. The HTML report and the
//! browser page draw the same simplification.
//!
//! ```
//! use massprop::mesh::display::display_mesh;
//! let cube = massprop::shapes::box_mesh([0.0; 3], [1.0; 3]);
//! let shown = display_mesh(&cube.view(), 100);
//! assert!(!shown.simplified && shown.indices.len() == 36);
//! let coarse = display_mesh(&cube.view(), 4);
//! assert!(coarse.simplified && coarse.indices.len() / 3 <= 12);
//! ```
use std::collections::{HashMap, HashSet};

use crate::mesh::{FaceIndex, MeshView};

/// A mesh to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayMesh {
    /// `3n` coordinates.
    pub positions: Vec<f64>,
    /// `3m` vertex indices.
    pub indices: Vec<u32>,
    /// Whether the faces were simplified (more than the budget were given).
    pub simplified: bool,
}

/// The attempts at a coarser grid before the last one is taken as it is.
const ATTEMPTS: usize = 8;

/// The mesh to draw, with about `limit` faces at most.
pub fn display_mesh<I: FaceIndex>(mesh: &MeshView<'_, I>, limit: usize) -> DisplayMesh {
    let vertices = mesh.vertices();
    // a view's indices are in range
    let faces: Vec<u32> = mesh
        .faces()
        .iter()
        .map(|i| i.to_index().unwrap_or_default() as u32)
        .collect();
    if faces.len() / 3 <= limit {
        return used_only(vertices, &faces);
    }
    let n = vertices.len() / 3;
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in vertices.chunks_exact(3) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let mut cells = ((limit as f64 / 2.0).sqrt() as i64) + 1;
    for attempt in 0.. {
        // each vertex's cell, numbered in the order the vertices first reach it
        let mut cell_of: HashMap<i64, u32> = HashMap::new();
        let mut sums: Vec<[f64; 4]> = Vec::new();
        let mut cluster = Vec::with_capacity(n);
        for p in vertices.chunks_exact(3) {
            let mut key = 0i64;
            for k in 0..3 {
                let q =
                    ((p[k] - lo[k]) / (hi[k] - lo[k]).max(1e-300) * cells as f64).floor() as i64;
                key = key * (cells + 1) + q;
            }
            let next = cell_of.len() as u32;
            let c = *cell_of.entry(key).or_insert(next);
            if c == next {
                sums.push([0.0; 4]);
            }
            let s = &mut sums[c as usize];
            s[0] += p[0];
            s[1] += p[1];
            s[2] += p[2];
            s[3] += 1.0;
            cluster.push(c);
        }
        let mut seen = HashSet::new();
        let mut kept = Vec::new();
        for f in faces.chunks_exact(3) {
            let t = [
                cluster[f[0] as usize],
                cluster[f[1] as usize],
                cluster[f[2] as usize],
            ];
            if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] && seen.insert(t) {
                kept.extend(t);
            }
        }
        if kept.len() / 3 <= limit || attempt + 1 == ATTEMPTS {
            let positions = sums
                .iter()
                .flat_map(|s| [s[0] / s[3], s[1] / s[3], s[2] / s[3]])
                .collect();
            return DisplayMesh {
                positions,
                indices: kept,
                simplified: true,
            };
        }
        cells = (cells as f64 * 0.8) as i64;
    }
    unreachable!("the last attempt returns")
}

/// The faces as given, over only the vertices they use (in their order).
fn used_only(vertices: &[f64], faces: &[u32]) -> DisplayMesh {
    let mut used = vec![false; vertices.len() / 3];
    for &i in faces {
        used[i as usize] = true;
    }
    let mut index = vec![0u32; used.len()];
    let mut positions = Vec::new();
    for (v, &u) in used.iter().enumerate() {
        if u {
            index[v] = (positions.len() / 3) as u32;
            positions.extend_from_slice(&vertices[3 * v..3 * v + 3]);
        }
    }
    DisplayMesh {
        positions,
        indices: faces.iter().map(|&i| index[i as usize]).collect(),
        simplified: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unused_vertices_are_dropped_and_faces_kept() {
        let v = [9.0, 9.0, 9.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let shown = display_mesh(&MeshView::new(&v, &[1u32, 2, 3]).unwrap(), 10);
        assert_eq!(shown.positions, v[3..].to_vec());
        assert_eq!(shown.indices, vec![0, 1, 2]);
    }

    #[test]
    fn a_fine_sphere_is_simplified_within_its_budget_and_keeps_its_extent() {
        let m = crate::mesh::shapes::uv_sphere(100, 200);
        let shown = display_mesh(&m.view(), 2000);
        assert!(shown.simplified);
        assert!(
            shown.indices.len() / 3 <= 2000,
            "{}",
            shown.indices.len() / 3
        );
        let reach = shown
            .positions
            .chunks_exact(3)
            .map(|p| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt())
            .fold(0.0f64, f64::max);
        assert!(reach > 0.95 && reach <= 1.0 + 1e-12, "{reach}");
        // no collapsed and no repeated face
        let tris: Vec<&[u32]> = shown.indices.chunks_exact(3).collect();
        assert!(tris
            .iter()
            .all(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2]));
        let distinct: HashSet<&[u32]> = tris.iter().copied().collect();
        assert_eq!(distinct.len(), tris.len());
    }
}
