//! The kernel of moments of any order, over the solid or the surface, [`LANES`]
//! triangles at a time on the [`Isa`] path chosen at run time (the same lanes, the same
//! operations and so the same bits on every path, as in [`crate::kernels::low_order`]).
//!
//! Per triangle it forms `S_α` for every `|α| ≤ order` as the coefficients of
//! `h_n(a·t, b·t, c·t)`, built degree by degree, and adds `weight · S_α` to plain block
//! sums that go into compensated pairs (the rule of [`crate::kernels::low_order`]): the weight is
//! `det = a · (b × c)` (double-double, rounded once) for the solid, twice the area for
//! the surface.
use crate::kernels::low_order::{absorb, corners, det3, lane_sum, twice_area, BLOCK};
use crate::kernels::moments::Region;
use crate::kernels::monomials::{degree_start, Table};
// (on a target with neither x86-64 nor aarch64 paths, such as wasm32, only the
// portable one is compiled and `Fused` goes unused)
#[cfg_attr(
    not(any(target_arch = "x86_64", target_arch = "aarch64")),
    allow(unused_imports)
)]
use crate::kernels::simd::{dispatch, Dekker, Fused, Isa, Products, LANES, V};
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::accumulate::{reduce_chunks, Sum2};
use std::ops::Range;

/// `Σ weight · S_α` over the mesh, about `o`, graded order (not yet scaled by
/// `α!/(n + k)!`).
pub(crate) fn weighted_sums<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    o: [f64; 3],
    table: &Table,
    region: Region,
) -> Vec<Sum2> {
    weighted_sums_on(Isa::active(), mesh, o, table, region)
}

/// [`weighted_sums`] on a given path (the portable one when the CPU lacks it).
fn weighted_sums_on<I: FaceIndex>(
    isa: Isa,
    mesh: &MeshView<'_, I>,
    o: [f64; 3],
    table: &Table,
    region: Region,
) -> Vec<Sum2> {
    let isa = isa.or_portable();
    let len = table.exps.len();
    reduce_chunks(
        mesh.face_count(),
        vec![Sum2::default(); len],
        |range| chunk_on(isa, mesh, range, o, table, region),
        |total, part| total.iter_mut().zip(part).for_each(|(t, p)| t.merge(p)),
    )
}

dispatch! {
    /// One chunk's weighted sums on the path `isa`.
    fn chunk_on<I: FaceIndex>(
        mesh: &MeshView<'_, I>,
        range: Range<usize>,
        o: [f64; 3],
        table: &Table,
        region: Region,
    ) -> Vec<Sum2> {
        avx512 => chunk::<I, Fused>(mesh, range, o, table, region),
        avx2 => chunk::<I, Fused>(mesh, range, o, table, region),
        portable => {
            #[cfg(target_arch = "aarch64")]
            return chunk::<I, Fused>(mesh, range, o, table, region);
            #[cfg(not(target_arch = "aarch64"))]
            chunk::<I, Dekker>(mesh, range, o, table, region)
        },
    }
}

#[inline(always)]
fn chunk<I: FaceIndex, P: Products>(
    mesh: &MeshView<'_, I>,
    range: Range<usize>,
    o: [f64; 3],
    table: &Table,
    region: Region,
) -> Vec<Sum2> {
    let len = table.exps.len();
    let mut hi = vec![V::default(); len];
    let mut lo = vec![V::default(); len];
    let mut block = vec![V::default(); len];
    let mut poly = Poly::new(len);
    let mut f = range.start;
    while f < range.end {
        // the low-order kernel's rule: plain sums over blocks of `BLOCK` faces per lane,
        // each block added into the compensated pairs
        let end = (f + BLOCK * LANES).min(range.end);
        block.fill(V::default());
        while f < end {
            let count = LANES.min(end - f);
            let v = corners(mesh, f, count, o);
            let w = match region {
                Region::Solid => {
                    let (d, e) = det3::<P, LANES>(v[0], v[1], v[2]);
                    d + e
                }
                Region::Surface => twice_area(&v),
            };
            poly.add_weighted(table, &v, w, &mut block);
            f += count;
        }
        absorb(&mut hi, &mut lo, &block);
    }
    hi.iter().zip(&lo).map(|(&h, &l)| lane_sum(h, l)).collect()
}

/// Scratch for the monomials `a^α` and the coefficients of `h_n(a·t, b·t)` and
/// `h_n(a·t, b·t, c·t)` for every degree `n ≤ order`, graded order: the three side by
/// side, `[a^α, h2_α, h3_α]` per monomial, so a group of a degree is one slice.
struct Poly {
    c: Vec<[V; 3]>,
}

impl Poly {
    fn new(len: usize) -> Self {
        Poly {
            c: vec![[V::default(); 3]; len],
        }
    }

    /// Adds `w · S_α` to `acc[α]` for every `|α| ≤ order`, graded order, forming `S_α`
    /// degree by degree: `(a·t)^n` has coefficients `(n!/α!)·a^α`, with `a^α` one
    /// product from a monomial of degree `n − 1`; `h2_n = (a·t)^n + (b·t) h2_(n−1)` and
    /// `h3_n = h2_n + (c·t) h3_(n−1)`, with `S_α` the coefficients of `h3`.
    #[inline(always)]
    fn add_weighted(&mut self, table: &Table, v: &[[V; 3]; 3], w: V, acc: &mut [V]) {
        self.c[0] = [V::splat(1.0); 3];
        acc[0] = acc[0] + w * self.c[0][2];
        for n in 1..=table.order {
            let degree = degree_start(n)..degree_start(n + 1);
            let mult = &table.multinomials[degree.clone()];
            self.degree(v, n, mult, w, &mut acc[degree]);
        }
    }

    /// The degree-`n` coefficients of the three polynomials from their degree `n − 1`.
    ///
    /// In graded order a degree splits into groups of equal `x` power, `g = n − p_x`
    /// from 0 to `n`, each listing `y` power descending. Dividing by `x` maps group `g`
    /// of degree `n` onto group `g` of degree `n − 1`, position for position; dividing by
    /// `y` or `z` maps it onto group `g − 1` of degree `n − 1` at the same or the
    /// previous position. So each coefficient gathers its (at most three) predecessors
    /// from contiguous slices, with no index tables, and is written once; the three
    /// polynomials go through one loop, each sum feeding the next in registers, and
    /// `w · h3` goes straight into the degree's sums `acc`.
    #[inline(always)]
    fn degree(&mut self, v: &[[V; 3]; 3], n: usize, mult: &[f64], w: V, acc: &mut [V]) {
        let (start, end) = (degree_start(n), degree_start(n + 1));
        let (lo, hi) = self.c.split_at_mut(start);
        let prev = &lo[degree_start(n - 1)..];
        let out = &mut hi[..end - start];
        for g in 0..=n {
            let o = g * (g + 1) / 2;
            let yz = &prev[o - g..o];
            let (out, mult, acc) = (&mut out[o..=o + g], &mult[o..=o + g], &mut acc[o..=o + g]);
            if g < n {
                group::<true>(v, out, &prev[o..=o + g], yz, mult, w, acc);
            } else {
                group::<false>(v, out, yz, yz, mult, w, acc);
            }
        }
    }
}

/// One group of [`Poly::degree`]. The monomial `a^α` is `a_x`, `a_y` or `a_z` (the
/// first axis it divides by) times its predecessor, and `(a·t)^n`'s coefficient is
/// `mult[i]` times it; for `h2` and `h3`, `out[i] = l_x·by_x[i] + l_y·by_yz[i] +
/// l_z·by_yz[i − 1]` (the terms whose index falls outside left out, and `by_x` unless
/// `X`), then `h2 += (a·t)^n`, `h3 += h2` and `acc += w · h3` entry by entry. `out`,
/// `by_x`, `mult` and `acc` have `g + 1` entries, `by_yz` has `g`. (No closures: they
/// would not inherit the caller's target features.)
#[inline(always)]
fn group<const X: bool>(
    v: &[[V; 3]; 3],
    out: &mut [[V; 3]],
    by_x: &[[V; 3]],
    by_yz: &[[V; 3]],
    mult: &[f64],
    w: V,
    acc: &mut [V],
) {
    let g = by_yz.len();
    // the lengths stated once, so the loop's indexing needs no bounds checks
    let n = g + 1;
    assert!(mult.len() == n && acc.len() == n && out.len() == n);
    assert!(!X || by_x.len() == n);
    let mut group = Group {
        v,
        out,
        by_x,
        by_yz,
        mult,
        w,
        acc,
    };
    // the two ends lack a predecessor; the entries between have all three, unbranched
    group.entry::<X, false>(0, g);
    if g > 0 {
        for i in 1..g {
            group.entry::<X, true>(i, g);
        }
        group.entry::<X, false>(g, g);
    }
}

/// The slices one [`group`] reads and writes.
struct Group<'a> {
    v: &'a [[V; 3]; 3],
    out: &'a mut [[V; 3]],
    by_x: &'a [[V; 3]],
    by_yz: &'a [[V; 3]],
    mult: &'a [f64],
    w: V,
    acc: &'a mut [V],
}

impl Group<'_> {
    /// Entry `i` of the group of size `g + 1`; `MID` when `0 < i < g`.
    #[inline(always)]
    fn entry<const X: bool, const MID: bool>(&mut self, i: usize, g: usize) {
        let (a, by_x, by_yz) = (self.v[0], self.by_x, self.by_yz);
        let mono = if X {
            a[0] * by_x[i][0]
        } else if i < g {
            a[1] * by_yz[i][0]
        } else {
            a[2] * by_yz[i - 1][0]
        };
        let ra = V::splat(self.mult[i]) * mono;
        let rb = linear::<X, MID>(self.v[1], by_x, by_yz, 1, i, g);
        let rc = linear::<X, MID>(self.v[2], by_x, by_yz, 2, i, g);
        let h2 = ra + rb;
        let h3 = h2 + rc;
        self.out[i] = [mono, h2, h3];
        self.acc[i] = self.acc[i] + self.w * h3;
    }
}

/// Entry `i` of `(l·t)·p` within one group (see [`group`]), `p` being polynomial `k`
/// of the side-by-side three; `MID` when `0 < i < g`, where every term is present.
#[inline(always)]
fn linear<const X: bool, const MID: bool>(
    l: [V; 3],
    by_x: &[[V; 3]],
    by_yz: &[[V; 3]],
    k: usize,
    i: usize,
    g: usize,
) -> V {
    if MID {
        let r = if X {
            l[0] * by_x[i][k] + l[1] * by_yz[i][k]
        } else {
            l[1] * by_yz[i][k]
        };
        return r + l[2] * by_yz[i - 1][k];
    }
    let mut r = if X { l[0] * by_x[i][k] } else { V::default() };
    if i < g {
        r = if X || i > 0 {
            r + l[1] * by_yz[i][k]
        } else {
            l[1] * by_yz[i][k]
        };
    }
    if i > 0 {
        r = if X || i < g {
            r + l[2] * by_yz[i - 1][k]
        } else {
            l[2] * by_yz[i - 1][k]
        };
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_gives_the_same_bits() {
        let mesh = crate::mesh::shapes::uv_sphere(46, 51).map_vertices(|p| {
            [
                3.0 + p[0] * (1.0 + 0.2 * p[1]),
                -1.0 + 0.5 * p[1],
                0.25 + p[2] + 0.1 * p[0],
            ]
        });
        let view = mesh.view();
        assert!(!view.face_count().is_multiple_of(LANES));
        let o = crate::mesh::frame::local_origin(&view);
        let table = Table::new(6);
        for region in [Region::Solid, Region::Surface] {
            let portable = weighted_sums_on(Isa::Portable, &view, o, &table, region);
            for isa in Isa::supported() {
                let got = weighted_sums_on(isa, &view, o, &table, region);
                for (j, (x, y)) in got.iter().zip(&portable).enumerate() {
                    assert_eq!(
                        (x.hi.to_bits(), x.lo.to_bits()),
                        (y.hi.to_bits(), y.lo.to_bits()),
                        "{isa:?}, {region:?}, monomial {j}"
                    );
                }
            }
        }
    }
}
