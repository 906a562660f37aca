//! The instruction sets the integration kernel is compiled for, chosen at run time.
//!
//! The kernel is written once over `LANES`-wide vectors of `f64` and compiled three
//! times: for baseline x86-64 (SSE2) or any other target, for AVX2 with FMA, and for
//! AVX-512. AVX2+FMA is taken when the CPU has it, else the portable path, unless
//! `MASSPROP_ISA` names another (`portable`, `avx2`, `avx512`). AVX-512 is opt-in:
//! on the Sapphire Rapids machine the benchmarks ran on it was 1.3–1.4× slower than
//! AVX2. The kernel is bound by its floating-point operations, and that is what a core
//! with one 512-bit FMA unit gives: 8 lanes at one instruction per cycle against 4 lanes
//! at up to three. So it is there to be measured, not assumed.
//!
//! The kernels run the `LANES` lanes as slices of the path's native width (`V<W>`), so
//! that one slice's working set fits the registers.
//!
//! Every path assigns the same triangles to the same lanes and does the same IEEE
//! operations in the same order. FMA is used only where it forms the exact error of a
//! product, which Dekker's portable TwoProduct also forms exactly, so **all paths give
//! the same bits**.

use std::sync::OnceLock;

/// Triangles integrated side by side, one per lane, on every path (so the lane
/// assignment, and with it every rounding, is the same everywhere).
pub(crate) const LANES: usize = 8;

/// A code path of the integration kernel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Isa {
    /// Baseline code for any CPU (SSE2 on x86-64, NEON on aarch64).
    Portable,
    /// x86-64 with AVX2 and FMA (Haswell, Zen and later).
    Avx2Fma,
    /// x86-64 with AVX-512F (Skylake-SP, Ice Lake, Zen 4 and later).
    Avx512,
}

impl Isa {
    /// The path's name, as `MASSPROP_ISA` spells it.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Portable => "portable",
            Isa::Avx2Fma => "avx2",
            Isa::Avx512 => "avx512",
        }
    }

    /// Whether this CPU can run the path.
    pub fn is_supported(self) -> bool {
        match self {
            Isa::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2Fma => {
                std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma")
            }
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => {
                Isa::Avx2Fma.is_supported() && std::arch::is_x86_feature_detected!("avx512f")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// This path if the CPU can run it, else the portable one: what a kernel runs, so
    /// that an unsupported path is never entered.
    pub fn or_portable(self) -> Isa {
        if self.is_supported() {
            self
        } else {
            Isa::Portable
        }
    }

    /// Every path this CPU can run, narrowest first.
    pub fn supported() -> Vec<Isa> {
        [Isa::Portable, Isa::Avx2Fma, Isa::Avx512]
            .into_iter()
            .filter(|i| i.is_supported())
            .collect()
    }

    /// The path taken when `MASSPROP_ISA` does not name one: AVX2+FMA when supported.
    pub fn preferred() -> Isa {
        if Isa::Avx2Fma.is_supported() {
            Isa::Avx2Fma
        } else {
            Isa::Portable
        }
    }

    /// The path in use: `MASSPROP_ISA` when it names a supported path, otherwise
    /// [`Isa::preferred`]. Decided once per process.
    pub fn active() -> Isa {
        static ACTIVE: OnceLock<Isa> = OnceLock::new();
        *ACTIVE.get_or_init(|| {
            let asked = std::env::var("MASSPROP_ISA").ok();
            Isa::supported()
                .into_iter()
                .find(|i| asked.as_deref().map(str::trim) == Some(i.name()))
                .unwrap_or_else(Isa::preferred)
        })
    }
}

/// `LANES` doubles operated on lane by lane; inside a function compiled for AVX2 or
/// AVX-512 the loops become single vector instructions.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub(crate) struct V<const N: usize = LANES>(pub [f64; N]);

impl<const N: usize> Default for V<N> {
    #[inline(always)]
    fn default() -> Self {
        V([0.0; N])
    }
}

/// Defines `$name(isa, args...)`, which runs one body compiled for the instruction set
/// `isa` names: AVX-512, AVX2 with FMA (both x86-64, with their target features
/// enabled) or the portable baseline. Each kernel writes its paths once, here.
///
/// The caller passes only a path [`Isa::is_supported`] says the CPU has (as
/// [`Isa::active`] and [`Isa::supported`] do): that is what makes the calls of the
/// target-feature functions sound.
macro_rules! dispatch {
    (
        $(#[$meta:meta])*
        fn $name:ident<$I:ident: FaceIndex>($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty {
            avx512 => $avx512:expr,
            avx2 => $avx2:expr,
            portable => $portable:expr $(,)?
        }
    ) => {
        $(#[$meta])*
        fn $name<$I: FaceIndex>(isa: $crate::kernels::simd::Isa, $($arg: $ty),*) -> $ret {
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f,avx2,fma")]
            fn avx512<$I: FaceIndex>($($arg: $ty),*) -> $ret {
                $avx512
            }
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            fn avx2<$I: FaceIndex>($($arg: $ty),*) -> $ret {
                $avx2
            }
            fn portable<$I: FaceIndex>($($arg: $ty),*) -> $ret {
                $portable
            }
            match isa {
                // SAFETY: callers pass only a path the CPU supports (see the macro's doc).
                #[cfg(target_arch = "x86_64")]
                $crate::kernels::simd::Isa::Avx512 => unsafe { avx512($($arg),*) },
                #[cfg(target_arch = "x86_64")]
                $crate::kernels::simd::Isa::Avx2Fma => unsafe { avx2($($arg),*) },
                _ => portable($($arg),*),
            }
        }
    };
}
pub(crate) use dispatch;

macro_rules! lanewise {
    ($trait:ident, $fn:ident, $op:tt) => {
        impl<const N: usize> std::ops::$trait for V<N> {
            type Output = V<N>;
            #[inline(always)]
            fn $fn(self, o: V<N>) -> V<N> {
                let mut r = self;
                for l in 0..N {
                    r.0[l] = self.0[l] $op o.0[l];
                }
                r
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);

impl<const N: usize> std::ops::Neg for V<N> {
    type Output = V<N>;
    #[inline(always)]
    fn neg(self) -> V<N> {
        let mut r = self;
        for l in 0..N {
            r.0[l] = -self.0[l];
        }
        r
    }
}

impl<const N: usize> V<N> {
    /// Every lane set to `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> V<N> {
        V([x; N])
    }

    /// Lane-wise absolute value.
    #[inline(always)]
    pub fn abs(self) -> V<N> {
        let mut r = self;
        for l in 0..N {
            r.0[l] = self.0[l].abs();
        }
        r
    }

    /// Lane-wise square root.
    #[inline(always)]
    pub fn sqrt(self) -> V<N> {
        let mut r = self;
        for l in 0..N {
            r.0[l] = self.0[l].sqrt();
        }
        r
    }
}

/// `(s, e)` with `s + e = a + b` exactly (Knuth's TwoSum, no branch).
#[inline(always)]
pub(crate) fn two_sum<const N: usize>(a: V<N>, b: V<N>) -> (V<N>, V<N>) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// How the exact product error is formed; both give the same bits (for products
/// whose error is not below the smallest normal double, about 2e-308).
pub(crate) trait Products {
    /// `(p, e)` with `p = fl(a·b)` and `p + e = a·b` exactly.
    fn two_prod<const N: usize>(a: V<N>, b: V<N>) -> (V<N>, V<N>);
}

/// Dekker's TwoProduct with Veltkamp's split: plain multiplies and adds.
pub(crate) struct Dekker;

/// Veltkamp's split: `x = hi + lo` with both halves 26 bits wide.
#[inline(always)]
fn split<const N: usize>(x: V<N>) -> (V<N>, V<N>) {
    let t = V::splat(134_217_729.0) * x; // 2^27 + 1
    let hi = t - (t - x);
    (hi, x - hi)
}

impl Products for Dekker {
    #[inline(always)]
    fn two_prod<const N: usize>(a: V<N>, b: V<N>) -> (V<N>, V<N>) {
        let p = a * b;
        let (ah, al) = split(a);
        let (bh, bl) = split(b);
        (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
    }
}

/// The error of the product read off one fused multiply-add. Only for code compiled
/// with FMA (otherwise `mul_add` is a slow library call).
#[cfg_attr(
    not(any(target_arch = "x86_64", target_arch = "aarch64")),
    allow(dead_code)
)]
pub(crate) struct Fused;

impl Products for Fused {
    #[inline(always)]
    fn two_prod<const N: usize>(a: V<N>, b: V<N>) -> (V<N>, V<N>) {
        let p = a * b;
        let mut e = p;
        for l in 0..N {
            e.0[l] = a.0[l].mul_add(b.0[l], -p.0[l]);
        }
        (p, e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_product_errors_are_exact_and_equal() {
        let a = V([1.0 + f64::EPSILON, 3.1, -7e10, 1e-30, 0.1, 2.5, -0.0, 1e150]);
        let b = V([
            1.0 - f64::EPSILON,
            1.0 / 3.0,
            1.7e-3,
            3.0,
            0.1,
            4.0,
            5.0,
            1e140,
        ]);
        let (p, e) = Dekker::two_prod(a, b);
        let (q, f) = Fused::two_prod(a, b);
        assert_eq!(p, q);
        assert_eq!(e.0[0], -f64::EPSILON * f64::EPSILON);
        assert_eq!(e.0[5], 0.0); // 2.5 × 4 is exact
        for l in 0..LANES {
            assert_eq!(e.0[l].to_bits(), f.0[l].to_bits(), "lane {l}");
        }
    }

    #[test]
    fn the_active_path_is_supported() {
        assert!(Isa::active().is_supported());
        assert_eq!(Isa::supported()[0], Isa::Portable);
    }
}
