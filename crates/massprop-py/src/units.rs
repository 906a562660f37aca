//! The core's tables of names: length units, materials and modes, so the Python API and
//! the command line offer exactly what the core accepts.
use massprop::body::materials::MATERIALS;
use massprop::body::request::Mode;
use massprop::LengthUnit;
use pyo3::prelude::*;

use crate::arrays::py_result;

/// unit(name) -> (symbol, metres): a length unit by symbol or name.
#[pyfunction]
pub(crate) fn unit(name: &str) -> PyResult<(&'static str, f64)> {
    let u = py_result(LengthUnit::parse(name))?;
    Ok((u.symbol(), u.metres()))
}

/// units() -> [(symbol, metres)]: every length unit, in the order of listings.
#[pyfunction]
pub(crate) fn units() -> Vec<(&'static str, f64)> {
    LengthUnit::ALL
        .iter()
        .map(|u| (u.symbol(), u.metres()))
        .collect()
}

/// materials() -> [(name, density kg/m³, source)].
#[pyfunction]
pub(crate) fn materials() -> Vec<(&'static str, f64, &'static str)> {
    MATERIALS
        .iter()
        .map(|m| (m.name, m.density, m.source))
        .collect()
}

/// modes() -> ["solid", "shell"].
#[pyfunction]
pub(crate) fn modes() -> Vec<&'static str> {
    Mode::ALL.iter().map(|m| m.name()).collect()
}

/// material_density(name) -> kg/m³ of a named material (case, spaces and underscores
/// ignored); MassPropError naming the known ones otherwise.
#[pyfunction]
pub(crate) fn material_density(name: &str) -> PyResult<f64> {
    py_result(massprop::body::materials::material_density(name))
}
