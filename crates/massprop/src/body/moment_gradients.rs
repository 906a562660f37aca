//! Exact derivatives of the moments of any order, of the surface area and of the
//! inertia about a fixed point with respect to every vertex coordinate.
//!
//! For a face `(a, b, c)` (relative to the point the moments are about),
//! `∫ x^α dV = det · S_α · α!/(n+3)!` over the tetrahedron it spans, with `S_α` the
//! coefficient of `t^α` in `h_n(a·t, b·t, c·t)` (the complete homogeneous polynomial of
//! degree `n = |α|`, as in the kernel of moments of any order). Both factors are carried as
//! dual numbers over the face's nine corner coordinates, so each face gives its exact
//! derivatives in one pass; they are added into the vertices the corners are.
use crate::body::gradients::Gradients;
use crate::kernels::monomials::{exponents, factorial, index};
use crate::mesh::{FaceIndex, MeshView};
use crate::{Error, Result};

/// A value and its derivatives with respect to a face's nine corner coordinates
/// (`a` 0..3, `b` 3..6, `c` 6..9).
#[derive(Debug, Clone, Copy)]
struct Dual {
    v: f64,
    d: [f64; 9],
}

impl Dual {
    fn constant(v: f64) -> Dual {
        Dual { v, d: [0.0; 9] }
    }

    fn variable(v: f64, i: usize) -> Dual {
        let mut d = [0.0; 9];
        d[i] = 1.0;
        Dual { v, d }
    }

    fn add(self, o: Dual) -> Dual {
        Dual {
            v: self.v + o.v,
            d: std::array::from_fn(|i| self.d[i] + o.d[i]),
        }
    }

    fn sub(self, o: Dual) -> Dual {
        self.add(o.scale(-1.0))
    }

    fn mul(self, o: Dual) -> Dual {
        Dual {
            v: self.v * o.v,
            d: std::array::from_fn(|i| self.d[i] * o.v + self.v * o.d[i]),
        }
    }

    fn scale(self, s: f64) -> Dual {
        Dual {
            v: self.v * s,
            d: self.d.map(|x| x * s),
        }
    }
}

/// One output's derivatives: `[vertex][j]` with respect to coordinate `j` of a vertex.
pub type VertexJacobian = Vec<[f64; 3]>;

/// The Jacobians of the volume moments `∫ (x − P)^α dV` for every `|α| ≤ order`
/// (graded order, as [`crate::Moments`] lists them), `P = about` held fixed: entry
/// `[α][vertex][j]` is the derivative with respect to coordinate `j` of that vertex, in
/// `L^(n+2)`. The triangles are taken as given (no check, no repair).
///
/// ```
/// // the volume of a unit cube moves by the area of the face a vertex pulls out
/// let cube = massprop::shapes::box_mesh([0.5; 3], [1.0; 3]);
/// let (exps, jac) = massprop::body::moment_gradients::moment_gradients(&cube.view(), 1, [0.0; 3]).unwrap();
/// assert_eq!(exps[0], [0, 0, 0]);
/// let total_x: f64 = jac[0].iter().map(|d| d[0]).sum();
/// assert!(total_x.abs() < 1e-15); // translating does not change the volume
/// ```
pub fn moment_gradients<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    order: usize,
    about: [f64; 3],
) -> Result<(Vec<[usize; 3]>, Vec<VertexJacobian>)> {
    if order > crate::body::request::MAX_ORDER {
        return Err(Error::InvalidArgument(format!(
            "order {order} is above the largest supported, {}",
            crate::body::request::MAX_ORDER
        )));
    }
    if about.iter().any(|x| !x.is_finite()) {
        return Err(Error::InvalidArgument(format!(
            "the point the moments are about must be finite, got {about:?}"
        )));
    }
    let exps = exponents(order);
    let scale: Vec<f64> = exps
        .iter()
        .map(|e| {
            let n = e[0] + e[1] + e[2];
            factorial(e[0]) * factorial(e[1]) * factorial(e[2]) / factorial(n + 3)
        })
        .collect();
    let mut jac = vec![vec![[0.0; 3]; mesh.vertex_count()]; exps.len()];
    let mut h2 = vec![Dual::constant(0.0); exps.len()];
    let mut h3 = vec![Dual::constant(0.0); exps.len()];
    let mut pa = vec![Dual::constant(0.0); exps.len()];
    for f in 0..mesh.face_count() {
        let t = mesh.triangle(f);
        let w: [[Dual; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|k| Dual::variable(t[i][k] - about[k], 3 * i + k))
        });
        let det = det(&w);
        coefficients(&exps, &w, &mut pa, &mut h2, &mut h3);
        let corners = mesh.face(f);
        for (m, s) in h3.iter().enumerate() {
            let term = det.mul(*s).scale(scale[m]);
            for (c, &v) in corners.iter().enumerate() {
                for k in 0..3 {
                    jac[m][v][k] += term.d[3 * c + k];
                }
            }
        }
    }
    Ok((exps, jac))
}

/// `a · (b × c)` of the corners.
fn det(w: &[[Dual; 3]; 3]) -> Dual {
    let [a, b, c] = w;
    let cross = [
        b[1].mul(c[2]).sub(b[2].mul(c[1])),
        b[2].mul(c[0]).sub(b[0].mul(c[2])),
        b[0].mul(c[1]).sub(b[1].mul(c[0])),
    ];
    a[0].mul(cross[0])
        .add(a[1].mul(cross[1]))
        .add(a[2].mul(cross[2]))
}

/// `S_α` for every `α` in `exps`, into `h3`: `(a·t)^n` has coefficients
/// `(n/α_k) a_k ×` its predecessor's, `h2_n = (a·t)^n + (b·t) h2_(n−1)` and
/// `h3_n = h2_n + (c·t) h3_(n−1)`, coefficient by coefficient.
fn coefficients(
    exps: &[[usize; 3]],
    w: &[[Dual; 3]; 3],
    pa: &mut [Dual],
    h2: &mut [Dual],
    h3: &mut [Dual],
) {
    let one = Dual::constant(1.0);
    for (m, e) in exps.iter().enumerate() {
        if m == 0 {
            (pa[0], h2[0], h3[0]) = (one, one, one);
            continue;
        }
        let n = (e[0] + e[1] + e[2]) as f64;
        let below = |k: usize| {
            let mut p = *e;
            p[k] -= 1;
            index(p[0], p[1], p[2])
        };
        let first = (0..3).find(|&k| e[k] > 0).unwrap_or(0);
        pa[m] = pa[below(first)].mul(w[0][first]).scale(n / e[first] as f64);
        let mut x2 = pa[m];
        for k in (0..3).filter(|&k| e[k] > 0) {
            x2 = x2.add(w[1][k].mul(h2[below(k)]));
        }
        h2[m] = x2;
        let mut x3 = x2;
        for k in (0..3).filter(|&k| e[k] > 0) {
            x3 = x3.add(w[2][k].mul(h3[below(k)]));
        }
        h3[m] = x3;
    }
}

/// The Jacobian of the surface area: `∂A/∂a = (b − c) × n̂ / 2` for a face `(a, b, c)`
/// with unit normal `n̂`, and cyclically (`L`). A degenerate face adds nothing.
pub fn area_gradient<I: FaceIndex>(mesh: &MeshView<'_, I>) -> Vec<[f64; 3]> {
    let mut out = vec![[0.0; 3]; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        let [a, b, c] = mesh.triangle(f);
        let sub = |p: [f64; 3], q: [f64; 3]| std::array::from_fn::<f64, 3, _>(|k| p[k] - q[k]);
        let n = cross(sub(b, a), sub(c, a));
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if len == 0.0 {
            continue;
        }
        let unit = n.map(|x| x / len);
        let corners = mesh.face(f);
        for (i, (p, q)) in [(b, c), (c, a), (a, b)].into_iter().enumerate() {
            let g = cross(sub(p, q), unit);
            for k in 0..3 {
                out[corners[i]][k] += 0.5 * g[k];
            }
        }
    }
    out
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The Jacobian of the inertia about a fixed `point`, from the Jacobians `g` of the
/// solid of `density` (`[vertex][a][b][j]`, `M·L`): with `d = c − P`,
/// `∂I_P = ∂I_c + ∂m (|d|² E − d dᵀ) + m (2 (d·∂c) E − ∂c dᵀ − d ∂cᵀ)`.
pub fn inertia_wrt_point_gradient(
    g: &Gradients,
    density: f64,
    point: [f64; 3],
) -> Vec<[[[f64; 3]; 3]; 3]> {
    let c = g.motions.scale_center_of_mass;
    let mass = density * g.motions.density_mass;
    let d: [f64; 3] = std::array::from_fn(|k| c[k] - point[k]);
    let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    (0..g.volume.len())
        .map(|v| {
            std::array::from_fn(|a| {
                std::array::from_fn(|b| {
                    std::array::from_fn(|k| {
                        let dc = |i: usize| g.center_of_mass[v][i][k];
                        let e = if a == b { 1.0 } else { 0.0 };
                        let d_dot = d[0] * dc(0) + d[1] * dc(1) + d[2] * dc(2);
                        g.inertia[v][a][b][k]
                            + g.mass[v][k] * (d2 * e - d[a] * d[b])
                            + mass * (2.0 * d_dot * e - dc(a) * d[b] - d[a] * dc(b))
                    })
                })
            })
        })
        .collect()
}
