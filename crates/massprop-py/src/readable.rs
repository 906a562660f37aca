//! A result as a person reads it, written by the core (`massprop::record::readable`),
//! so the command line, the HTML report and the page print the same figures.
use massprop::record::readable::{
    parts_table, report_units as units_of, table, ReportUnits, Style,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::py_result;
use crate::properties::MassProperties;

/// readable(props, *, report_units=None, digits=False, unicode=True) -> dict: the table
/// of ``props`` in report units (``"mm,g"``; None: the mesh's unit and g or kg): its
/// ``length`` and ``mass`` units, its ``lines`` (label, figures, plain, scale, unit, or
/// text), and the whole as ``text`` and as tab-separated ``tsv``. ``digits``: each
/// figure to the place of its uncertainty (error bounds, input sensitivity).
#[pyfunction]
#[pyo3(signature = (props, *, report_units = None, digits = false, unicode = true))]
pub(crate) fn readable<'py>(
    py: Python<'py>,
    props: PyRef<'_, MassProperties>,
    report_units: Option<&str>,
    digits: bool,
    unicode: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let style = Style::of(unicode);
    let t = py_result(table(&props.record(), report_units, digits, style))?;
    crate::values::record(py, &t.to_value())
}

/// readable_parts(parts, *, report_units=None, unicode=True) -> dict: the table of an
/// assembly's parts alone (their records, ``PartProperties.to_dict()``), for when the
/// whole has no properties; as :func:`readable`.
#[pyfunction]
#[pyo3(signature = (parts, *, report_units = None, unicode = true))]
pub(crate) fn readable_parts<'py>(
    py: Python<'py>,
    parts: Vec<Bound<'py, PyAny>>,
    report_units: Option<&str>,
    unicode: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let style = Style::of(unicode);
    let records = parts
        .iter()
        .map(crate::values::from_py)
        .collect::<PyResult<Vec<_>>>()?;
    let t = py_result(parts_table(&records, report_units, style))?;
    crate::values::record(py, &t.to_value())
}

/// parse_report_units(text) -> (length, mass): the units ``text`` names (``"mm,g"``;
/// either may be None); raises MassPropError for text that names no unit or an unknown
/// one.
#[pyfunction]
pub(crate) fn parse_report_units(
    text: &str,
) -> PyResult<(Option<&'static str>, Option<&'static str>)> {
    let u = py_result(ReportUnits::parse(text))?;
    Ok((u.length.map(|l| l.symbol()), u.mass.map(|m| m.symbol())))
}

/// report_units(props, report_units=None) -> (length, mass): the units a table of
/// ``props`` uses (``"mm"``, ``"g"``), without making it: what ``props --format json``
/// says its text uses.
#[pyfunction]
#[pyo3(signature = (props, report_units = None))]
pub(crate) fn report_units(
    props: PyRef<'_, MassProperties>,
    report_units: Option<&str>,
) -> PyResult<(String, String)> {
    py_result(units_of(&props.record(), report_units))
}
