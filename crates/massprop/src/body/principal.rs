//! Principal moments and axes: a symmetric eigen-decomposition (cyclic Jacobi, accurate
//! to a few ulps of the largest moment), a deterministic sign rule, and the checks
//! simulators apply to an inertia tensor.
use crate::numeric::accumulate::Sum2;
use crate::numeric::vector::{cross, dot};

/// Moments closer than this fraction of the largest are reported as repeated.
pub const REPEATED_TOLERANCE: f64 = 1e-10;
/// Round-off allowance for positive definiteness and the triangle inequality, as a
/// fraction of the largest moment.
pub const VALIDITY_TOLERANCE: f64 = 1e-12;
/// A third moment below this fraction of `(λ/m)^{3/2} · m` is treated as zero (a
/// symmetric body) and the fallback sign rule is used.
pub const SKEW_TOLERANCE: f64 = 1e-9;

/// The principal frame of an inertia tensor: `I = R diag(λ) Rᵀ`.
#[derive(Debug, Clone, PartialEq)]
pub struct PrincipalFrame {
    /// Principal moments `λ`, ascending.
    pub moments: [f64; 3],
    /// `R`, row-major: column `k` (`axes[i][k]`, i = 0..3) is the axis of `moments[k]`.
    /// A proper rotation: orthonormal columns, det +1.
    pub axes: [[f64; 3]; 3],
    /// `repeated[0]`: λ₀ ≈ λ₁; `repeated[1]`: λ₁ ≈ λ₂ (within [`REPEATED_TOLERANCE`]).
    /// The axes of a repeated moment are any orthonormal basis of its eigenspace.
    pub repeated: [bool; 2],
    /// Which rule fixed each axis's sign.
    pub sign_rule: [SignRule; 3],
}

/// How an axis's direction (±) was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignRule {
    /// The third central moment along the axis is positive.
    Skewness,
    /// Symmetric along the axis: its largest component (first of equals) is positive.
    LargestComponent,
    /// Flipped (or made `e₀ × e₁`) to keep det R = +1: the axis whose sign was the least
    /// determined yields.
    Handedness,
}

impl PrincipalFrame {
    /// Axis `k` as a vector.
    pub fn axis(&self, k: usize) -> [f64; 3] {
        [self.axes[0][k], self.axes[1][k], self.axes[2][k]]
    }

    /// The moments are a physically valid inertia: positive and satisfying the triangle
    /// inequality `λ_i + λ_j ≥ λ_k`, both up to round-off.
    pub fn validity(&self) -> Validity {
        let [a, b, c] = self.moments;
        let tol = VALIDITY_TOLERANCE * c.abs().max(a.abs());
        Validity {
            positive_definite: a > tol,
            triangle_inequality: a + b >= c - tol,
        }
    }
}

/// The checks physics engines apply to principal moments.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Validity {
    /// Every principal moment is positive.
    pub positive_definite: bool,
    /// `λ₀ + λ₁ ≥ λ₂` (λ ascending) up to round-off.
    pub triangle_inequality: bool,
}

/// Eigenvalues (ascending) and eigenvectors (columns) of a symmetric 3×3 matrix, by
/// cyclic Jacobi rotations. Not yet signed: see [`principal_frame`].
pub fn symmetric_eigen(m: [[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..32 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        let diag = a[0][0].powi(2) + a[1][1].powi(2) + a[2][2].powi(2);
        if off == 0.0 || off <= 1e-36 * diag {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            // Rotation that zeroes a[p][q] (Golub & Van Loan, Alg. 8.4.1).
            let tau = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = tau.signum() / (tau.abs() + (1.0 + tau * tau).sqrt());
            let t = if tau == 0.0 { 1.0 } else { t };
            let c = 1.0 / (1.0 + t * t).sqrt();
            let s = t * c;
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = c * akp - s * akq;
                a[k][q] = s * akp + c * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
            for row in v.iter_mut() {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| a[i][i].total_cmp(&a[j][j]));
    let vals = order.map(|i| a[i][i]);
    let vecs = std::array::from_fn(|r| order.map(|i| v[r][i]));
    (vals, vecs)
}

fn normalize(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt();
    a.map(|x| x / n)
}

/// `∫ (e · (x − c))³ dV` from the ten central third moments (graded order
/// xxx, xxy, xxz, xyy, xyz, xzz, yyy, yyz, yzz, zzz).
pub fn third_moment_along(e: [f64; 3], m3: &[f64; 10]) -> f64 {
    const T: [([usize; 3], f64); 10] = [
        ([3, 0, 0], 1.0),
        ([2, 1, 0], 3.0),
        ([2, 0, 1], 3.0),
        ([1, 2, 0], 3.0),
        ([1, 1, 1], 6.0),
        ([1, 0, 2], 3.0),
        ([0, 3, 0], 1.0),
        ([0, 2, 1], 3.0),
        ([0, 1, 2], 3.0),
        ([0, 0, 3], 1.0),
    ];
    let mut s = Sum2::default();
    for (k, (p, w)) in T.iter().enumerate() {
        s.add(w * e[0].powi(p[0] as i32) * e[1].powi(p[1] as i32) * e[2].powi(p[2] as i32) * m3[k]);
    }
    s.value()
}

/// The signed, right-handed principal frame of inertia `inertia` (about the centre of
/// mass) of a body of `mass` whose central third moments per unit density are `m3`.
///
/// Sign rule, axis by axis: the third central moment along the axis is made positive;
/// where it is below [`SKEW_TOLERANCE`] (a body symmetric about that plane) the axis's
/// component of largest magnitude is made positive. If the three choices give det −1,
/// the axis whose choice was least determined (smallest relative third moment) is
/// flipped. Repeated moments get a deterministic basis of their eigenspace first.
pub fn principal_frame(
    inertia: [[f64; 3]; 3],
    mass: f64,
    volume: f64,
    m3: &[f64; 10],
) -> PrincipalFrame {
    let (moments, vecs) = symmetric_eigen(inertia);
    let scale = moments[2].abs().max(f64::MIN_POSITIVE);
    let repeated = [
        (moments[1] - moments[0]).abs() <= REPEATED_TOLERANCE * scale,
        (moments[2] - moments[1]).abs() <= REPEATED_TOLERANCE * scale,
    ];
    let mut axes: [[f64; 3]; 3] = std::array::from_fn(|k| [vecs[0][k], vecs[1][k], vecs[2][k]]);
    canonical_eigenspaces(&mut axes, repeated);

    // Normalised skewness of each axis: ∫(e·r)³ dV / (V · σ³), σ² = ∫(e·r)² dV / V.
    let skew: [f64; 3] = std::array::from_fn(|k| {
        let e = axes[k];
        let second = dot(e, mat_vec(&inertia, e)); // = ∫(|r|² − (e·r)²) dm
        let trace = inertia[0][0] + inertia[1][1] + inertia[2][2];
        let var = ((0.5 * trace - second) / mass).abs().max(f64::MIN_POSITIVE);
        third_moment_along(e, m3) / (volume.abs() * libm::pow(var, 1.5))
    });
    let mut rule = [SignRule::Skewness; 3];
    for k in 0..3 {
        let flip = if skew[k].abs() > SKEW_TOLERANCE {
            skew[k] < 0.0
        } else {
            rule[k] = SignRule::LargestComponent;
            let e = axes[k];
            let big = (0..3).fold(0, |b, i| {
                if e[i].abs() > e[b].abs() * (1.0 + 1e-12) {
                    i
                } else {
                    b
                }
            });
            e[big] < 0.0
        };
        if flip {
            axes[k] = axes[k].map(|x| -x);
        }
    }
    if dot(cross(axes[0], axes[1]), axes[2]) < 0.0 {
        let weakest = (0..3).fold(0, |w, k| if skew[k].abs() < skew[w].abs() { k } else { w });
        axes[weakest] = axes[weakest].map(|x| -x);
        rule[weakest] = SignRule::Handedness;
    }
    PrincipalFrame {
        moments,
        axes: std::array::from_fn(|r| std::array::from_fn(|k| axes[k][r])),
        repeated,
        sign_rule: rule,
    }
}

/// Replaces the axes of a repeated moment by a basis that depends only on the
/// eigenspace: for a pair, the mesh axis least aligned with the distinct axis,
/// projected; for three equal moments, the mesh axes.
fn canonical_eigenspaces(axes: &mut [[f64; 3]; 3], repeated: [bool; 2]) {
    let unit = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    match repeated {
        [true, true] => *axes = unit,
        [true, false] | [false, true] => {
            let (lone, pair) = if repeated[0] {
                (2, [0, 1])
            } else {
                (0, [1, 2])
            };
            let d = axes[lone];
            let pick = (0..3).fold(0, |b, i| if d[i].abs() < d[b].abs() { i } else { b });
            let u = unit[pick];
            let first = normalize(std::array::from_fn(|i| u[i] - dot(u, d) * d[i]));
            axes[pair[0]] = first;
            axes[pair[1]] = cross(d, first);
        }
        [false, false] => {}
    }
}

fn mat_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| dot(m[i], v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_diagonalises() {
        let m = [[4.0, 1.0, -2.0], [1.0, 3.0, 0.5], [-2.0, 0.5, 6.0]];
        let (l, v) = symmetric_eigen(m);
        assert!(l[0] <= l[1] && l[1] <= l[2]);
        for k in 0..3 {
            let e = [v[0][k], v[1][k], v[2][k]];
            let me = mat_vec(&m, e);
            for i in 0..3 {
                assert!((me[i] - l[k] * e[i]).abs() < 1e-14);
            }
        }
        // trace and determinant are invariant
        assert!((l.iter().sum::<f64>() - 13.0).abs() < 1e-14);
    }
}
