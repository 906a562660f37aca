//! Compensated summation and the fixed-order parallel reduction.
//!
//! Every sum over triangles is kept as an unevaluated pair `hi + lo` updated with
//! Knuth's TwoSum, so the rounding error of adding millions of terms is carried instead
//! of lost. Triangles are cut into chunks of [`CHUNK`] faces; the chunk sums are combined
//! in chunk order, so the result is the same bit for bit for any number of threads.

/// Faces per chunk of the reduction: large enough to amortise scheduling, small enough
/// to balance two to dozens of threads on meshes of 10⁴ faces and up.
pub const CHUNK: usize = 4096;

/// A reduction over fewer chunks than this runs on the calling thread: handing work to
/// another core costs 50–120 µs on a virtual machine whose idle cores sleep (measured
/// on this project's 2-vCPU Firecracker VM, see the README's speed section), more
/// than half of three chunks' work. The chunks, and so the bits, are the same.
pub const PARALLEL_CHUNKS: usize = 4;

/// Whether a pass over `faces` faces is worth handing to other threads (see
/// [`PARALLEL_CHUNKS`]): the one rule the reductions and the surface checks follow.
pub(crate) fn worth_sharing(faces: usize) -> bool {
    faces.div_ceil(CHUNK) >= PARALLEL_CHUNKS
}

/// An exact pair `hi + lo` with `|lo| ≤ ulp(hi)/2`, the running sum of a compensated
/// summation (a double-double number).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Sum2 {
    /// The leading part, the rounded value of the sum.
    pub hi: f64,
    /// The rounding error carried along.
    pub lo: f64,
}

#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    (s, err)
}

/// `a · b` as `(p, e)` with `p + e` exactly the product (Dekker's TwoProduct with
/// Veltkamp's split). Scalar: the reference the vector kernels are tested against.
#[inline(always)]
pub(crate) fn two_prod(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let p = a * b;
    let split = |x: f64| {
        let t = SPLIT * x;
        let hi = t - (t - x);
        (hi, x - hi)
    };
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// `a · (b × c)` as a double-double: the six triple products are formed exactly to
/// second order, so the result is right to ~1 ulp however much the terms cancel (thin
/// bodies far from the local origin, long slivers). Scalar: the reference the vector
/// kernels are tested against (`kernels::reference` forms it per lane).
#[cfg(test)]
pub(crate) fn det3_dd(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> Sum2 {
    let mut s = Sum2::default();
    let mut term = |x: f64, y: f64, z: f64| {
        let (p, pe) = two_prod(y, z);
        let (q, qe) = two_prod(x, p);
        s.add(q);
        s.lo += qe + x * pe;
    };
    term(a[0], b[1], c[2]);
    term(-a[0], b[2], c[1]);
    term(a[1], b[2], c[0]);
    term(-a[1], b[0], c[2]);
    term(a[2], b[0], c[1]);
    term(-a[2], b[1], c[0]);
    s.normalized()
}

impl Sum2 {
    /// Adds `d · x` for a double-double `d` (the product's own rounding is kept at the
    /// level of `x`'s precision).
    #[inline(always)]
    pub fn add_scaled(&mut self, d: Sum2, x: f64) {
        self.add(d.hi * x);
        self.lo += d.lo * x;
    }

    /// A pair holding exactly `x`.
    pub fn new(x: f64) -> Self {
        Sum2 { hi: x, lo: 0.0 }
    }

    /// Adds one term, carrying its rounding error.
    #[inline(always)]
    pub fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.hi, x);
        self.hi = s;
        self.lo += e;
    }

    /// Adds another compensated sum.
    #[inline(always)]
    pub fn merge(&mut self, other: Sum2) {
        let (s, e) = two_sum(self.hi, other.hi);
        self.hi = s;
        self.lo += e + other.lo;
    }

    /// The value, rounded once.
    #[inline]
    pub fn value(self) -> f64 {
        self.hi + self.lo
    }

    /// Renormalised so that `lo` is below half an ulp of `hi`.
    pub fn normalized(self) -> Self {
        let (hi, lo) = two_sum(self.hi, self.lo);
        Sum2 { hi, lo }
    }
}

/// `f(i, &mut items[i])` for every item, on all threads when the `parallel` feature is
/// on.
pub(crate) fn for_each_mut<T: Send>(items: &mut [T], f: impl Fn(usize, &mut T) + Sync + Send) {
    #[cfg(feature = "parallel")]
    if items.len() > 1 {
        use rayon::prelude::*;
        items.par_iter_mut().enumerate().for_each(|(i, t)| f(i, t));
        return;
    }
    // one item on the calling thread: a hand-off to the pool costs more than most
    // single pieces of work (see `PARALLEL_CHUNKS`)
    items.iter_mut().enumerate().for_each(|(i, t)| f(i, t));
}

/// `(0..n).map(f).collect()`, on all threads when the `parallel` feature is on (in
/// index order either way).
pub(crate) fn map_range<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync + Send) -> Vec<T> {
    #[cfg(feature = "parallel")]
    if n > 1 {
        use rayon::prelude::*;
        return (0..n).into_par_iter().map(f).collect();
    }
    // nothing to share: on the calling thread (see `for_each_mut`)
    (0..n).map(f).collect()
}

/// Threads the parallel loops run on (1 without the `parallel` feature).
pub(crate) fn threads() -> usize {
    #[cfg(feature = "parallel")]
    return rayon::current_num_threads();
    #[cfg(not(feature = "parallel"))]
    1
}

/// Sums `kernel(range)` over fixed chunks of `0..n` and merges the partial results in
/// chunk order: deterministic for any thread count.
pub fn reduce_chunks<T, K, M>(n: usize, zero: T, kernel: K, merge: M) -> T
where
    T: Send + Clone,
    K: Fn(std::ops::Range<usize>) -> T + Sync + Send,
    M: Fn(&mut T, T),
{
    let chunks = n.div_ceil(CHUNK);
    let range = |c: usize| c * CHUNK..((c + 1) * CHUNK).min(n);
    #[cfg(feature = "parallel")]
    let parts: Vec<T> = {
        use rayon::prelude::*;
        if worth_sharing(n) {
            (0..chunks)
                .into_par_iter()
                .map(|c| kernel(range(c)))
                .collect()
        } else {
            (0..chunks).map(|c| kernel(range(c))).collect()
        }
    };
    #[cfg(not(feature = "parallel"))]
    let parts: Vec<T> = (0..chunks).map(|c| kernel(range(c))).collect();
    let mut total = zero;
    for p in parts {
        merge(&mut total, p);
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_prod_and_det_are_exact_where_plain_arithmetic_is_not() {
        let (p, e) = two_prod(1.0 + f64::EPSILON, 1.0 - f64::EPSILON);
        assert_eq!((p, e), (1.0, -f64::EPSILON * f64::EPSILON));
        // a nearly flat tetrahedron: the plain determinant loses every digit
        let a = [1e8, 1.0, 0.5];
        let b = [1e8 + 1.0, 1.0, 0.5];
        let c = [1e8, 2.0, 0.5 + 2f64.powi(-30)];
        let d = det3_dd(a, b, c);
        // b = a + u, c = a + v with u = (1, 0, 0), v = (0, 1, 2^-30), so
        // a·(b×c) = a·(u×v) = a·(0, −2^-30, 1) = 0.5 − 2^-30 exactly
        assert_eq!(d.value(), 0.5 - 2f64.powi(-30));
        let plain = a[0] * (b[1] * c[2] - b[2] * c[1])
            + a[1] * (b[2] * c[0] - b[0] * c[2])
            + a[2] * (b[0] * c[1] - b[1] * c[0]);
        assert_ne!(plain, 0.5 - 2f64.powi(-30));
    }

    #[test]
    fn carries_what_plain_summation_loses() {
        // 1 + 1e-16 added 10⁶ times: plain f64 summation returns exactly 1.
        let mut s = Sum2::new(1.0);
        let mut plain = 1.0f64;
        for _ in 0..1_000_000 {
            s.add(1e-16);
            plain += 1e-16;
        }
        assert_eq!(plain, 1.0);
        assert!((s.value() - (1.0 + 1e-10)).abs() < 1e-22);
    }

    #[test]
    fn chunked_reduction_is_in_order() {
        let n = 3 * CHUNK + 17;
        let got = reduce_chunks(n, Vec::new(), |r| vec![r.start], |acc, v| acc.extend(v));
        assert_eq!(got, vec![0, CHUNK, 2 * CHUNK, 3 * CHUNK]);
    }
}

// Double-double products and quotients, for the few operations done once per mesh
// (shifting moments to the centroid) where a plain product would round away the
// digits the compensated sums kept. Accurate to ~2⁻¹⁰⁴ relative.
impl std::ops::Mul for Sum2 {
    type Output = Sum2;
    fn mul(self, other: Sum2) -> Sum2 {
        let p = self.hi * other.hi;
        let e = self.hi.mul_add(other.hi, -p);
        let lo = e + (self.hi * other.lo + self.lo * other.hi);
        Sum2 { hi: p, lo }.normalized()
    }
}

impl std::ops::Div for Sum2 {
    type Output = Sum2;
    fn div(self, other: Sum2) -> Sum2 {
        let q1 = self.hi / other.hi;
        let r = self - other.mul_f64(q1);
        let q2 = r.hi / other.hi;
        let r = r - other.mul_f64(q2);
        let q3 = r.hi / other.hi;
        let mut q = Sum2::new(q1);
        q.add(q2);
        q.add(q3);
        q.normalized()
    }
}

impl std::ops::Sub for Sum2 {
    type Output = Sum2;
    fn sub(self, other: Sum2) -> Sum2 {
        let mut s = self;
        s.merge(-other);
        s.normalized()
    }
}

impl std::ops::Neg for Sum2 {
    type Output = Sum2;
    fn neg(self) -> Sum2 {
        Sum2 {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sum2 {
    /// `self × x` for a plain float.
    pub fn mul_f64(self, x: f64) -> Sum2 {
        self * Sum2::new(x)
    }
}

#[cfg(test)]
mod dd_tests {
    use super::*;

    #[test]
    fn division_is_double_double_accurate() {
        let third = Sum2::new(1.0) / Sum2::new(3.0);
        let back = third.mul_f64(3.0);
        assert!((back.hi - 1.0).abs() + back.lo.abs() < 1e-30, "{back:?}");
        // 0.1 is not a float: (0.1 as f64) × 10 ≠ 1 exactly, and the pair shows by how much.
        let p = Sum2::new(0.1).mul_f64(10.0);
        assert_eq!(p.hi, 1.0);
        assert_eq!(p.lo, 5.551115123125783e-17);
    }
}
