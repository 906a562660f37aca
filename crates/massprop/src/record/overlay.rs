//! The lines drawn over a mesh, once for the pictures, the HTML report and the browser
//! page: the surface's boundary edges, the principal axes as arrows from the centre of
//! mass, and the equivalent primitive's wireframe (a box's twelve edges, an
//! ellipsoid's three principal ellipses). Mesh coordinates: a result with a unit is in
//! metres, and the lines are drawn over the mesh's own coordinates.
//!
//! ```
//! use massprop::record::overlay::{arrow_tips, ARROW_RADII};
//! use massprop::record::robot::Described;
//! let cube = massprop::shapes::box_mesh([0.0; 3], [2.0; 3]);
//! let p = massprop::MassProperties::from_mesh(&cube.view(), 1.0).unwrap();
//! let tips = arrow_tips(&Described::of(&p));
//! // radius of gyration of a cube of side 2: sqrt(8/12 * 8 / 8) = sqrt(2/3)
//! let reach: f64 = tips[0].iter().map(|x| x * x).sum::<f64>().sqrt();
//! assert!((reach - ARROW_RADII * (2.0f64 / 3.0).sqrt()).abs() < 1e-12);
//! ```
use crate::body::primitives::{Match, Shape};
use crate::record::robot::Described;
use crate::Result;

/// The colour of each principal axis's arrow (RGB, 0 to 1), smallest moment first.
pub const AXIS_COLORS: [[f64; 3]; 3] = [[0.55, 0.0, 0.8], [0.0, 0.6, 0.0], [0.0, 0.3, 1.0]];
/// The colour of the boundary edges.
pub const BOUNDARY_COLOR: [f64; 3] = [1.0, 0.55, 0.0];
/// The colour of the primitive's wireframe.
pub const PRIMITIVE_COLOR: [f64; 3] = [0.2, 0.2, 0.2];
/// How far the arrows reach: this many radii of gyration along each axis.
pub const ARROW_RADII: f64 = 1.5;
/// The segments of each ellipse of an ellipsoid's wireframe.
const ELLIPSE_SEGMENTS: usize = 96;

/// One set of segments of one colour: `points` holds both ends of each segment,
/// `x y z x y z`, mesh coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// `boundary`, `axis`, or `primitive`.
    pub kind: &'static str,
    /// RGB, 0 to 1.
    pub color: [f64; 3],
    /// The segments' ends, flat.
    pub points: Vec<f64>,
}

/// Mesh units per result length.
fn mesh_lengths(b: &Described) -> f64 {
    1.0 / b.metres_per_input_unit.unwrap_or(1.0)
}

/// The centre of mass in mesh coordinates.
pub fn center_in_mesh(b: &Described) -> [f64; 3] {
    let k = mesh_lengths(b);
    b.center_of_mass.map(|x| x * k)
}

/// The tips of the three principal-axis arrows: the centre of mass plus
/// [`ARROW_RADII`] radii of gyration along each axis, mesh coordinates.
pub fn arrow_tips(b: &Described) -> [[f64; 3]; 3] {
    let (c, k) = (center_in_mesh(b), mesh_lengths(b));
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            c[j] + k * (ARROW_RADII * b.radii_of_gyration[i] * b.principal_axes[j][i])
        })
    })
}

/// The equivalent primitive's wireframe as segments (pairs of points), mesh
/// coordinates; the fit's error for a tensor no primitive has.
pub fn primitive_segments(
    b: &Described,
    shape: Shape,
    matched: Match,
) -> Result<Vec<[[f64; 3]; 2]>> {
    let fit = b.fit(shape, matched)?;
    let k = mesh_lengths(b);
    let r = fit.rotation;
    let at = |local: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|j| {
            k * (fit.center[j] + (local[0] * r[j][0] + local[1] * r[j][1] + local[2] * r[j][2]))
        })
    };
    let mut out = Vec::new();
    match shape {
        Shape::Box => {
            let corner = |n: usize| -> [f64; 3] {
                std::array::from_fn(
                    |i| if (n >> (2 - i)) & 1 == 1 { 0.5 } else { -0.5 } * fit.dims[i],
                )
            };
            for a in 0..8usize {
                for c in a + 1..8 {
                    if (a ^ c).count_ones() == 1 {
                        out.push([at(corner(a)), at(corner(c))]);
                    }
                }
            }
        }
        Shape::Ellipsoid => {
            let s = fit.dims;
            for (i, j) in [(0, 1), (1, 2), (2, 0)] {
                let point = |n: usize| {
                    let t = 2.0 * std::f64::consts::PI * n as f64 / ELLIPSE_SEGMENTS as f64;
                    let mut local = [0.0; 3];
                    local[i] = s[i] * libm::cos(t);
                    local[j] = s[j] * libm::sin(t);
                    at(local)
                };
                for n in 0..ELLIPSE_SEGMENTS {
                    out.push([point(n), point(n + 1)]);
                }
            }
        }
    }
    Ok(out)
}

fn flat(segments: &[[[f64; 3]; 2]]) -> Vec<f64> {
    segments
        .iter()
        .flat_map(|s| s.iter().flatten().copied())
        .collect()
}

/// The arrows of the principal axes, then the wireframe of `shape` when the body has
/// one (a tensor no primitive has draws no wireframe).
pub fn overlays(b: &Described, shape: Option<Shape>, matched: Match) -> Vec<Line> {
    let c = center_in_mesh(b);
    let mut out: Vec<Line> = arrow_tips(b)
        .iter()
        .zip(AXIS_COLORS)
        .map(|(tip, color)| Line {
            kind: "axis",
            color,
            points: c.iter().chain(tip.iter()).copied().collect(),
        })
        .collect();
    if let Some(segments) = shape.and_then(|s| primitive_segments(b, s, matched).ok()) {
        out.push(Line {
            kind: "primitive",
            color: PRIMITIVE_COLOR,
            points: flat(&segments),
        });
    }
    out
}

/// The boundary edges (vertex index pairs) of a mesh as one line.
pub fn boundary(vertices: &[f64], edges: &[[u32; 2]]) -> Line {
    let at = |v: u32| &vertices[3 * v as usize..3 * v as usize + 3];
    Line {
        kind: "boundary",
        color: BOUNDARY_COLOR,
        points: edges
            .iter()
            .flat_map(|e| at(e[0]).iter().chain(at(e[1])).copied())
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Described {
        let m = crate::mesh::shapes::box_mesh([1.0, 2.0, 3.0], [2.0, 4.0, 6.0]);
        Described::of(&crate::MassProperties::from_mesh(&m.view(), 1.0).unwrap())
    }

    #[test]
    fn a_boxs_wireframe_is_the_box_itself() {
        let b = cube();
        let edges = primitive_segments(&b, Shape::Box, Match::Density).unwrap();
        assert_eq!(edges.len(), 12);
        // the equivalent box of a box is the box: its corners are the mesh's
        for end in edges.iter().flatten() {
            let off = [end[0] - 1.0, end[1] - 2.0, end[2] - 3.0];
            let mut half: Vec<f64> = off.iter().map(|x| x.abs()).collect();
            half.sort_by(f64::total_cmp);
            for (h, want) in half.iter().zip([1.0, 2.0, 3.0]) {
                assert!((h - want).abs() < 1e-12, "{end:?}");
            }
        }
    }

    #[test]
    fn an_ellipsoids_wireframe_is_three_closed_ellipses() {
        let segments = primitive_segments(&cube(), Shape::Ellipsoid, Match::Mass).unwrap();
        assert_eq!(segments.len(), 3 * ELLIPSE_SEGMENTS);
        for ellipse in segments.chunks(ELLIPSE_SEGMENTS) {
            let (first, last) = (ellipse[0][0], ellipse[ELLIPSE_SEGMENTS - 1][1]);
            assert!((0..3).all(|k| (first[k] - last[k]).abs() < 1e-12));
        }
    }

    #[test]
    fn lines_are_in_mesh_units() {
        let mut b = cube();
        b.metres_per_input_unit = Some(1e-3);
        b.center_of_mass = b.center_of_mass.map(|x| x * 1e-3);
        let c = center_in_mesh(&b);
        assert!((c[2] - 3.0).abs() < 1e-12, "{c:?}");
        assert_eq!(overlays(&b, None, Match::Mass).len(), 3);
    }
}
