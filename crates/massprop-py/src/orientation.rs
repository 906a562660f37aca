//! Rotation matrices as robot descriptions write them (the core's, so the Python
//! package and the WebAssembly page write the same digits).
use pyo3::prelude::*;

/// rpy_from_matrix(r) -> (roll, pitch, yaw): fixed axes, ``R = Rz(yaw) Ry(pitch) Rx(roll)``.
#[pyfunction]
pub(crate) fn rpy_from_matrix(r: [[f64; 3]; 3]) -> (f64, f64, f64) {
    let [a, b, c] = massprop::numeric::orientation::rpy_from_matrix(&r);
    (a, b, c)
}

/// quat_from_matrix(r) -> (w, x, y, z): the unit quaternion, w ≥ 0.
#[pyfunction]
pub(crate) fn quat_from_matrix(r: [[f64; 3]; 3]) -> (f64, f64, f64, f64) {
    let [w, x, y, z] = massprop::numeric::orientation::quat_from_matrix(&r);
    (w, x, y, z)
}
