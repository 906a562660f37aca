//! Numbers as the text outputs write them, once for every front end: the shortest text
//! that reads back as the same double (in Python's `repr` layout, which the robot
//! descriptions have always used), and a fixed number of significant digits (C's `%g`).
//!
//! ```
//! use massprop::numeric::decimal::{exact, significant};
//! assert_eq!(exact(0.1), "0.1");
//! assert_eq!(exact(1e-5), "1e-05");
//! assert_eq!(exact(-0.0), "0.0");
//! assert_eq!(exact(1e16), "1e+16");
//! assert_eq!(significant(2.0 / 3.0, 9), "0.666666667");
//! ```

/// The shortest text that reads back as `x` (no `-0`): fixed notation for decimal
/// exponents −4 to 15, else `d.ddde±XX`, as Python's `repr`.
pub fn exact(x: f64) -> String {
    if x == 0.0 {
        return "0.0".into();
    }
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    // `{:e}` without a precision gives the shortest digits that round-trip
    let sci = format!("{:e}", x.abs());
    let (mantissa, exp) = sci.split_once('e').expect("an exponent");
    let e: i32 = exp.parse().expect("a whole exponent");
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    let sign = if x < 0.0 { "-" } else { "" };
    if !(-4..16).contains(&e) {
        let frac = if digits.len() > 1 {
            format!("{}.{}", &digits[..1], &digits[1..])
        } else {
            digits
        };
        let esign = if e < 0 { '-' } else { '+' };
        return format!("{sign}{frac}e{esign}{:02}", e.abs());
    }
    if e < 0 {
        return format!("{sign}0.{}{digits}", "0".repeat((-e - 1) as usize));
    }
    let point = (e + 1) as usize;
    let whole = if digits.len() >= point {
        digits[..point].to_string()
    } else {
        format!("{digits:0<point$}")
    };
    let rest = digits.get(point..).unwrap_or("");
    format!("{sign}{whole}.{}", if rest.is_empty() { "0" } else { rest })
}

/// `x` to `digits` significant digits, trailing zeros dropped, in exponent form
/// (`1.5e-07`) when the exponent is below −4 or at least `digits`: C's and Python's
/// `%.{digits}g`.
pub fn significant(x: f64, digits: usize) -> String {
    let digits = digits.max(1);
    if !x.is_finite() {
        return exact(x);
    }
    if x == 0.0 {
        return if x.is_sign_negative() { "-0" } else { "0" }.into();
    }
    let sci = format!("{:.*e}", digits - 1, x);
    let (mantissa, exp) = sci.split_once('e').expect("an exponent");
    let e: i32 = exp.parse().expect("a whole exponent");
    if e < -4 || e >= digits as i32 {
        let esign = if e < 0 { '-' } else { '+' };
        return format!("{}e{esign}{:02}", trim_zeros(mantissa), e.abs());
    }
    let decimals = (digits as i32 - 1 - e) as usize;
    trim_zeros(&format!("{x:.decimals$}")).to_string()
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_matches_pythons_repr() {
        // the strings Python 3 prints for these doubles
        let cases = [
            (1.0, "1.0"),
            (-2.5, "-2.5"),
            (123456789012345.0, "123456789012345.0"),
            (1234567890123456.0, "1234567890123456.0"),
            (1e16, "1e+16"),
            (1.5e16, "1.5e+16"),
            (0.0001, "0.0001"),
            (0.00012, "0.00012"),
            (1.2e-5, "1.2e-05"),
            (1e-300, "1e-300"),
            (1.0 / 3.0, "0.3333333333333333"),
            (7850.0, "7850.0"),
            (5e-324, "5e-324"),
            (f64::MAX, "1.7976931348623157e+308"),
        ];
        for (x, want) in cases {
            assert_eq!(exact(x), want);
            assert_eq!(exact(x).parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn significant_matches_printf() {
        let cases = [
            (0.5, 9, "0.5"),
            (1234567890.0, 9, "1.23456789e+09"),
            (123456789.0, 9, "123456789"),
            (0.0001, 9, "0.0001"),
            (0.00001234, 9, "1.234e-05"),
            (7850.0, 9, "7850"),
            (-1.0 / 3.0, 3, "-0.333"),
            (999999999.5, 9, "1e+09"),
            (0.0, 9, "0"),
        ];
        for (x, d, want) in cases {
            assert_eq!(significant(x, d), want, "{x} %.{d}g");
        }
    }
}
