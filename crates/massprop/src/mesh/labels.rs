//! Parts from a label per face (a PLY colour or part id, an STL colour, a 3MF
//! material): the faces grouped label by label, in order of first appearance, each
//! group a named [`Part`].
use crate::mesh::Part;
use crate::Mesh;

/// Reorders the faces so each label's faces are contiguous (in file order within a
/// label, labels in order of first appearance) and makes each group a part named
/// `name(label)`. `labels` has one entry per triangle.
pub(crate) fn group_by_label(mesh: &mut Mesh, labels: &[u32], name: impl Fn(u32) -> String) {
    debug_assert_eq!(labels.len(), mesh.faces.len() / 3);
    let mut order: Vec<u32> = Vec::new(); // labels by first appearance
    let mut rank = std::collections::HashMap::new();
    for &l in labels {
        rank.entry(l).or_insert_with(|| {
            order.push(l);
            order.len() - 1
        });
    }
    // each face's rank, then a stable sort by it; the counts of each rank in one pass
    // (a count per label over all faces would be quadratic in the parts)
    let ranks: Vec<usize> = labels.iter().map(|l| rank[l]).collect();
    let mut count = vec![0usize; order.len()];
    for &r in &ranks {
        count[r] += 1;
    }
    let mut faces: Vec<usize> = (0..labels.len()).collect();
    faces.sort_by_key(|&f| ranks[f]); // stable
    let old = std::mem::take(&mut mesh.faces);
    mesh.faces = faces
        .iter()
        .flat_map(|&f| [old[3 * f], old[3 * f + 1], old[3 * f + 2]])
        .collect();
    let mut start = 0;
    for (&l, &n) in order.iter().zip(&count) {
        mesh.parts.push(Part {
            name: name(l),
            faces: start..start + n,
        });
        start += n;
    }
}

/// A part per named face range (3MF build items, glTF nodes), each split by material
/// where its faces have several (`name [material]`, faces of no material keep `name`;
/// the split parts grouped as [`group_by_label`] does). `material` has one entry per
/// triangle.
pub(crate) fn parts_by_material<M: AsRef<str> + Ord + std::hash::Hash>(
    mesh: &mut Mesh,
    items: &[(String, std::ops::Range<usize>)],
    material: &[Option<M>],
) {
    let several = |faces: &std::ops::Range<usize>| {
        let mut used: Vec<&Option<M>> = material[faces.clone()].iter().collect();
        used.sort();
        used.dedup();
        used.len() > 1
    };
    let split: Vec<bool> = items.iter().map(|(_, faces)| several(faces)).collect();
    if !split.contains(&true) {
        // no range is split: its faces are already together, one part each
        mesh.parts = items
            .iter()
            .map(|(name, faces)| Part {
                name: name.clone(),
                faces: faces.clone(),
            })
            .collect();
        return;
    }
    // keyed by the item, never by its name: two nodes of one name (unnamed nodes take
    // their mesh's) stay two parts, as they do when nothing is split
    let mut keys: Vec<String> = Vec::new();
    let mut known: std::collections::HashMap<(usize, Option<&M>), u32> =
        std::collections::HashMap::new();
    let mut labels = vec![0u32; mesh.faces.len() / 3];
    for (item, ((name, faces), &split)) in items.iter().zip(&split).enumerate() {
        for f in faces.clone() {
            let m = material[f].as_ref().filter(|_| split);
            labels[f] = *known.entry((item, m)).or_insert_with(|| {
                keys.push(match m {
                    Some(m) => format!("{name} [{}]", m.as_ref()),
                    None => name.clone(),
                });
                (keys.len() - 1) as u32
            });
        }
    }
    group_by_label(mesh, &labels, |k| keys[k as usize].clone());
}

/// `#rrggbb` of an 8-bit colour.
pub(crate) fn hex_colour(rgb: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_are_grouped_stably_by_first_appearance() {
        let mut m = Mesh {
            vertices: vec![0.0; 9],
            faces: vec![0, 1, 2, 1, 2, 0, 2, 0, 1, 0, 2, 1],
            ..Mesh::default()
        };
        group_by_label(&mut m, &[7, 3, 7, 3], |l| format!("L{l}"));
        assert_eq!(m.faces, [0, 1, 2, 2, 0, 1, 1, 2, 0, 0, 2, 1]);
        let parts: Vec<_> = m
            .parts
            .iter()
            .map(|p| (p.name.as_str(), p.faces.clone()))
            .collect();
        assert_eq!(parts, [("L7", 0..2), ("L3", 2..4)]);
        assert_eq!(hex_colour([160, 16, 255]), "#a010ff");
    }
    #[test]
    fn items_of_one_name_stay_apart_when_split_by_material() {
        // two items both called "link" (glTF nodes without names take their mesh's),
        // each with two materials: four parts, never the two items merged
        let mut mesh = Mesh {
            faces: vec![0; 3 * 4],
            ..Mesh::default()
        };
        let items = vec![("link".to_string(), 0..2), ("link".to_string(), 2..4)];
        let m = |s: &str| Some(s.to_string());
        parts_by_material(
            &mut mesh,
            &items,
            &[m("steel"), m("brass"), m("steel"), m("brass")],
        );
        let parts: Vec<_> = mesh
            .parts
            .iter()
            .map(|p| (p.name.as_str(), p.faces.clone()))
            .collect();
        assert_eq!(
            parts,
            [
                ("link [steel]", 0..1),
                ("link [brass]", 1..2),
                ("link [steel]", 2..3),
                ("link [brass]", 3..4)
            ]
        );
    }
}
