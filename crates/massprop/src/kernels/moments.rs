//! Monomial moments of any order over the solid bounded by a mesh or over its surface.
//!
//! Each outward triangle `(a, b, c)` and the local origin span a signed tetrahedron with
//! `det = a · (b × c)`. For `α = (p, q, r)`, `n = |α|`:
//!
//! ```text
//! ∫_tet x^α dV = det · α! / (n + 3)! · S_α        ∫_T x^α dA = 2A · α! / (n + 2)! · S_α
//! S_α = Σ_{β1+β2+β3 = α} Π_i (|β_i|! / β_i!) v_i^β_i = [t^α] h_n(a·t, b·t, c·t)
//! ```
//!
//! where `h_n` is the complete homogeneous symmetric polynomial of degree `n`, built
//! degree by degree (`h_n(A,B,C) = C·h_{n−1}(A,B,C) + h_n(A,B)`). Summed over a closed
//! surface this is the divergence-theorem integral of the seed note (eq. 5–11), exact.
//! Orders up to 3 (what mass properties need) use an unrolled kernel.
pub(crate) use crate::kernels::low_order::low_order_sums;
use crate::kernels::monomials::{self, binomial, factorial, Table};
use crate::mesh::frame::local_origin;
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::accumulate::{reduce_chunks, Sum2};
use crate::{Error, Result};

/// What is integrated over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// The solid bounded by the (closed, outward) surface: `∫ x^α dV`.
    Solid,
    /// The surface itself, per unit area: `∫ x^α dA`; orientation does not matter.
    Surface,
}

/// The moments `∫ (x − o)^α` for every `|α| ≤ order` about a point `o`, graded order
/// (see [`crate::kernels::monomials`]), each kept as a double-double.
///
/// Units: mesh length units^(3+|α|) for a solid, ^(2+|α|) for a surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Moments {
    order: usize,
    about: [f64; 3],
    region: Region,
    values: Vec<Sum2>,
}

impl Moments {
    /// Integrates the mesh, in the local frame of [`local_origin`]. Use
    /// [`Moments::about_point`] or [`Moments::central`] for another point.
    ///
    /// ```
    /// use massprop::{Moments, Region};
    /// let cube = massprop::shapes::box_mesh([0.0; 3], [2.0, 2.0, 2.0]);
    /// let m = Moments::of_mesh(&cube.view(), 2, Region::Solid).unwrap();
    /// assert_eq!(m.get(0, 0, 0), 8.0);
    /// assert!((m.get(2, 0, 0) - 8.0 / 3.0).abs() < 1e-15); // ∫x² over [-1,1]³
    /// ```
    pub fn of_mesh<I: FaceIndex>(
        mesh: &MeshView<'_, I>,
        order: usize,
        region: Region,
    ) -> Result<Self> {
        if mesh.face_count() == 0 {
            return Err(Error::InvalidMesh("the mesh has no faces".into()));
        }
        let o = local_origin(mesh);
        let values = if order <= 3 && region == Region::Solid {
            let low = low_order_sums(mesh, o);
            low.moments[..monomials::count(order)].to_vec()
        } else {
            general_sums(mesh, o, order, region)
        };
        Ok(Moments {
            order,
            about: o,
            region,
            values,
        })
    }

    /// Highest order held.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The point the moments are about.
    pub fn about(&self) -> [f64; 3] {
        self.about
    }

    /// Solid or surface moments.
    pub fn region(&self) -> Region {
        self.region
    }

    /// `∫ (x−o)^p (y−o)^q (z−o)^r`; panics if `p + q + r` exceeds the order.
    pub fn get(&self, p: usize, q: usize, r: usize) -> f64 {
        assert!(
            p + q + r <= self.order,
            "moment ({p},{q},{r}) above order {}",
            self.order
        );
        self.values[monomials::index(p, q, r)].value()
    }

    /// The moment as a double-double (for further exact-ish arithmetic).
    pub fn get_dd(&self, p: usize, q: usize, r: usize) -> Sum2 {
        self.values[monomials::index(p, q, r)]
    }

    /// Every moment, rounded to f64, graded order.
    pub fn values(&self) -> Vec<f64> {
        self.values.iter().map(|v| v.value()).collect()
    }

    /// `(exponents, value)` pairs in graded order.
    pub fn iter(&self) -> impl Iterator<Item = ([usize; 3], f64)> + '_ {
        monomials::exponents(self.order)
            .into_iter()
            .zip(self.values.iter().map(|v| v.value()))
    }

    /// The same body turned inside out: every moment negated (surface moments are
    /// unchanged, they do not depend on orientation).
    pub fn flipped(&self) -> Moments {
        let mut m = self.clone();
        if m.region == Region::Solid {
            m.values.iter_mut().for_each(|v| *v = -*v);
        }
        m
    }

    /// The centroid offset from [`Moments::about`], as double-doubles: `m_e / m_0`.
    pub fn centroid_offset(&self) -> Result<[Sum2; 3]> {
        if self.order < 1 {
            return Err(Error::InvalidArgument(
                "the centroid needs moments of order 1".into(),
            ));
        }
        let m0 = self.values[0];
        if m0.hi == 0.0 {
            return Err(Error::Topology(
                "the volume (or area) is zero, so the centroid is undefined; \
                 the mesh may be flat or degenerate"
                    .into(),
            ));
        }
        Ok(std::array::from_fn(|k| self.values[1 + k] / m0))
    }

    /// The centroid (centre of volume, or of area for a surface).
    pub fn centroid(&self) -> Result<[f64; 3]> {
        let d = self.centroid_offset()?;
        Ok(std::array::from_fn(|k| self.about[k] + d[k].value()))
    }

    /// The moments about another point: `∫ (x − P)^α`.
    pub fn about_point(&self, point: [f64; 3]) -> Moments {
        // x − P = (x − o) + (o − P); o − P as an exact pair.
        let d = std::array::from_fn(|k| {
            let mut s = Sum2::new(self.about[k]);
            s.add(-point[k]);
            s.normalized()
        });
        self.shifted(d, point)
    }

    /// The central moments, about the centroid.
    pub fn central(&self) -> Result<Moments> {
        let c = self.centroid_offset()?;
        let at = std::array::from_fn(|k| self.about[k] + c[k].value());
        Ok(self.shifted(c.map(|x| -x), at))
    }

    /// Binomial shift by `d` (moments of `y = (x − o) + d`), one axis at a time.
    fn shifted(&self, d: [Sum2; 3], about: [f64; 3]) -> Moments {
        let exps = monomials::exponents(self.order);
        let mut vals = self.values.clone();
        for axis in 0..3 {
            let mut powers = vec![Sum2::new(1.0)];
            for _ in 0..self.order {
                powers.push(*powers.last().unwrap() * d[axis]);
            }
            let prev = vals.clone();
            for (i, e) in exps.iter().enumerate() {
                let mut acc = Sum2::default();
                for j in 0..=e[axis] {
                    let mut f = *e;
                    f[axis] = j;
                    let term = (prev[monomials::index(f[0], f[1], f[2])] * powers[e[axis] - j])
                        .mul_f64(binomial(e[axis], j));
                    acc.merge(term);
                }
                vals[i] = acc.normalized();
            }
        }
        Moments {
            order: self.order,
            about,
            region: self.region,
            values: vals,
        }
    }
}

/// Any order, solid or surface: `Σ weight · S_α`, then `α!/(n+3)!` (solid, weight det)
/// or `α!/(n+2)!` (surface, weight 2A).
fn general_sums<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    o: [f64; 3],
    order: usize,
    region: Region,
) -> Vec<Sum2> {
    let table = Table::new(order);
    let mut sums = crate::kernels::general::weighted_sums(mesh, o, &table, region);
    let extra = match region {
        Region::Solid => 3,
        Region::Surface => 2,
    };
    for (m, e) in sums.iter_mut().zip(&table.exps) {
        let n = e[0] + e[1] + e[2];
        let alpha_fact = factorial(e[0]) * factorial(e[1]) * factorial(e[2]);
        // α!/(n+k)! as one division keeps it within an ulp for every order ≤ 18.
        *m = m.mul_f64(alpha_fact) / Sum2::new(factorial(n + extra));
    }
    sums
}

/// `a · (b × c)` in plain double precision.
#[inline(always)]
pub(crate) fn det3(v: &[[f64; 3]; 3]) -> f64 {
    let [a, b, c] = v;
    a[0] * (b[1] * c[2] - b[2] * c[1])
        + a[1] * (b[2] * c[0] - b[0] * c[2])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

#[inline(always)]
fn twice_area(v: &[[f64; 3]; 3]) -> f64 {
    let [a, b, c] = v;
    let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
    ];
    (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

/// The corners of face `f` relative to the local origin `o`.
#[inline(always)]
fn local_triangle<I: FaceIndex>(mesh: &MeshView<'_, I>, f: usize, o: [f64; 3]) -> [[f64; 3]; 3] {
    relative_to(&mesh.triangle(f), o)
}

/// The corners `t` relative to the point `o`.
#[inline(always)]
pub(crate) fn relative_to(t: &[[f64; 3]; 3], o: [f64; 3]) -> [[f64; 3]; 3] {
    t.map(|p| crate::numeric::vector::sub(p, o))
}

/// The compensated, chunk-ordered sum of `term` over every triangle in the local frame.
fn sum_over_triangles<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    term: impl Fn(&[[f64; 3]; 3]) -> f64 + Sync + Send,
) -> f64 {
    let o = local_origin(mesh);
    reduce_chunks(
        mesh.face_count(),
        Sum2::default(),
        |range| {
            let mut acc = Sum2::default();
            for f in range {
                acc.add(term(&local_triangle(mesh, f, o)));
            }
            acc
        },
        |t, p| t.merge(p),
    )
    .value()
}

/// The signed volume `Σ det / 6` (mesh units³): positive for a closed outward mesh.
pub fn signed_volume<I: FaceIndex>(mesh: &MeshView<'_, I>) -> f64 {
    sum_over_triangles(mesh, det3) / 6.0
}

/// The surface area of the mesh (sum of triangle areas, mesh units²).
pub fn surface_area<I: FaceIndex>(mesh: &MeshView<'_, I>) -> f64 {
    0.5 * sum_over_triangles(mesh, twice_area)
}

impl Moments {
    /// Moments from already summed values (graded order), about `about`.
    pub(crate) fn from_parts(
        order: usize,
        about: [f64; 3],
        region: Region,
        values: Vec<Sum2>,
    ) -> Moments {
        debug_assert_eq!(values.len(), monomials::count(order));
        Moments {
            order,
            about,
            region,
            values,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn unit_tetrahedron_matches_dirichlet_integral() {
        // ∫ over the standard simplex of x^p y^q z^r = p! q! r! / (p+q+r+3)!
        let tet = crate::Mesh::from_points(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        );
        for order in [3, 6] {
            let m = Moments::of_mesh(&tet.view(), order, Region::Solid)
                .unwrap()
                .about_point([0.0; 3]);
            for (e, v) in m.iter() {
                let n = e[0] + e[1] + e[2];
                let want = factorial(e[0]) * factorial(e[1]) * factorial(e[2]) / factorial(n + 3);
                assert!((v - want).abs() <= 4e-16 * want, "{e:?}: {v} vs {want}");
            }
        }
    }

    #[test]
    fn low_order_kernel_equals_general_kernel() {
        let b = box_mesh([0.3, -0.2, 0.1], [1.0, 2.0, 3.0]).map_vertices(|p| {
            [
                p[0] + 0.1 * p[1],
                p[1] - 0.05 * p[2] * p[0],
                p[2] + 0.02 * p[0] * p[1],
            ]
        });
        let view = b.view();
        let o = local_origin(&view);
        let low = low_order_sums(&view, o);
        let gen = general_sums(&view, o, 3, Region::Solid);
        for n in 0..=3 {
            let range = monomials::degree_start(n)..monomials::degree_start(n + 1);
            let scale = range
                .clone()
                .map(|i| low.moments[i].value().abs())
                .fold(0.0, f64::max);
            for i in range {
                let (x, y) = (low.moments[i].value(), gen[i].value());
                assert!(
                    (x - y).abs() <= 1e-14 * scale,
                    "{i}: {x} vs {y} (scale {scale})"
                );
            }
        }
    }

    #[test]
    fn surface_moments_of_a_cube() {
        // Surface of [-1,1]³: area 24, ∫x² dA = 2·(4·1) + 4·(4/3) = 8 + 16/3.
        let cube = box_mesh([0.0; 3], [2.0, 2.0, 2.0]);
        let m = Moments::of_mesh(&cube.view(), 4, Region::Surface).unwrap();
        assert!((m.get(0, 0, 0) - 24.0).abs() < 1e-13);
        assert!((m.get(2, 0, 0) - (8.0 + 16.0 / 3.0)).abs() < 1e-13);
        assert!(m.get(1, 0, 0).abs() < 1e-14);
    }
}
