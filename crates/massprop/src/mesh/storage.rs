//! How a file stored its coordinates, and the uncertainty that leaves on each: the
//! input precision the sensitivity of the results is measured against.
//!
//! A binary STL or a glTF stores float32, so each coordinate read is only known to half
//! a float32 ulp; a text format stores the digits it printed. Text exporters print either
//! a fixed number of decimals (`%.6f`) or of significant digits (`%g`); both grids are
//! found from the shortest round-trip form of every value (the file's trailing zeros are
//! gone, but some value uses every digit), and each coordinate takes the coarser of the
//! two half-spacings, which is the exporter's for either kind of file.

/// How the coordinates were stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Storage {
    /// IEEE single precision (binary STL, glTF, binary PLY `float`).
    Float32,
    /// IEEE double precision (binary PLY `double`, arrays).
    Float64,
    /// Printed digits (OBJ, ASCII STL and PLY, OFF, 3MF, COLLADA).
    Text,
}

impl Storage {
    /// The name used by the API and the command line: `float32`, `float64`, `text`.
    pub fn name(self) -> &'static str {
        match self {
            Storage::Float32 => "float32",
            Storage::Float64 => "float64",
            Storage::Text => "text",
        }
    }

    /// The storage a name gives (see [`Storage::name`]).
    pub fn parse(name: &str) -> Option<Storage> {
        Some(match name {
            "float32" => Storage::Float32,
            "float64" => Storage::Float64,
            "text" => Storage::Text,
            _ => return None,
        })
    }
}

/// Half the spacing of the grid each coordinate was stored on (`L`): how far the value
/// read can be from the one the file's author had.
///
/// ```
/// use massprop::mesh::storage::{coordinate_precision, Storage};
/// // a %.3f file: every value on a 0.001 grid, whatever its size
/// let d = coordinate_precision(&[1.5, 12.125, 0.25], Storage::Text);
/// assert!(d.iter().all(|x| (x - 0.0005).abs() < 1e-18));
/// // float32: half a float32 ulp (2⁻²³ at 1, so 2⁻²⁴)
/// assert_eq!(coordinate_precision(&[1.0], Storage::Float32), [2f64.powi(-24)]);
/// ```
pub fn coordinate_precision(vertices: &[f64], storage: Storage) -> Vec<f64> {
    match storage {
        Storage::Float32 => vertices.iter().map(|&x| half_ulp_f32(x)).collect(),
        Storage::Float64 => vertices.iter().map(|&x| half_ulp_f64(x)).collect(),
        Storage::Text => text_precision(vertices),
    }
}

fn half_ulp_f32(x: f64) -> f64 {
    let f = (x as f32).abs();
    if f.is_finite() {
        0.5 * (f.next_up() - f) as f64
    } else {
        f64::INFINITY
    }
}

fn half_ulp_f64(x: f64) -> f64 {
    let a = x.abs();
    0.5 * (a.next_up() - a)
}

/// The decimal exponent of the first and of the last significant digit of `x` in its
/// shortest round-trip form (`None` for zero).
fn digits(x: f64) -> Option<(i32, i32)> {
    if x == 0.0 || !x.is_finite() {
        return None;
    }
    let s = format!("{:e}", x.abs());
    let (mantissa, exp) = s.split_once('e')?;
    let exp: i32 = exp.parse().ok()?;
    let count = mantissa.chars().filter(char::is_ascii_digit).count() as i32;
    Some((exp, exp - (count - 1)))
}

fn text_precision(vertices: &[f64]) -> Vec<f64> {
    let d: Vec<Option<(i32, i32)>> = vertices.iter().map(|&x| digits(x)).collect();
    // the finest last digit (fixed decimals) and the most significant digits (%g)
    let finest = d.iter().flatten().map(|&(_, last)| last).min().unwrap_or(0);
    let most = d
        .iter()
        .flatten()
        .map(|&(first, last)| first - last + 1)
        .max()
        .unwrap_or(1);
    let fixed = 0.5 * 10f64.powi(finest);
    d.iter()
        .map(|x| match x {
            Some((first, _)) => fixed.max(0.5 * 10f64.powi(first - most + 1)),
            None => fixed,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits_files_keep_the_grid_of_each_magnitude() {
        // %g with 4 significant digits: 1234 is known to 0.5, 0.001234 to 5e-7
        let d = coordinate_precision(&[1234.0, 0.001234, 12.5], Storage::Text);
        assert!((d[0] - 0.5).abs() < 1e-15);
        assert!((d[1] - 5e-7).abs() < 1e-21);
        assert!((d[2] - 0.005).abs() < 1e-17);
    }

    #[test]
    fn full_precision_text_is_known_to_the_double() {
        let x = 0.1f64 + 0.2; // 0.30000000000000004: 17 digits
        let d = coordinate_precision(&[x, 1.0 / 3.0], Storage::Text);
        assert!(d[0] <= 1e-16 && d[0] > 0.0);
    }

    #[test]
    fn zero_and_float64() {
        assert_eq!(
            coordinate_precision(&[0.0, 0.5], Storage::Text),
            [0.05, 0.05]
        );
        assert_eq!(
            coordinate_precision(&[1.0], Storage::Float64),
            [f64::EPSILON / 2.0]
        );
    }
}
