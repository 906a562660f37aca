//! Moments of order ≤ 2 of a part measured by another source than its mesh: a CAD
//! kernel's integral of the B-rep that the mesh tessellates (STEP files).
//!
//! The mesh is still checked as any part's is (a tessellation that is not closed is
//! refused), and still gives what the other source does not: its third moments, which
//! fix the signs of the principal axes. The volume, area, centre of mass and inertia
//! are the given ones; density, mass, unit and the assembly's composition are applied
//! to them exactly as to a mesh's, once, here.
use crate::body::inertia::{from_parts, MassProperties};
use crate::kernels::monomials::{count, exponents};
use crate::numeric::accumulate::Sum2;
use crate::{Error, Result};

/// A part's moments per unit density in mesh units, from another source.
///
/// `second` is `∫ r rᵀ dV` with `r = x − center` (not the inertia tensor: its trace
/// gives it, `I = tr(S) E − S`), so the three sources of a tensor cannot be confused.
#[derive(Debug, Clone, PartialEq)]
pub struct GivenMoments {
    /// The part's name, as in [`crate::body::parts::PartRequest::names`].
    pub name: String,
    /// Volume, `L³`.
    pub volume: f64,
    /// Surface area, `L²`.
    pub area: f64,
    /// Centroid, mesh frame, `L`.
    pub center: [f64; 3],
    /// Central second moments `∫ r rᵀ dV`, mesh axes, `L⁵`.
    pub second: [[f64; 3]; 3],
    /// What the moments come from, for the part's warnings (`"the B-rep"`).
    pub source: String,
}

impl GivenMoments {
    /// Checks that the values describe a solid: finite, a positive volume and area, a
    /// symmetric second moment.
    pub fn validate(&self) -> Result<()> {
        let all = [self.volume, self.area]
            .into_iter()
            .chain(self.center)
            .chain(self.second.iter().flatten().copied());
        if let Some(x) = all.into_iter().find(|x| !x.is_finite()) {
            return Err(self.bad(format!("a value is not finite ({x})")));
        }
        if self.volume <= 0.0 {
            return Err(self.bad(format!(
                "its volume is {:e}, not positive: the solid is inside out or not closed",
                self.volume
            )));
        }
        if self.area <= 0.0 {
            return Err(self.bad(format!("its area is {:e}, not positive", self.area)));
        }
        let s = &self.second;
        let scale = s[0][0].abs() + s[1][1].abs() + s[2][2].abs();
        let asymmetric = [(0, 1), (0, 2), (1, 2)]
            .into_iter()
            .any(|(i, j)| (s[i][j] - s[j][i]).abs() > 1e-12 * scale);
        if asymmetric {
            return Err(self.bad("its second moments are not symmetric".into()));
        }
        Ok(())
    }

    fn bad(&self, why: String) -> Error {
        Error::InvalidArgument(format!(
            "the moments of part '{}' from {} do not describe a solid: {why}",
            self.name, self.source
        ))
    }

    /// The inertia tensor about the centroid per unit density: `tr(S) E − S`.
    fn inertia(&self) -> [[f64; 3]; 3] {
        let s = &self.second;
        let trace = s[0][0] + s[1][1] + s[2][2];
        std::array::from_fn(|i| {
            std::array::from_fn(|j| if i == j { trace - s[i][i] } else { -s[i][j] })
        })
    }

    /// The part's properties per unit density in mesh units: these moments, with the
    /// mesh's third central moments (`mesh`: the part's mesh integrated) for the axes'
    /// signs, and its repairs and warnings (the front end that gave the moments says
    /// where they come from, once for the file rather than once a part).
    pub(crate) fn properties(&self, mesh: &MassProperties) -> MassProperties {
        let mut p = from_parts(
            mesh.region,
            self.volume,
            self.area,
            1.0,
            self.center,
            self.inertia(),
            mesh.central_third,
            mesh.warnings.clone(),
        );
        p.repairs = mesh.repairs.clone();
        p
    }

    /// `sums` (moments of order ≤ 3 about `o` per unit density, in monomial order) as
    /// these moments moved to `o`; those of order 3 from `third`, the mesh's central third
    /// moments (per unit density, `xxx, xxy, ... zzz`), taken about this centroid, so
    /// that every order is moved by the same centroid and second moments:
    /// `∫ xᵢxⱼxₖ = Tᵢⱼₖ + dᵢSⱼₖ + dⱼSᵢₖ + dₖSᵢⱼ + V dᵢdⱼdₖ` with `d` the centroid from `o`.
    pub(crate) fn replace_sums(&self, sums: &mut [Sum2], o: [f64; 3], third: &[f64; 10]) {
        let (v, s) = (self.volume, &self.second);
        let d: [f64; 3] = std::array::from_fn(|k| self.center[k] - o[k]);
        let order = if sums.len() >= count(3) { 3 } else { 2 };
        // graded order: the n-th exponent is the n-th sum
        for (n, e) in exponents(order).into_iter().enumerate() {
            // the axes of the monomial x^p y^q z^r, one per degree
            let ax: Vec<usize> = (0..3).flat_map(|k| std::iter::repeat_n(k, e[k])).collect();
            sums[n] = match ax[..] {
                [] => Sum2::new(v),
                [i] => Sum2::new(v * d[i]),
                [i, j] => {
                    let mut m = Sum2::new(s[i][j]);
                    m.add(v * d[i] * d[j]);
                    m
                }
                [i, j, k] => {
                    let mut m = Sum2::new(third[n - count(2)]);
                    m.add(d[i] * s[j][k]);
                    m.add(d[j] * s[i][k]);
                    m.add(d[k] * s[i][j]);
                    m.add(v * d[i] * d[j] * d[k]);
                    m
                }
                _ => unreachable!("orders above 3 are not replaced"),
            };
        }
    }
}
