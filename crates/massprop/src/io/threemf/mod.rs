//! 3MF (3D Manufacturing Format), core specification: a zip package whose model part
//! (found through `_rels/.rels`, else the first `.model` file) holds `<object>`s with a
//! `<mesh>` or `<components>`, and a `<build>` of `<item>`s. Every build item becomes a
//! [`crate::Part`], its object's meshes placed by the component and item transforms (3MF
//! transforms act on row vectors: `p' = [x y z 1] · M`, `M` given as 12 numbers
//! `m00 m01 m02 m10 ... m32`). The model's `unit` (default millimetre) is kept as the
//! declared unit. Objects of type `support` or `other` are not solids and are skipped.
//! Base materials (`<basematerials>`, given to an object by its `pid`/`pindex` and to a
//! triangle by its `pid`/`p1`) split a build item whose triangles have several into
//! parts named `object [material]`. The model part is parsed as it streams from the
//! inflater; a zip bomb is refused by its inflated size, its ratio to the compressed size
//! and its longest run without a tag.
use crate::io::text::excerpt;
use std::collections::HashMap;
use std::io::Read;

use quick_xml::events::{BytesStart, Event};

use crate::mesh::units::LengthUnit;
use crate::Mesh;

use crate::mesh::affine::{then, Affine, IDENTITY};
use crate::mesh::budget::PLACEMENT_BYTES;
use crate::mesh::scene::{Placement, Scene, Shape};

mod archive;
use archive::{bomb, inflate_cap, model_part_name, Lines};

mod write;
pub use write::to_bytes;

/// The most bytes a model part may inflate to (a guard against zip bombs).
const MAX_MODEL_BYTES: u64 = 4 << 30;

/// The most a model part may inflate, relative to its compressed size (at least 1 MiB
/// of it): 3MF XML of numbers compresses 3 to 10 times, a bomb a thousand.
const MAX_RATIO: u64 = 200;

#[derive(Default)]
struct Object {
    name: Option<String>,
    kind: String,
    vertices: Vec<f64>,
    faces: Vec<u32>,
    components: Vec<(u32, Affine)>,
    /// The object's property group and index (`pid`, `pindex`).
    property: Option<(u32, u32)>,
    /// Each triangle's own (`pid`, `p1`), if it has one.
    triangle_property: Vec<Option<(u32, u32)>>,
}

/// Base material names by group id.
type Materials = HashMap<u32, Vec<crate::mesh::scene::Material>>;

/// Parses a 3MF package's bytes; errors say what is wrong and where.
pub fn parse(bytes: &[u8]) -> Result<Mesh, String> {
    scene(bytes)?
        .expand(crate::io::triangle_limit())
        .map_err(|e| e.replace("the scene", "the build"))
}

/// The package's scene: each mesh object a [`Shape`] once (per material it inherits),
/// each of its placements by the build items and their components a [`Placement`],
/// each build item an item.
pub fn scene(bytes: &[u8]) -> Result<Scene, String> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes))
        .map_err(|e| format!("not a 3MF (zip) package: {e}"))?;
    let name = model_part_name(&mut zip)?;
    let (unit, objects, build, materials) = {
        let entry = zip
            .by_name(&name)
            .map_err(|e| format!("cannot open '{name}' in the package: {e}"))?;
        let cap = inflate_cap(entry.compressed_size());
        let compressed = entry.compressed_size();
        let lines = Lines::new(entry.take(cap + 1));
        let seen = lines.total.clone();
        let model = parse_model(std::io::BufReader::new(lines));
        // past the cap the stream was cut: whatever the parser made of it, a bomb
        if seen.get() > cap {
            return Err(bomb(&name, cap, compressed));
        }
        model.map_err(|e| format!("{name}: {e}"))?
    };
    if build.is_empty() {
        return Err(format!("{name}: the <build> has no <item>"));
    }
    // count before placing: components may reuse an object many times per level, so
    // the placements are bounded by the budget, as the meshes were when read
    let mut memo = HashMap::new();
    let (mut triangles, mut placements) = (0u64, 0u64);
    for (id, _) in &build {
        let (t, p) = expansion(&objects, *id, 0, &mut memo).map_err(|e| format!("{name}: {e}"))?;
        triangles = triangles.saturating_add(t);
        placements = placements.saturating_add(p);
    }
    crate::mesh::budget::reserve(placements.saturating_mul(PLACEMENT_BYTES), || {
        format!(
            "{name}: the build places meshes {placements} times ({triangles} triangles \
             in all); those placements"
        )
    })?;
    let mut placed = Placed {
        scene: Scene {
            unit: Some(unit),
            ..Scene::default()
        },
        objects: &objects,
        materials: &materials,
        shape_of: HashMap::new(),
    };
    for (k, (id, t)) in build.iter().enumerate() {
        let obj_name = objects.get(id).and_then(|o| o.name.clone());
        placed
            .scene
            .items
            .push(obj_name.unwrap_or_else(|| format!("object {id}")));
        placed
            .place(*id, t, None, 0)
            .map_err(|e| format!("{name}: build item {k}: {e}"))?;
    }
    let scene = placed.scene;
    if scene.expanded_triangles() == 0 {
        return Err(format!("{name}: the build items have no triangles"));
    }
    Ok(scene)
}

/// The triangles object `id` expands to and the placements of meshes that makes, its
/// components' included (saturating); an unknown object counts 0 here and is reported
/// when placed. Components that lead back to an object being counted form a cycle:
/// refused.
fn expansion(
    objects: &HashMap<u32, Object>,
    id: u32,
    depth: usize,
    memo: &mut HashMap<u32, Option<(u64, u64)>>,
) -> Result<(u64, u64), String> {
    if depth > 64 {
        return Err("components nest more than 64 deep".into());
    }
    match memo.get(&id) {
        Some(Some(n)) => return Ok(*n),
        Some(None) => {
            return Err(format!(
                "the components of object {id} lead back to it (a cycle)"
            ))
        }
        None => {}
    }
    let Some(o) = objects.get(&id) else {
        return Ok((0, 0));
    };
    if o.kind == "support" || o.kind == "other" {
        return Ok((0, 0));
    }
    memo.insert(id, None); // being counted
    let own = (o.faces.len() / 3) as u64;
    let mut n = (own, u64::from(own > 0));
    for (c, _) in &o.components {
        let (t, p) = expansion(objects, *c, depth + 1, memo)?;
        n = (n.0.saturating_add(t), n.1.saturating_add(p));
    }
    memo.insert(id, Some(n));
    Ok(n)
}

fn attr(e: &BytesStart, key: &[u8]) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.local_name().as_ref() == key)
        .and_then(|a| {
            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .ok()
                .map(|v| v.into_owned())
        })
}

type Model = (
    LengthUnit,
    HashMap<u32, Object>,
    Vec<(u32, Affine)>,
    Materials,
);

/// Parses a model part as it streams in (from the inflater, never whole in memory).
fn parse_model<R: Read>(input: std::io::BufReader<Lines<R>>) -> Result<Model, String> {
    let mut reader = quick_xml::Reader::from_reader(input);
    let mut buf = Vec::new();
    let mut unit = LengthUnit::Mm;
    let mut objects: HashMap<u32, Object> = HashMap::new();
    let mut build = Vec::new();
    let mut current: Option<(u32, Object)> = None;
    let mut materials: Materials = HashMap::new();
    let mut group: Option<u32> = None;
    loop {
        let pos = reader.buffer_position();
        buf.clear();
        let ev = match reader.read_event_into(&mut buf) {
            Ok(ev) => ev,
            Err(e) => {
                let place = reader.get_ref().get_ref().place(reader.error_position());
                return Err(format!("{place}: malformed XML: {e}"));
            }
        };
        let place = reader.get_ref().get_ref().place(pos);
        let at = |what: String| format!("{place}: {what}");
        let num = |e: &BytesStart, k: &[u8]| -> Result<f64, String> {
            let v = attr(e, k).ok_or_else(|| {
                at(format!(
                    "<{}> lacks '{}'",
                    String::from_utf8_lossy(e.local_name().as_ref()),
                    String::from_utf8_lossy(k)
                ))
            })?;
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| at(format!("'{}' is not a finite number", excerpt(&v))))
        };
        match ev {
            Event::Start(e) | Event::Empty(e) => match e.local_name().as_ref() {
                b"model" => {
                    if let Some(u) = attr(&e, b"unit") {
                        unit = LengthUnit::parse(&u).map_err(|err| at(err.to_string()))?;
                    }
                }
                b"object" => {
                    let id = num(&e, b"id")?;
                    let obj = Object {
                        name: attr(&e, b"name"),
                        kind: attr(&e, b"type").unwrap_or_else(|| "model".into()),
                        property: property(&e, b"pindex"),
                        ..Object::default()
                    };
                    current = Some((id as u32, obj));
                }
                b"basematerials" => {
                    let id = num(&e, b"id")? as u32;
                    materials.entry(id).or_default();
                    group = Some(id);
                }
                b"base" => {
                    if let Some(g) = group {
                        let list = materials.entry(g).or_default();
                        let n = list.len();
                        let name = attr(&e, b"name").unwrap_or_else(|| format!("material {n}"));
                        list.push(name.into());
                    }
                }
                b"vertex" => {
                    let (_, o) = current
                        .as_mut()
                        .ok_or_else(|| at("<vertex> outside an <object>".into()))?;
                    for k in [&b"x"[..], b"y", b"z"] {
                        o.vertices.push(num(&e, k)?);
                    }
                }
                b"triangle" => {
                    let (_, o) = current
                        .as_mut()
                        .ok_or_else(|| at("<triangle> outside an <object>".into()))?;
                    let n = o.vertices.len() / 3;
                    for k in [&b"v1"[..], b"v2", b"v3"] {
                        let v = num(&e, k)?;
                        if v < 0.0 || v.fract() != 0.0 || v >= n as f64 {
                            return Err(at(format!(
                                "triangle vertex {v} is out of range ({n} vertices so far)"
                            )));
                        }
                        o.faces.push(v as u32);
                    }
                    o.triangle_property.push(property(&e, b"p1"));
                }
                b"component" => {
                    let (_, o) = current
                        .as_mut()
                        .ok_or_else(|| at("<component> outside an <object>".into()))?;
                    let id = num(&e, b"objectid")? as u32;
                    let t = transform(&e).map_err(at)?;
                    o.components.push((id, t));
                }
                b"item" => {
                    let id = num(&e, b"objectid")? as u32;
                    build.push((id, transform(&e).map_err(at)?));
                }
                _ => {}
            },
            Event::End(e) if e.local_name().as_ref() == b"object" => {
                if let Some((id, o)) = current.take() {
                    objects.insert(id, o);
                }
            }
            Event::End(e) if e.local_name().as_ref() == b"basematerials" => group = None,
            Event::Eof => break,
            _ => {}
        }
    }
    Ok((unit, objects, build, materials))
}

/// An element's (`pid`, index attribute) when it has both as whole numbers.
fn property(e: &BytesStart, index: &[u8]) -> Option<(u32, u32)> {
    let whole = |k: &[u8]| attr(e, k).and_then(|v| v.trim().parse::<u32>().ok());
    Some((whole(b"pid")?, whole(index)?))
}

fn transform(e: &BytesStart) -> Result<Affine, String> {
    let Some(t) = attr(e, b"transform") else {
        return Ok(IDENTITY);
    };
    let v: Vec<f64> = t
        .split_whitespace()
        .filter_map(|x| x.parse().ok())
        .collect();
    if v.len() != 12 || v.iter().any(|x| !x.is_finite()) {
        return Err(format!(
            "transform '{}' is not 12 finite numbers",
            excerpt(&t)
        ));
    }
    Ok(std::array::from_fn(|r| {
        std::array::from_fn(|c| v[3 * r + c])
    }))
}

/// The build being placed: the scene so far, and the shape each mesh object became
/// under each material it inherits.
struct Placed<'a> {
    scene: Scene,
    objects: &'a HashMap<u32, Object>,
    materials: &'a Materials,
    shape_of: HashMap<(u32, Option<(u32, u32)>), usize>,
}

impl Placed<'_> {
    /// Places object `id` with transform `t` in the current item; `inherited` is the
    /// material property of the object that refers to it.
    fn place(
        &mut self,
        id: u32,
        t: &Affine,
        inherited: Option<(u32, u32)>,
        depth: usize,
    ) -> Result<(), String> {
        if depth > 64 {
            return Err("components nest more than 64 deep (a cycle?)".into());
        }
        let o = self
            .objects
            .get(&id)
            .ok_or_else(|| format!("refers to object {id}, which is not defined"))?;
        if o.kind == "support" || o.kind == "other" {
            return Ok(());
        }
        let own = o.property.or(inherited);
        if !o.faces.is_empty() {
            let shape = match self.shape_of.get(&(id, own)) {
                Some(&s) => s,
                None => {
                    let materials = (0..o.faces.len() / 3)
                        .map(|k| {
                            let p = o.triangle_property.get(k).copied().flatten().or(own);
                            p.and_then(|(g, i)| self.materials.get(&g)?.get(i as usize).cloned())
                        })
                        .collect();
                    self.scene.shapes.push(Shape {
                        vertices: o.vertices.clone(),
                        faces: o.faces.clone(),
                        materials,
                    });
                    self.shape_of.insert((id, own), self.scene.shapes.len() - 1);
                    self.scene.shapes.len() - 1
                }
            };
            self.scene.placements.push(Placement {
                shape,
                transform: *t,
                item: self.scene.items.len() - 1,
            });
        }
        for (cid, ct) in &o.components {
            self.place(*cid, &then(ct, t), own, depth + 1)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::archive::read_entry;
    use super::write::package;
    use super::*;

    fn model_of(xml: &[u8]) -> Result<Model, String> {
        parse_model(std::io::BufReader::new(Lines::new(xml)))
    }

    #[test]
    fn round_trip_with_unit_and_transform() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0, 2.0, 4.0]);
        let m = parse(&to_bytes(&b, LengthUnit::Mm, None)).unwrap();
        assert_eq!(
            (m.vertices.clone(), m.faces.clone()),
            (b.vertices.clone(), b.faces.clone())
        );
        assert_eq!(m.unit, Some(LengthUnit::Mm));
        assert_eq!(m.parts[0].name, "part");
        // mirrored in y and moved: still outward, volume 8
        let t = [1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 5.0, 6.0, 7.0];
        let m = parse(&to_bytes(&b, LengthUnit::In, Some(t))).unwrap();
        assert_eq!(
            &m.vertices[..3],
            &[
                b.vertices[0] + 5.0,
                6.0 - b.vertices[1],
                b.vertices[2] + 7.0
            ]
        );
        assert!((crate::kernels::moments::signed_volume(&m.view()) - 8.0).abs() < 1e-12);
        assert_eq!(m.unit, Some(LengthUnit::In));
    }

    #[test]
    fn base_materials_split_an_object_into_parts() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0; 3]);
        let mut zip =
            zip::ZipArchive::new(std::io::Cursor::new(to_bytes(&b, LengthUnit::Mm, None))).unwrap();
        let xml = String::from_utf8(read_entry(&mut zip, "3D/3dmodel.model").unwrap()).unwrap();
        let with = xml
            .replace(
                "<resources>",
                "<resources><basematerials id=\"7\"><base name=\"Steel\" \
                 displaycolor=\"#A0A0A0\"/><base name=\"Rubber\"/></basematerials>",
            )
            .replace("name=\"part\"", "name=\"part\" pid=\"7\" pindex=\"0\"")
            .replacen("v3=\"2\"/>", "v3=\"2\" pid=\"7\" p1=\"1\"/>", 1);
        let m = parse(&package(&with)).unwrap();
        let parts: Vec<_> = m
            .parts
            .iter()
            .map(|p| (p.name.as_str(), p.faces.clone()))
            .collect();
        assert_eq!(parts, [("part [Steel]", 0..11), ("part [Rubber]", 11..12)]);
        // one material for the whole object: the object's name alone
        let one = with.replace(" pid=\"7\" p1=\"1\"", "");
        let m = parse(&package(&one)).unwrap();
        assert_eq!(m.parts.len(), 1);
        assert_eq!(m.parts[0].name, "part");
    }

    #[test]
    fn errors_say_where() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0; 3]);
        let good = to_bytes(&b, LengthUnit::Mm, None);
        assert!(parse(&good[..good.len() / 2])
            .unwrap_err()
            .contains("not a 3MF"));
        assert!(parse(b"PK\x03\x04garbage").is_err());
        let mut zip = zip::ZipArchive::new(std::io::Cursor::new(&good[..])).unwrap();
        let xml = String::from_utf8(read_entry(&mut zip, "3D/3dmodel.model").unwrap()).unwrap();
        let bad = xml.replace("v3=\"2\"", "v3=\"99\"");
        let e = model_of(bad.as_bytes()).err().unwrap();
        assert!(
            e.starts_with("line ") && e.contains("triangle vertex 99 is out of range"),
            "{e}"
        );
        let e = model_of(xml.replace("x=\"0.0\"", "x=\"abc\"").as_bytes())
            .err()
            .unwrap();
        assert!(e.contains("'abc' is not a finite number"), "{e}");
    }
}
