//! Certified error bounds: how far each returned number of a solid can be from the
//! exact value for the vertices given (the derivation is in `docs/error-bounds.md`).
//!
//! The bound is a-posteriori and has two parts:
//! - a reference pass integrates the volume, first and second moments again, face by
//!   face in double-double about an origin the shift to is exact, with running sums of
//!   absolute values `A₀ = Σ D_f`, `A₁ = Σ D_f ρ_f`, `A₂ = Σ 2 D_f ρ_f²` (`D_f` the sum
//!   of the six triple products' magnitudes in the face's determinant, `ρ_f` the sum of
//!   its corners' largest coordinates) that bound the reference's own error by
//!   `(512 + 8N) u² Aₙ / (n+3)!`;
//! - each returned number is compared with the reference carried through the same
//!   formulas in double-double (units, density, the shift to the centre of mass): the
//!   bound is the difference plus the reference's error propagated to first order
//!   (doubled), so it accounts for every rounding of the kernel, the shift and the
//!   scaling at once. The principal moments and axes are bounded from the residual of
//!   the returned frame against the returned tensor (Weyl, Ostrowski, Davis–Kahan).
//!
//! A bound derived from absolute sums alone would be `√N` or more times the actual
//! error of a compensated sum (the actual rounding errors cancel at random, the bound
//! cannot know their signs); comparing with a reference accurate to `u²` keeps the
//! bound within a small factor of the actual error.
use crate::body::inertia::MassProperties;
use crate::kernels::moments::Region;
use crate::kernels::reference::{reference_sums, reference_sums_of, ReferenceSums, PAIRS};
use crate::kernels::simd::Isa;
use crate::mesh::frame::exact_origin;
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::accumulate::{two_prod, Sum2};

/// The unit roundoff of f64, `2⁻⁵³`.
const U: f64 = f64::EPSILON / 2.0;

pub use crate::body::uncertainty::ErrorBounds;

/// The integrals of a solid per unit density in mesh units about an exact origin, in
/// double-double, with bounds on their own errors.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    origin: [f64; 3],
    m0: Sum2,
    m1: [Sum2; 3],
    m2: [Sum2; 6],
    /// Bounds on the error of `m0`, of each `m1`, of each `m2`.
    err: [f64; 3],
}

impl Reference {
    /// Integrates `mesh` (turned over when `flip`) face by face in double-double.
    pub fn of<I: FaceIndex>(mesh: &MeshView<'_, I>, flip: bool) -> Reference {
        let o = exact_origin(mesh);
        let sums = reference_sums(Isa::active(), mesh, o);
        Self::from_sums(o, mesh.face_count(), sums, flip)
    }

    /// As [`Reference::of`], of `n` triangles about `o`, an origin the shift to is
    /// exact for every corner (see [`exact_origin`]).
    pub(crate) fn of_triangles(
        o: [f64; 3],
        n: usize,
        triangles: impl Iterator<Item = [[f64; 3]; 3]>,
        flip: bool,
    ) -> Reference {
        Self::from_sums(o, n, reference_sums_of(Isa::active(), o, triangles), flip)
    }

    /// The reference of the running sums of `n` faces.
    fn from_sums(o: [f64; 3], n: usize, sums: ReferenceSums, flip: bool) -> Reference {
        let ReferenceSums { m0, m1, m2, abs } = sums;
        let sign = if flip { -1.0 } else { 1.0 };
        let scale = |x: Sum2, d: f64| (x / Sum2::new(d)).mul_f64(sign);
        let n = n as f64;
        // the constant covers the determinant, the products and every merge (see the
        // docs); the factor 1 + 1e-3 the rounding of the absolute sums themselves
        let k = (512.0 + 8.0 * n) * U * U * (1.0 + 1e-3);
        Reference {
            origin: o,
            m0: scale(m0, 6.0),
            m1: m1.map(|x| scale(x, 24.0)),
            m2: m2.map(|x| scale(x, 120.0)),
            err: [k * abs[0] / 6.0, k * abs[1] / 24.0, k * abs[2] / 120.0],
        }
    }

    /// The volume, first and second moments (graded order: 1, x, y, z, xx, xy, xz,
    /// yy, yz, zz) about `o`, shifted from the exact origin in double-double.
    pub fn moments_about(&self, o: [f64; 3]) -> [Sum2; 10] {
        let d: [Sum2; 3] = std::array::from_fn(|k| {
            let mut x = Sum2::new(self.origin[k]);
            x.add(-o[k]);
            x.normalized()
        });
        let m1: [Sum2; 3] = std::array::from_fn(|k| {
            let mut x = self.m1[k];
            x.merge(d[k] * self.m0);
            x.normalized()
        });
        let mut out = [Sum2::default(); 10];
        out[0] = self.m0;
        out[1..4].copy_from_slice(&m1);
        for (j, &(p, q)) in PAIRS.iter().enumerate() {
            // ∫ (y + d_p)(y + d_q) = m2 + d_p m1_q + d_q m1_p + d_p d_q m0, with the m1
            // about the exact origin
            let mut x = self.m2[j];
            x.merge(d[p] * self.m1[q]);
            x.merge(d[q] * self.m1[p]);
            x.merge(d[p] * d[q] * self.m0);
            out[4 + j] = x.normalized();
        }
        out
    }

    /// The bounds of `p`, the properties of this solid in result units: lengths
    /// multiplied by `scale` (exact, as a double-double: 1/1000 for millimetres), and
    /// the density `p.density`, or `mass / volume` when the mass was given. `None` for
    /// a shell.
    pub fn bounds(
        &self,
        p: &MassProperties,
        scale: Sum2,
        mass: Option<f64>,
    ) -> Option<ErrorBounds> {
        // (a NaN volume fails the comparison too)
        if p.region != Region::Solid
            || self.m0.hi.partial_cmp(&self.err[0]) != Some(std::cmp::Ordering::Greater)
        {
            return None;
        }
        let (s2, s3) = (scale * scale, scale * scale * scale);
        let s5 = s2 * s3;
        let sf = scale.value().abs() * (1.0 + 8.0 * U);
        let (sf3, sf5) = (sf * sf * sf, sf.powi(5));
        // volume and density
        let volume = self.m0 * s3;
        let d_volume = self.err[0] * sf3;
        let (density, d_rel_density) = match mass {
            Some(m) => (
                Sum2::new(m) / volume,
                2.0 * d_volume / (volume.hi - d_volume),
            ),
            None => (Sum2::new(p.density), 0.0),
        };
        let rho = density.value().abs();
        // centre of mass: c = o + m1/m0, per axis
        let local: [Sum2; 3] = self.m1.map(|x| x / self.m0);
        let v_low = self.m0.hi - self.err[0];
        let d_local: [f64; 3] = std::array::from_fn(|k| {
            2.0 * (self.err[1] + local[k].value().abs() * self.err[0]) / v_low
        });
        let center: [Sum2; 3] = std::array::from_fn(|k| {
            let mut c = Sum2::new(self.origin[k]);
            c.merge(local[k]);
            c.normalized() * scale
        });
        // central second moments C = m2 − m1 m1ᵀ / m0, and the tensor ρ (tr C · E − C)
        let c2: [Sum2; 6] = std::array::from_fn(|j| {
            let (p, q) = PAIRS[j];
            self.m2[j] - self.m1[p] * local[q]
        });
        let d_c2: [f64; 6] = std::array::from_fn(|j| {
            let (p, q) = PAIRS[j];
            let (cp, cq) = (local[p].value().abs(), local[q].value().abs());
            let rounding =
                16.0 * U * U * (self.m2[j].value().abs() + (self.m1[p] * local[q]).value().abs());
            2.0 * (self.err[2] + (cp + cq) * self.err[1] + cp * cq * self.err[0]) + rounding
        });
        let at = |p: usize, q: usize| {
            PAIRS
                .iter()
                .position(|&x| x == (p.min(q), p.max(q)))
                .unwrap()
        };
        let tensor: [[(Sum2, f64); 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                if i == j {
                    let (a, b) = ((i + 1) % 3, (i + 2) % 3);
                    let mut t = c2[at(a, a)];
                    t.merge(c2[at(b, b)]);
                    (t.normalized(), d_c2[at(a, a)] + d_c2[at(b, b)])
                } else {
                    (-c2[at(i, j)], d_c2[at(i, j)])
                }
            })
        });
        let inertia_ref = tensor.map(|r| r.map(|(t, _)| t * s5 * density));
        let d_inertia: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let (_, e) = tensor[i][j];
                rho * sf5 * e + inertia_ref[i][j].value().abs() * d_rel_density
            })
        });
        // the returned numbers against the reference
        let off = |got: f64, want: Sum2| (Sum2::new(got) - want).value().abs();
        let safe = |x: f64| x * (1.0 + 1e-12);
        let volume_bound = safe(off(p.volume, volume) + d_volume);
        let mass_bound =
            safe(off(p.mass, volume * density) + rho * d_volume + p.mass.abs() * d_rel_density);
        let center_bound: [f64; 3] =
            std::array::from_fn(|k| safe(off(p.center_of_mass[k], center[k]) + d_local[k] * sf));
        let inertia_bound: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| safe(off(p.inertia[i][j], inertia_ref[i][j]) + d_inertia[i][j]))
        });
        let (moments, axes) = frame_bounds(p, &inertia_bound);
        Some(ErrorBounds {
            volume: volume_bound,
            mass: mass_bound,
            center_of_mass: center_bound,
            inertia: inertia_bound,
            principal_moments: moments.map(safe),
            principal_axes: Some(axes.map(safe)),
            coordinate: None,
            storage: None,
        })
    }
}

/// Bounds on the principal moments and axes of `p` given entrywise bounds on its
/// tensor's error: Weyl and Ostrowski for the moments, Davis–Kahan for the axes, from
/// the residual `R = J Q − Q Λ` of the returned frame and `η = ‖QᵀQ − I‖`.
fn frame_bounds(p: &MassProperties, inertia_bound: &[[f64; 3]; 3]) -> ([f64; 3], [f64; 3]) {
    let j = &p.inertia;
    let q = &p.principal.axes;
    let lambda = p.principal.moments;
    let frob = |m: &dyn Fn(usize, usize) -> f64| {
        let s: f64 = (0..3)
            .flat_map(|i| (0..3).map(move |k| (i, k)))
            .map(|(i, k)| m(i, k).powi(2))
            .sum();
        s.sqrt() * (1.0 + 4.0 * U)
    };
    let eta_j = frob(&|i, k| inertia_bound[i][k]);
    let norm_j = frob(&|i, k| j[i][k]);
    // the residual R = J Q − Q Λ and QᵀQ − I in double-double: right to ~u² of their
    // terms, which the slack of `slack` covers
    let dot = |terms: &mut dyn Iterator<Item = (f64, f64)>| {
        let mut acc = Sum2::default();
        let mut size = 0.0f64;
        for (x, y) in terms {
            let (h, l) = two_prod(x, y);
            acc.merge(Sum2 { hi: h, lo: l });
            size += (x * y).abs();
        }
        acc.value().abs() * (1.0 + 2.0 * U) + 16.0 * U * U * size
    };
    let residual: [f64; 3] = std::array::from_fn(|k| {
        let col: f64 = (0..3)
            .map(|i| {
                let mut terms = (0..3)
                    .map(|m| (j[i][m], q[m][k]))
                    .chain([(-q[i][k], lambda[k])]);
                dot(&mut terms).powi(2)
            })
            .sum();
        col.sqrt() * (1.0 + 4.0 * U)
    });
    let norm_r = (residual.iter().map(|r| r * r).sum::<f64>()).sqrt() * (1.0 + 4.0 * U);
    let eta = frob(&|a, b| {
        let one = if a == b { -1.0 } else { 0.0 };
        let mut terms = (0..3).map(|i| (q[i][a], q[i][b])).chain([(one, 1.0)]);
        dot(&mut terms)
    });
    let moments: [f64; 3] = std::array::from_fn(|k| {
        eta_j + norm_r * (1.0 + eta) + norm_j * eta + lambda[k].abs() * eta
    });
    let axes: [f64; 3] = std::array::from_fn(|k| {
        let gap = (0..3)
            .filter(|&i| i != k)
            .map(|i| (lambda[i] - lambda[k]).abs() * (1.0 - 4.0 * U) - moments[i])
            .fold(f64::INFINITY, f64::min);
        let norm_q = (1.0 - eta).max(0.0).sqrt();
        if gap.is_nan() || gap <= 0.0 || norm_q.is_nan() || norm_q <= 0.0 {
            return f64::INFINITY;
        }
        let sine = (residual[k] + eta_j * (1.0 + eta)) / (norm_q * gap);
        if sine >= 1.0 {
            std::f64::consts::FRAC_PI_2
        } else {
            libm::asin(sine) * (1.0 + 4.0 * U)
        }
    });
    (moments, axes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::request::{compute, Request};

    fn bounded(mesh: &crate::Mesh, req: &Request) -> (MassProperties, ErrorBounds) {
        let p = compute(&mesh.view(), req).unwrap().properties.unwrap();
        let b = p.error_bounds.expect("a solid's bounds");
        (p, b)
    }

    #[test]
    fn a_box_of_dyadic_corners_is_bounded_by_its_closed_form() {
        // 2 × 1 × 0.5 at (4, −2, 1): every value is exact in binary, V = 1, Izz = 5/12
        let mesh = crate::shapes::box_mesh([4.0, -2.0, 1.0], [2.0, 1.0, 0.5]);
        let req = Request {
            error_bounds: true,
            ..Request::default()
        };
        let (p, b) = bounded(&mesh, &req);
        assert!((p.volume - 1.0).abs() <= b.volume && b.volume < 1e-15);
        // 5/12 is not a float: the difference taken in double-double
        let izz = Sum2::new(5.0) / Sum2::new(12.0);
        assert!((Sum2::new(p.inertia[2][2]) - izz).value().abs() <= b.inertia[2][2]);
        assert!((p.center_of_mass[0] - 4.0).abs() <= b.center_of_mass[0]);
        // distinct moments: every axis is bounded, and tightly
        assert!(
            b.principal_axes.unwrap().iter().all(|a| *a < 1e-14),
            "{b:?}"
        );
    }

    #[test]
    fn a_planted_error_is_covered() {
        let mesh = crate::shapes::box_mesh([4.0, -2.0, 1.0], [2.0, 1.0, 0.5]);
        let reference = Reference::of(&mesh.view(), false);
        let mut p = MassProperties::from_mesh(&mesh.view(), 1.0).unwrap();
        p.volume += 1e-12;
        p.center_of_mass[1] -= 3e-13;
        p.inertia[0][1] += 2e-12;
        let b = reference.bounds(&p, Sum2::new(1.0), None).unwrap();
        assert!(b.volume >= 1e-12 && b.volume < 1.01e-12);
        assert!(b.center_of_mass[1] >= 3e-13 && b.center_of_mass[1] < 3.01e-13);
        assert!(b.inertia[0][1] >= 2e-12);
        // the returned frame is no longer that of the returned tensor
        assert!(b.principal_moments.iter().all(|x| *x >= 2e-12));
    }
}
