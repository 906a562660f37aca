//! A named piece of a mesh file as a frozen Python value.
use pyo3::prelude::*;

/// A named piece of a mesh file (OBJ object/group, STL solid, glTF node, 3MF build
/// item): the faces ``start:end`` of the mesh.
#[pyclass(frozen, eq, hash, module = "massprop._core", name = "Part")]
#[derive(Clone, PartialEq, Eq, Hash)]
pub(crate) struct Part {
    /// The part's name in the file.
    #[pyo3(get)]
    pub(crate) name: String,
    /// Its first face.
    #[pyo3(get)]
    pub(crate) start: usize,
    /// One past its last face.
    #[pyo3(get)]
    pub(crate) end: usize,
}

#[pymethods]
impl Part {
    #[new]
    fn new(name: String, start: usize, end: usize) -> Self {
        Part { name, start, end }
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let name = pyo3::types::PyString::new(py, &self.name).repr()?;
        Ok(format!(
            "Part(name={name}, start={}, end={})",
            self.start, self.end
        ))
    }
}

impl From<&massprop::Part> for Part {
    fn from(p: &massprop::Part) -> Self {
        Part {
            name: p.name.clone(),
            start: p.faces.start,
            end: p.faces.end,
        }
    }
}
