//! Primitive meshes, and the cuboid and ellipsoid with the same principal moments as a
//! body (seed note, part D).
//!
//! With principal moments `λ` and `tr = λ₀ + λ₁ + λ₂`, let `β_k = tr − 2 λ_k`. A box of
//! full edges `d` (or an ellipsoid of semi-axes `d`) of mass `M` has
//! `λ_k = α M (d_i² + d_j²)` with `α = 1/12` (box) or `1/5` (ellipsoid), so
//! `d_k² = β_k / (2 α M)`: the largest extent lies along the axis of least inertia.
//! * `Match::Mass`: the primitive has the body's mass `M` (what physics engines use).
//! * `Match::Density`: the primitive has the body's density `ρ`, so `M = ρ · vol(d)` and
//!   `d_k⁵ = β_k² / (γ ρ √(β_i β_j))`, `γ = 1/6` (box) or `8π/15` (ellipsoid); a flat
//!   body (`β = 0`) has no such primitive.
use crate::body::principal::VALIDITY_TOLERANCE;
use crate::mesh::shapes::{box_mesh, uv_sphere};
use crate::{Error, MassProperties, Mesh, Result};

/// The kind of primitive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// A cuboid; dimensions are full edge lengths.
    Box,
    /// An ellipsoid; dimensions are semi-axes.
    Ellipsoid,
}

impl Shape {
    /// Every shape, as [`Shape::name`] spells it.
    pub const ALL: [Shape; 2] = [Shape::Box, Shape::Ellipsoid];

    /// `box` or `ellipsoid`.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Box => "box",
            Shape::Ellipsoid => "ellipsoid",
        }
    }

    /// Parses `box` or `ellipsoid`.
    pub fn parse(name: &str) -> Result<Shape> {
        Shape::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| {
                Error::InvalidArgument(format!("shape must be 'box' or 'ellipsoid', got '{name}'"))
            })
    }
}

/// What the primitive shares with the body besides the principal moments.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Match {
    /// Same density: the primitive's mass is its own volume times the body's density.
    Density,
    /// Same mass as the body.
    Mass,
}

impl Match {
    /// Every match, as [`Match::name`] spells it.
    pub const ALL: [Match; 2] = [Match::Density, Match::Mass];

    /// `density` or `mass`.
    pub fn name(self) -> &'static str {
        match self {
            Match::Density => "density",
            Match::Mass => "mass",
        }
    }

    /// Parses `density` or `mass`.
    pub fn parse(name: &str) -> Result<Match> {
        Match::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                Error::InvalidArgument(format!("match must be 'density' or 'mass', got '{name}'"))
            })
    }
}

/// What a fit reads of a body: its principal frame, centre of mass, mass and density
/// (a result's record has them, so a front end that holds only the record can fit).
#[derive(Debug, Clone, PartialEq)]
pub struct PrincipalBody {
    /// Principal moments, ascending (mass × L²).
    pub moments: [f64; 3],
    /// Principal axes as the columns of a rotation, row-major.
    pub axes: [[f64; 3]; 3],
    /// Centre of mass, mesh frame.
    pub center: [f64; 3],
    /// Mass.
    pub mass: f64,
    /// Density, mass per L³.
    pub density: f64,
}

/// A box or ellipsoid centred at the body's centre of mass, aligned with its principal
/// axes, with the same principal moments.
#[derive(Debug, Clone, PartialEq)]
pub struct EquivalentPrimitive {
    /// Box or ellipsoid.
    pub shape: Shape,
    /// Which variant.
    pub matched: Match,
    /// Centre, mesh frame (the body's centre of mass).
    pub center: [f64; 3],
    /// Rotation, row-major; column `k` is the direction of `dims[k]` (the body's
    /// principal axes).
    pub rotation: [[f64; 3]; 3],
    /// Full edge lengths (box) or semi-axes (ellipsoid), descending, mesh units.
    pub dims: [f64; 3],
    /// The primitive's mass.
    pub mass: f64,
    /// The primitive's inertia tensor about its centre, mesh axes.
    pub inertia: [[f64; 3]; 3],
}

impl EquivalentPrimitive {
    /// Fits the primitive to `props`.
    ///
    /// ```
    /// use massprop::{EquivalentPrimitive, MassProperties, Match, Shape};
    /// let b = massprop::shapes::box_mesh([0.0; 3], [3.0, 2.0, 1.0]);
    /// let props = MassProperties::from_mesh(&b.view(), 2.0).unwrap();
    /// let fit = EquivalentPrimitive::fit(&props, Shape::Box, Match::Density).unwrap();
    /// assert!((fit.dims[0] - 3.0).abs() < 1e-12 && (fit.dims[2] - 1.0).abs() < 1e-12);
    /// assert!((fit.mass - 12.0).abs() < 1e-11);
    /// ```
    pub fn fit(props: &MassProperties, shape: Shape, matched: Match) -> Result<Self> {
        if props.region == crate::Region::Surface && matched == Match::Density {
            return Err(Error::InvalidArgument(
                "a shell's density is per unit area, so no solid primitive has it: fit a \
                 shell with match='mass' (--match mass)"
                    .into(),
            ));
        }
        let body = PrincipalBody {
            moments: props.principal.moments,
            axes: props.principal.axes,
            center: props.center_of_mass,
            mass: props.mass,
            density: props.density,
        };
        Self::fit_principal(&body, shape, matched)
    }

    /// Fits the primitive to a body given by its principal data.
    pub fn fit_principal(props: &PrincipalBody, shape: Shape, matched: Match) -> Result<Self> {
        let lam = props.moments;
        let tr = lam[0] + lam[1] + lam[2];
        let tol = VALIDITY_TOLERANCE * tr.abs();
        let beta: [f64; 3] = std::array::from_fn(|k| tr - 2.0 * lam[k]);
        if let Some(k) = (0..3).find(|&k| beta[k] < -tol || lam[k] <= 0.0) {
            return Err(Error::InvalidArgument(format!(
                "no primitive has principal moments {lam:?}: {} (β_{k} = {:e}); the \
                 inertia is not physically valid, the mesh is probably open or inside out",
                if lam[k] <= 0.0 {
                    "a moment is not positive"
                } else {
                    "they break the triangle inequality"
                },
                beta[k]
            )));
        }
        let beta = beta.map(|b| b.max(0.0));
        let (alpha, unit_volume) = match shape {
            Shape::Box => (1.0 / 12.0, 1.0),
            Shape::Ellipsoid => (0.2, 4.0 * std::f64::consts::PI / 3.0),
        };
        let (dims, mass) = match matched {
            Match::Mass => (
                beta.map(|b| (b / (2.0 * alpha * props.mass)).sqrt()),
                props.mass,
            ),
            Match::Density => {
                if beta.iter().any(|&b| b <= tol) {
                    return Err(Error::InvalidArgument(format!(
                        "the body is flat or needle-like (β = {beta:?}): a primitive of the \
                         same density would need an infinite extent; use match=\"mass\""
                    )));
                }
                let gamma = 2.0 * alpha * unit_volume;
                let rho = props.density;
                let d: [f64; 3] = std::array::from_fn(|k| {
                    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                    libm::pow(
                        beta[k] * beta[k] / (gamma * rho * (beta[i] * beta[j]).sqrt()),
                        0.2,
                    )
                });
                (d, rho * unit_volume * d[0] * d[1] * d[2])
            }
        };
        let own: [f64; 3] = std::array::from_fn(|k| {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            alpha * mass * (dims[i] * dims[i] + dims[j] * dims[j])
        });
        let r = props.axes;
        let inertia = std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..3).map(|k| r[i][k] * own[k] * r[j][k]).sum())
        });
        Ok(EquivalentPrimitive {
            shape,
            matched,
            center: props.center,
            rotation: r,
            dims,
            mass,
            inertia,
        })
    }

    /// The primitive as a closed, outward mesh placed in the mesh frame; an ellipsoid is
    /// tessellated with `segments` meridians (and `segments / 2` parallels).
    pub fn to_mesh(&self, segments: usize) -> Mesh {
        let local = match self.shape {
            Shape::Box => box_mesh([0.0; 3], self.dims),
            Shape::Ellipsoid => {
                let d = self.dims;
                uv_sphere(segments.max(8) / 2, segments.max(8))
                    .map_vertices(|p| [p[0] * d[0], p[1] * d[1], p[2] * d[2]])
            }
        };
        let (r, c) = (self.rotation, self.center);
        local.map_vertices(|p| {
            std::array::from_fn(|i| c[i] + r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2])
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shell_fits_by_mass_only() {
        let m = box_mesh([0.0; 3], [3.0, 2.0, 1.0]);
        let shell = MassProperties::of_shell(&m.view(), 1.0).unwrap();
        let err = EquivalentPrimitive::fit(&shell, Shape::Box, Match::Density).unwrap_err();
        assert!(err.to_string().contains("per unit area"), "{err}");
        let fit = EquivalentPrimitive::fit(&shell, Shape::Box, Match::Mass).unwrap();
        assert_eq!(fit.mass, shell.mass);
    }

    #[test]
    fn box_and_sphere_meshes_are_closed_and_outward() {
        for m in [box_mesh([1.0, 2.0, 3.0], [1.0, 2.0, 3.0]), uv_sphere(8, 16)] {
            let r = crate::surface::topology::check(&m.view());
            assert!(r.ok() && r.manifold, "{r:?}");
        }
    }

    #[test]
    fn same_mass_box_of_a_box_is_the_box() {
        let b = box_mesh([0.0; 3], [4.0, 1.0, 2.0]);
        let p = MassProperties::from_mesh(&b.view(), 3.0).unwrap();
        let f = EquivalentPrimitive::fit(&p, Shape::Box, Match::Mass).unwrap();
        for (d, want) in f.dims.iter().zip([4.0, 2.0, 1.0]) {
            assert!((d - want).abs() < 1e-12, "{:?}", f.dims);
        }
        assert_eq!(f.mass, p.mass);
    }
}
