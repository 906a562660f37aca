//! The double-double pass over the faces: the volume, first and second moments of a
//! solid, each face's terms formed to twice the working precision, with the absolute
//! sums that bound their error. It is the error bounds' reference and the integral of
//! thin bodies, whose determinants cancel (`body::error_bounds`, `body::inertia`).
//!
//! Laid out as the main kernel is: [`LANES`] faces side by side, one a lane, in chunks
//! of [`CHUNK`] faces on the thread pool; each lane's sums, then the lanes in lane order,
//! then the chunks in chunk order. So the bits are the same on every path (FMA forms a
//! product's error exactly, as Dekker's portable TwoProduct does) and every thread count.
use crate::kernels::simd::{two_sum, Isa, Products, LANES, V};
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::accumulate::{reduce_chunks, Sum2, CHUNK};

/// The pairs `(p, q)` of the second moments, in the order xx, xy, xz, yy, yz, zz.
pub(crate) const PAIRS: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// The sums of the pass about an origin `o`: `Σ det`, `Σ det (Σ corners)` and
/// `Σ det (s_p s_q + Σ corners_p corners_q)` (the numerators of the moments before their
/// factorials), and `A₀ = Σ D_f`, `A₁ = Σ D_f ρ_f`, `A₂ = Σ 2 D_f ρ_f²` (`D_f` the sum
/// of the magnitudes of the six triple products of the face's determinant, `ρ_f` the
/// sum of its corners' largest coordinates).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct ReferenceSums {
    pub m0: Sum2,
    pub m1: [Sum2; 3],
    pub m2: [Sum2; 6],
    pub abs: [f64; 3],
}

impl ReferenceSums {
    /// Adds the sums of later faces.
    fn merge(&mut self, other: ReferenceSums) {
        self.m0.merge(other.m0);
        for (a, b) in self.m1.iter_mut().zip(other.m1) {
            a.merge(b);
        }
        for (a, b) in self.m2.iter_mut().zip(other.m2) {
            a.merge(b);
        }
        for (a, b) in self.abs.iter_mut().zip(other.abs) {
            *a += b;
        }
    }
}

/// The sums of a mesh's faces about `o`, on the path `isa` and the thread pool.
pub(crate) fn reference_sums<I: FaceIndex>(
    isa: Isa,
    mesh: &MeshView<'_, I>,
    o: [f64; 3],
) -> ReferenceSums {
    let isa = isa.or_portable();
    reduce_chunks(
        mesh.face_count(),
        ReferenceSums::default(),
        |range| chunk_sums(isa, range.map(|f| mesh.triangle(f)), o),
        |total, part| total.merge(part),
    )
}

/// As [`reference_sums`], of triangles given one after the other (the placed copies
/// of an instance), on this thread: the same chunks, so the same bits as the faces of
/// a mesh in the same order.
pub(crate) fn reference_sums_of(
    isa: Isa,
    o: [f64; 3],
    triangles: impl Iterator<Item = [[f64; 3]; 3]>,
) -> ReferenceSums {
    let isa = isa.or_portable();
    let mut total = ReferenceSums::default();
    let mut triangles = triangles.peekable();
    while triangles.peek().is_some() {
        total.merge(chunk_sums(isa, triangles.by_ref().take(CHUNK), o));
    }
    total
}

/// One chunk's sums, compiled for AVX2 with FMA where `isa` has it.
fn chunk_sums(
    isa: Isa,
    triangles: impl Iterator<Item = [[f64; 3]; 3]>,
    o: [f64; 3],
) -> ReferenceSums {
    #[cfg(target_arch = "x86_64")]
    if isa != Isa::Portable {
        #[target_feature(enable = "avx2,fma")]
        fn fused<T: Iterator<Item = [[f64; 3]; 3]>>(triangles: T, o: [f64; 3]) -> ReferenceSums {
            lanes::<crate::kernels::simd::Fused>(triangles, o)
        }
        // SAFETY: every path but the portable one is granted by `Isa::is_supported`
        // only on a CPU with AVX2 and FMA, and `or_portable` kept only such a path
        return unsafe { fused(triangles, o) };
    }
    let _ = isa;
    #[cfg(target_arch = "aarch64")]
    return lanes::<crate::kernels::simd::Fused>(triangles, o);
    #[cfg(not(target_arch = "aarch64"))]
    lanes::<crate::kernels::simd::Dekker>(triangles, o)
}

/// A double-double per lane: `hi + lo`.
#[derive(Clone, Copy, Default)]
struct Dd {
    hi: V,
    lo: V,
}

impl Dd {
    /// `hi` alone.
    #[inline(always)]
    fn new(hi: V) -> Dd {
        Dd {
            hi,
            lo: V::default(),
        }
    }

    /// Adds one term, carrying its rounding error (`Sum2::add`).
    #[inline(always)]
    fn add(&mut self, x: V) {
        let (s, e) = two_sum(self.hi, x);
        self.hi = s;
        self.lo = self.lo + e;
    }

    /// Adds another double-double (`Sum2::merge`).
    #[inline(always)]
    fn merge(&mut self, o: Dd) {
        let (s, e) = two_sum(self.hi, o.hi);
        self.hi = s;
        self.lo = self.lo + (e + o.lo);
    }

    /// Renormalised (`Sum2::normalized`).
    #[inline(always)]
    fn normalized(self) -> Dd {
        let (hi, lo) = two_sum(self.hi, self.lo);
        Dd { hi, lo }
    }

    /// The product, renormalised (`Sum2 * Sum2`).
    #[inline(always)]
    fn mul<P: Products>(self, o: Dd) -> Dd {
        let (p, e) = P::two_prod(self.hi, o.hi);
        let lo = e + (self.hi * o.lo + self.lo * o.hi);
        Dd { hi: p, lo }.normalized()
    }
}

/// The running sums of each lane.
#[derive(Default)]
struct Lanes {
    m0: Dd,
    m1: [Dd; 3],
    m2: [Dd; 6],
    abs: [V; 3],
}

/// The sums of `triangles`, [`LANES`] at a time, one a lane (the last group padded with
/// triangles collapsed onto `o`, which add exactly zero).
#[inline(always)]
fn lanes<P: Products>(
    mut triangles: impl Iterator<Item = [[f64; 3]; 3]>,
    o: [f64; 3],
) -> ReferenceSums {
    let mut acc = Lanes::default();
    loop {
        let mut group = [[o; 3]; LANES];
        let mut count = 0;
        for slot in group.iter_mut() {
            match triangles.next() {
                Some(t) => {
                    *slot = t;
                    count += 1;
                }
                None => break,
            }
        }
        if count == 0 {
            break;
        }
        faces::<P>(&group, o, &mut acc);
        if count < LANES {
            break;
        }
    }
    lane_sums(&acc)
}

/// One group of faces added to the lanes' sums: per lane, the operations of the
/// scalar formulation (`det3_dd`, `Sum2`) in the same order.
#[inline(always)]
fn faces<P: Products>(group: &[[[f64; 3]; 3]; LANES], o: [f64; 3], acc: &mut Lanes) {
    // exact: the caller's origin makes every shift exact (`frame::exact_origin`)
    let w: [[V; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|k| V(std::array::from_fn(|l| group[l][i][k] - o[k])))
    });
    let det = det_dd::<P>(w[0], w[1], w[2]);
    let d = abs_det(&w);
    let mut rho = V::default();
    for corner in &w {
        let mut m = V::default();
        for x in corner {
            for l in 0..LANES {
                m.0[l] = m.0[l].max(x.0[l].abs());
            }
        }
        rho = rho + m;
    }
    acc.abs[0] = acc.abs[0] + d;
    acc.abs[1] = acc.abs[1] + d * rho;
    acc.abs[2] = acc.abs[2] + V::splat(2.0) * d * rho * rho;
    acc.m0.merge(det);
    let s: [Dd; 3] = std::array::from_fn(|k| {
        let mut x = Dd::new(w[0][k]);
        x.add(w[1][k]);
        x.add(w[2][k]);
        x.normalized()
    });
    for k in 0..3 {
        acc.m1[k].merge(det.mul::<P>(s[k]));
    }
    for (j, &(p, q)) in PAIRS.iter().enumerate() {
        let mut x = s[p].mul::<P>(s[q]);
        for corner in &w {
            let (h, l) = P::two_prod(corner[p], corner[q]);
            x.merge(Dd { hi: h, lo: l });
        }
        acc.m2[j].merge(det.mul::<P>(x.normalized()));
    }
}

/// `a · (b × c)` per lane as `numeric::accumulate::det3_dd` forms it: six triple products, each to
/// second order, summed with their errors.
#[inline(always)]
fn det_dd<P: Products>(a: [V; 3], b: [V; 3], c: [V; 3]) -> Dd {
    let mut s = Dd::default();
    term::<P>(&mut s, a[0], b[1], c[2]);
    term::<P>(&mut s, -a[0], b[2], c[1]);
    term::<P>(&mut s, a[1], b[2], c[0]);
    term::<P>(&mut s, -a[1], b[0], c[2]);
    term::<P>(&mut s, a[2], b[0], c[1]);
    term::<P>(&mut s, -a[2], b[1], c[0]);
    s.normalized()
}

/// One triple product `x y z` added to `s`. (A function, not a closure: closures are
/// not inlined with the caller's target features.)
#[inline(always)]
fn term<P: Products>(s: &mut Dd, x: V, y: V, z: V) {
    let (p, pe) = P::two_prod(y, z);
    let (q, qe) = P::two_prod(x, p);
    s.add(q);
    s.lo = s.lo + (qe + x * pe);
}

/// `D_f`: the sum of the magnitudes of the six triple products of `w₀ · (w₁ × w₂)`.
#[inline(always)]
fn abs_det(w: &[[V; 3]; 3]) -> V {
    let [a, b, c] = w.map(|p| p.map(V::abs));
    a[0] * (b[1] * c[2] + b[2] * c[1])
        + a[1] * (b[2] * c[0] + b[0] * c[2])
        + a[2] * (b[0] * c[1] + b[1] * c[0])
}

/// The lanes' sums merged in lane order.
fn lane_sums(acc: &Lanes) -> ReferenceSums {
    let sum = |x: &Dd| {
        let mut s = Sum2::default();
        for l in 0..LANES {
            s.merge(Sum2 {
                hi: x.hi.0[l],
                lo: x.lo.0[l],
            });
        }
        s
    };
    ReferenceSums {
        m0: sum(&acc.m0),
        m1: acc.m1.each_ref().map(sum),
        m2: acc.m2.each_ref().map(sum),
        abs: acc.abs.map(|v| v.0.iter().sum()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::accumulate::{det3_dd, two_prod};

    /// The scalar formulation, face by face: what each lane does.
    fn scalar(o: [f64; 3], t: [[f64; 3]; 3]) -> ReferenceSums {
        let w: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|k| t[i][k] - o[k]));
        let det = det3_dd(w[0], w[1], w[2]);
        let s: [Sum2; 3] = std::array::from_fn(|k| {
            let mut x = Sum2::new(w[0][k]);
            x.add(w[1][k]);
            x.add(w[2][k]);
            x.normalized()
        });
        let m2 = PAIRS.map(|(p, q)| {
            let mut x = s[p] * s[q];
            for corner in &w {
                let (h, l) = two_prod(corner[p], corner[q]);
                x.merge(Sum2 { hi: h, lo: l });
            }
            det * x.normalized()
        });
        ReferenceSums {
            m0: det,
            m1: s.map(|x| det * x),
            m2,
            abs: [0.0; 3],
        }
    }

    fn lumpy() -> crate::Mesh {
        let mut mesh = crate::shapes::uv_sphere(24, 48);
        for (i, v) in mesh.vertices.chunks_exact_mut(3).enumerate() {
            let r = 1.0 + 0.1 * ((i * 7919) % 13) as f64 / 13.0;
            let at = [1e5 / 3.0, -0.1, 7.0];
            for k in 0..3 {
                v[k] = v[k] * r + at[k];
            }
        }
        mesh
    }

    #[test]
    fn each_lane_forms_a_face_s_terms_as_the_scalar_formulation_does() {
        let mesh = lumpy();
        let view = mesh.view();
        let o = [33333.0, 0.0, 7.0];
        for f in [0, 1, 17, view.face_count() - 1] {
            let t = view.triangle(f);
            let one = reference_sums_of(Isa::Portable, o, std::iter::once(t));
            let want = scalar(o, t);
            assert_eq!(
                (one.m0, one.m1, one.m2),
                (want.m0, want.m1, want.m2),
                "face {f}"
            );
        }
    }

    #[test]
    fn every_path_and_both_ways_in_give_the_same_bits() {
        // more than one chunk, and a last group of fewer than LANES faces
        let mut mesh = lumpy();
        while mesh.faces.len() / 3 < 2 * CHUNK + 5 {
            let more = mesh.faces.clone();
            mesh.faces.extend(more);
        }
        let view = mesh.view();
        let o = [33333.0, 0.0, 7.0];
        let portable = reference_sums(Isa::Portable, &view, o);
        assert!(portable.m2.iter().all(|m| m.lo != 0.0));
        for isa in Isa::supported() {
            assert_eq!(reference_sums(isa, &view, o), portable, "{}", isa.name());
            let one_by_one = (0..view.face_count()).map(|f| view.triangle(f));
            assert_eq!(
                reference_sums_of(isa, o, one_by_one),
                portable,
                "{}",
                isa.name()
            );
        }
    }
}
