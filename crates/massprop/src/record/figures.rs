//! Numbers as a person reads them in a table: a block of figures (a vector, a tensor,
//! one quantity) shares one notation, so its columns line up and never mix
//! `0.000005709` with `7.18e-10`. A block whose largest figure is between 10⁻⁴ and 10⁹
//! is written in fixed decimals; any other takes a common power of ten, a multiple of 3
//! (`×10⁻⁶`), shown beside the unit. Each figure keeps a number of significant digits
//! (on the block's largest figure, so the block shares its decimals), or, with an
//! uncertainty, the digits up to the first one the uncertainty can change.
//!
//! ```
//! use massprop::record::figures::{block, Digits};
//! let b = block(&[1.25, -0.5, 1e-20], &Digits::Significant(4));
//! assert_eq!(b.figures, ["1.250", "-0.500", "0.000"]);
//! assert_eq!(b.exponent, 0);
//! let b = block(&[1.45708e-5, 4.4974e-6], &Digits::Significant(4));
//! assert_eq!((b.figures[0].as_str(), b.exponent), ("14.57", -6));
//! ```

/// How many digits each figure keeps.
#[derive(Debug, Clone, PartialEq)]
pub enum Digits {
    /// This many significant digits on the block's largest figure.
    Significant(usize),
    /// Each figure to the decimal place of its uncertainty (same order as the figures;
    /// zero or NaN: the default digits; infinite, as a repeated moment's axes: nothing
    /// after the point, since not even the first digit is sure).
    Meaningful(Vec<f64>),
}

/// The digits a table shows by default: as many as CAD systems print (every digit is
/// in the JSON).
pub const DEFAULT_DIGITS: usize = 6;

/// A block's figures, written in one notation: each `figure × 10^exponent` is the value.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// The figures as text (no padding; `-0` is written `0`).
    pub figures: Vec<String>,
    /// The common power of ten (0 for fixed decimals).
    pub exponent: i32,
}

impl Block {
    /// The power of ten as a person reads it beside a unit: `×10⁻⁶` (`x1e-6` in ASCII),
    /// empty for none.
    pub fn scale(&self, unicode: bool) -> String {
        if self.exponent == 0 {
            return String::new();
        }
        if !unicode {
            return format!("x1e{}", self.exponent);
        }
        let sup: String = self
            .exponent
            .to_string()
            .chars()
            .map(|c| match c {
                '-' => '⁻',
                d => "⁰¹²³⁴⁵⁶⁷⁸⁹"
                    .chars()
                    .nth(d.to_digit(10).unwrap_or(0) as usize)
                    .unwrap_or('?'),
            })
            .collect();
        format!("×10{sup}")
    }

    /// Each figure as a number a spreadsheet reads, the power of ten folded in
    /// (`14.5708e-6`).
    pub fn plain(&self) -> Vec<String> {
        self.figures
            .iter()
            .map(|f| {
                if self.exponent == 0 || f == "0" {
                    f.clone()
                } else {
                    format!("{f}e{}", self.exponent)
                }
            })
            .collect()
    }
}

/// The figures of `values` in one notation (see the module's doc).
pub fn block(values: &[f64], digits: &Digits) -> Block {
    block_at_scale(values, digits, 0.0)
}

/// As [`block`], the notation and the decimals chosen as if the largest figure were at
/// least `reference`: a centre of mass a rounding error from the origin is `0.0000` on
/// the scale of the body, not `2.55 ×10⁻³³`.
pub fn block_at_scale(values: &[f64], digits: &Digits, reference: f64) -> Block {
    let largest = values
        .iter()
        .filter(|x| x.is_finite())
        .fold(reference.abs(), |m, x| m.max(x.abs()));
    let exponent = if largest == 0.0 || (1e-4..1e9).contains(&largest) {
        0
    } else {
        3 * (libm::log10(largest).floor() as i32).div_euclid(3)
    };
    // exact, and the same bits natively and in WebAssembly
    let scale: f64 = format!("1e{exponent}").parse().unwrap_or(1.0);
    let top = if largest > 0.0 {
        libm::log10(largest / scale).floor() as i32
    } else {
        0
    };
    let default = |n: usize| (n as i32 - 1 - top).clamp(0, 17) as usize;
    let figures = values
        .iter()
        .enumerate()
        .map(|(k, &x)| {
            if !x.is_finite() {
                // NaN: a figure the record does not have (a shell part's volume)
                return if x.is_nan() {
                    "n/a"
                } else if x > 0.0 {
                    "inf"
                } else {
                    "-inf"
                }
                .into();
            }
            let decimals = match digits {
                Digits::Significant(n) => default(*n),
                Digits::Meaningful(u) => match u.get(k) {
                    Some(&u) if u == f64::INFINITY => 0,
                    Some(&u) if u > 0.0 && u.is_finite() => {
                        (-libm::log10(u / scale).floor() as i32).clamp(0, 17) as usize
                    }
                    _ => default(DEFAULT_DIGITS),
                },
            };
            let text = format!("{:.*}", decimals, x / scale);
            // a figure that rounds to zero is written without its sign
            if text
                .trim_start_matches('-')
                .chars()
                .all(|c| c == '0' || c == '.')
            {
                text.trim_start_matches('-').to_string()
            } else {
                text
            }
        })
        .collect();
    Block { figures, exponent }
}

/// `figure` without the zeros that end its fraction (`0.00785000` → `0.00785`,
/// `6000.00` → `6000`): for a figure shown to a number of significant digits, not to
/// the place of its uncertainty, where trailing zeros are digits too.
pub fn trimmed(figure: &str) -> String {
    if !figure.contains('.') {
        return figure.into();
    }
    figure
        .trim_end_matches('0')
        .trim_end_matches('.')
        .to_string()
}

/// `figures` padded so that their decimal points line up: the whole parts right-aligned,
/// the fractions left-aligned.
pub fn aligned(figures: &[String]) -> Vec<String> {
    let split = |f: &str| match f.find('.') {
        Some(i) => (f[..i].to_string(), f[i..].to_string()),
        None => (f.to_string(), String::new()),
    };
    let parts: Vec<(String, String)> = figures.iter().map(|f| split(f)).collect();
    let whole = parts
        .iter()
        .map(|(w, _)| w.chars().count())
        .max()
        .unwrap_or(0);
    let frac = parts
        .iter()
        .map(|(_, f)| f.chars().count())
        .max()
        .unwrap_or(0);
    parts
        .iter()
        .map(|(w, f)| format!("{w:>whole$}{f:<frac$}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_block_shares_its_decimals_and_its_power_of_ten() {
        let b = block(&[14570.8191288, 0.0, -4497.39583], &Digits::Significant(6));
        assert_eq!(b.figures, ["14570.8", "0.0", "-4497.4"]);
        assert_eq!(b.exponent, 0);
        // SI for a millimetre part: a common ×10⁻¹², never a mix of notations
        let b = block(
            &[1.45708191288e-11, 4.497e-12, 0.0],
            &Digits::Significant(6),
        );
        assert_eq!(b.figures, ["14.5708", "4.4970", "0.0000"]);
        assert_eq!((b.exponent, b.scale(true).as_str()), (-12, "×10⁻¹²"));
        assert_eq!(b.scale(false), "x1e-12");
        assert_eq!(b.plain()[0], "14.5708e-12");
        let b = block(&[2.5e10], &Digits::Significant(3));
        assert_eq!((b.figures[0].as_str(), b.exponent), ("25.0", 9));
    }

    #[test]
    fn each_figure_stops_at_the_digit_its_uncertainty_can_change() {
        let b = block(&[1.23456789, 0.5], &Digits::Meaningful(vec![0.002, 0.0]));
        assert_eq!(b.figures, ["1.235", "0.50000"]);
        // an axis of a repeated moment: not even its first digit is sure
        let b = block(&[-0.99, 0.1], &Digits::Meaningful(vec![f64::INFINITY; 2]));
        assert_eq!(b.figures, ["-1", "0"]);
        let b = block(&[-0.0001], &Digits::Significant(3));
        assert_eq!(b.figures, ["-0.000100"]);
        let b = block(&[-1e-30, 1.0], &Digits::Significant(3));
        assert_eq!(b.figures, ["0.00", "1.00"]);
    }

    #[test]
    fn a_reference_scale_makes_rounding_noise_zero() {
        let b = block_at_scale(&[2.55e-33, 0.0, 1e-35], &Digits::Significant(6), 25.0);
        assert_eq!((b.figures[0].as_str(), b.exponent), ("0.0000", 0));
        assert_eq!(trimmed("0.00785000"), "0.00785");
        assert_eq!(trimmed("6000.00"), "6000");
        assert_eq!(trimmed("6000"), "6000");
    }

    #[test]
    fn aligned_figures_line_up_at_the_point() {
        let a = aligned(&["5500".into(), "0.00785".into(), "43.175".into()]);
        assert_eq!(a, ["5500      ", "   0.00785", "  43.175  "]);
    }
}
