//! The one affine-map type of every reader's node tree (glTF nodes, 3MF components and
//! build items, COLLADA nodes) and of a [`crate::mesh::scene::Scene`]'s placements.
//!
//! One convention, 3MF's row vectors: rows 0 to 2 are the images of the x, y and z unit
//! vectors (the columns of the linear part `A`), row 3 the translation `t`, so
//! `p ↦ A p + t` is `q[c] = p₀ a[0][c] + p₁ a[1][c] + p₂ a[2][c] + a[3][c]`. Each file
//! format's own layout (glTF's column-major 4×4, COLLADA's row-major 4×4 for column
//! vectors) is read into it by a constructor here, and every tree is composed with
//! [`then`], whose order of sums is the one every reader used, so a placed vertex keeps
//! its bits.

/// An affine map: rows 0 to 2 the images of the unit vectors, row 3 the translation.
pub type Affine = [[f64; 3]; 4];

/// The identity map.
pub const IDENTITY: Affine = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0; 3]];

/// `a` applied to `p`, summed in this order (every reader rounds a placed vertex so,
/// which keeps an expanded scene bit-for-bit the mesh the readers always made).
#[inline]
pub fn apply(a: &Affine, p: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|c| p[0] * a[0][c] + p[1] * a[1][c] + p[2] * a[2][c] + a[3][c])
}

/// The determinant of the linear part (negative: the map mirrors, and a placed mesh's
/// faces are wound back so that it stays outward).
pub fn det(a: &Affine) -> f64 {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

/// `first`, then `second`: `p ↦ second(first(p))`. A child's local map is `first` and
/// its parent's world map `second`.
///
/// ```
/// use massprop::mesh::affine::{apply, then, translation, scaling};
/// let m = then(&scaling([2.0, 2.0, 2.0]), &translation([1.0, 0.0, 0.0]));
/// assert_eq!(apply(&m, [1.0, 1.0, 1.0]), [3.0, 2.0, 2.0]);
/// ```
pub fn then(first: &Affine, second: &Affine) -> Affine {
    let mut m = [[0.0; 3]; 4];
    for r in 0..4 {
        for c in 0..3 {
            m[r][c] = (0..3).map(|k| first[r][k] * second[k][c]).sum::<f64>()
                + if r == 3 { second[3][c] } else { 0.0 };
        }
    }
    m
}

/// The translation by `t`.
pub fn translation(t: [f64; 3]) -> Affine {
    let mut m = IDENTITY;
    m[3] = t;
    m
}

/// The scaling by `s` along the axes.
pub fn scaling(s: [f64; 3]) -> Affine {
    let mut m = [[0.0; 3]; 4];
    for (k, &f) in s.iter().enumerate() {
        m[k][k] = f;
    }
    m
}

/// The rotation by `degrees` about `axis` (right-handed; any length but zero); `None`
/// for a zero axis with a non-zero angle, which names no rotation.
pub fn rotation(axis: [f64; 3], degrees: f64) -> Option<Affine> {
    let [x, y, z] = axis;
    let n = (x * x + y * y + z * z).sqrt();
    if n == 0.0 {
        return (degrees == 0.0).then_some(IDENTITY);
    }
    let (x, y, z) = (x / n, y / n, z / n);
    let (s, c) = libm::sincos(degrees.to_radians());
    let t = 1.0 - c;
    // Rodrigues' matrix for column vectors, row by row
    Some(from_column_vector_rows([
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0.0],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0.0],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0.0],
    ]))
}

/// A map written for column vectors, `q = M · [p 1]`, given by the first three rows of
/// `M` (COLLADA's `<matrix>`, row by row).
pub fn from_column_vector_rows(m: [[f64; 4]; 3]) -> Affine {
    std::array::from_fn(|j| std::array::from_fn(|i| m[i][j]))
}

/// A map given as a 4×4 matrix stored by columns (glTF's `matrix`, `m[col][row]`);
/// `None` when its last row is not `0 0 0 1` (a projective matrix names no affine map).
pub fn from_columns(m: [[f64; 4]; 4]) -> Option<Affine> {
    let last_row = [m[0][3], m[1][3], m[2][3], m[3][3]];
    (last_row == [0.0, 0.0, 0.0, 1.0]).then(|| std::array::from_fn(|c| [m[c][0], m[c][1], m[c][2]]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composition_applies_the_first_map_first() {
        let r = rotation([0.0, 0.0, 1.0], 90.0).unwrap();
        let t = translation([1.0, 2.0, 3.0]);
        let p = [1.0, 0.0, 0.0];
        let rt = apply(&then(&r, &t), p);
        let expected = [1.0, 3.0, 3.0];
        for k in 0..3 {
            assert!((rt[k] - expected[k]).abs() < 1e-15, "{rt:?}");
        }
        assert_eq!(apply(&then(&t, &r), p)[1], 2.0);
        assert_eq!(then(&IDENTITY, &t), t);
        assert_eq!(then(&t, &IDENTITY), t);
    }

    #[test]
    fn a_rotation_about_any_axis_keeps_lengths_and_orientation() {
        let r = rotation([1.0, -2.0, 0.5], 37.0).unwrap();
        assert!((det(&r) - 1.0).abs() < 1e-15);
        let q = apply(&r, [3.0, 4.0, 12.0]);
        let length = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
        assert!((length - 13.0).abs() < 1e-13);
        assert_eq!(rotation([0.0; 3], 0.0), Some(IDENTITY));
        assert_eq!(rotation([0.0; 3], 5.0), None);
    }

    #[test]
    fn each_format_layout_reads_into_the_same_map() {
        // x ↦ 2x + 5 along the first axis, in COLLADA's rows and in glTF's columns
        let collada = from_column_vector_rows([
            [2.0, 0.0, 0.0, 5.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]);
        let mut columns = [[0.0; 4]; 4];
        columns[0] = [2.0, 0.0, 0.0, 0.0];
        columns[1] = [0.0, 1.0, 0.0, 0.0];
        columns[2] = [0.0, 0.0, 1.0, 0.0];
        columns[3] = [5.0, 0.0, 0.0, 1.0];
        assert_eq!(from_columns(columns), Some(collada));
        assert_eq!(
            collada,
            then(&scaling([2.0, 1.0, 1.0]), &translation([5.0, 0.0, 0.0]))
        );
        columns[0][3] = 0.5;
        assert_eq!(from_columns(columns), None);
    }
}
