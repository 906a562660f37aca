//! The transform kit of the node tree: column-vector affine maps `p' = m · [p 1]` as
//! three rows of four, composed in document order.

/// A column-vector affine transform: `p' = m · [p 1]`, rows of four.
pub(super) type Affine = [[f64; 4]; 3];

pub(super) const IDENTITY: Affine = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];

/// `<rotate>`: axis x y z, angle in degrees.
pub(super) fn rotation([x, y, z, degrees]: [f64; 4]) -> Result<Affine, String> {
    let n = (x * x + y * y + z * z).sqrt();
    if n == 0.0 {
        if degrees == 0.0 {
            return Ok(IDENTITY);
        }
        return Err("<rotate> about a zero axis".into());
    }
    let (x, y, z) = (x / n, y / n, z / n);
    let (s, c) = libm::sincos(degrees.to_radians());
    let t = 1.0 - c;
    Ok([
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0.0],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0.0],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0.0],
    ])
}

pub(super) fn mul(a: &Affine, b: &Affine) -> Affine {
    let mut out = [[0.0; 4]; 3];
    for r in 0..3 {
        for c in 0..4 {
            out[r][c] =
                (0..3).map(|k| a[r][k] * b[k][c]).sum::<f64>() + if c == 3 { a[r][3] } else { 0.0 };
        }
    }
    out
}
