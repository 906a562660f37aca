//! The one entry point every API function and command calls (`compute`), the request's
//! keywords parsed once for it and for `validate_request`.
use massprop::body::materials::Density;
use massprop::body::request::{compute_arrays, About, InputPrecision, Mode, Request};
use massprop::mesh::storage::Storage;
use numpy::PyReadonlyArray2;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{py_result, with_arrays, Faces};
use crate::counters::crossing;
use crate::errors::bad_argument;
use crate::moments::Moments;
use crate::properties::MassProperties;
use crate::report::CheckReport;

/// A density as Python gives it: a number, or text (a number or a material name).
fn density_arg(ob: &Bound<'_, PyAny>) -> PyResult<Density> {
    if let Ok(s) = ob.extract::<String>() {
        return Ok(Density::Named(s));
    }
    ob.extract::<f64>().map(Density::Value).map_err(|_| {
        bad_argument(format!(
            "density must be a number or a material name, got {ob}"
        ))
    })
}

fn about_arg(ob: &Bound<'_, PyAny>) -> PyResult<About> {
    if let Ok(s) = ob.extract::<String>() {
        return match s.as_str() {
            "origin" => Ok(About::Origin),
            "centroid" => Ok(About::Centroid),
            other => Err(bad_argument(format!(
                "about must be 'origin', 'centroid' or a point, got '{other}'"
            ))),
        };
    }
    let p: Vec<f64> = ob
        .extract()
        .map_err(|_| bad_argument("about must be 'origin', 'centroid' or a point"))?;
    match <[f64; 3]>::try_from(p.as_slice()) {
        Ok(a) => Ok(About::Point(a)),
        Err(_) => Err(bad_argument(format!(
            "about point must be 3 finite numbers, got {p:?}"
        ))),
    }
}

/// `input_sensitivity=`: True (the file's storage), False, "float32" / "float64" /
/// "text", or an uncertainty in mesh units.
fn precision_arg(ob: &Bound<'_, PyAny>) -> PyResult<Option<InputPrecision>> {
    const USAGE: &str = "input_sensitivity must be True, False, 'float32', 'float64', 'text' \
                         or an uncertainty in mesh units";
    if let Ok(b) = ob.cast::<pyo3::types::PyBool>() {
        return Ok(b.is_true().then_some(InputPrecision::Stored));
    }
    if let Ok(name) = ob.extract::<String>() {
        return Storage::parse(&name)
            .map(|s| Some(InputPrecision::Storage(s)))
            .ok_or_else(|| bad_argument(format!("{USAGE}, got '{name}'")));
    }
    let d: f64 = ob.extract().map_err(|_| bad_argument(USAGE))?;
    Ok(Some(InputPrecision::Absolute(d)))
}

/// A mapping from part names to values, in its own order.
fn named<T>(
    key: &str,
    ob: &Bound<'_, PyAny>,
    each: impl Fn(&Bound<'_, PyAny>) -> PyResult<T>,
) -> PyResult<Vec<(String, T)>> {
    let d = ob
        .cast::<PyDict>()
        .map_err(|_| bad_argument(format!("{key} must map part names to values")))?;
    d.iter()
        .map(|(k, v)| {
            let name: String = k
                .extract()
                .map_err(|_| bad_argument(format!("{key}: part names must be text, got {k}")))?;
            Ok((name, each(&v)?))
        })
        .collect()
}

/// The mesh's parts: `Part` values (or `(name, start, end)` tuples).
fn parts_arg(ob: &Bound<'_, PyAny>) -> PyResult<Vec<massprop::Part>> {
    let mut out = Vec::new();
    for item in ob.try_iter()? {
        let item = item?;
        let (name, start, end): (String, usize, usize) = match item.cast::<crate::part::Part>() {
            Ok(p) => {
                let p = p.get();
                (p.name.clone(), p.start, p.end)
            }
            Err(_) => item
                .extract()
                .map_err(|_| bad_argument("parts must be Part values or (name, start, end)"))?,
        };
        out.push(massprop::Part {
            name,
            faces: start..end,
        });
    }
    Ok(out)
}

/// How Python calls the Rust type a keyword wants.
fn py_kind(rust: &str) -> &'static str {
    match rust {
        "f64" => "number",
        "bool" => "bool",
        "usize" => "whole number >= 0",
        _ => "str",
    }
}

/// The request a call's keywords give (see ``massprop.mass_properties``): one parser
/// for `compute` and `validate_request`, so they cannot disagree.
pub(crate) fn request_from(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Request> {
    let mut req = Request::default();
    let Some(kwargs) = kwargs else {
        return Ok(req);
    };
    /// The keyword's value as `T`, or a MassPropError naming the keyword and the value.
    fn value<'py, T: for<'a> FromPyObject<'a, 'py>>(
        key: &str,
        v: &Bound<'py, PyAny>,
    ) -> PyResult<T> {
        v.extract::<T>().map_err(|_| {
            let kind = std::any::type_name::<T>()
                .rsplit("::")
                .next()
                .unwrap_or("value");
            let shown = v.repr().map(|r| r.to_string()).unwrap_or_default();
            bad_argument(format!("{key} must be a {}, got {shown}", py_kind(kind)))
        })
    }
    for (key, v) in kwargs.iter() {
        if v.is_none() {
            continue;
        }
        let key: String = key.extract()?;
        match key.as_str() {
            "unit" => req.unit = Some(value(&key, &v)?),
            "declared_unit" => {
                req.declared_unit = Some(py_result(massprop::LengthUnit::parse(&value::<String>(
                    &key, &v,
                )?))?)
            }
            "density" => req.density = density_arg(&v)?,
            "mass" => req.mass = Some(value(&key, &v)?),
            "mode" => req.mode = py_result(Mode::parse(&value::<String>(&key, &v)?))?,
            "thickness" => req.thickness = Some(value(&key, &v)?),
            "areal_density" => req.areal_density = Some(value(&key, &v)?),
            "check" => req.check = value(&key, &v)?,
            "error_bounds" => req.error_bounds = value(&key, &v)?,
            "input_sensitivity" => req.input_precision = precision_arg(&v)?,
            "declared_storage" => {
                let name: String = value(&key, &v)?;
                req.declared_storage = Some(Storage::parse(&name).ok_or_else(|| {
                    bad_argument(format!("declared_storage: unknown storage '{name}'"))
                })?)
            }
            "close_holes" => req.solid.close_holes = value(&key, &v)?,
            "hull" => req.solid.hull = value(&key, &v)?,
            "weld_tolerance" => req.solid.weld_tolerance = value(&key, &v)?,
            "properties" => req.properties = value(&key, &v)?,
            "order" => req.order = Some(value(&key, &v)?),
            "about" => req.about = about_arg(&v)?,
            "parts" => req.parts.names = parts_arg(&v)?,
            "part_density" => {
                req.parts.density = named(&key, &v, density_arg)?;
            }
            "part_mass" => req.parts.mass = named(&key, &v, |x| value::<f64>("part_mass", x))?,
            "part_default" => req.parts.default = value(&key, &v)?,
            "list_parts" => req.parts.list = value(&key, &v)?,
            other => {
                return Err(PyTypeError::new_err(format!(
                    "unexpected keyword argument '{other}'"
                )))
            }
        }
    }
    Ok(req)
}

/// What `compute` and `compute_file` return: (MassProperties | None, Moments | None,
/// CheckReport | None, warnings).
type Computed = (
    Option<Py<PyAny>>,
    Option<Moments>,
    Option<Py<CheckReport>>,
    Vec<String>,
);

/// compute(vertices, faces, **request) -> (MassProperties | None, Moments | None,
/// CheckReport | None, warnings): the one call behind every API function.
#[pyfunction]
#[pyo3(signature = (vertices, faces, **request))]
pub(crate) fn compute<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    request: Option<&Bound<'py, PyDict>>,
) -> PyResult<Computed> {
    crossing();
    let req = request_from(request)?;
    let out = with_arrays!(py, vertices, faces, |v, f| {
        crate::counters::validated();
        compute_arrays(v, f, &req)
    })?;
    computed(py, out)
}

/// compute_file(path, **request) -> as `compute`, of the mesh in a file, read by the
/// core so that no array crosses to Python (the command line prints numbers without
/// numpy); the file's parts and declared unit stand in for the request's.
#[pyfunction]
#[pyo3(signature = (path, **request))]
pub(crate) fn compute_file<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    request: Option<&Bound<'py, PyDict>>,
) -> PyResult<Computed> {
    crossing();
    let req = request_from(request)?;
    let out = py
        .detach(|| {
            crate::counters::validated();
            massprop::io::compute_file(&path, &req)
        })
        .map_err(crate::errors::to_py)?;
    computed(py, out)
}

/// The Python values of an outcome.
fn computed(py: Python<'_>, out: massprop::Outcome) -> PyResult<Computed> {
    let report = out
        .report
        .map(|r| Py::new(py, CheckReport::from(r)))
        .transpose()?;
    let props = out
        .properties
        .map(|p| MassProperties::new_object(py, p, report.as_ref().map(|r| r.clone_ref(py))))
        .transpose()?;
    let moments = out.moments.map(Moments::from);
    Ok((props, moments, report, out.warnings))
}

/// validate_request(**request): raises for a value `compute` would refuse (a material
/// without a unit passes: the file may declare one).
#[pyfunction]
#[pyo3(signature = (**request))]
pub(crate) fn validate_request(request: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
    crossing();
    py_result(request_from(request)?.validate())
}
