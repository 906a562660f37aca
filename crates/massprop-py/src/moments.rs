//! Moments of any order as a frozen Python value.
use massprop::kernels::monomials;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{frozen, vec3, vector};

/// The moments ``∫ (x − P)^α dV`` for every ``|α| ≤ order``, in graded order, mesh units.
#[pyclass(frozen, module = "massprop._core", name = "Moments")]
pub(crate) struct Moments {
    pub(crate) inner: massprop::Moments,
}

impl From<massprop::Moments> for Moments {
    fn from(inner: massprop::Moments) -> Self {
        Moments { inner }
    }
}

#[pymethods]
impl Moments {
    /// The highest total degree.
    #[getter]
    fn order(&self) -> usize {
        self.inner.order()
    }
    /// (3,) float: the point ``P`` the moments are about, mesh frame.
    #[getter]
    fn about(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.inner.about())
    }
    /// (k, 3) uint32: the exponents (p, q, r) of each moment, graded order.
    #[getter]
    fn exponents(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let order = self.inner.order();
        let e: Vec<u32> = monomials::exponents(order)
            .into_iter()
            .flatten()
            .map(|x| x as u32)
            .collect();
        frozen(
            PyArray1::from_vec(py, e)
                .reshape([monomials::count(order), 3])?
                .into_any(),
        )
    }
    /// (k,) float: the moments, ``L^(3+p+q+r)``.
    #[getter]
    fn values(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vector(py, &self.inner.values())
    }

    /// {(p, q, r): value}, graded order.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (e, x) in self.inner.iter() {
            d.set_item((e[0], e[1], e[2]), x)?;
        }
        Ok(d)
    }

    fn __len__(&self) -> usize {
        monomials::count(self.inner.order())
    }
}

/// exponents(order) -> [(p, q, r)]: every monomial of degree ≤ order, in the graded order
/// the moments are listed in (by degree, then p descending, then q descending).
#[pyfunction]
pub(crate) fn exponents(order: usize) -> PyResult<Vec<(usize, usize, usize)>> {
    if order > massprop::body::request::MAX_ORDER {
        return Err(crate::errors::bad_argument(format!(
            "order {order} is above the supported maximum of {}",
            massprop::body::request::MAX_ORDER
        )));
    }
    Ok(monomials::exponents(order)
        .into_iter()
        .map(|e| (e[0], e[1], e[2]))
        .collect())
}
