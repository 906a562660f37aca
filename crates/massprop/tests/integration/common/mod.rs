//! Test meshes and the exact oracle: every f64 is a dyadic rational, so the moments of
//! orders 0–2 of the very same float vertices can be computed exactly in big integers.
#![allow(dead_code)]
use massprop::Mesh;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};

/// A small deterministic generator (xorshift64*), so tests need no seed handling.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A random proper rotation (from a random unit quaternion).
pub fn rotation(rng: &mut Rng) -> [[f64; 3]; 3] {
    let g = |r: &mut Rng| {
        let (u, v) = (r.f64().max(1e-300), r.f64());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    };
    let q = [g(rng), g(rng), g(rng), g(rng)];
    massprop::numeric::orientation::matrix_from_quat(q).expect("a Gaussian quaternion is not zero")
}

pub fn rotate(m: &Mesh, r: [[f64; 3]; 3]) -> Mesh {
    m.map_vertices(|p| std::array::from_fn(|i| r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2]))
}

pub fn translate(m: &Mesh, t: [f64; 3]) -> Mesh {
    m.map_vertices(|p| [p[0] + t[0], p[1] + t[1], p[2] + t[2]])
}

/// A torus about z: major radius `big`, minor `small`, `nu × nv` quads.
pub fn torus(big: f64, small: f64, nu: usize, nv: usize) -> Mesh {
    let tau = 2.0 * std::f64::consts::PI;
    let mut pts = Vec::new();
    for i in 0..nu {
        let u = tau * i as f64 / nu as f64;
        for j in 0..nv {
            let v = tau * j as f64 / nv as f64;
            let r = big + small * v.cos();
            pts.push([r * u.cos(), r * u.sin(), small * v.sin()]);
        }
    }
    let at = |i: usize, j: usize| ((i % nu) * nv + j % nv) as u32;
    let mut tris = Vec::new();
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            tris.push([a, b, c]);
            tris.push([a, c, d]);
        }
    }
    Mesh::from_points(&pts, &tris)
}

/// A lumpy, asymmetric closed body (a sphere with a smooth radial bump and noise).
pub fn blob(rings: usize, seed: u64) -> Mesh {
    let mut rng = Rng::new(seed);
    let s = massprop::shapes::uv_sphere(rings, 2 * rings);
    s.map_vertices(|p| {
        let bump =
            1.0 + 0.3 * (3.0 * p[0]).sin() * (2.0 * p[1] + 1.0).cos() + 0.2 * p[2] * p[2] * p[0];
        let k = bump * (1.0 + 0.01 * rng.f64());
        [
            1.3 * k * p[0] + 0.1,
            0.8 * k * p[1],
            0.6 * k * p[2] + 0.2 * p[0] * p[0],
        ]
    })
}

/// The box [0,a]×[0,b]×[0,c] with each face cut into an `n × n` grid of quads, every
/// interior grid point moved within its face plane by a random dyadic amount: the
/// solid is still exactly the box, with 12 n² irregular triangles.
pub fn jittered_box(size: [f64; 3], n: usize, offset: [f64; 3], seed: u64) -> Mesh {
    let mut rng = Rng::new(seed);
    let mut pts: Vec<[f64; 3]> = Vec::new();
    let mut index = std::collections::HashMap::new();
    let mut tris = Vec::new();
    // faces: (normal axis, side, u axis, v axis) with u × v = outward normal
    let faces = [
        (0, 0, 2, 1),
        (0, 1, 1, 2),
        (1, 0, 0, 2),
        (1, 1, 2, 0),
        (2, 0, 1, 0),
        (2, 1, 0, 1),
    ];
    let step = |axis: usize| size[axis] / n as f64;
    for &(ax, side, u, v) in &faces {
        let mut grid = vec![vec![0u32; n + 1]; n + 1];
        for (i, row) in grid.iter_mut().enumerate() {
            for (j, slot) in row.iter_mut().enumerate() {
                let mut key = [0i64; 3];
                key[ax] = side as i64 * n as i64;
                key[u] = i as i64;
                key[v] = j as i64;
                *slot = *index.entry(key).or_insert_with(|| {
                    let mut p = [0.0; 3];
                    for k in 0..3 {
                        let on_edge = key[k] == 0 || key[k] == n as i64;
                        // jitter by a multiple of step/64 inside the face, exactly representable
                        let jit = if on_edge {
                            0.0
                        } else {
                            ((rng.next_u64() % 33) as f64 - 16.0) / 64.0
                        };
                        p[k] = offset[k] + (key[k] as f64 + jit) * step(k);
                    }
                    pts.push(p);
                    (pts.len() - 1) as u32
                });
            }
        }
        for i in 0..n {
            for j in 0..n {
                let (a, b, c, d) = (
                    grid[i][j],
                    grid[i + 1][j],
                    grid[i + 1][j + 1],
                    grid[i][j + 1],
                );
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            }
        }
    }
    Mesh::from_points(&pts, &tris)
}

pub fn rational(x: f64) -> BigRational {
    BigRational::from_float(x).expect("finite")
}

pub fn to_f64(x: &BigRational) -> f64 {
    x.to_f64().expect("representable")
}

/// Exact volume moments of orders 0–2 about the mesh origin, of the float vertices.
pub struct Exact {
    pub m0: BigRational,
    pub m1: [BigRational; 3],
    pub m2: [[BigRational; 3]; 3],
}

impl Exact {
    /// Classic per-tetrahedron formulas (det/6, det/24·s, det/120·(Σ v_p v_q + s_p s_q)),
    /// in integers: coordinates are made integers by one common power of two.
    pub fn of(mesh: &Mesh) -> Exact {
        let rel: Vec<BigRational> = mesh
            .vertices
            .iter()
            .enumerate()
            .map(|(i, &x)| rational(x) - rational(mesh.vertices[i % 3]))
            .collect();
        let k = rel.iter().map(|r| r.denom().bits()).max().unwrap_or(1);
        let scale = BigInt::from(1) << (k - 1);
        let ints: Vec<BigInt> = rel
            .iter()
            .map(|r| r.numer() * (&scale / r.denom()))
            .collect();
        let mut d0 = BigInt::zero();
        let mut d1: [BigInt; 3] = Default::default();
        let mut d2: [[BigInt; 3]; 3] = Default::default();
        for t in mesh.faces.chunks_exact(3) {
            let v = |i: u32, c: usize| &ints[3 * i as usize + c];
            let (a, b, c) = (t[0], t[1], t[2]);
            let det = v(a, 0) * (v(b, 1) * v(c, 2) - v(b, 2) * v(c, 1))
                + v(a, 1) * (v(b, 2) * v(c, 0) - v(b, 0) * v(c, 2))
                + v(a, 2) * (v(b, 0) * v(c, 1) - v(b, 1) * v(c, 0));
            let s: [BigInt; 3] = std::array::from_fn(|p| v(a, p) + v(b, p) + v(c, p));
            d0 += &det;
            for p in 0..3 {
                d1[p] += &det * &s[p];
                for q in p..3 {
                    let qpq = v(a, p) * v(a, q) + v(b, p) * v(b, q) + v(c, p) * v(c, q);
                    d2[p][q] += &det * (&s[p] * &s[q] + qpq);
                }
            }
        }
        let unit = BigRational::new(BigInt::from(1), scale.clone());
        let pow = |n: usize| (0..n).fold(BigRational::from_integer(1.into()), |acc, _| acc * &unit);
        let frac = |n: i64| BigRational::new(BigInt::from(1), BigInt::from(n));
        let m0 = BigRational::from_integer(d0) * pow(3) * frac(6);
        let m1r: [BigRational; 3] =
            std::array::from_fn(|p| BigRational::from_integer(d1[p].clone()) * pow(4) * frac(24));
        let mut m2r: [[BigRational; 3]; 3] = Default::default();
        for p in 0..3 {
            for q in p..3 {
                let x = BigRational::from_integer(d2[p][q].clone()) * pow(5) * frac(120);
                m2r[p][q] = x.clone();
                m2r[q][p] = x;
            }
        }
        // shift from the reference vertex back to the mesh origin, exactly
        let o: [BigRational; 3] = std::array::from_fn(|k| rational(mesh.vertices[k]));
        let m1: [BigRational; 3] = std::array::from_fn(|p| &m1r[p] + &o[p] * &m0);
        let m2 = std::array::from_fn(|p| {
            std::array::from_fn(|q| {
                &m2r[p][q] + &o[p] * &m1r[q] + &o[q] * &m1r[p] + &o[p] * &o[q] * &m0
            })
        });
        Exact { m0, m1, m2 }
    }

    pub fn center(&self) -> [BigRational; 3] {
        std::array::from_fn(|k| &self.m1[k] / &self.m0)
    }

    /// Inertia about the centre of mass per unit density.
    pub fn inertia(&self) -> [[BigRational; 3]; 3] {
        let c: [[BigRational; 3]; 3] = std::array::from_fn(|p| {
            std::array::from_fn(|q| &self.m2[p][q] - &self.m1[p] * &self.m1[q] / &self.m0)
        });
        let tr = &c[0][0] + &c[1][1] + &c[2][2];
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                if i == j {
                    &tr - &c[i][i]
                } else {
                    -c[i][j].clone()
                }
            })
        })
    }

    /// Principal moments (ascending) by bisection on the exact characteristic
    /// polynomial, each bracketed around `guess` (simple roots only).
    pub fn principal_moments(&self, guess: [f64; 3]) -> [f64; 3] {
        let i = self.inertia();
        let det3 = |l: &BigRational| {
            let a = |r: usize, c: usize| {
                if r == c {
                    &i[r][c] - l
                } else {
                    i[r][c].clone()
                }
            };
            a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1))
                - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0))
                + a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0))
        };
        let scale = guess[2].abs();
        guess.map(|g| {
            let mut lo = rational(g - 1e-12 * scale);
            let mut hi = rational(g + 1e-12 * scale);
            let (flo, fhi) = (det3(&lo), det3(&hi));
            assert!(
                flo.is_zero()
                    || fhi.is_zero()
                    || (flo < BigRational::zero()) != (fhi < BigRational::zero()),
                "no sign change around {g}"
            );
            let neg_lo = flo < BigRational::zero();
            for _ in 0..64 {
                let mid = (&lo + &hi) / BigRational::from_integer(2.into());
                if (det3(&mid) < BigRational::zero()) == neg_lo {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            to_f64(&lo)
        })
    }
}

/// Relative error of a tensor, Frobenius norm, against the exact one.
pub fn tensor_error(got: &[[f64; 3]; 3], exact: &[[BigRational; 3]; 3]) -> f64 {
    let mut num = BigRational::zero();
    let mut den = BigRational::zero();
    for i in 0..3 {
        for j in 0..3 {
            let d = rational(got[i][j]) - &exact[i][j];
            num += &d * &d;
            den += &exact[i][j] * &exact[i][j];
        }
    }
    (to_f64(&num) / to_f64(&den)).sqrt()
}

/// `|got − exact| / scale`, with the difference taken exactly.
pub fn rel_error(got: f64, exact: &BigRational, scale: f64) -> f64 {
    (to_f64(&(rational(got) - exact))).abs() / scale
}
