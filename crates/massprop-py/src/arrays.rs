//! numpy arrays in and out: the face array in any integer dtype numpy hands over without
//! a copy, contiguous (k, 3) blocks read in place, and results as read-only arrays made
//! once per value.
use massprop::{FaceIndex, MeshView};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{mesh_error, to_py};

/// The face array in any integer dtype numpy hands over without a copy.
pub(crate) enum Faces<'py> {
    U32(PyReadonlyArray2<'py, u32>),
    I32(PyReadonlyArray2<'py, i32>),
    I64(PyReadonlyArray2<'py, i64>),
    U64(PyReadonlyArray2<'py, u64>),
}

impl<'py> FromPyObject<'_, 'py> for Faces<'py> {
    type Error = PyErr;
    fn extract(ob: Borrowed<'_, 'py, PyAny>) -> PyResult<Self> {
        if let Ok(a) = ob.extract() {
            return Ok(Faces::I64(a));
        }
        if let Ok(a) = ob.extract() {
            return Ok(Faces::U32(a));
        }
        if let Ok(a) = ob.extract() {
            return Ok(Faces::I32(a));
        }
        if let Ok(a) = ob.extract() {
            return Ok(Faces::U64(a));
        }
        Err(mesh_error(
            "faces must be a 2-D integer array of shape (m, 3)",
        ))
    }
}

/// A (k, 3) C-contiguous array as its flat slice.
pub(crate) fn flat<'a, T: numpy::Element>(
    a: &'a PyReadonlyArray2<'_, T>,
    what: &str,
) -> PyResult<&'a [T]> {
    let shape = a.shape();
    if shape[1] != 3 {
        return Err(mesh_error(format!(
            "{what} must have shape (k, 3), got ({}, {})",
            shape[0], shape[1]
        )));
    }
    a.as_slice()
        .map_err(|_| mesh_error(format!("{what} must be C-contiguous")))
}

/// Calls `$work(vertices, faces)` on the flat arrays, whatever the face dtype, without
/// the GIL; `$work` is generic over the index type.
macro_rules! with_arrays {
    ($py:expr, $vertices:expr, $faces:expr, |$v:ident, $f:ident| $body:expr) => {{
        let $v = $crate::arrays::flat(&$vertices, "vertices")?;
        match &$faces {
            $crate::arrays::Faces::U32(a) => {
                let $f = $crate::arrays::flat(a, "faces")?;
                $py.detach(|| $body)
            }
            $crate::arrays::Faces::I32(a) => {
                let $f = $crate::arrays::flat(a, "faces")?;
                $py.detach(|| $body)
            }
            $crate::arrays::Faces::I64(a) => {
                let $f = $crate::arrays::flat(a, "faces")?;
                $py.detach(|| $body)
            }
            $crate::arrays::Faces::U64(a) => {
                let $f = $crate::arrays::flat(a, "faces")?;
                $py.detach(|| $body)
            }
        }
        .map_err($crate::errors::to_py)
    }};
}
pub(crate) use with_arrays;

/// Runs `work` on a validated view of the arrays (the one validation of this call).
pub(crate) fn on_view<I: FaceIndex, T>(
    v: &[f64],
    f: &[I],
    work: impl FnOnce(&MeshView<'_, I>) -> massprop::Result<T>,
) -> massprop::Result<T> {
    crate::counters::validated();
    MeshView::new(v, f).and_then(|view| work(&view))
}

/// Runs `work` on a validated view and the checked welding tolerance (the rule is the
/// core's: a finite length ≥ 0), for the surface queries that take one.
pub(crate) fn on_welded_view<I: FaceIndex, T>(
    v: &[f64],
    f: &[I],
    tolerance: f64,
    work: impl FnOnce(&MeshView<'_, I>, f64) -> T,
) -> massprop::Result<T> {
    let tol = massprop::mesh::weld::validate_tolerance(tolerance)?;
    on_view(v, f, |view| Ok(work(view, tol)))
}

/// A read-only numpy array: results are values, and an array shared by every read of
/// an attribute must not be changed through one of them.
pub(crate) fn frozen<'py>(a: Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
    let kwargs = PyDict::new(a.py());
    kwargs.set_item("write", false)?;
    a.call_method("setflags", (), Some(&kwargs))?;
    Ok(a.unbind())
}

/// A (3,) float64 array.
pub(crate) fn vec3(py: Python<'_>, v: &[f64; 3]) -> PyResult<Py<PyAny>> {
    frozen(PyArray1::from_slice(py, v).into_any())
}

/// A (3, 3) float64 array, row-major.
pub(crate) fn mat3(py: Python<'_>, m: &[[f64; 3]; 3]) -> PyResult<Py<PyAny>> {
    frozen(
        PyArray1::from_slice(py, m.as_flattened())
            .reshape([3, 3])?
            .into_any(),
    )
}

/// A flat float64 array.
pub(crate) fn vector(py: Python<'_>, v: &[f64]) -> PyResult<Py<PyAny>> {
    frozen(PyArray1::from_slice(py, v).into_any())
}

/// A core mesh as numpy arrays: vertices (n, 3) float64, faces (m, 3) uint32 (moved,
/// not copied; writable, they belong to the caller).
pub(crate) fn mesh_arrays(
    py: Python<'_>,
    mesh: massprop::Mesh,
) -> PyResult<(Bound<'_, PyAny>, Bound<'_, PyAny>)> {
    let (nv, nf) = (mesh.vertices.len() / 3, mesh.faces.len() / 3);
    Ok((
        PyArray1::from_vec(py, mesh.vertices)
            .reshape([nv, 3])?
            .into_any(),
        PyArray1::from_vec(py, mesh.faces)
            .reshape([nf, 3])?
            .into_any(),
    ))
}

/// A core error as a Python one (for the `?` of code that holds the GIL).
pub(crate) fn py_result<T>(r: massprop::Result<T>) -> PyResult<T> {
    r.map_err(to_py)
}
