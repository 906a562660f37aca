//! The kernel of moments of any order, over the solid or the surface, [`LANES`]
//! triangles at a time on the [`Isa`] path chosen at run time (the same lanes, the same
//! operations and so the same bits on every path, as in [`crate::low_order`]).
//!
//! Per triangle it forms `S_α` for every `|α| ≤ order` as the coefficients of
//! `h_n(a·t, b·t, c·t)`, built degree by degree, and adds `weight · S_α` to compensated
//! sums: the weight is `det = a · (b × c)` for the solid, twice the area for the
//! surface.
use crate::accumulate::{reduce_chunks, Sum2};
use crate::low_order::{corners, det3, lane_sum, twice_area};
use crate::mesh::{FaceIndex, MeshView};
use crate::moments::Region;
use crate::monomials::{degree_start, Table};
use crate::simd::{two_sum, Dekker, Fused, Isa, Products, LANES, V};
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

fn chunk_on<I: FaceIndex>(
    isa: Isa,
    mesh: &MeshView<'_, I>,
    range: Range<usize>,
    o: [f64; 3],
    table: &Table,
    region: Region,
) -> Vec<Sum2> {
    match isa {
        // SAFETY: `weighted_sums_on` only passes a path the CPU supports.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { chunk_avx512(mesh, range, o, table, region) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2Fma => unsafe { chunk_avx2(mesh, range, o, table, region) },
        _ => chunk_portable(mesh, range, o, table, region),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,fma")]
fn chunk_avx512<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    range: Range<usize>,
    o: [f64; 3],
    table: &Table,
    region: Region,
) -> Vec<Sum2> {
    chunk::<I, Fused>(mesh, range, o, table, region)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn chunk_avx2<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    range: Range<usize>,
    o: [f64; 3],
    table: &Table,
    region: Region,
) -> Vec<Sum2> {
    chunk::<I, Fused>(mesh, range, o, table, region)
}

fn chunk_portable<I: FaceIndex>(
    mesh: &MeshView<'_, I>,
    range: Range<usize>,
    o: [f64; 3],
    table: &Table,
    region: Region,
) -> Vec<Sum2> {
    #[cfg(target_arch = "aarch64")]
    return chunk::<I, Fused>(mesh, range, o, table, region);
    #[cfg(not(target_arch = "aarch64"))]
    chunk::<I, Dekker>(mesh, range, o, table, region)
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
    let mut poly = Poly::new(len);
    let mut f = range.start;
    while f < range.end {
        let count = LANES.min(range.end - f);
        let v = corners(mesh, f, count, o);
        let w = match region {
            Region::Solid => det3::<P, LANES>(v[0], v[1], v[2]).0,
            Region::Surface => twice_area(&v),
        };
        for (j, &s) in poly.symmetric(table, &v).iter().enumerate() {
            let (sum, e) = two_sum(hi[j], w * s);
            hi[j] = sum;
            lo[j] = lo[j] + e;
        }
        f += count;
    }
    hi.iter().zip(&lo).map(|(&h, &l)| lane_sum(h, l)).collect()
}

/// Scratch for the coefficients of `(a·t)^n`, `h_n(a·t, b·t)` and `h_n(a·t, b·t, c·t)`.
struct Poly {
    a_pow: Vec<V>,
    h2: Vec<V>,
    h3: Vec<V>,
}

impl Poly {
    fn new(len: usize) -> Self {
        Poly {
            a_pow: vec![V::default(); len],
            h2: vec![V::default(); len],
            h3: vec![V::default(); len],
        }
    }

    /// `S_α` for every `|α| ≤ order`, graded order.
    #[inline(always)]
    fn symmetric(&mut self, table: &Table, v: &[[V; 3]; 3]) -> &[V] {
        let [a, b, c] = v;
        self.a_pow.fill(V::default());
        self.a_pow[0] = V::splat(1.0);
        self.h2[0] = V::splat(1.0);
        self.h3[0] = V::splat(1.0);
        for n in 1..=table.order {
            let (lo, hi, end) = (degree_start(n - 1), degree_start(n), degree_start(n + 1));
            for j in lo..hi {
                for axis in 0..3 {
                    let t = table.up[axis][j];
                    self.a_pow[t] = self.a_pow[t] + a[axis] * self.a_pow[j];
                }
            }
            // h2_n = a_n + B·h2_{n−1}; h3_n = h2_n + C·h3_{n−1}
            self.h2[hi..end].copy_from_slice(&self.a_pow[hi..end]);
            for j in lo..hi {
                for axis in 0..3 {
                    let t = table.up[axis][j];
                    self.h2[t] = self.h2[t] + b[axis] * self.h2[j];
                }
            }
            self.h3[hi..end].copy_from_slice(&self.h2[hi..end]);
            for j in lo..hi {
                for axis in 0..3 {
                    let t = table.up[axis][j];
                    self.h3[t] = self.h3[t] + c[axis] * self.h3[j];
                }
            }
        }
        &self.h3
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_gives_the_same_bits() {
        let mesh = crate::primitives::uv_sphere(46, 51).map_vertices(|p| {
            [
                3.0 + p[0] * (1.0 + 0.2 * p[1]),
                -1.0 + 0.5 * p[1],
                0.25 + p[2] + 0.1 * p[0],
            ]
        });
        let view = mesh.view();
        assert!(!view.face_count().is_multiple_of(LANES));
        let o = crate::frame::local_origin(&view);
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
