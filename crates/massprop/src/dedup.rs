//! Finding equal keys among millions, in parallel and in cache-sized pieces.
//!
//! One map of every key is far larger than the caches, so each lookup would be a miss
//! to main memory. Instead the items are partitioned by the top bits of their key's
//! hash (equal keys share a partition), their keys copied next to their numbers so each
//! partition reads one contiguous run, and each partition is searched with its own
//! small map. The answer does not depend on the partitioning: it is the same as one
//! pass over one map.
use crate::fasthash::FastHash;
use std::collections::HashMap;
use std::hash::{BuildHasher, Hash};
use std::sync::atomic::{AtomicU32, Ordering::Relaxed};

/// Partitions (a power of two): about 1/256 of the keys each, a map that fits in a
/// core's cache for millions of keys.
const PARTS: usize = 256;

/// For each item `i` in `0..n`, the first item with the same key (`first[i] ≤ i`, and
/// `first[i] == i` exactly for the first of each key).
pub(crate) fn first_occurrence<K>(n: usize, key: impl Fn(usize) -> K + Sync) -> Vec<u32>
where
    K: Hash + Eq + Copy + Default + Send + Sync,
{
    let part_of = |k: &K| (FastHash.hash_one(k) >> 56) as usize & (PARTS - 1);
    let part: Vec<u8> = map_range(n, |i| part_of(&key(i)) as u8);
    // items grouped by partition, in item order within each (a counting sort): the
    // items are cut into one contiguous range per thread, each range counted and then
    // copied into its own run of each partition, after the runs of the ranges before
    // it, so the order is the same for any number of threads
    let threads = crate::accumulate::threads().clamp(1, n.max(1));
    let range = |t: usize| t * n / threads..(t + 1) * n / threads;
    let counts: Vec<[usize; PARTS]> = map_range(threads, |t| {
        let mut count = [0usize; PARTS];
        for &p in &part[range(t)] {
            count[p as usize] += 1;
        }
        count
    });
    let mut start = [0usize; PARTS + 1];
    for p in 0..PARTS {
        start[p + 1] = start[p] + counts.iter().map(|c| c[p]).sum::<usize>();
    }
    let mut order = vec![(K::default(), 0u32); n];
    let mut runs: Vec<Vec<&mut [(K, u32)]>> = (0..threads).map(|_| Vec::new()).collect();
    let mut rest = &mut order[..];
    for p in 0..PARTS {
        for (t, count) in counts.iter().enumerate() {
            let (run, tail) = rest.split_at_mut(count[p]);
            runs[t].push(run);
            rest = tail;
        }
    }
    crate::accumulate::for_each_mut(&mut runs, |t, runs| {
        let mut next = [0usize; PARTS];
        for i in range(t) {
            let p = part[i] as usize;
            runs[p][next[p]] = (key(i), i as u32);
            next[p] += 1;
        }
    });
    drop(runs);
    drop(part);
    let first_in = |p: usize| -> Vec<u32> {
        let members = &order[start[p]..start[p + 1]];
        let mut seen: HashMap<K, u32, FastHash> =
            HashMap::with_capacity_and_hasher(members.len(), FastHash);
        members
            .iter()
            .map(|&(k, i)| *seen.entry(k).or_insert(i))
            .collect()
    };
    // each partition writes its own items' entries, a disjoint set, straight into the
    // answer (relaxed atomic stores: plain stores on x86-64 and aarch64), so no second
    // n-long copy of the answers is ever held
    let first: Vec<AtomicU32> = (0..n).map(|_| AtomicU32::new(0)).collect();
    map_range(PARTS, |p| {
        let members = &order[start[p]..start[p + 1]];
        for (&(_, i), f) in members.iter().zip(first_in(p)) {
            first[i as usize].store(f, Relaxed);
        }
    });
    first.into_iter().map(AtomicU32::into_inner).collect()
}

/// `(0..n).map(f).collect()`, on all threads when the `parallel` feature is on.
fn map_range<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync + Send) -> Vec<T> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map(f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    (0..n).map(f).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_of_each_key_like_one_map() {
        let keys: Vec<u64> = (0..50_000u64).map(|i| (i * 7919) % 3001).collect();
        let got = first_occurrence(keys.len(), |i| keys[i]);
        let mut seen = HashMap::new();
        for (i, &k) in keys.iter().enumerate() {
            assert_eq!(got[i], *seen.entry(k).or_insert(i as u32), "item {i}");
        }
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn the_answer_does_not_depend_on_the_thread_count() {
        let keys: Vec<[u64; 2]> = (0..70_001u64).map(|i| [(i * 7919) % 4099, i % 3]).collect();
        let mut seen = HashMap::new();
        let want: Vec<u32> = (0..keys.len())
            .map(|i| *seen.entry(keys[i]).or_insert(i as u32))
            .collect();
        for threads in [1, 2, 3, 7] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let got = pool.install(|| first_occurrence(keys.len(), |i| keys[i]));
            assert!(got == want, "{threads} threads");
        }
    }
}
