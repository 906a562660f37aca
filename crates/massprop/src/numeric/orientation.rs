//! A rotation matrix as robot descriptions write it: roll, pitch, yaw (URDF, SDFormat)
//! and the unit quaternion (MJCF, USD).
//!
//! The angles use the `libm` crate's `atan2` and `asin`, not the platform's: glibc's and
//! a browser's differ in the last bit, and the Python package and the WebAssembly page
//! must write the same digits.

/// Roll, pitch, yaw (fixed axes x, y, z: `R = Rz(yaw) Ry(pitch) Rx(roll)`) of a rotation
/// matrix `r` (row-major); in gimbal lock (|sin pitch| ≥ 1 − 1e-12) roll is 0.
///
/// ```
/// use massprop::numeric::orientation::rpy_from_matrix;
/// // a quarter turn about z
/// let rpy = rpy_from_matrix(&[[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
/// assert_eq!(rpy, [0.0, 0.0, std::f64::consts::FRAC_PI_2]);
/// ```
pub fn rpy_from_matrix(r: &[[f64; 3]; 3]) -> [f64; 3] {
    let s = -r[2][0];
    if s.abs() >= 1.0 - 1e-12 {
        let pitch = std::f64::consts::FRAC_PI_2.copysign(s);
        return [0.0, pitch, libm::atan2(-r[0][1], r[1][1])];
    }
    [
        libm::atan2(r[2][1], r[2][2]),
        libm::asin(s),
        libm::atan2(r[1][0], r[0][0]),
    ]
}

/// The unit quaternion (w, x, y, z), w ≥ 0, of a rotation matrix `r` (row-major):
/// Shepperd's method, from the largest of the trace and the diagonal.
///
/// ```
/// use massprop::numeric::orientation::quat_from_matrix;
/// let q = quat_from_matrix(&[[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// assert!((q[0] - h).abs() < 1e-15 && (q[1] - h).abs() < 1e-15 && q[2] == 0.0);
/// ```
pub fn quat_from_matrix(r: &[[f64; 3]; 3]) -> [f64; 4] {
    let m = |i: usize, j: usize| r[i][j];
    let t = m(0, 0) + m(1, 1) + m(2, 2);
    let q = if t > 0.0 {
        let s = 2.0 * (1.0 + t).sqrt();
        [
            0.25 * s,
            (m(2, 1) - m(1, 2)) / s,
            (m(0, 2) - m(2, 0)) / s,
            (m(1, 0) - m(0, 1)) / s,
        ]
    } else if m(0, 0) > m(1, 1) && m(0, 0) > m(2, 2) {
        let s = 2.0 * (1.0 + m(0, 0) - m(1, 1) - m(2, 2)).sqrt();
        [
            (m(2, 1) - m(1, 2)) / s,
            0.25 * s,
            (m(0, 1) + m(1, 0)) / s,
            (m(0, 2) + m(2, 0)) / s,
        ]
    } else if m(1, 1) > m(2, 2) {
        let s = 2.0 * (1.0 + m(1, 1) - m(0, 0) - m(2, 2)).sqrt();
        [
            (m(0, 2) - m(2, 0)) / s,
            (m(0, 1) + m(1, 0)) / s,
            0.25 * s,
            (m(1, 2) + m(2, 1)) / s,
        ]
    } else {
        let s = 2.0 * (1.0 + m(2, 2) - m(0, 0) - m(1, 1)).sqrt();
        [
            (m(1, 0) - m(0, 1)) / s,
            (m(0, 2) + m(2, 0)) / s,
            (m(1, 2) + m(2, 1)) / s,
            0.25 * s,
        ]
    };
    let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    let sign = if q[0] < 0.0 { -1.0 } else { 1.0 };
    q.map(|c| sign * c / n)
}

/// The rotation matrix (row-major) of a quaternion (w, x, y, z), normalised first; `None`
/// for the zero quaternion.
///
/// ```
/// use massprop::numeric::orientation::matrix_from_quat;
/// let r = matrix_from_quat([0.0, 0.0, 0.0, 2.0]).unwrap(); // a half turn about z
/// assert_eq!(r, [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]);
/// ```
pub fn matrix_from_quat(q: [f64; 4]) -> Option<[[f64; 3]; 3]> {
    let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    if n == 0.0 {
        return None;
    }
    let [w, x, y, z] = q.map(|c| c / n);
    Some([
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Rz(yaw) Ry(pitch) Rx(roll)`.
    fn matrix(roll: f64, pitch: f64, yaw: f64) -> [[f64; 3]; 3] {
        let (sr, cr) = roll.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        let (sy, cy) = yaw.sin_cos();
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    }

    #[test]
    fn angles_and_quaternions_give_back_the_matrix() {
        for &(roll, pitch, yaw) in &[
            (0.3, -0.2, 1.1),
            (-2.9, 1.2, -0.4),
            (3.0, 0.0, 3.0),
            (0.1, 1.5, 2.0),
        ] {
            let r = matrix(roll, pitch, yaw);
            let back = rpy_from_matrix(&r);
            let again = matrix(back[0], back[1], back[2]);
            let q = quat_from_matrix(&r);
            let from_q = matrix_from_quat(q).unwrap();
            assert!(q[0] >= 0.0);
            for i in 0..3 {
                for j in 0..3 {
                    assert!(
                        (again[i][j] - r[i][j]).abs() < 1e-14,
                        "{roll} {pitch} {yaw}"
                    );
                    assert!(
                        (from_q[i][j] - r[i][j]).abs() < 1e-14,
                        "{roll} {pitch} {yaw}"
                    );
                }
            }
        }
    }

    #[test]
    fn gimbal_lock_puts_the_turn_in_yaw() {
        let r = matrix(0.0, std::f64::consts::FRAC_PI_2, 0.7);
        let rpy = rpy_from_matrix(&r);
        assert_eq!(rpy[0], 0.0);
        assert_eq!(rpy[1], std::f64::consts::FRAC_PI_2);
        assert!((rpy[2] - 0.7).abs() < 1e-12);
    }
}
