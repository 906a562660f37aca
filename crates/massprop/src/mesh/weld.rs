//! Welding: which vertices count as one for the surface checks (exactly equal positions,
//! or within a tolerance). Welding never moves the geometry that is integrated.
use std::collections::HashMap;

use crate::mesh::fasthash::FastHash;
use crate::mesh::{FaceIndex, MeshView};
use crate::{Error, Result};

/// Maps each vertex to the first vertex at exactly the same position (-0.0 == 0.0).
pub fn weld_exact<I: FaceIndex>(mesh: &MeshView<'_, I>) -> (Vec<u32>, usize) {
    let map = crate::mesh::dedup::first_occurrence(mesh.vertex_count(), |i| {
        mesh.vertex(i).map(|c| (c + 0.0).to_bits())
    });
    let distinct = map
        .iter()
        .enumerate()
        .filter(|&(i, &r)| r as usize == i)
        .count();
    (map, distinct)
}

/// Which vertices the surface checks count as one: no map at all when every vertex
/// already has its own position (the common case of an indexed mesh, found by
/// [`crate::mesh::distinct::all_distinct`] without building one).
pub(crate) struct Weld {
    /// The representative of each vertex; `None`: each vertex is its own.
    pub map: Option<Vec<u32>>,
    /// Distinct representatives.
    pub distinct: usize,
}

impl Weld {
    /// The weld of `mesh` within `tolerance` (see [`weld`]).
    pub(crate) fn of<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> Self {
        let exact = tolerance.is_nan() || tolerance <= 0.0; // as [`weld`] reads it
        if exact && crate::mesh::distinct::all_distinct(mesh) {
            return Weld {
                map: None,
                distinct: mesh.vertex_count(),
            };
        }
        let (map, distinct) = weld(mesh, tolerance);
        Weld {
            map: Some(map),
            distinct,
        }
    }

    /// The representative of vertex `i`.
    #[inline(always)]
    pub(crate) fn of_vertex(&self, i: usize) -> u32 {
        match &self.map {
            Some(m) => m[i],
            None => i as u32,
        }
    }

    /// The map itself, built when each vertex is its own.
    pub(crate) fn into_map(self, vertices: usize) -> Vec<u32> {
        self.map.unwrap_or_else(|| (0..vertices as u32).collect())
    }
}

/// The welding tolerance itself, or an error when it is not a finite length ≥ 0.
pub fn validate_tolerance(tolerance: f64) -> Result<f64> {
    if tolerance.is_finite() && tolerance >= 0.0 {
        Ok(tolerance)
    } else {
        Err(Error::BadValue {
            what: "weld_tolerance",
            value: tolerance,
            limit: "a finite length ≥ 0",
        })
    }
}

/// Maps each vertex to a representative vertex within `tolerance` (Euclidean, mesh
/// units) of it; `0` welds only exactly equal positions. Greedy in vertex order: a
/// vertex joins the first earlier representative within reach, so the result is
/// deterministic. Returns the map and the number of representatives.
pub fn weld<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> (Vec<u32>, usize) {
    if tolerance.is_nan() || tolerance <= 0.0 {
        return weld_exact(mesh);
    }
    let cell = |p: [f64; 3]| p.map(|c| (c / tolerance).floor() as i64);
    let mut grid: HashMap<[i64; 3], Vec<u32>, FastHash> = HashMap::default();
    let mut map = Vec::with_capacity(mesh.vertex_count());
    let mut distinct = 0;
    for i in 0..mesh.vertex_count() {
        let p = mesh.vertex(i);
        let c = cell(p);
        let mut found = None;
        'search: for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let Some(reps) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) else {
                        continue;
                    };
                    for &r in reps {
                        let q = mesh.vertex(r as usize);
                        let d2: f64 = (0..3).map(|k| (p[k] - q[k]) * (p[k] - q[k])).sum();
                        if d2 <= tolerance * tolerance {
                            found = Some(r);
                            break 'search;
                        }
                    }
                }
            }
        }
        let id = found.unwrap_or_else(|| {
            grid.entry(c).or_default().push(i as u32);
            distinct += 1;
            i as u32
        });
        map.push(id);
    }
    (map, distinct)
}
