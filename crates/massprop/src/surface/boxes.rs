//! Pairs of axis-aligned boxes that meet, by sweep and prune: the boxes sorted along the
//! axis their centres spread most on, each compared only with the boxes whose interval
//! on that axis is still open. Near-linear for parts spread through space (a grid of
//! `n` parts in a plane costs `n^1.5` at worst), where comparing every pair is
//! quadratic: 80 k disjoint cubes took 27 s to nest that way.

/// A box: lowest and highest corner.
pub(crate) type Aabb = ([f64; 3], [f64; 3]);

/// Every pair `(i, j)`, `i < j`, of boxes that intersect (closed boxes: touching
/// counts), in increasing order.
pub(crate) fn meeting_pairs(boxes: &[Aabb]) -> Vec<(usize, usize)> {
    let n = boxes.len();
    if n < 2 {
        return Vec::new();
    }
    let axis = widest_axis(boxes);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| {
        boxes[a].0[axis]
            .total_cmp(&boxes[b].0[axis])
            .then(a.cmp(&b))
    });
    let meets = |a: &Aabb, b: &Aabb| (0..3).all(|k| a.0[k] <= b.1[k] && b.0[k] <= a.1[k]);
    let mut open: Vec<usize> = Vec::new();
    let mut pairs = Vec::new();
    for &i in &order {
        let lo = boxes[i].0[axis];
        open.retain(|&j| boxes[j].1[axis] >= lo);
        for &j in &open {
            if meets(&boxes[i], &boxes[j]) {
                pairs.push((i.min(j), i.max(j)));
            }
        }
        open.push(i);
    }
    pairs.sort_unstable();
    pairs
}

/// The axis along which the boxes' centres spread most.
fn widest_axis(boxes: &[Aabb]) -> usize {
    let spread = |k: usize| {
        let (lo, hi) = boxes
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), b| {
                let c = 0.5 * (b.0[k] + b.1[k]);
                (lo.min(c), hi.max(c))
            });
        if hi >= lo {
            hi - lo
        } else {
            0.0
        }
    };
    (0..3)
        .max_by(|&a, &b| spread(a).total_cmp(&spread(b)))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sweep_finds_the_pairs_every_pair_comparison_finds() {
        // a 3D scatter of boxes of mixed sizes: compare with the quadratic definition
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let boxes: Vec<Aabb> = (0..400)
            .map(|_| {
                let c = [next() * 20.0, next() * 20.0, next() * 3.0];
                let h = [next() * 2.0, next() * 0.5, next()];
                (
                    std::array::from_fn(|k| c[k] - h[k]),
                    std::array::from_fn(|k| c[k] + h[k]),
                )
            })
            .collect();
        let mut every = Vec::new();
        for i in 0..boxes.len() {
            for j in i + 1..boxes.len() {
                let (a, b) = (&boxes[i], &boxes[j]);
                if (0..3).all(|k| a.0[k] <= b.1[k] && b.0[k] <= a.1[k]) {
                    every.push((i, j));
                }
            }
        }
        assert!(!every.is_empty());
        assert_eq!(meeting_pairs(&boxes), every);
        // touching counts; one box or none has no pairs
        let unit = |x: f64| ([x, 0.0, 0.0], [x + 1.0, 1.0, 1.0]);
        assert_eq!(meeting_pairs(&[unit(0.0), unit(1.0), unit(2.5)]), [(0, 1)]);
        assert!(meeting_pairs(&[unit(0.0)]).is_empty());
    }
}
