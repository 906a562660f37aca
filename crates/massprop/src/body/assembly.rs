//! Bodies made of parts: the mass properties of a union of disjoint bodies from those of
//! the parts, by the parallel-axis theorem (and its third-order analogue for the moments
//! the principal-axis sign rule uses). Parts may have different densities.
use crate::body::inertia::{from_parts, MassProperties};
use crate::kernels::moments::Region;
use crate::kernels::monomials::{self, binomial};
use crate::surface::solid::Repairs;
use crate::{Error, Result};

impl MassProperties {
    /// The body made of `self` and `other` (disjoint, in the same frame and units).
    ///
    /// ```
    /// use massprop::{shapes::box_mesh, MassProperties};
    /// let a = MassProperties::from_mesh(&box_mesh([0.5, 0.5, 0.5], [1.0; 3]).view(), 1.0).unwrap();
    /// let b = MassProperties::from_mesh(&box_mesh([1.5, 0.5, 0.5], [1.0; 3]).view(), 1.0).unwrap();
    /// let both = a.combined(&b).unwrap();
    /// let whole = MassProperties::from_mesh(&box_mesh([1.0, 0.5, 0.5], [2.0, 1.0, 1.0]).view(), 1.0).unwrap();
    /// assert!((both.inertia[1][1] - whole.inertia[1][1]).abs() < 1e-15);
    /// assert!((both.center_of_mass[0] - 1.0).abs() < 1e-15);
    /// ```
    pub fn combined(&self, other: &MassProperties) -> Result<MassProperties> {
        combine(&[self.clone(), other.clone()])
    }
}

/// The union of disjoint bodies given by their properties (same frame and units, all
/// solids or all shells). The result is in the first part's unit; a shell's thickness is
/// not kept (the parts may differ), its volume is the sum when every part's is known.
pub fn combine(parts: &[MassProperties]) -> Result<MassProperties> {
    let Some(first) = parts.first() else {
        return Err(Error::InvalidArgument("no parts to combine".into()));
    };
    let units = |p: &MassProperties| if p.unit.is_some() { "m" } else { "mesh units" };
    if let Some(other) = parts
        .iter()
        .find(|p| p.unit.is_some() != first.unit.is_some())
    {
        return Err(Error::InvalidArgument(format!(
            "cannot add properties in different units ({} and {})",
            units(first),
            units(other)
        )));
    }
    if parts.iter().any(|p| p.region != first.region) {
        return Err(Error::InvalidArgument(
            "cannot add a solid and a shell: their densities are per volume and per area".into(),
        ));
    }
    let mass: f64 = parts.iter().map(|p| p.mass).sum();
    let com: [f64; 3] = std::array::from_fn(|k| {
        parts
            .iter()
            .map(|p| p.mass * p.center_of_mass[k])
            .sum::<f64>()
            / mass
    });
    let mut inertia = [[0.0; 3]; 3];
    for p in parts {
        let i = p.inertia_wrt_point(com);
        for r in 0..3 {
            for c in 0..3 {
                inertia[r][c] += i[r][c];
            }
        }
    }
    // a shell's volume is known only with its thickness (0 otherwise), so theirs adds up
    // only when every part's is known
    let volume: f64 = match first.region {
        Region::Surface if parts.iter().any(|p| p.volume <= 0.0) => 0.0,
        _ => parts.iter().map(|p| p.volume).sum(),
    };
    let area: f64 = parts.iter().map(|p| p.area).sum();
    let measure = match first.region {
        Region::Solid => volume,
        Region::Surface => area,
    };
    let density = mass / measure;
    // third central moments per unit of the combined density
    let mut third = [0.0; 10];
    for p in parts {
        let d: [f64; 3] = std::array::from_fn(|k| p.center_of_mass[k] - com[k]);
        let shifted = shifted_third(p, d);
        for k in 0..10 {
            third[k] += p.density * shifted[k] / density;
        }
    }
    let mut warnings = Vec::new();
    let mut repairs = Repairs::default();
    for p in parts {
        warnings.extend(p.warnings.iter().cloned());
        repairs.holes_closed += p.repairs.holes_closed;
        repairs.faces_added += p.repairs.faces_added;
        repairs.area_added += p.repairs.area_added;
        repairs.faces_reoriented += p.repairs.faces_reoriented;
        repairs.components_flipped += p.repairs.components_flipped;
    }
    let mut out = from_parts(
        first.region,
        volume,
        area,
        density,
        com,
        inertia,
        third,
        warnings,
    );
    out.repairs = repairs;
    out.unit = first.unit;
    Ok(out)
}

/// The third moments (per unit density) of part `p` about the point at `−d` from its
/// centre of mass: `∫ (r + d)^α`, `|α| = 3`, from its moments of order 0, 2 and 3.
fn shifted_third(p: &MassProperties, d: [f64; 3]) -> [f64; 10] {
    let rho = p.density;
    let tr = 0.5 * (p.inertia[0][0] + p.inertia[1][1] + p.inertia[2][2]);
    // second central moments ∫ r_i r_j per unit density, from I = ρ(tr S · E − S)
    let second = |i: usize, j: usize| {
        let e = if i == j { tr } else { 0.0 };
        (e - p.inertia[i][j]) / rho
    };
    let mu = |b: [usize; 3]| -> f64 {
        match b[0] + b[1] + b[2] {
            0 => p.measure(),
            1 => 0.0,
            2 => {
                let axes: Vec<usize> = (0..3).flat_map(|k| std::iter::repeat_n(k, b[k])).collect();
                second(axes[0], axes[1])
            }
            _ => p.central_third[monomials::index(b[0], b[1], b[2]) - 10],
        }
    };
    let exps = monomials::exponents(3);
    std::array::from_fn(|k| {
        let a = exps[10 + k];
        let mut s = 0.0;
        for b0 in 0..=a[0] {
            for b1 in 0..=a[1] {
                for b2 in 0..=a[2] {
                    let c = binomial(a[0], b0) * binomial(a[1], b1) * binomial(a[2], b2);
                    let dp = d[0].powi((a[0] - b0) as i32)
                        * d[1].powi((a[1] - b1) as i32)
                        * d[2].powi((a[2] - b2) as i32);
                    s += c * dp * mu([b0, b1, b2]);
                }
            }
        }
        s
    })
}

impl std::ops::Add for &MassProperties {
    type Output = Result<MassProperties>;
    fn add(self, other: &MassProperties) -> Result<MassProperties> {
        self.combined(other)
    }
}
