//! Graded ordering of the monomials `x^p y^q z^r`, `p + q + r ≤ N`.
//!
//! Degree by degree; within a degree `p` descending, then `q` descending:
//! `1, x, y, z, x², xy, xz, y², yz, z², x³, ...`. This is the order of every moment
//! array of the crate and of the Python and JSON outputs.

/// Number of monomials of degree at most `order`: `(N+1)(N+2)(N+3)/6`.
pub const fn count(order: usize) -> usize {
    (order + 1) * (order + 2) * (order + 3) / 6
}

/// Index of the first monomial of degree `n`.
pub const fn degree_start(n: usize) -> usize {
    n * (n + 1) * (n + 2) / 6
}

/// Index of `x^p y^q z^r` in the graded order.
pub const fn index(p: usize, q: usize, r: usize) -> usize {
    let n = p + q + r;
    let k = n - p;
    degree_start(n) + k * (k + 1) / 2 + (k - q)
}

/// All exponents `(p, q, r)` of degree at most `order`, in graded order.
pub fn exponents(order: usize) -> Vec<[usize; 3]> {
    let mut out = Vec::with_capacity(count(order));
    for n in 0..=order {
        for p in (0..=n).rev() {
            for q in (0..=n - p).rev() {
                out.push([p, q, n - p - q]);
            }
        }
    }
    out
}

/// `k!` as a float (exact up to 22!).
pub fn factorial(k: usize) -> f64 {
    (1..=k).map(|i| i as f64).product()
}

/// Binomial coefficient as a float (exact while it fits in 53 bits).
pub fn binomial(n: usize, k: usize) -> f64 {
    let mut c = 1.0;
    for i in 0..k {
        c = c * (n - i) as f64 / (i + 1) as f64;
    }
    c.round()
}

/// The monomials up to a degree, in graded order. (The kernel walks them by the group
/// structure of the graded order itself, see `general.rs`, so no index tables are kept.)
#[derive(Debug, Clone)]
pub struct Table {
    /// Highest degree.
    pub order: usize,
    /// Exponents of every monomial, graded order.
    pub exps: Vec<[usize; 3]>,
    /// The multinomial coefficient `|α|! / α!` of every monomial, graded order: its
    /// coefficient in `(a·t)^|α|` is that times `a^α`.
    pub multinomials: Vec<f64>,
}

impl Table {
    /// The monomials up to `order`.
    pub fn new(order: usize) -> Self {
        let exps = exponents(order);
        let multinomials = exps
            .iter()
            .map(|&[x, y, z]| binomial(x + y + z, x) * binomial(y + z, y))
            .collect();
        Table {
            order,
            exps,
            multinomials,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_matches_enumeration() {
        for (i, e) in exponents(9).iter().enumerate() {
            assert_eq!(index(e[0], e[1], e[2]), i);
        }
        assert_eq!(exponents(9).len(), count(9));
        assert_eq!(index(0, 0, 1), 3);
        assert_eq!(index(1, 1, 1), 14);
    }

    #[test]
    fn binomials_and_factorials() {
        assert_eq!(binomial(12, 6), 924.0);
        assert_eq!(factorial(15), 1_307_674_368_000.0);
    }

    #[test]
    fn multinomials_are_the_coefficients_of_a_power_of_a_sum() {
        // (x + y + z)^n at x = y = z = 1 is 3^n: the coefficients of a degree sum to it
        let t = Table::new(10);
        for n in 0..=10 {
            let sum: f64 = (degree_start(n)..degree_start(n + 1))
                .map(|i| t.multinomials[i])
                .sum();
            assert_eq!(sum, 3f64.powi(n as i32), "degree {n}");
        }
        assert_eq!(t.multinomials[index(2, 3, 4)], 1260.0); // 9! / (2! 3! 4!)
    }
}
