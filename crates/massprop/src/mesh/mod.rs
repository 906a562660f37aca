//! Triangle meshes: an owned [`Mesh`] and a borrowed [`MeshView`] over flat arrays.
//!
//! The view is what every kernel takes, so numpy arrays (or any flat buffers) are read in
//! place: `vertices` holds `3n` coordinates `x0 y0 z0 x1 ...`, `faces` holds `3m` vertex
//! indices. Faces are wound counter-clockwise seen from outside (outward normals).
//!
//! Layer 1: the mesh types, their validation, units, welding and simple shapes.
//! Imports `numeric` only.
pub mod affine;
pub mod budget;
pub(crate) mod dedup;
pub mod display;
pub(crate) mod distinct;
pub(crate) mod fasthash;
pub mod frame;
pub(crate) mod labels;
pub mod scene;
pub mod shapes;
pub mod storage;
pub mod units;
pub mod weld;

use crate::mesh::units::LengthUnit;
use crate::{Error, Result};

/// An integer type usable as a vertex index (`u32`, `u64`, `i32`, `i64`, `usize`).
pub trait FaceIndex: Copy + Send + Sync + 'static {
    /// The index as `usize`, or `None` when it is negative or does not fit.
    fn to_index(self) -> Option<usize>;

    /// Whether every index in `indices` is a vertex number below `n`. (A min/max
    /// reduction, which vectorises, rather than a test per index.)
    fn all_below(indices: &[Self], n: usize) -> bool;
}

macro_rules! face_index {
    ($($t:ty),*) => {$(
        impl FaceIndex for $t {
            #[inline(always)]
            fn to_index(self) -> Option<usize> {
                usize::try_from(self).ok()
            }

            fn all_below(indices: &[Self], n: usize) -> bool {
                let (lo, hi) = indices
                    .iter()
                    .fold((<$t>::MAX, <$t>::MIN), |(lo, hi), &i| (lo.min(i), hi.max(i)));
                indices.is_empty()
                    || (lo.to_index().is_some() && matches!(hi.to_index(), Some(h) if h < n))
            }
        }
    )*};
}
face_index!(u32, u64, i32, i64, usize);

/// A borrowed triangle mesh over flat coordinate and index arrays.
#[derive(Debug, Clone, Copy)]
pub struct MeshView<'a, I: FaceIndex = u32> {
    vertices: &'a [f64],
    faces: &'a [I],
    bounds: ([f64; 3], [f64; 3]),
}

impl<'a, I: FaceIndex> MeshView<'a, I> {
    /// Wraps flat arrays after checking them: lengths multiple of 3, every index in
    /// range, every coordinate finite. No faces is a valid view (its check is empty);
    /// the computations refuse it ("the mesh has no faces").
    ///
    /// ```
    /// use massprop::MeshView;
    /// let v = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
    /// assert_eq!(MeshView::new(&v, &[0u32, 1, 2]).unwrap().face_count(), 1);
    /// let e = MeshView::new(&v, &[0u32, 1, 3]).unwrap_err().to_string();
    /// assert!(e.contains("3"), "{e}"); // the index out of range is named
    /// assert!(MeshView::new(&[f64::NAN; 9], &[0u32, 1, 2]).is_err());
    /// assert_eq!(MeshView::new(&v, &[] as &[u32]).unwrap().face_count(), 0);
    /// ```
    pub fn new(vertices: &'a [f64], faces: &'a [I]) -> Result<Self> {
        if !vertices.len().is_multiple_of(3) {
            return Err(Error::InvalidMesh(format!(
                "vertices must have 3 coordinates each: got {} numbers",
                vertices.len()
            )));
        }
        if !faces.len().is_multiple_of(3) {
            return Err(Error::InvalidMesh(format!(
                "faces must have 3 indices each: got {} numbers",
                faces.len()
            )));
        }
        let n = vertices.len() / 3;
        // One parallel pass per array, fused with the bounding box; the serial search
        // for the first offender runs only when there is one, to name it.
        let (bounds, finite) = scan_vertices(vertices);
        if !finite {
            let k = vertices.iter().position(|c| !c.is_finite()).unwrap_or(0);
            return Err(Error::InvalidMesh(format!(
                "vertex {} has a non-finite coordinate ({})",
                k / 3,
                vertices[k]
            )));
        }
        if !indices_below(faces, n) {
            for (k, &i) in faces.iter().enumerate() {
                if !matches!(i.to_index(), Some(i) if i < n) {
                    let valid = match n {
                        0 => "there are no vertices".to_string(),
                        1 => "there is 1 vertex (valid index: 0)".to_string(),
                        n => format!(
                            "there are only {n} vertices (valid indices: 0 to {})",
                            n - 1
                        ),
                    };
                    return Err(Error::InvalidMesh(format!(
                        "face {} refers to vertex {} but {valid}",
                        k / 3,
                        index_text(i)
                    )));
                }
            }
        }
        Ok(MeshView {
            vertices,
            faces,
            bounds,
        })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.vertices.len() / 3
    }

    /// Number of triangles.
    pub fn face_count(&self) -> usize {
        self.faces.len() / 3
    }

    /// The flat coordinate array.
    pub fn vertices(&self) -> &'a [f64] {
        self.vertices
    }

    /// The flat index array.
    pub fn faces(&self) -> &'a [I] {
        self.faces
    }

    /// Vertex `i` as a point.
    #[inline(always)]
    pub fn vertex(&self, i: usize) -> [f64; 3] {
        [
            self.vertices[3 * i],
            self.vertices[3 * i + 1],
            self.vertices[3 * i + 2],
        ]
    }

    /// The three vertex indices of face `f` (validated at construction).
    #[inline(always)]
    pub fn face(&self, f: usize) -> [usize; 3] {
        let g = |k: usize| self.faces[3 * f + k].to_index().unwrap_or(0);
        [g(0), g(1), g(2)]
    }

    /// The three corners of face `f`.
    #[inline(always)]
    pub fn triangle(&self, f: usize) -> [[f64; 3]; 3] {
        let [a, b, c] = self.face(f);
        [self.vertex(a), self.vertex(b), self.vertex(c)]
    }

    /// Axis-aligned bounding box `(min, max)` of all vertices (found when the view
    /// was made; `+∞, −∞` when there are none).
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        self.bounds
    }

    /// An owned copy with `u32` indices.
    pub fn to_mesh(&self) -> Mesh {
        Mesh {
            vertices: self.vertices.to_vec(),
            faces: (0..self.face_count())
                .flat_map(|f| self.face(f).map(|i| i as u32))
                .collect(),
            ..Mesh::default()
        }
    }
}

/// The bounding box of flat coordinates, and whether every coordinate is finite.
fn scan_vertices(vertices: &[f64]) -> (([f64; 3], [f64; 3]), bool) {
    let empty = (([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), true);
    crate::numeric::accumulate::reduce_chunks(
        vertices.len() / 3,
        empty,
        |range| scan_block(&vertices[3 * range.start..3 * range.end]),
        |acc, ((lo, hi), ok)| {
            for k in 0..3 {
                acc.0 .0[k] = acc.0 .0[k].min(lo[k]);
                acc.0 .1[k] = acc.0 .1[k].max(hi[k]);
            }
            acc.1 &= ok;
        },
    )
}

/// [`scan_vertices`] of one block of whole vertices. Four vertices (12 numbers) are
/// taken at a time, lane `j` always holding coordinate `j mod 3`, so the minimum,
/// maximum and finiteness run as independent vector lanes, not as one dependent chain
/// per coordinate.
fn scan_block(coordinates: &[f64]) -> (([f64; 3], [f64; 3]), bool) {
    const W: usize = 12;
    let mut lo = [f64::INFINITY; W];
    let mut hi = [f64::NEG_INFINITY; W];
    // finite iff 0·x is 0 (NaN and ±∞ give NaN): one multiply, no branch
    let mut nonfinite = [0.0f64; W];
    let mut update = |j: usize, x: f64| {
        // `<`, not `f64::min`: a NaN is caught by `nonfinite`, so the NaN rules of
        // `min` are not needed and the comparison maps onto one vector instruction
        lo[j] = if x < lo[j] { x } else { lo[j] };
        hi[j] = if x > hi[j] { x } else { hi[j] };
        nonfinite[j] += x * 0.0;
    };
    let mut blocks = coordinates.chunks_exact(W);
    for p in &mut blocks {
        for (j, &x) in p.iter().enumerate() {
            update(j, x);
        }
    }
    for (j, &x) in blocks.remainder().iter().enumerate() {
        update(j, x);
    }
    let mut bounds = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for j in 0..W {
        bounds.0[j % 3] = bounds.0[j % 3].min(lo[j]);
        bounds.1[j % 3] = bounds.1[j % 3].max(hi[j]);
    }
    (bounds, nonfinite.iter().sum::<f64>() == 0.0)
}

/// Whether every index is a valid vertex number below `n`.
fn indices_below<I: FaceIndex>(faces: &[I], n: usize) -> bool {
    crate::numeric::accumulate::reduce_chunks(
        faces.len(),
        true,
        |range| I::all_below(&faces[range], n),
        |acc, ok| *acc &= ok,
    )
}

fn index_text<I: FaceIndex>(i: I) -> String {
    match i.to_index() {
        Some(i) => i.to_string(),
        None => "a negative or oversized index".to_string(),
    }
}

/// An owned triangle mesh with `u32` indices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// Flat coordinates, 3 per vertex.
    pub vertices: Vec<f64>,
    /// Flat vertex indices, 3 per face.
    pub faces: Vec<u32>,
    /// The named pieces of the file (OBJ objects and groups, glTF nodes, 3MF objects),
    /// each a contiguous range of faces; empty when the file has no such structure.
    pub parts: Vec<Part>,
    /// The length unit the file declares (glTF: metres, 3MF: its `unit`), if any.
    pub unit: Option<LengthUnit>,
    /// How the file stored the coordinates (`None`: not read from a file), for the
    /// input sensitivity of the results.
    pub storage: Option<storage::Storage>,
}

/// A named piece of a mesh file: the faces `faces.start..faces.end`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Part {
    /// The name in the file (`object/group` for OBJ), or a generated `#k`.
    pub name: String,
    /// The range of face indices.
    pub faces: std::ops::Range<usize>,
}

impl Mesh {
    /// A mesh from points and index triples (not validated until viewed).
    pub fn from_points(points: &[[f64; 3]], triangles: &[[u32; 3]]) -> Self {
        Mesh {
            vertices: points.iter().flatten().copied().collect(),
            faces: triangles.iter().flatten().copied().collect(),
            ..Mesh::default()
        }
    }

    /// A view of the faces of one part (all vertices, that part's faces).
    pub fn part_view(&self, part: &Part) -> Result<MeshView<'_, u32>> {
        let r = 3 * part.faces.start..3 * part.faces.end;
        match self.faces.get(r) {
            Some(f) => MeshView::new(&self.vertices, f),
            None => Err(Error::InvalidArgument(format!(
                "part '{}' covers faces {:?} but the mesh has {}",
                part.name,
                part.faces,
                self.faces.len() / 3
            ))),
        }
    }

    /// A checked view of the mesh (see [`MeshView::new`]).
    pub fn try_view(&self) -> Result<MeshView<'_, u32>> {
        MeshView::new(&self.vertices, &self.faces)
    }

    /// A view of the mesh; panics if the mesh is malformed (use [`Mesh::try_view`] for
    /// untrusted data).
    pub fn view(&self) -> MeshView<'_, u32> {
        self.try_view().expect("malformed mesh")
    }

    /// Applies `f` to every vertex (a translation, a rotation...).
    pub fn map_vertices(&self, mut f: impl FnMut([f64; 3]) -> [f64; 3]) -> Mesh {
        let vertices = self
            .vertices
            .chunks_exact(3)
            .flat_map(|p| f([p[0], p[1], p[2]]))
            .collect();
        Mesh {
            vertices,
            faces: self.faces.clone(),
            parts: self.parts.clone(),
            unit: self.unit,
            // the new coordinates were computed, not stored
            storage: None,
        }
    }

    /// The meshes one after the other as one mesh, each one's faces renumbered past the
    /// vertices before it (no parts, no unit).
    pub(crate) fn joined(meshes: &[&Mesh]) -> Mesh {
        let mut all = Mesh::default();
        for m in meshes {
            let base = (all.vertices.len() / 3) as u32;
            all.vertices.extend(&m.vertices);
            all.faces.extend(m.faces.iter().map(|i| i + base));
        }
        all
    }

    /// The same surface with every face wound the other way (inside out).
    pub fn flipped(&self) -> Mesh {
        let faces = self
            .faces
            .chunks_exact(3)
            .flat_map(|t| [t[0], t[2], t[1]])
            .collect();
        Mesh {
            vertices: self.vertices.clone(),
            faces,
            parts: self.parts.clone(),
            unit: self.unit,
            storage: self.storage,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_out_of_range_and_nan() {
        let v = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let e = MeshView::new(&v, &[0u32, 1, 3]).unwrap_err();
        assert!(e.to_string().contains("face 0 refers to vertex 3"), "{e}");
        let e = MeshView::new(&v, &[0i64, -1, 2]).unwrap_err();
        assert!(e.to_string().contains("negative"), "{e}");
        let mut w = v;
        w[4] = f64::NAN;
        let e = MeshView::new(&w, &[0u32, 1, 2]).unwrap_err();
        assert!(e.to_string().contains("vertex 1 has a non-finite"), "{e}");
        assert!(MeshView::new(&v[..8], &[0u32, 1, 2]).is_err());
    }

    /// Coordinates spanning several 4-vertex blocks, several parallel chunks and a
    /// ragged remainder, so that every lane and the tail are exercised.
    fn cloud(n: usize) -> Vec<f64> {
        (0..3 * n)
            .map(|i| ((i * 7919) % 1009) as f64 - 500.25)
            .collect()
    }

    #[test]
    fn bounds_are_the_coordinatewise_extremes() {
        for n in [1, 3, 4, 5, 4096 * 2 + 7] {
            let v = cloud(n);
            let (lo, hi) = scan_vertices(&v);
            let mut want = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            for p in v.chunks_exact(3) {
                for k in 0..3 {
                    want.0[k] = want.0[k].min(p[k]);
                    want.1[k] = want.1[k].max(p[k]);
                }
            }
            assert_eq!((lo, hi), (want, true), "n = {n}");
        }
    }

    #[test]
    fn every_non_finite_coordinate_is_found_wherever_it_is() {
        let n = 4096 + 5;
        let faces = [0u32, 1, 2];
        for k in [0, 1, 2, 5, 11, 12, 3 * 4096 + 1, 3 * n - 1] {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut v = cloud(n);
                v[k] = bad;
                let e = MeshView::new(&v, &faces).unwrap_err().to_string();
                assert!(
                    e.contains(&format!("vertex {} has a non-finite", k / 3)),
                    "{e}"
                );
            }
        }
    }

    #[test]
    fn every_index_type_rejects_what_is_not_a_vertex() {
        let v = cloud(5);
        let ok = [0usize, 1, 4, 4, 3, 2];
        assert!(MeshView::new(&v, &ok).is_ok());
        assert!(MeshView::new(&v, &ok.map(|i| i as u32)).is_ok());
        assert!(MeshView::new(&v, &ok.map(|i| i as i32)).is_ok());
        assert!(MeshView::new(&v, &ok.map(|i| i as i64)).is_ok());
        assert!(MeshView::new(&v, &ok.map(|i| i as u64)).is_ok());
        for at in 0..6 {
            let mut f = ok.map(|i| i as i64);
            f[at] = 5;
            let e = MeshView::new(&v, &f).unwrap_err().to_string();
            assert!(
                e.contains(&format!("face {} refers to vertex 5", at / 3)),
                "{e}"
            );
            f[at] = i64::MIN;
            assert!(MeshView::new(&v, &f)
                .unwrap_err()
                .to_string()
                .contains("negative"));
            let mut g = ok.map(|i| i as u32);
            g[at] = u32::MAX;
            assert!(MeshView::new(&v, &g).is_err());
            let mut g = ok.map(|i| i as i32);
            g[at] = -1;
            assert!(MeshView::new(&v, &g).is_err());
        }
    }
}
