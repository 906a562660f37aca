//! Whether every vertex of a mesh sits at its own position, decided without a map.
//!
//! Most meshes handed over as arrays are already indexed: no two vertices share a
//! position, and welding them changes nothing. Proving that with a hash map costs a
//! cache miss per vertex; here each position is hashed to 64 bits in one streaming
//! pass, the hashes are split by their top bits into partitions small enough for a
//! core's cache (one counting sort), and each partition's hashes are put in a small
//! open-addressing table. Equal positions have equal hashes, so they meet in one table;
//! equal hashes only ever make the answer "maybe not" (the caller then welds exactly):
//! the answer "distinct" is never wrong.
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::accumulate::{for_each_mut, map_range};
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};

/// The hashes are split by their top bits into this many partitions (a power of two),
/// each small enough that its table stays in a core's cache.
const PARTS: usize = 1 << 10;

/// Whether no two vertices of `mesh` have exactly the same position (`-0.0 == 0.0`).
pub(crate) fn all_distinct<I: FaceIndex>(mesh: &MeshView<'_, I>) -> bool {
    let n = mesh.vertex_count();
    let hash = |i: usize| position_hash(mesh.vertex(i));
    if n <= CHUNK {
        let keys: Vec<u64> = (0..n).map(hash).collect();
        return unique(&keys, &mut Vec::new());
    }
    // a counting sort of the hashes by partition, each piece of the vertices counted
    // and then scattered on its own (the hashes computed twice rather than stored)
    let part = |k: u64| (k >> (64 - PARTS.trailing_zeros())) as usize;
    let piece = |c: usize| c * CHUNK..((c + 1) * CHUNK).min(n);
    let pieces = n.div_ceil(CHUNK);
    let mut counts: Vec<Vec<u32>> = map_range(pieces, |c| {
        let mut count = vec![0u32; PARTS];
        for i in piece(c) {
            count[part(hash(i))] += 1;
        }
        count
    });
    let mut start = vec![0usize; PARTS + 1];
    for p in 0..PARTS {
        let mut at = start[p];
        for count in counts.iter_mut() {
            (count[p], at) = (at as u32, at + count[p] as usize);
        }
        start[p + 1] = at;
    }
    // disjoint positions from each piece: relaxed stores, plain moves on x86-64 and
    // aarch64
    let sorted: Vec<AtomicU64> = (0..n).map(|_| AtomicU64::new(0)).collect();
    for_each_mut(&mut counts, |c, cursor| {
        for i in piece(c) {
            let k = hash(i);
            let at = &mut cursor[part(k)];
            sorted[*at as usize].store(k, Relaxed);
            *at += 1;
        }
    });
    drop(counts);
    let groups = PARTS / 16;
    map_range(groups, |g| {
        let mut keys = Vec::new();
        let mut table = Vec::new();
        (g * 16..(g + 1) * 16).all(|p| {
            keys.clear();
            keys.extend(
                sorted[start[p]..start[p + 1]]
                    .iter()
                    .map(|k| k.load(Relaxed)),
            );
            unique(&keys, &mut table)
        })
    })
    .into_iter()
    .all(|ok| ok)
}

/// Vertices per piece of the parallel passes; up to this many, one table.
const CHUNK: usize = 1 << 14;

/// Whether the hashes of one partition are all different: an open-addressing table of
/// twice their number, indexed by the bits below the partition's, `0` marking a free
/// slot (a hash of `0` is kept aside).
fn unique(keys: &[u64], table: &mut Vec<u64>) -> bool {
    let size = (2 * keys.len()).next_power_of_two().max(2);
    table.clear();
    table.resize(size, 0);
    let mask = size - 1;
    let mut zero = false;
    for &k in keys {
        if k == 0 {
            if zero {
                return false;
            }
            zero = true;
            continue;
        }
        let mut at = (k >> 20) as usize & mask;
        loop {
            match table[at] {
                0 => {
                    table[at] = k;
                    break;
                }
                t if t == k => return false,
                _ => at = (at + 1) & mask,
            }
        }
    }
    true
}

/// A 64-bit hash of a position's bits, `-0.0` counted as `0.0` (the folded multiply of
/// [`crate::mesh::fasthash`], one round per coordinate).
#[inline(always)]
fn position_hash(p: [f64; 3]) -> u64 {
    p.iter().fold(0u64, |h, &c| {
        crate::mesh::fasthash::mix(h ^ (c + 0.0).to_bits())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distinct(points: &[[f64; 3]]) -> bool {
        let v: Vec<f64> = points.iter().flatten().copied().collect();
        all_distinct(&MeshView::new(&v, &[] as &[u32]).unwrap())
    }

    /// A grid of `n` points, with point `dup` (if any) moved onto point 0.
    fn grid(n: usize, dup: Option<usize>) -> Vec<[f64; 3]> {
        let mut p: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                [
                    (i % 97) as f64,
                    (i / 97 % 89) as f64 * 0.5,
                    (i / 8633) as f64,
                ]
            })
            .collect();
        if let Some(d) = dup {
            p[d] = p[0];
        }
        p
    }

    #[test]
    fn one_repeated_position_is_found_at_every_size() {
        // both sides of CHUNK, the repeat at the start, middle and end
        for n in [
            2,
            5,
            1000,
            CHUNK - 1,
            CHUNK,
            CHUNK + 1,
            3 * CHUNK + 7,
            70 * CHUNK,
        ] {
            assert!(distinct(&grid(n, None)), "n = {n}");
            for d in [1, n / 2, n - 1].into_iter().filter(|&d| d > 0) {
                assert!(!distinct(&grid(n, Some(d))), "n = {n}, repeat at {d}");
            }
        }
    }

    #[test]
    fn signed_zeros_are_one_position_and_neighbours_are_not() {
        assert!(!distinct(&[[0.0, 1.0, 2.0], [-0.0, 1.0, 2.0]]));
        let next = f64::from_bits(2f64.to_bits() + 1);
        assert!(distinct(&[[0.0, 1.0, 2.0], [0.0, 1.0, next]]));
    }
}
