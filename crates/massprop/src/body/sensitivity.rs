//! Input sensitivity: how far each result can move when every coordinate is uncertain
//! by the precision the file stored it with (see [`crate::mesh::storage`]).
//!
//! To first order, a result `r` moves by at most `Σᵢ |∂r/∂xᵢ| δᵢ` when each coordinate
//! `xᵢ` moves by at most `δᵢ`: the exact Jacobians of [`crate::body::gradients`]
//! contracted with absolute values. (The second-order terms are of relative size
//! `δ / L`, below 10⁻⁷ even for float32.) The principal moments take their Jacobian
//! where they are simple, and Weyl's bound `‖ΔI‖_F` where it is smaller or undefined.
use crate::body::gradients::gradients;
use crate::mesh::{FaceIndex, MeshView};
use crate::Result;

/// How far each result can move, per unit density in mesh units (see the module), or
/// in the result's units once [`InputSensitivity::in_units`] scaled it.
pub use crate::body::uncertainty::InputSensitivity;

/// The sensitivity of the solid `mesh` bounds, at unit density in mesh units, to
/// coordinates uncertain by `precision` (one per coordinate, `L`).
pub fn input_sensitivity<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    precision: &[f64],
) -> Result<InputSensitivity> {
    let g = gradients(mesh, 1.0)?;
    let d = |v: usize, k: usize| precision[3 * v + k];
    let mut s = InputSensitivity {
        volume: 0.0,
        mass: 0.0,
        center_of_mass: [0.0; 3],
        inertia: [[0.0; 3]; 3],
        principal_moments: [0.0; 3],
        principal_axes: None,
        coordinate: Some(precision.iter().fold(0.0, |m, x| m.max(*x))),
        storage: None,
    };
    let mut principal_defined = [true; 3];
    for v in 0..mesh.vertex_count() {
        for k in 0..3 {
            let dx = d(v, k);
            s.volume += g.volume[v][k].abs() * dx;
            for i in 0..3 {
                s.center_of_mass[i] += g.center_of_mass[v][i][k].abs() * dx;
                let p = g.principal_moments[v][i][k];
                if p.is_finite() {
                    s.principal_moments[i] += p.abs() * dx;
                } else {
                    principal_defined[i] = false;
                }
                for j in 0..3 {
                    s.inertia[i][j] += g.inertia[v][i][j][k].abs() * dx;
                }
            }
        }
    }
    s.mass = s.volume;
    let weyl = s
        .inertia
        .iter()
        .flatten()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt();
    for (m, defined) in s.principal_moments.iter_mut().zip(principal_defined) {
        *m = if defined { m.min(weyl) } else { weyl };
    }
    Ok(s)
}

impl crate::body::uncertainty::Uncertainty {
    /// In result units: lengths times `scale`, masses times `density` (or, with the
    /// mass given, `mass` fixed and the density `mass / volume` moving with the volume).
    pub fn in_units(
        &self,
        scale: f64,
        density: f64,
        mass_given: bool,
        volume: f64,
        inertia: &[[f64; 3]; 3],
    ) -> Self {
        let s = scale.abs();
        let (s3, s5) = (s * s * s, s.powi(5));
        let rel_volume = self.volume / volume.abs();
        let tensor = |x: f64, value: f64| {
            density * s5 * x
                + if mass_given {
                    value.abs() * rel_volume
                } else {
                    0.0
                }
        };
        InputSensitivity {
            volume: self.volume * s3,
            mass: if mass_given {
                0.0
            } else {
                density * self.volume * s3
            },
            center_of_mass: self.center_of_mass.map(|x| x * s),
            inertia: std::array::from_fn(|i| {
                std::array::from_fn(|j| tensor(self.inertia[i][j], inertia[i][j]))
            }),
            principal_moments: {
                let largest = inertia.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                self.principal_moments.map(|x| tensor(x, largest))
            },
            principal_axes: None,
            coordinate: self.coordinate.map(|c| c * s),
            storage: self.storage,
        }
    }
}
