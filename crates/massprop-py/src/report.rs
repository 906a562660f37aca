//! The surface check's report as a frozen Python value.
use massprop::surface::topology;
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{on_welded_view, with_arrays, Faces};
use crate::counters::crossing;

/// What :func:`massprop.check` found about a surface. Vertices at exactly equal
/// positions (or within the welding tolerance) are welded first; edge examples are
/// pairs of input vertex indices.
#[pyclass(frozen, module = "massprop._core", name = "CheckReport")]
pub(crate) struct CheckReport {
    pub(crate) inner: massprop::CheckReport,
}

impl From<massprop::CheckReport> for CheckReport {
    fn from(inner: massprop::CheckReport) -> Self {
        CheckReport { inner }
    }
}

fn pairs(v: &[[usize; 2]]) -> Vec<(usize, usize)> {
    v.iter().map(|e| (e[0], e[1])).collect()
}

#[pymethods]
impl CheckReport {
    /// Vertices in the input.
    #[getter]
    fn vertices(&self) -> usize {
        self.inner.vertices
    }
    /// Faces in the input.
    #[getter]
    fn faces(&self) -> usize {
        self.inner.faces
    }
    /// Distinct vertex positions after welding.
    #[getter]
    fn welded_vertices(&self) -> usize {
        self.inner.welded_vertices
    }
    /// Every edge has exactly two faces.
    #[getter]
    fn watertight(&self) -> bool {
        self.inner.watertight
    }
    /// A closed cycle: every edge is run as often one way as the other (parts may touch
    /// along edges), so the volume integral does not depend on the origin.
    #[getter]
    fn closed(&self) -> bool {
        self.inner.closed
    }
    /// Edges run more often one way than the other (holes, faces wound against their
    /// neighbours, fins); zero exactly when closed.
    #[getter]
    fn unbalanced_edges(&self) -> usize {
        self.inner.unbalanced_edges
    }
    /// Edges with an odd number of faces, three or more (a fin, or a hole where parts
    /// meet).
    #[getter]
    fn odd_edges(&self) -> usize {
        self.inner.odd_edges
    }
    /// A few unbalanced edges, as (vertex, vertex).
    #[getter]
    fn unbalanced_edge_examples(&self) -> Vec<(usize, usize)> {
        pairs(&self.inner.unbalanced_edge_examples)
    }
    /// Every edge with two faces is run once in each direction.
    #[getter]
    fn consistently_oriented(&self) -> bool {
        self.inner.consistently_oriented
    }
    /// Closed and of positive signed volume (normals point out).
    #[getter]
    fn outward(&self) -> bool {
        self.inner.outward
    }
    /// No edge has more than two faces and every vertex has one fan of faces.
    #[getter]
    fn manifold(&self) -> bool {
        self.inner.manifold
    }
    /// Edges with a single face (holes).
    #[getter]
    fn boundary_edges(&self) -> usize {
        self.inner.boundary_edges
    }
    /// Edges with three or more faces.
    #[getter]
    fn nonmanifold_edges(&self) -> usize {
        self.inner.nonmanifold_edges
    }
    /// Vertices where separate fans of faces meet (bow ties).
    #[getter]
    fn nonmanifold_vertices(&self) -> usize {
        self.inner.nonmanifold_vertices
    }
    /// Edges whose two faces run them the same way.
    #[getter]
    fn inconsistent_edges(&self) -> usize {
        self.inner.inconsistent_edges
    }
    /// Faces of zero area.
    #[getter]
    fn degenerate_faces(&self) -> usize {
        self.inner.degenerate_faces
    }
    /// Groups of faces connected through shared edges.
    #[getter]
    fn components(&self) -> usize {
        self.inner.components
    }
    /// Vertices no face refers to.
    #[getter]
    fn unreferenced_vertices(&self) -> usize {
        self.inner.unreferenced_vertices
    }
    /// When the holes are cracks (every boundary vertex has another far closer than the
    /// mesh's size), the widest, mesh units; else None.
    #[getter]
    fn weld_gap(&self) -> Option<f64> {
        self.inner.weld_gap
    }
    /// The weld tolerance that closes those cracks (a power of ten), or None.
    #[getter]
    fn suggested_weld_tolerance(&self) -> Option<f64> {
        self.inner.suggested_weld_tolerance()
    }
    /// The signed volume, mesh units³.
    #[getter]
    fn signed_volume(&self) -> f64 {
        self.inner.signed_volume
    }
    /// The solid's mass properties are well defined as given.
    #[getter]
    fn ok(&self) -> bool {
        self.inner.ok()
    }
    /// The problems as sentences (empty when the mesh is fine).
    #[getter]
    fn problems(&self) -> Vec<String> {
        self.inner.problems()
    }
    /// A few boundary edges, as (vertex, vertex).
    #[getter]
    fn boundary_edge_examples(&self) -> Vec<(usize, usize)> {
        pairs(&self.inner.boundary_edge_examples)
    }
    /// A few non-manifold edges.
    #[getter]
    fn nonmanifold_edge_examples(&self) -> Vec<(usize, usize)> {
        pairs(&self.inner.nonmanifold_edge_examples)
    }
    /// A few inconsistently oriented edges.
    #[getter]
    fn inconsistent_edge_examples(&self) -> Vec<(usize, usize)> {
        pairs(&self.inner.inconsistent_edge_examples)
    }
    /// A few degenerate faces.
    #[getter]
    fn degenerate_face_examples(&self) -> Vec<usize> {
        self.inner.degenerate_face_examples.clone()
    }

    /// Every field, JSON-ready (edge examples as lists of two): the core's record
    /// (``massprop::record::result::check_report``).
    pub(crate) fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        crate::values::record(py, &massprop::record::result::check_report(&self.inner))
    }

    fn __repr__(&self) -> String {
        let r = &self.inner;
        format!(
            "CheckReport(ok={}, closed={}, faces={}, boundary_edges={}, \
             nonmanifold_edges={}, inconsistent_edges={}, components={})",
            if r.ok() { "True" } else { "False" },
            if r.closed { "True" } else { "False" },
            r.faces,
            r.boundary_edges,
            r.nonmanifold_edges,
            r.inconsistent_edges,
            r.components
        )
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<CheckReport>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    /// Pickles as its dict (so an error carrying a report crosses a process pool).
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let rebuild = py
            .import("massprop._core")?
            .getattr("_check_report_from_dict")?;
        Ok((rebuild, (self.to_dict(py)?,)))
    }
}

/// _check_report_from_dict(d) -> CheckReport: the report `to_dict` gave (unpickling).
#[pyfunction]
pub(crate) fn _check_report_from_dict(d: &Bound<'_, PyDict>) -> PyResult<CheckReport> {
    fn get<'py, T: for<'a> FromPyObject<'a, 'py>>(d: &Bound<'py, PyDict>, k: &str) -> PyResult<T> {
        match d.get_item(k)? {
            Some(v) => v.extract().map_err(|_| {
                pyo3::exceptions::PyValueError::new_err(format!(
                    "CheckReport field '{k}' is malformed"
                ))
            }),
            None => Err(pyo3::exceptions::PyKeyError::new_err(k.to_string())),
        }
    }
    let edges = |k: &str| -> PyResult<Vec<[usize; 2]>> {
        let v: Vec<Vec<usize>> = get(d, k)?;
        v.into_iter()
            .map(|e| {
                <[usize; 2]>::try_from(e.as_slice()).map_err(|_| {
                    pyo3::exceptions::PyValueError::new_err(format!(
                        "'{k}' holds an edge of {} vertices",
                        e.len()
                    ))
                })
            })
            .collect()
    };
    Ok(CheckReport {
        inner: massprop::CheckReport {
            vertices: get(d, "vertices")?,
            faces: get(d, "faces")?,
            welded_vertices: get(d, "welded_vertices")?,
            watertight: get(d, "watertight")?,
            closed: get(d, "closed")?,
            consistently_oriented: get(d, "consistently_oriented")?,
            outward: get(d, "outward")?,
            manifold: get(d, "manifold")?,
            boundary_edges: get(d, "boundary_edges")?,
            nonmanifold_edges: get(d, "nonmanifold_edges")?,
            nonmanifold_vertices: get(d, "nonmanifold_vertices")?,
            inconsistent_edges: get(d, "inconsistent_edges")?,
            unbalanced_edges: get(d, "unbalanced_edges")?,
            odd_edges: get(d, "odd_edges")?,
            degenerate_faces: get(d, "degenerate_faces")?,
            components: get(d, "components")?,
            unreferenced_vertices: get(d, "unreferenced_vertices")?,
            signed_volume: get(d, "signed_volume")?,
            weld_gap: get(d, "weld_gap")?,
            boundary_edge_examples: edges("boundary_edge_examples")?,
            nonmanifold_edge_examples: edges("nonmanifold_edge_examples")?,
            inconsistent_edge_examples: edges("inconsistent_edge_examples")?,
            unbalanced_edge_examples: edges("unbalanced_edge_examples")?,
            degenerate_face_examples: get(d, "degenerate_face_examples")?,
        },
    })
}

/// check(vertices, faces, weld_tolerance=0.0) -> CheckReport.
#[pyfunction]
#[pyo3(signature = (vertices, faces, weld_tolerance = 0.0))]
pub(crate) fn check<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    weld_tolerance: f64,
) -> PyResult<CheckReport> {
    crossing();
    let r = with_arrays!(py, vertices, faces, |v, f| {
        on_welded_view(v, f, weld_tolerance, topology::check_welded)
    })?;
    Ok(r.into())
}
