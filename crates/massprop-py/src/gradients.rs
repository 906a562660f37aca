//! The Jacobians of the mass properties with respect to the vertices, and their
//! vector–Jacobian product, as numpy arrays in the documented shapes.
use massprop::body::gradients::{self as core, Cotangents};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::arrays::{frozen, on_view, with_arrays, Faces};
use crate::counters::crossing;

/// A read-only float64 array of `shape` from values in C order.
fn shaped<'py>(py: Python<'py>, values: Vec<f64>, shape: &[usize]) -> PyResult<Py<PyAny>> {
    frozen(PyArray1::from_vec(py, values).reshape(shape)?.into_any())
}

/// The Jacobians (volume, mass, centre of mass, inertia, principal moments) and the
/// motions' derivatives (density: mass, inertia; scale: volume, centre of mass,
/// inertia; rotation: centre of mass, inertia).
type Jacobians = (
    [Py<PyAny>; 6],
    (f64, Py<PyAny>),
    (f64, Py<PyAny>, Py<PyAny>),
    (Py<PyAny>, Py<PyAny>),
    Option<Py<PyAny>>,
);

/// gradients(vertices, faces, density, point=None) -> ((volume (n, 3), mass (n, 3),
/// center_of_mass (3, n, 3), inertia (3, 3, n, 3), principal_moments (3, n, 3),
/// area (n, 3)), (dm/dρ, dI/dρ (3, 3)), (dV/ds, dc/ds (3,), dI/ds (3, 3)),
/// (dc/dω (3, 3), dI/dω (3, 3, 3)), inertia about `point` (3, 3, n, 3) or None):
/// entry [..., k, j] of a Jacobian is the derivative with respect to coordinate j of
/// vertex k.
#[pyfunction]
#[pyo3(signature = (vertices, faces, density, point=None))]
pub(crate) fn gradients<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    density: f64,
    point: Option<[f64; 3]>,
) -> PyResult<Jacobians> {
    crossing();
    let (g, area, about) = with_arrays!(py, vertices, faces, |v, f| on_view(v, f, |view| {
        let g = core::gradients(view, density)?;
        let area = massprop::body::moment_gradients::area_gradient(view);
        let about = point
            .map(|p| massprop::body::moment_gradients::inertia_wrt_point_gradient(&g, density, p));
        Ok::<_, massprop::Error>((g, area, about))
    }))?;
    let n = g.volume.len();
    let volume = g.volume.into_iter().flatten().collect();
    let mass = g.mass.into_iter().flatten().collect();
    // per vertex [i][j] → (3, n, 3)
    let mut com = vec![0.0; 9 * n];
    let mut principal = vec![0.0; 9 * n];
    let inertia = tensor_jacobian(&g.inertia);
    for k in 0..n {
        for i in 0..3 {
            for j in 0..3 {
                com[(i * n + k) * 3 + j] = g.center_of_mass[k][i][j];
                principal[(i * n + k) * 3 + j] = g.principal_moments[k][i][j];
            }
        }
    }
    let m = &g.motions;
    let flat3 = |x: &[[f64; 3]; 3]| x.iter().flatten().copied().collect::<Vec<f64>>();
    let flat33 =
        |x: &[[[f64; 3]; 3]; 3]| x.iter().flatten().flatten().copied().collect::<Vec<f64>>();
    Ok((
        [
            shaped(py, volume, &[n, 3])?,
            shaped(py, mass, &[n, 3])?,
            shaped(py, com, &[3, n, 3])?,
            shaped(py, inertia, &[3, 3, n, 3])?,
            shaped(py, principal, &[3, n, 3])?,
            shaped(py, area.into_iter().flatten().collect(), &[n, 3])?,
        ],
        (
            m.density_mass,
            shaped(py, flat3(&m.density_inertia), &[3, 3])?,
        ),
        (
            m.scale_volume,
            shaped(py, m.scale_center_of_mass.to_vec(), &[3])?,
            shaped(py, flat3(&m.scale_inertia), &[3, 3])?,
        ),
        (
            shaped(py, flat3(&m.rotation_center_of_mass), &[3, 3])?,
            shaped(py, flat33(&m.rotation_inertia), &[3, 3, 3])?,
        ),
        about
            .map(|j| shaped(py, tensor_jacobian(&j), &[3, 3, n, 3]))
            .transpose()?,
    ))
}

/// A tensor's Jacobian per vertex `[k][a][b][j]` as (3, 3, n, 3) in C order.
fn tensor_jacobian(per_vertex: &[[[[f64; 3]; 3]; 3]]) -> Vec<f64> {
    let n = per_vertex.len();
    let mut out = vec![0.0; 27 * n];
    for (k, t) in per_vertex.iter().enumerate() {
        for a in 0..3 {
            for b in 0..3 {
                for j in 0..3 {
                    out[((a * 3 + b) * n + k) * 3 + j] = t[a][b][j];
                }
            }
        }
    }
    out
}

/// A monomial's exponents `(p, q, r)`.
type Exponent = (usize, usize, usize);

/// moment_gradients(vertices, faces, order, about (3,)) -> (exponents, (len, n, 3)):
/// the Jacobian of every volume moment `∫ (x − P)^α dV`, `|α| ≤ order`, graded order.
#[pyfunction]
pub(crate) fn moment_gradients<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    order: usize,
    about: [f64; 3],
) -> PyResult<(Vec<Exponent>, Py<PyAny>)> {
    crossing();
    let (exps, jac) = with_arrays!(py, vertices, faces, |v, f| on_view(v, f, |view| {
        massprop::body::moment_gradients::moment_gradients(view, order, about)
    }))?;
    let (len, n) = (jac.len(), jac.first().map_or(0, |j| j.len()));
    let flat: Vec<f64> = jac.into_iter().flatten().flatten().collect();
    Ok((
        exps.into_iter().map(|e| (e[0], e[1], e[2])).collect(),
        shaped(py, flat, &[len, n, 3])?,
    ))
}

/// vjp(vertices, faces, density, d_volume, d_mass, d_center_of_mass (3,),
/// d_inertia (3, 3)) -> (n, 3): the gradient of a loss with those output gradients,
/// in one pass over the faces.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub(crate) fn vjp<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    density: f64,
    d_volume: f64,
    d_mass: f64,
    d_center_of_mass: [f64; 3],
    d_inertia: [[f64; 3]; 3],
) -> PyResult<Py<PyAny>> {
    crossing();
    let w = Cotangents {
        volume: d_volume,
        mass: d_mass,
        center_of_mass: d_center_of_mass,
        inertia: d_inertia,
    };
    let g = with_arrays!(py, vertices, faces, |v, f| on_view(v, f, |view| {
        core::vjp(view, density, &w)
    }))?;
    let n = g.len();
    shaped(py, g.into_iter().flatten().collect(), &[n, 3])
}
