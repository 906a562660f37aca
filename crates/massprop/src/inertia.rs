//! Rigid-body parameters from the moments of order 0–3.
//!
//! Conventions (also in `docs/conventions.md`): with `r = x − c` from the centre of
//! mass `c` and uniform density `ρ`,
//!
//! ```text
//! I = ∫ (|r|² E − r rᵀ) dm,   Ixx = ∫ (y² + z²) dm,   Ixy = −∫ x y dm
//! ```
//!
//! in the axes of the mesh. Units: mass = density × length³, inertia = mass × length².
use crate::accumulate::Sum2;
use crate::mesh::{FaceIndex, MeshView};
use crate::moments::{low_order_sums, Moments, Region};
use crate::principal::{principal_frame, PrincipalFrame, Validity};
use crate::topology::{check, CheckReport};
use crate::{frame, Error, Result};

/// Mass properties of a homogeneous solid. Lengths in mesh units `L`, density in
/// mass units per `L³`.
#[derive(Debug, Clone, PartialEq)]
pub struct MassProperties {
    /// Volume, `L³`.
    pub volume: f64,
    /// Surface area, `L²`.
    pub area: f64,
    /// Mass, density × volume.
    pub mass: f64,
    /// Density, mass per `L³`.
    pub density: f64,
    /// Centre of mass, mesh frame, `L`.
    pub center_of_mass: [f64; 3],
    /// Inertia tensor about the centre of mass, mesh axes, mass × `L²`; off-diagonal
    /// entries are `−∫ x y dm` etc.
    pub inertia: [[f64; 3]; 3],
    /// Principal moments (ascending) and axes.
    pub principal: PrincipalFrame,
    /// Central third moments per unit density (xxx, xxy, ... zzz), `L⁶`.
    pub central_third: [f64; 10],
    /// What was assumed or repaired, as sentences.
    pub warnings: Vec<String>,
}

impl MassProperties {
    /// Checks the surface, then integrates. A closed mesh that is entirely inside out is
    /// integrated turned outward, with a warning; an open, non-manifold or
    /// inconsistently wound mesh is refused with the counts ([`Error::Topology`]).
    ///
    /// `density` in mass per mesh unit³ (must be positive and finite).
    pub fn from_mesh<I: FaceIndex>(mesh: &MeshView<'_, I>, density: f64) -> Result<Self> {
        Self::from_checked(mesh, density, &check(mesh))
    }

    /// As [`MassProperties::from_mesh`], with a check report already made.
    pub fn from_checked<I: FaceIndex>(
        mesh: &MeshView<'_, I>,
        density: f64,
        report: &CheckReport,
    ) -> Result<Self> {
        validate_density(density)?;
        let mut warnings = refuse_unless_closed(mesh, report)?;
        let flip = !report.outward;
        if flip {
            warnings.push(inside_out_warning(report.signed_volume));
        }
        Self::integrate(mesh, density, flip, warnings)
    }

    /// Integrates without any topology check: the caller vouches that the mesh is the
    /// closed, outward boundary of a solid (otherwise the numbers depend on the origin).
    pub fn from_mesh_unchecked<I: FaceIndex>(mesh: &MeshView<'_, I>, density: f64) -> Result<Self> {
        validate_density(density)?;
        Self::integrate(mesh, density, false, Vec::new())
    }

    fn integrate<I: FaceIndex>(
        mesh: &MeshView<'_, I>,
        density: f64,
        flip: bool,
        warnings: Vec<String>,
    ) -> Result<Self> {
        if mesh.face_count() == 0 {
            return Err(Error::InvalidMesh("the mesh has no faces".into()));
        }
        let o = frame::local_origin(mesh);
        let low = low_order_sums(mesh, o);
        let sign = if flip { -1.0 } else { 1.0 };
        let values: Vec<Sum2> = low.moments.iter().map(|m| m.mul_f64(sign)).collect();
        let moments = Moments::from_parts(3, o, Region::Solid, values);
        from_moments(&moments, low.area.value(), density, warnings)
    }

    /// Sets the mass, deriving the density (`mass` must be positive and finite).
    pub fn with_mass(&self, mass: f64) -> Result<Self> {
        if !(mass.is_finite() && mass > 0.0) {
            return Err(Error::InvalidArgument(format!(
                "mass must be positive and finite, got {mass}"
            )));
        }
        Ok(self.scaled_density(mass / self.volume))
    }

    /// The same body with another density.
    pub fn scaled_density(&self, density: f64) -> Self {
        let f = density / self.density;
        let mut p = self.clone();
        p.density = density;
        p.mass = density * self.volume;
        p.inertia = self.inertia.map(|r| r.map(|x| x * f));
        p.principal.moments = self.principal.moments.map(|x| x * f);
        p
    }

    /// The inertia tensor about `point` (parallel-axis theorem), mesh axes:
    /// `I_P = I_c + m (|d|² E − d dᵀ)`, `d = c − P`.
    pub fn inertia_wrt_point(&self, point: [f64; 3]) -> [[f64; 3]; 3] {
        shift_inertia(&self.inertia, self.mass, self.center_of_mass, point)
    }

    /// Radii of gyration about the principal axes, `√(λ_k / m)`, `L`.
    pub fn radii_of_gyration(&self) -> [f64; 3] {
        self.principal
            .moments
            .map(|l| (l.max(0.0) / self.mass).sqrt())
    }

    /// Positive definiteness and the triangle inequality of the principal moments.
    pub fn validity(&self) -> Validity {
        self.principal.validity()
    }
}

/// The parallel-axis theorem: the inertia about `point` of a body of `mass` whose
/// inertia about its centre of mass `center` is `inertia`:
/// `I_P = I_c + m (|d|² E − d dᵀ)`, `d = c − P`.
pub fn shift_inertia(
    inertia: &[[f64; 3]; 3],
    mass: f64,
    center: [f64; 3],
    point: [f64; 3],
) -> [[f64; 3]; 3] {
    let d: [f64; 3] = std::array::from_fn(|k| center[k] - point[k]);
    let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let e = if i == j { d2 } else { 0.0 };
            inertia[i][j] + mass * (e - d[i] * d[j])
        })
    })
}

fn validate_density(density: f64) -> Result<()> {
    if density.is_finite() && density > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidArgument(format!(
            "density must be positive and finite, got {density}"
        )))
    }
}

/// The warning given when a closed mesh is integrated turned outward.
pub(crate) fn inside_out_warning(signed_volume: f64) -> String {
    format!("the mesh is inside out (signed volume {signed_volume:e}); it was integrated turned outward")
}

/// Refuses a mesh that does not bound a solid; returns no warnings yet (a place for
/// repairs to report).
pub(crate) fn refuse_unless_closed<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    r: &CheckReport,
) -> Result<Vec<String>> {
    if mesh.face_count() == 0 {
        return Err(Error::InvalidMesh("the mesh has no faces".into()));
    }
    if mesh.vertex_count() < 4 {
        return Err(Error::InvalidMesh(format!(
            "a solid needs at least 4 vertices, the mesh has {}",
            mesh.vertex_count()
        )));
    }
    if r.closed() {
        if r.signed_volume == 0.0 {
            return Err(Error::Topology(
                "the mesh encloses zero volume (flat, or every face cancels another)".into(),
            ));
        }
        return Ok(Vec::new());
    }
    let mut why = r.problems();
    why.retain(|p| !p.contains("non-manifold vertices") && !p.contains("degenerate"));
    Err(Error::Topology(format!(
        "the mesh is not the closed, consistently oriented surface of a solid: {}. The \
         volume integral of such a surface depends on where the origin is, so solid mass \
         properties are undefined; repair the mesh (close holes, fix the winding) first",
        why.join("; ")
    )))
}

/// Mass properties from solid moments of order ≥ 2 (order 3 for the sign rule) per
/// unit density and the surface area.
pub fn from_moments(
    m: &Moments,
    area: f64,
    density: f64,
    mut warnings: Vec<String>,
) -> Result<MassProperties> {
    let volume = m.get(0, 0, 0);
    if volume.is_nan() || volume <= 0.0 {
        return Err(Error::Topology(format!(
            "the volume is {volume:e}, not positive: the surface is inside out or does not \
             enclose a solid"
        )));
    }
    let central = m.central()?;
    let com = central.about();
    let c = |p, q, r| central.get(p, q, r);
    let (xx, yy, zz) = (c(2, 0, 0), c(0, 2, 0), c(0, 0, 2));
    let (xy, xz, yz) = (c(1, 1, 0), c(1, 0, 1), c(0, 1, 1));
    let inertia = [
        [density * (yy + zz), -density * xy, -density * xz],
        [-density * xy, density * (xx + zz), -density * yz],
        [-density * xz, -density * yz, density * (xx + yy)],
    ];
    let m3: [f64; 10] = if m.order() >= 3 {
        let third = &central.values()[10..20];
        std::array::from_fn(|k| third[k])
    } else {
        [0.0; 10]
    };
    let mass = density * volume;
    let principal = principal_frame(inertia, mass, volume, &m3);
    let v = principal.validity();
    if !v.positive_definite || !v.triangle_inequality {
        warnings.push(format!(
            "the inertia tensor is not physically valid (principal moments {:?}: {}); \
             simulators reject it. The mesh is probably open, self-intersecting or \
             wound inconsistently",
            principal.moments,
            if !v.positive_definite {
                "not positive definite"
            } else {
                "triangle inequality broken"
            }
        ));
    }
    Ok(MassProperties {
        volume,
        area,
        mass,
        density,
        center_of_mass: com,
        inertia,
        principal,
        central_third: m3,
        warnings,
    })
}
