//! Exact copies: components made of the same triangles at the same place, wound the same
//! way (a part pasted twice, instances of one mesh left at one transform, bricks
//! stacked by accident).
//!
//! Copies of one solid overlap entirely, so each is counted again; they are found here
//! in time linear in the faces, so that the nesting and overlap analyses compare each
//! distinct component once instead of every pair of the copies (10 000 copies would be
//! 50 million pairs of boxes that meet).
use std::collections::HashMap;

use crate::mesh::{FaceIndex, MeshView};
use crate::surface::boxes::Aabb;

/// A triangle's corners as coordinate bits, from its smallest corner on (its winding
/// kept): equal for the same triangle however its corners were numbered.
type Canonical = [u64; 9];

/// How the components repeat one another, from [`exact_copies`].
#[derive(Debug, Default, PartialEq)]
pub(crate) struct Copies {
    /// For each component, the first earlier component it is an exact copy of.
    pub same: Vec<Option<usize>>,
    /// For each component, the first other component that is its surface turned inside
    /// out at the same place (its triangles reversed): as given, the two cancel.
    pub reversed: Vec<Option<usize>>,
}

impl Copies {
    /// Each copy with the component it copies, as `(first, copy)`, in copy order.
    pub(crate) fn pairs(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (self.same.iter().enumerate()).filter_map(|(i, c)| c.map(|first| (first, i)))
    }

    /// The boxes with each copy's made empty, so that it meets nothing: the box sweeps
    /// then compare a copy through the component it copies only.
    pub(crate) fn firsts_only(&self, boxes: &[Aabb]) -> Vec<Aabb> {
        const NOWHERE: Aabb = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        (boxes.iter().zip(&self.same))
            .map(|(b, copy)| if copy.is_some() { NOWHERE } else { *b })
            .collect()
    }
}

/// The copies among components with boxes `boxes`; `triangles(i)` gives the triangles
/// of component `i` as wound. Components are compared only when their face counts and
/// boxes agree to the bit (a box is exact, a volume summed in another face order is
/// not), so a mesh without copies costs one hash per component.
pub(crate) fn exact_copies<T>(
    boxes: &[([f64; 3], [f64; 3])],
    triangles: impl Fn(usize) -> T,
) -> Copies
where
    T: ExactSizeIterator<Item = [[f64; 3]; 3]>,
{
    let n = boxes.len();
    let mut out = Copies {
        same: vec![None; n],
        reversed: vec![None; n],
    };
    let bits = |p: [f64; 3]| p.map(|x| (x + 0.0).to_bits());
    let mut alike: HashMap<_, Vec<usize>> = HashMap::new();
    for (i, &(lo, hi)) in boxes.iter().enumerate() {
        alike
            .entry((triangles(i).len(), bits(lo), bits(hi)))
            .or_default()
            .push(i);
    }
    let mut groups: Vec<Vec<usize>> = alike.into_values().filter(|g| g.len() > 1).collect();
    groups.sort_unstable();
    for group in groups {
        // each distinct shape among the alike, with its first component
        let mut first: HashMap<Vec<Canonical>, usize> = HashMap::new();
        let mut turned: Vec<(usize, Vec<Canonical>)> = Vec::new();
        for &i in &group {
            let shape = canonical(triangles(i));
            match first.get(&shape) {
                Some(&f) => out.same[i] = Some(f),
                None => {
                    first.insert(shape, i);
                    turned.push((i, canonical(triangles(i).map(|[a, b, c]| [a, c, b]))));
                }
            }
        }
        // a shape whose reverse is another's: it and each of its copies
        for (i, inside_out) in turned {
            if let Some(&j) = first.get(&inside_out) {
                out.reversed[i] = Some(j);
            }
        }
        for &i in &group {
            if let Some(f) = out.same[i] {
                out.reversed[i] = out.reversed[f];
            }
        }
    }
    out
}

/// The triangles, each from its smallest corner (its winding kept), sorted.
fn canonical(triangles: impl Iterator<Item = [[f64; 3]; 3]>) -> Vec<Canonical> {
    let mut out: Vec<Canonical> = triangles
        .map(|t| {
            let t = t.map(|p| p.map(|x| (x + 0.0).to_bits()));
            let first = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
            let mut bits = [0u64; 9];
            for k in 0..3 {
                bits[3 * k..3 * k + 3].copy_from_slice(&t[(first + k) % 3]);
            }
            bits
        })
        .collect();
    out.sort_unstable();
    out
}

/// The triangles of `faces` of `mesh`, wound as `flip` says.
pub(crate) fn wound<'a, I: FaceIndex>(
    mesh: &'a MeshView<'_, I>,
    faces: &'a [u32],
    flip: &'a [bool],
) -> impl ExactSizeIterator<Item = [[f64; 3]; 3]> + 'a {
    faces.iter().map(move |&f| {
        let [a, b, c] = mesh.triangle(f as usize);
        if flip[f as usize] {
            [a, c, b]
        } else {
            [a, b, c]
        }
    })
}
