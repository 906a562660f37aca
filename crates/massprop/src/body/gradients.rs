//! Exact first derivatives of the volume, mass, centre of mass and inertia tensor with
//! respect to every vertex coordinate, and their vector–Jacobian product.
//!
//! Each face `(a, b, c)` (coordinates relative to a local origin `o`, the centre of the
//! bounding box, so far-away parts keep their digits) adds the integrals over the
//! tetrahedron `(o, a, b, c)`, with `d = a · (b × c)` and `S = a + b + c`:
//!
//! * `V = d / 6`,
//! * `∫ x_i dV = d S_i / 24`,
//! * `∫ x_i x_j dV = d (S_i S_j + a_i a_j + b_i b_j + c_i c_j) / 120`,
//!
//! polynomials whose derivatives follow from `∂d/∂a = b × c`, `∂d/∂b = c × a`,
//! `∂d/∂c = a × b`. The mass properties are then `m = ρ V`, `c = o + M₁ / V` and
//! `I = ρ (tr(Σ) 1 − Σ)` with `Σ = M₂ − M₁ M₁ᵀ / V` (the second moment about the centre
//! of mass), differentiated by the chain rule. The products of inertia are tensor
//! entries (`Ixy = −∫ x y dm`), as everywhere in massprop.
//!
//! The sums are plain f64 (each derivative is a sum of a vertex's faces' terms, not a
//! cancellation of large totals); the forward quantities they are chained through are
//! the compensated ones of [`crate::MassProperties`] only to within its precision.
use crate::mesh::{FaceIndex, MeshView};
use crate::{Error, Result};

/// The Jacobians, one entry per vertex `k` (units: the mesh's length `L`, the density's
/// mass `M`).
#[derive(Debug, Clone, PartialEq)]
pub struct Gradients {
    /// `∂V/∂v_k` (`L²`).
    pub volume: Vec<[f64; 3]>,
    /// `∂m/∂v_k = ρ ∂V/∂v_k` (`M/L`).
    pub mass: Vec<[f64; 3]>,
    /// `[i][j] = ∂c_i/∂v_kj` (dimensionless).
    pub center_of_mass: Vec<[[f64; 3]; 3]>,
    /// `[a][b][j] = ∂I_ab/∂v_kj`, the inertia about the centre of mass (`M·L`).
    pub inertia: Vec<[[[f64; 3]; 3]; 3]>,
    /// `[i][j] = ∂λ_i/∂v_kj` for the principal moments `λ` (ascending): `uᵢᵀ ∂I uᵢ`
    /// with `uᵢ` the principal axis, where `λ_i` is simple; NaN where it is repeated
    /// (within 1e-9 of the largest), since a repeated moment has no derivative.
    pub principal_moments: Vec<[[f64; 3]; 3]>,
    /// The derivatives with respect to the density, a uniform scale and a rigid motion.
    pub motions: Motions,
}

/// Derivatives with respect to the density and to motions of the whole mesh (every
/// vertex moved together), at the mesh as it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Motions {
    /// `∂m/∂ρ = V` (`L³`).
    pub density_mass: f64,
    /// `∂I/∂ρ = I/ρ` (`L⁵`); the volume and the centre of mass do not depend on it.
    pub density_inertia: [[f64; 3]; 3],
    /// `∂V/∂s = 3V` for the mesh scaled by `s` about the origin, at `s = 1`.
    pub scale_volume: f64,
    /// `∂c/∂s = c`.
    pub scale_center_of_mass: [f64; 3],
    /// `∂I/∂s = 5I`.
    pub scale_inertia: [[f64; 3]; 3],
    /// `[k][i] = ∂c_i/∂ω_k` for the mesh rotated by the rotation vector `ω` about the
    /// origin, at `ω = 0`: `e_k × c`. (A translation `t` moves `c` by `t` and changes
    /// nothing else: `∂c/∂t = 1`.)
    pub rotation_center_of_mass: [[f64; 3]; 3],
    /// `[k][a][b] = ∂I_ab/∂ω_k = ([e_k]× I − I [e_k]×)_ab`.
    pub rotation_inertia: [[[f64; 3]; 3]; 3],
}

/// The upstream gradients a vector–Jacobian product takes: how a scalar loss changes
/// with each output.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Cotangents {
    /// `∂loss/∂V`.
    pub volume: f64,
    /// `∂loss/∂m`.
    pub mass: f64,
    /// `∂loss/∂c_i`.
    pub center_of_mass: [f64; 3],
    /// `∂loss/∂I_ab` (the tensor is symmetric: only `w + wᵀ` matters).
    pub inertia: [[f64; 3]; 3],
}

/// The ten integrals `V, M₁, M₂` (about the local origin) and, per vertex, their
/// derivatives.
struct Totals {
    v: f64,
    m1: [f64; 3],
    m2: [[f64; 3]; 3],
}

/// The derivatives of one face's integrals with respect to its three corners:
/// `dv[p][k]`, `dm1[p][k][i]`, `dm2[p][k][i][j]`.
struct FaceTerms {
    dv: [[f64; 3]; 3],
    dm1: [[[f64; 3]; 3]; 3],
    dm2: [[[[f64; 3]; 3]; 3]; 3],
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn face_terms(p: [[f64; 3]; 3]) -> FaceTerms {
    let g = [cross(p[1], p[2]), cross(p[2], p[0]), cross(p[0], p[1])];
    let d = (0..3).map(|k| p[0][k] * g[0][k]).sum::<f64>();
    let s = [0, 1, 2].map(|i| p[0][i] + p[1][i] + p[2][i]);
    let q = |i: usize, j: usize| s[i] * s[j] + (0..3).map(|c| p[c][i] * p[c][j]).sum::<f64>();
    let delta = |a: usize, b: usize| if a == b { 1.0 } else { 0.0 };
    let mut t = FaceTerms {
        dv: [[0.0; 3]; 3],
        dm1: [[[0.0; 3]; 3]; 3],
        dm2: [[[[0.0; 3]; 3]; 3]; 3],
    };
    for c in 0..3 {
        for k in 0..3 {
            let gd = g[c][k];
            t.dv[c][k] = gd / 6.0;
            for i in 0..3 {
                t.dm1[c][k][i] = (gd * s[i] + d * delta(i, k)) / 24.0;
                for j in 0..3 {
                    // ∂q_ij/∂p_ck = δ_ik S_j + S_i δ_jk + δ_ik p_cj + p_ci δ_jk
                    let dq = delta(i, k) * (s[j] + p[c][j]) + delta(j, k) * (s[i] + p[c][i]);
                    t.dm2[c][k][i][j] = (gd * q(i, j) + d * dq) / 120.0;
                }
            }
        }
    }
    t
}

/// The local origin: the centre of the bounding box.
fn origin<I: FaceIndex>(mesh: &MeshView<'_, I>) -> [f64; 3] {
    let (lo, hi) = mesh.bounds();
    [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]))
}

fn corners<I: FaceIndex>(mesh: &MeshView<'_, I>, f: usize, o: [f64; 3]) -> [[f64; 3]; 3] {
    mesh.triangle(f)
        .map(|p| [p[0] - o[0], p[1] - o[1], p[2] - o[2]])
}

fn totals<I: FaceIndex>(mesh: &MeshView<'_, I>, o: [f64; 3]) -> Result<Totals> {
    let mut t = Totals {
        v: 0.0,
        m1: [0.0; 3],
        m2: [[0.0; 3]; 3],
    };
    for f in 0..mesh.face_count() {
        let p = corners(mesh, f, o);
        let d = (0..3).map(|k| p[0][k] * cross(p[1], p[2])[k]).sum::<f64>();
        let s = [0, 1, 2].map(|i| p[0][i] + p[1][i] + p[2][i]);
        t.v += d / 6.0;
        for i in 0..3 {
            t.m1[i] += d * s[i] / 24.0;
            for j in 0..3 {
                let q = s[i] * s[j] + p[0][i] * p[0][j] + p[1][i] * p[1][j] + p[2][i] * p[2][j];
                t.m2[i][j] += d * q / 120.0;
            }
        }
    }
    if t.v.is_nan() || t.v <= 0.0 {
        return Err(Error::InvalidArgument(format!(
            "the mesh encloses a volume of {:e}: the centre of mass and the inertia have no \
             derivative (an open or inside-out mesh? see massprop check)",
            t.v
        )));
    }
    Ok(t)
}

fn check_density(density: f64) -> Result<()> {
    if !(density.is_finite() && density > 0.0) {
        return Err(Error::InvalidArgument(format!(
            "density must be a positive finite number, got {density}"
        )));
    }
    Ok(())
}

/// The Jacobians of volume, mass, centre of mass and inertia (about the centre of mass)
/// with respect to every vertex coordinate, for the solid of uniform `density` the
/// triangles bound (taken as given: no check, no repair).
///
/// ```
/// let cube = massprop::shapes::box_mesh([0.5; 3], [1.0; 3]);
/// let g = massprop::body::gradients::gradients(&cube.view(), 2.0).unwrap();
/// let total: f64 = g.volume.iter().map(|d| d[0]).sum();
/// assert!(total.abs() < 1e-15); // translating the cube does not change its volume
/// assert_eq!(g.mass[0][0], 2.0 * g.volume[0][0]);
/// ```
pub fn gradients<I: FaceIndex>(mesh: &MeshView<'_, I>, density: f64) -> Result<Gradients> {
    check_density(density)?;
    let o = origin(mesh);
    let t = totals(mesh, o)?;
    let n = mesh.vertex_count();
    let mut dv = vec![[0.0; 3]; n];
    let mut dm1 = vec![[[0.0; 3]; 3]; n];
    let mut dm2 = vec![[[[0.0; 3]; 3]; 3]; n];
    for f in 0..mesh.face_count() {
        let ft = face_terms(corners(mesh, f, o));
        for (c, &v) in mesh.face(f).iter().enumerate() {
            for k in 0..3 {
                dv[v][k] += ft.dv[c][k];
                for i in 0..3 {
                    dm1[v][k][i] += ft.dm1[c][k][i];
                    for j in 0..3 {
                        dm2[v][k][i][j] += ft.dm2[c][k][i][j];
                    }
                }
            }
        }
    }
    let c = t.m1.map(|x| x / t.v);
    let inertia = central_inertia(&t, c, density);
    let mut out = Gradients {
        volume: dv.clone(),
        mass: dv.iter().map(|d| d.map(|x| density * x)).collect(),
        center_of_mass: vec![[[0.0; 3]; 3]; n],
        inertia: vec![[[[0.0; 3]; 3]; 3]; n],
        principal_moments: vec![[[0.0; 3]; 3]; n],
        motions: motions(t.v, [0, 1, 2].map(|k| o[k] + c[k]), inertia, density),
    };
    for v in 0..n {
        for k in 0..3 {
            let d_v = dv[v][k];
            for i in 0..3 {
                out.center_of_mass[v][i][k] = (dm1[v][k][i] - c[i] * d_v) / t.v;
            }
            // ∂Σ = ∂M₂ − (∂M₁ cᵀ + c ∂M₁ᵀ) + c cᵀ ∂V
            let mut ds = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    ds[i][j] = dm2[v][k][i][j] - dm1[v][k][i] * c[j] - c[i] * dm1[v][k][j]
                        + c[i] * c[j] * d_v;
                }
            }
            let trace = ds[0][0] + ds[1][1] + ds[2][2];
            for a in 0..3 {
                for b in 0..3 {
                    let id = if a == b { trace } else { 0.0 };
                    out.inertia[v][a][b][k] = density * (id - ds[a][b]);
                }
            }
        }
    }
    let (lam, axes) = crate::body::principal::symmetric_eigen(inertia);
    let top = lam.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let simple = [0, 1, 2].map(|i| (0..3).all(|j| j == i || (lam[i] - lam[j]).abs() > 1e-9 * top));
    for v in 0..n {
        for i in 0..3 {
            let u = [axes[0][i], axes[1][i], axes[2][i]];
            for k in 0..3 {
                out.principal_moments[v][i][k] = if simple[i] {
                    (0..3)
                        .map(|a| {
                            (0..3)
                                .map(|b| u[a] * out.inertia[v][a][b][k] * u[b])
                                .sum::<f64>()
                        })
                        .sum()
                } else {
                    f64::NAN
                };
            }
        }
    }
    Ok(out)
}

/// The inertia about the centre of mass, `ρ (tr Σ 1 − Σ)`.
fn central_inertia(t: &Totals, c: [f64; 3], density: f64) -> [[f64; 3]; 3] {
    let mut sigma = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            sigma[i][j] = t.m2[i][j] - t.m1[i] * c[j];
        }
    }
    let tr = sigma[0][0] + sigma[1][1] + sigma[2][2];
    std::array::from_fn(|a| {
        std::array::from_fn(|b| density * (if a == b { tr } else { 0.0 } - sigma[a][b]))
    })
}

fn motions(volume: f64, com: [f64; 3], inertia: [[f64; 3]; 3], density: f64) -> Motions {
    let e = |k: usize| std::array::from_fn::<f64, 3, _>(|i| if i == k { 1.0 } else { 0.0 });
    // [e]× I − I [e]×, with ([e]× x) = e × x
    let commutator = |k: usize| -> [[f64; 3]; 3] {
        let ek = e(k);
        let skew = [
            [0.0, -ek[2], ek[1]],
            [ek[2], 0.0, -ek[0]],
            [-ek[1], ek[0], 0.0],
        ];
        std::array::from_fn(|a| {
            std::array::from_fn(|b| {
                (0..3)
                    .map(|m| skew[a][m] * inertia[m][b] - inertia[a][m] * skew[m][b])
                    .sum()
            })
        })
    };
    Motions {
        density_mass: volume,
        density_inertia: inertia.map(|r| r.map(|x| x / density)),
        scale_volume: 3.0 * volume,
        scale_center_of_mass: com,
        scale_inertia: inertia.map(|r| r.map(|x| 5.0 * x)),
        rotation_center_of_mass: [0, 1, 2].map(|k| cross(e(k), com)),
        rotation_inertia: [0, 1, 2].map(commutator),
    }
}

/// `∂loss/∂v_k` for a loss whose gradients with respect to the outputs are `w`, in one
/// pass over the faces, without forming the Jacobians.
///
/// ```
/// let cube = massprop::shapes::box_mesh([0.5; 3], [1.0; 3]);
/// let view = cube.view();
/// let g = massprop::body::gradients::gradients(&view, 1.0).unwrap();
/// let w = massprop::body::gradients::Cotangents { volume: 1.0, ..Default::default() };
/// let v = massprop::body::gradients::vjp(&view, 1.0, &w).unwrap();
/// assert_eq!(v, g.volume);
/// ```
pub fn vjp<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    density: f64,
    w: &Cotangents,
) -> Result<Vec<[f64; 3]>> {
    check_density(density)?;
    let o = origin(mesh);
    let t = totals(mesh, o)?;
    let c = t.m1.map(|x| x / t.v);
    // the loss as a function of (V, M₁, M₂): weights on each
    let gi = w.inertia;
    let tr = gi[0][0] + gi[1][1] + gi[2][2];
    // ⟨w, ρ (tr Σ 1 − Σ)⟩ = ρ ⟨K, Σ⟩ with K = tr(w) 1 − (w + wᵀ)/2
    let mut k = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            k[a][b] = density * ((if a == b { tr } else { 0.0 }) - 0.5 * (gi[a][b] + gi[b][a]));
        }
    }
    // Σ = M₂ − M₁ M₁ᵀ / V: ∂⟨K,Σ⟩/∂M₂ = K, /∂M₁ = −2 K c, /∂V = cᵀ K c
    let kc = [0, 1, 2].map(|a| (0..3).map(|b| k[a][b] * c[b]).sum::<f64>());
    let ckc = (0..3).map(|a| c[a] * kc[a]).sum::<f64>();
    let w2 = k; // symmetric
    let w1 = [0, 1, 2].map(|i| w.center_of_mass[i] / t.v - 2.0 * kc[i]);
    let cm = (0..3).map(|i| w.center_of_mass[i] * c[i]).sum::<f64>() / t.v;
    let w0 = w.volume + density * w.mass + ckc - cm;
    let quad = |x: [f64; 3], y: [f64; 3]| -> f64 {
        (0..3)
            .map(|a| x[a] * (0..3).map(|b| w2[a][b] * y[b]).sum::<f64>())
            .sum()
    };
    let apply =
        |x: [f64; 3]| -> [f64; 3] { [0, 1, 2].map(|a| (0..3).map(|b| w2[a][b] * x[b]).sum()) };
    // the loss per face is w0 d/6 + w1·S d/24 + ⟨W, Q⟩ d/120 with ⟨W, Q⟩ = SᵀWS + Σ pᵀWp,
    // so its gradient at corner p is ∂d/∂p · α + d (w1/24 + W (S + p)/60)
    let mut out = vec![[0.0; 3]; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        let p = corners(mesh, f, o);
        let g = [cross(p[1], p[2]), cross(p[2], p[0]), cross(p[0], p[1])];
        let d = (0..3).map(|kk| p[0][kk] * g[0][kk]).sum::<f64>();
        let s = [0, 1, 2].map(|i| p[0][i] + p[1][i] + p[2][i]);
        let ws = apply(s);
        let alpha = w0 / 6.0
            + (0..3).map(|i| w1[i] * s[i]).sum::<f64>() / 24.0
            + (quad(s, s) + quad(p[0], p[0]) + quad(p[1], p[1]) + quad(p[2], p[2])) / 120.0;
        for (corner, &v) in mesh.face(f).iter().enumerate() {
            let wp = apply(p[corner]);
            for kk in 0..3 {
                out[v][kk] +=
                    g[corner][kk] * alpha + d * (w1[kk] / 24.0 + (ws[kk] + wp[kk]) / 60.0);
            }
        }
    }
    Ok(out)
}
