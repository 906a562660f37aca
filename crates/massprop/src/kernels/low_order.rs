//! The kernel mass properties run on: solid moments of orders 0 to 3 and the surface
//! area in one pass, [`LANES`] triangles at a time, on the [`Isa`] path chosen at run
//! time.
//!
//! Per triangle `(a, b, c)` in the local frame, with `det = a · (b × c)` formed in
//! double-double and rounded once, `s = a + b + c` and `Q_pq = Σ v_p v_q`, the sums
//! `α!·S_α` are: degree 2 `s_p s_q + Q_pq`; degree 3 `s_p s_q s_r + 2 Σ v_p v_q v_r +
//! s_p Q_qr + s_q Q_pr + s_r Q_pq` (from `h_3 = (p1³ + 3 p1 p2 + 2 p3)/6`), evaluated as
//! `2 Σ w_p w_q w_r − (5/4) s_p s_q s_r` over the shifted corners `w = v + s/2`.
//!
//! Each lane sums [`BLOCK`] of its triangles in plain double precision, then adds the
//! block into its compensated pair; at the end of a chunk of
//! [`crate::numeric::accumulate::CHUNK`] faces the lanes are merged in lane order, and the
//! chunks in chunk order, so the result is the same bit for bit for any thread count
//! and on every path.
use crate::kernels::monomials::factorial;
// (on a target with neither x86-64 nor aarch64 paths, such as wasm32, only the
// portable one is compiled and `Fused` goes unused)
#[cfg_attr(
    not(any(target_arch = "x86_64", target_arch = "aarch64")),
    allow(unused_imports)
)]
use crate::kernels::simd::{dispatch, two_sum, Dekker, Fused, Isa, Products, LANES, V};
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::accumulate::{reduce_chunks, Sum2};

/// Sums of the order-0..3 solid kernel plus the surface area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LowSums {
    pub area: Sum2,
    pub moments: [Sum2; 20],
    /// `Σ |det| / 6`, the volume's condition: far above the volume, the faces'
    /// determinants cancel (thin walls) and the plain-double terms of the higher
    /// moments lose digits in proportion (see `MassProperties::integrate`).
    pub abs_volume: f64,
}

/// Quantities summed: the 20 moments of orders 0..3 (graded order), the area, the low
/// part of the volume (see [`triangle`]), then `Σ |det|`.
const SUMS: usize = 23;
const AREA: usize = 20;
const VOLUME_LO: usize = 21;
const ABS_VOLUME: usize = 22;

/// The moments of orders 0..3 (scaled by `α!/(n+3)!`, so they are the integrals) and
/// the area, about the local origin `o`, on the active path.
pub(crate) fn low_order_sums<I: FaceIndex>(mesh: &MeshView<'_, I>, o: [f64; 3]) -> LowSums {
    low_order_sums_on(Isa::active(), mesh, o)
}

/// [`low_order_sums`] on a given path (the portable one when the CPU lacks it).
pub(crate) fn low_order_sums_on<I: FaceIndex>(
    isa: Isa,
    mesh: &MeshView<'_, I>,
    o: [f64; 3],
) -> LowSums {
    let isa = isa.or_portable();
    let mut sums = reduce_chunks(
        mesh.face_count(),
        [Sum2::default(); SUMS],
        |range| chunk_on(isa, mesh, range, o),
        |total, part| {
            for (t, p) in total.iter_mut().zip(part) {
                t.merge(p);
            }
        },
    );
    let mut out = LowSums {
        area: sums[AREA].mul_f64(0.5),
        moments: [Sum2::default(); 20],
        abs_volume: sums[ABS_VOLUME].value() / 6.0,
    };
    sums[0].merge(sums[VOLUME_LO]);
    for (i, m) in out.moments.iter_mut().enumerate() {
        let degree = match i {
            0 => 0,
            1..=3 => 1,
            4..=9 => 2,
            _ => 3,
        };
        // divided in double-double: 1/6, 1/24, ... are not floats, and their rounding
        // alone would cost the volume an ulp
        *m = sums[i] / Sum2::new(factorial(degree + 3));
    }
    out
}

dispatch! {
    /// One chunk's sums on the path `isa` (the portable baseline has FMA on aarch64, not
    /// on x86-64).
    fn chunk_on<I: FaceIndex>(
        mesh: &MeshView<'_, I>,
        range: std::ops::Range<usize>,
        o: [f64; 3],
    ) -> [Sum2; SUMS] {
        avx512 => chunk::<I, Fused, 8>(mesh, range, o),
        avx2 => chunk::<I, Fused, 4>(mesh, range, o),
        portable => {
            #[cfg(target_arch = "aarch64")]
            return chunk::<I, Fused, 2>(mesh, range, o);
            #[cfg(not(target_arch = "aarch64"))]
            chunk::<I, Dekker, 2>(mesh, range, o)
        },
    }
}

/// Per-lane compensated sums: `hi + lo` for every quantity in each of `W` lanes.
struct Lanes<const W: usize> {
    hi: [V<W>; SUMS],
    lo: [V<W>; SUMS],
}

impl<const W: usize> Lanes<W> {
    fn new() -> Self {
        Lanes {
            hi: [V::default(); SUMS],
            lo: [V::default(); SUMS],
        }
    }

    /// Adds one block of plain sums, each into its compensated pair.
    #[inline(always)]
    fn absorb(&mut self, block: &[V<W>; SUMS]) {
        absorb(&mut self.hi, &mut self.lo, block);
    }
}

/// Adds each block sum into its compensated pair `hi + lo` (TwoSum): the step of the
/// block rule (see [`BLOCK`]) both kernels share.
#[inline(always)]
pub(crate) fn absorb<const W: usize>(hi: &mut [V<W>], lo: &mut [V<W>], block: &[V<W>]) {
    for ((h, l), &b) in hi.iter_mut().zip(lo.iter_mut()).zip(block) {
        let (s, e) = two_sum(*h, b);
        *h = s;
        *l = *l + e;
    }
}

/// Each lane sums this many of its triangles in plain double precision before the
/// block sum goes into the lane's compensated pair. The plain sum of a few terms costs
/// no more accuracy than forming each term does (its rounding is of the same size as
/// the terms' own), while TwoSum, six operations, runs once per block instead of once
/// per triangle; the compensated pairs keep millions of blocks from accumulating error.
pub(crate) const BLOCK: usize = 16;

/// The compensated pairs of the lanes merged in lane order (the fixed rule that makes
/// every path and thread count give the same bits).
pub(crate) fn lane_sum(hi: V, lo: V) -> Sum2 {
    let mut s = Sum2::default();
    for l in 0..LANES {
        s.merge(Sum2 {
            hi: hi.0[l],
            lo: lo.0[l],
        });
    }
    s
}

/// Twice the area of each lane's triangle: `|(b − a) × (c − a)|`.
#[inline(always)]
pub(crate) fn twice_area<const W: usize>(v: &[[V<W>; 3]; 3]) -> V<W> {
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

/// The chunk's sums. The [`LANES`] lanes are run as `LANES / W` slices of `W`, the
/// vector width of the path (8 on AVX-512, 4 on AVX2, 2 on SSE2 and NEON): each lane
/// still integrates the same faces in the same order, so the bits do not depend on
/// `W`, while the working set of one slice fits the path's registers.
#[inline(always)]
fn chunk<I: FaceIndex, P: Products, const W: usize>(
    mesh: &MeshView<'_, I>,
    range: std::ops::Range<usize>,
    o: [f64; 3],
) -> [Sum2; SUMS] {
    const { assert!(LANES.is_multiple_of(W) && LANES / W <= 4) };
    let slices = LANES / W;
    let mut acc = [Lanes::<W>::new(), Lanes::new(), Lanes::new(), Lanes::new()];
    let mut f = range.start;
    while f < range.end {
        let mut block = [[V::<W>::default(); SUMS]; 4];
        // the volume's block sums, (hi, lo) per slice: see `triangle`. (Kept out of
        // `block`: a TwoSum into the array made the compiler scalarise the kernel, twice
        // the instructions; here it costs 8 %.)
        let mut volume = [(V::<W>::default(), V::<W>::default()); 4];
        let end = (f + BLOCK * LANES).min(range.end);
        while f < end {
            let count = LANES.min(end - f);
            for (h, (block, volume)) in block
                .iter_mut()
                .zip(volume.iter_mut())
                .enumerate()
                .take(slices)
            {
                let first = f + h * W;
                let n = count.saturating_sub(h * W).min(W);
                let v = corners(mesh, first, n, o);
                let [a, b, c] = v;
                let (hi, lo) = det3::<P, W>(a, b, c);
                triangle::<P, W>(&v, hi + lo, hi, block);
                let (s, e) = two_sum(volume.0, hi);
                *volume = (s, volume.1 + (e + lo));
            }
            f += count;
        }
        for ((lanes, block), volume) in acc
            .iter_mut()
            .zip(block.iter_mut())
            .zip(&volume)
            .take(slices)
        {
            block[0] = volume.0;
            block[VOLUME_LO] = volume.1;
            lanes.absorb(block);
        }
    }
    std::array::from_fn(|k| {
        let (mut hi, mut lo) = (V::<LANES>::default(), V::<LANES>::default());
        for h in 0..slices {
            hi.0[h * W..(h + 1) * W].copy_from_slice(&acc[h].hi[k].0);
            lo.0[h * W..(h + 1) * W].copy_from_slice(&acc[h].lo[k].0);
        }
        lane_sum(hi, lo)
    })
}

/// The corners of faces `first..first + count` relative to `o`, one face per lane;
/// lanes past `count` repeat vertex 0 at all three corners, a degenerate triangle
/// that adds exactly zero to every sum.
#[inline(always)]
pub(crate) fn corners<I: FaceIndex, const W: usize>(
    mesh: &MeshView<'_, I>,
    first: usize,
    count: usize,
    o: [f64; 3],
) -> [[V<W>; 3]; 3] {
    let mut idx = [[0usize; W]; 3];
    let faces = mesh.faces();
    if count == W {
        // one bounds check for the whole group, not one per index
        let group = &faces[3 * first..3 * (first + W)];
        for l in 0..W {
            for i in 0..3 {
                idx[i][l] = 3 * group[3 * l + i].to_index().unwrap_or(0);
            }
        }
    } else if count > 0 {
        // (a slice past the last face has none, and its `first` may lie past the end)
        for (l, f) in faces[3 * first..3 * (first + count)]
            .chunks_exact(3)
            .enumerate()
        {
            for i in 0..3 {
                idx[i][l] = 3 * f[i].to_index().unwrap_or(0);
            }
        }
    }
    let vertices = mesh.vertices();
    let mut v = [[V::default(); 3]; 3];
    for i in 0..3 {
        for k in 0..3 {
            // one vector per coordinate (a gather where the ISA has one), built lane by
            // lane so that nothing is scattered back to memory
            for l in 0..W {
                // SAFETY: `MeshView::new` checked every index against the vertex count,
                // and 0 is a vertex because the mesh has a face.
                v[i][k].0[l] = unsafe { *vertices.get_unchecked(idx[i][l] + k) };
            }
            v[i][k] = v[i][k] - V::splat(o[k]);
        }
    }
    v
}

/// `a · (b × c)` as a double-double: each component of `b × c` is formed to twice
/// the working precision, then dotted with `a` exactly, so the result is right to
/// about an ulp however much the terms cancel (thin bodies, long slivers).
#[inline(always)]
pub(crate) fn det3<P: Products, const W: usize>(
    a: [V<W>; 3],
    b: [V<W>; 3],
    c: [V<W>; 3],
) -> (V<W>, V<W>) {
    let n = [
        cross_dd::<P, W>(b[1], c[2], b[2], c[1]),
        cross_dd::<P, W>(b[2], c[0], b[0], c[2]),
        cross_dd::<P, W>(b[0], c[1], b[1], c[0]),
    ];
    let (r0, e0) = P::two_prod(a[0], n[0].0);
    let (r1, e1) = P::two_prod(a[1], n[1].0);
    let (r2, e2) = P::two_prod(a[2], n[2].0);
    let (s, f1) = two_sum(r0, r1);
    let (s, f2) = two_sum(s, r2);
    let tails = (e0 + a[0] * n[0].1) + (e1 + a[1] * n[1].1) + (e2 + a[2] * n[2].1);
    two_sum(s, (f1 + f2) + tails)
}

/// `x·y − z·w` as a double-double. (A function, not a closure: closures are not
/// inlined with the caller's target features, and `mul_add` would become a call.)
#[inline(always)]
fn cross_dd<P: Products, const W: usize>(x: V<W>, y: V<W>, z: V<W>, w: V<W>) -> (V<W>, V<W>) {
    let (p, pe) = P::two_prod(x, y);
    let (q, qe) = P::two_prod(z, w);
    let (h, e) = two_sum(p, -q);
    (h, e + (pe - qe))
}

/// The six pairwise products `v_p v_q` of one point: xx, xy, xz, yy, yz, zz.
#[inline(always)]
fn pairs<const W: usize>(v: [V<W>; 3]) -> [V<W>; 6] {
    [
        v[0] * v[0],
        v[0] * v[1],
        v[0] * v[2],
        v[1] * v[1],
        v[1] * v[2],
        v[2] * v[2],
    ]
}

/// Adds each lane's triangle's terms to the plain block sums `acc`, in [`SUMS`] order,
/// but the volume, which [`chunk`] sums with TwoSum face by face from the
/// double-double determinant (right to about u² however much its terms cancel: thin
/// bodies, long slivers): half an ulp of each face's determinant, from rounding it or
/// from a plain block sum, would add up past an ulp of the volume when the faces'
/// determinants are many times it. The higher moments take `det` rounded once;
/// `det_hi` feeds `Σ |det|`.
#[inline(always)]
fn triangle<P: Products, const W: usize>(
    v: &[[V<W>; 3]; 3],
    det: V<W>,
    det_hi: V<W>,
    acc: &mut [V<W>; SUMS],
) {
    let [a, b, c] = *v;
    acc[ABS_VOLUME] = acc[ABS_VOLUME] + det_hi.abs();
    acc[AREA] = acc[AREA] + twice_area(v);

    let s = [a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]];
    let (aa, bb, cc) = (pairs(a), pairs(b), pairs(c));
    let mut q = [V::<W>::default(); 6];
    for k in 0..6 {
        q[k] = aa[k] + bb[k] + cc[k];
    }

    for k in 0..3 {
        acc[1 + k] = acc[1 + k] + det * s[k];
    }
    let ss = pairs(s);
    for k in 0..6 {
        acc[4 + k] = acc[4 + k] + det * (ss[k] + q[k]);
    }
    // 6·h3 = 2 Σ_i (v_i + s/2)^⊗3 − (5/4) s^⊗3: four cubes instead of the ten
    // three-term products of the power-sum form (the s·Q terms are absorbed by the
    // shift); the rounding of the shift only touches order 3, whose tolerance is loose
    let (wa, wb, wc) = (shifted(a, s), shifted(b, s), shifted(c, s));
    let (ca, cb, cc) = (
        cubes(wa, &pairs(wa)),
        cubes(wb, &pairs(wb)),
        cubes(wc, &pairs(wc)),
    );
    let cs = cubes(s, &ss);
    let det2 = det + det;
    for k in 0..10 {
        let t = (ca[k] + cb[k] + cc[k]) - V::splat(0.625) * cs[k];
        acc[10 + k] = acc[10 + k] + det2 * t;
    }
}

/// `v + s/2`. (A function, not a closure: see [`cross_dd`].)
#[inline(always)]
fn shifted<const W: usize>(v: [V<W>; 3], s: [V<W>; 3]) -> [V<W>; 3] {
    let half = V::splat(0.5);
    [v[0] + half * s[0], v[1] + half * s[1], v[2] + half * s[2]]
}

/// The ten products `u_p u_r u_w` (p ≤ r ≤ w) in graded order (xxx, xxy, xxz, xyy, xyz,
/// xzz, yyy, yyz, yzz, zzz), from the pairwise products `uu` in [`pairs`] order.
#[inline(always)]
fn cubes<const W: usize>(u: [V<W>; 3], uu: &[V<W>; 6]) -> [V<W>; 10] {
    [
        uu[0] * u[0],
        uu[0] * u[1],
        uu[0] * u[2],
        uu[1] * u[1],
        uu[1] * u[2],
        uu[2] * u[2],
        uu[3] * u[1],
        uu[3] * u[2],
        uu[4] * u[2],
        uu[5] * u[2],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::frame::local_origin;

    /// A lumpy closed body with 2 chunks and a ragged last group.
    fn lumpy() -> crate::Mesh {
        let (nu, nv) = (61usize, 70usize);
        let mut vertices = Vec::new();
        for i in 0..nu {
            for j in 0..nv {
                let (u, v) = (
                    i as f64 / nu as f64 * std::f64::consts::TAU,
                    j as f64 / nv as f64 * std::f64::consts::TAU,
                );
                let r = 0.6 + 0.1 * (3.0 * u).sin() * (2.0 * v).cos();
                vertices.push([
                    1e3 + (2.0 + r * v.cos()) * u.cos(),
                    -2e3 + (2.0 + r * v.cos()) * u.sin(),
                    0.5 + r * v.sin(),
                ]);
            }
        }
        let id = |i: usize, j: usize| ((i % nu) * nv + j % nv) as u32;
        let mut faces = Vec::new();
        for i in 0..nu {
            for j in 0..nv {
                faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                faces.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        crate::Mesh::from_points(&vertices, &faces)
    }

    #[test]
    fn every_path_gives_the_same_bits() {
        let mesh = lumpy();
        let view = mesh.view();
        assert!(
            !view.face_count().is_multiple_of(LANES)
                && view.face_count() > 2 * crate::numeric::accumulate::CHUNK
        );
        let o = local_origin(&view);
        let portable = low_order_sums_on(Isa::Portable, &view, o);
        for isa in Isa::supported() {
            let got = low_order_sums_on(isa, &view, o);
            for k in 0..20 {
                let (x, y) = (got.moments[k], portable.moments[k]);
                assert_eq!(
                    (x.hi.to_bits(), x.lo.to_bits()),
                    (y.hi.to_bits(), y.lo.to_bits()),
                    "{isa:?}, moment {k}"
                );
            }
            assert_eq!(got.area, portable.area, "{isa:?}, area");
        }
    }

    #[test]
    fn lanes_give_the_one_at_a_time_sums() {
        // The same moments as summing triangle by triangle with the scalar
        // double-double determinant (the pre-vector kernel's rule), to 1e-15.
        let mesh = lumpy();
        let view = mesh.view();
        let o = local_origin(&view);
        let got = low_order_sums_on(Isa::active(), &view, o);
        let mut vol = Sum2::default();
        let mut area = Sum2::default();
        for f in 0..view.face_count() {
            let t = view.triangle(f);
            let [a, b, c]: [[f64; 3]; 3] =
                std::array::from_fn(|i| std::array::from_fn(|k| t[i][k] - o[k]));
            vol.merge(crate::numeric::accumulate::det3_dd(a, b, c));
            let n = crate::numeric::vector::triangle_normal(a, b, c);
            area.add(0.5 * crate::numeric::vector::dot(n, n).sqrt());
        }
        let vol = vol.value() / 6.0;
        assert!((got.moments[0].value() - vol).abs() <= 1e-15 * vol);
        assert!((got.area.value() - area.value()).abs() <= 1e-15 * area.value());
    }
}
