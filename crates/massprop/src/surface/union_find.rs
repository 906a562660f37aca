//! A union-find that threads can share: the surface checks join faces (components) and
//! corners (fans) across edges from all threads at once.
//!
//! Every set's root is its smallest element, because a union always links the larger
//! root under the smaller: so parents only ever point down (`parent[x] ≤ x`, no
//! cycles), and the sets and their roots come out the same whatever the order of the
//! unions and the number of threads. A link is a compare-and-swap on a root that must
//! still be a root, retried if another thread linked it first; a find halves the path
//! as it goes, which only ever replaces a parent by one of its ancestors.
use std::sync::atomic::{AtomicU32, Ordering::Relaxed};

/// Disjoint sets over `0..n`.
pub(crate) struct UnionFind(Vec<AtomicU32>);

impl UnionFind {
    /// `n` singletons.
    pub(crate) fn new(n: usize) -> Self {
        assert!(
            n <= u32::MAX as usize,
            "a union-find takes at most 2³² elements"
        );
        UnionFind((0..n as u32).map(AtomicU32::new).collect())
    }

    /// The root (smallest element) of `x`'s set.
    pub(crate) fn find(&self, mut x: u32) -> u32 {
        loop {
            let p = self.0[x as usize].load(Relaxed);
            if p == x {
                return x;
            }
            let g = self.0[p as usize].load(Relaxed);
            if g != p {
                // path halving: `g` is an ancestor of `x`, so the shortcut is safe
                // whatever other threads do meanwhile
                self.0[x as usize].store(g, Relaxed);
            }
            x = g;
        }
    }

    /// Joins the sets of `a` and `b`.
    pub(crate) fn union(&self, a: u32, b: u32) {
        let (mut a, mut b) = (a, b);
        loop {
            let (ra, rb) = (self.find(a), self.find(b));
            if ra == rb {
                return;
            }
            let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
            if self.0[hi as usize]
                .compare_exchange(hi, lo, Relaxed, Relaxed)
                .is_ok()
            {
                return;
            }
            // `hi` was linked by another thread: start again from the two roots
            (a, b) = (lo, hi);
        }
    }

    /// [`UnionFind::union`] when no other thread is using the sets: the link is a
    /// plain store, not a compare-and-swap (a locked instruction, which costs as much
    /// as the rest of a union on a mesh that fits the caches). The sets come out the
    /// same.
    pub(crate) fn union_alone(&self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
            self.0[hi as usize].store(lo, Relaxed);
        }
    }

    /// Whether `x` is the root of its set (once no union is running).
    pub(crate) fn is_root(&self, x: u32) -> bool {
        self.0[x as usize].load(Relaxed) == x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chain of unions split over threads: one set rooted at 0, whatever the order.
    #[cfg(feature = "parallel")]
    #[test]
    fn shared_unions_give_the_serial_sets() {
        use rayon::prelude::*;
        let n = 200_000u32;
        // pairs (i, i + 7) and (i, i + 11) mod n, in a scrambled order: one set
        // when n is not a multiple of 7 or 11; plus the serial answer for a subset
        let pairs: Vec<(u32, u32)> = (0..n)
            .flat_map(|i| [(i, (i + 7) % n), ((i * 7919) % n, (i * 7919 + 11) % n)])
            .collect();
        let shared = UnionFind::new(n as usize);
        pairs.par_iter().for_each(|&(a, b)| shared.union(a, b));
        assert!((0..n).all(|x| shared.find(x) == 0));
        // disjoint sets: even and odd numbers joined among themselves
        let split = UnionFind::new(n as usize);
        (0..n - 2)
            .into_par_iter()
            .for_each(|i| split.union((i * 7919) % (n - 2), (i * 7919) % (n - 2) + 2));
        for x in 0..n {
            assert_eq!(split.find(x), x % 2, "element {x}");
        }
        assert_eq!((0..n).filter(|&x| split.is_root(x)).count(), 2);
        // the same unions by one thread alone, linking with plain stores
        let alone = UnionFind::new(n as usize);
        for i in 0..n - 2 {
            alone.union_alone((i * 7919) % (n - 2), (i * 7919) % (n - 2) + 2);
        }
        assert!((0..n).all(|x| alone.find(x) == split.find(x)));
    }
}
