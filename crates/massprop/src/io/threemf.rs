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
use std::io::{Read, Seek};

use quick_xml::events::{BytesStart, Event};

use crate::mesh::units::LengthUnit;
use crate::Mesh;

use crate::mesh::budget::PLACEMENT_BYTES;
use crate::mesh::scene::{Affine, Placement, Scene, Shape, IDENTITY};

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

fn model_part_name<R: Read + Seek>(zip: &mut zip::ZipArchive<R>) -> Result<String, String> {
    if let Ok(rels) = read_entry(zip, "_rels/.rels") {
        let text = String::from_utf8_lossy(&rels);
        let mut reader = quick_xml::Reader::from_str(&text);
        loop {
            match reader.read_event() {
                Ok(Event::Empty(e)) | Ok(Event::Start(e))
                    if e.local_name().as_ref() == b"Relationship" =>
                {
                    let kind = attr(&e, b"Type").unwrap_or_default();
                    if kind.ends_with("/3dmodel") {
                        if let Some(t) = attr(&e, b"Target") {
                            return Ok(t.trim_start_matches('/').to_string());
                        }
                    }
                }
                Ok(Event::Eof) | Err(_) => break,
                _ => {}
            }
        }
    }
    zip.file_names()
        .find(|n| n.to_ascii_lowercase().ends_with(".model"))
        .map(str::to_string)
        .ok_or_else(|| "the package has no 3D model part (no '.model' file)".to_string())
}

fn read_entry<R: Read + Seek>(zip: &mut zip::ZipArchive<R>, name: &str) -> Result<Vec<u8>, String> {
    let mut f = zip
        .by_name(name)
        .map_err(|e| format!("cannot open '{name}' in the package: {e}"))?;
    let cap = inflate_cap(f.compressed_size());
    let mut out = Vec::new();
    f.by_ref()
        .take(cap + 1)
        .read_to_end(&mut out)
        .map_err(|e| format!("cannot inflate '{name}': {e}"))?;
    if out.len() as u64 > cap {
        return Err(bomb(name, cap, f.compressed_size()));
    }
    Ok(out)
}

/// A zip bomb inflates a little into a lot: the most a part of `compressed` bytes may
/// inflate to.
fn inflate_cap(compressed: u64) -> u64 {
    MAX_MODEL_BYTES.min(MAX_RATIO.saturating_mul(compressed.max(1 << 20)))
}

fn bomb(name: &str, cap: u64, compressed: u64) -> String {
    format!(
        "'{name}' inflates past {cap} bytes from {compressed} compressed (more than \
         {MAX_RATIO} times, or past {MAX_MODEL_BYTES} bytes): refused as a zip bomb"
    )
}

/// The inflated model part as it streams to the XML parser, counting bytes and keeping
/// where the lines of the last stretch start, so a message can name the line of an
/// error without the whole part in memory.
struct Lines<R> {
    inner: R,
    total: std::rc::Rc<std::cell::Cell<u64>>,
    /// Lines before `recent`'s first entry, and the offsets of recent line ends.
    before: u64,
    recent: std::collections::VecDeque<u64>,
    /// Bytes since the last `<` or `>`: a run of text the parser would buffer whole.
    run: u64,
}

/// The longest text between two tags a model part may hold (3MF has none to speak of;
/// a bomb of whitespace would otherwise be buffered whole by the parser).
const MAX_TEXT_RUN: u64 = 16 << 20;

/// Line ends remembered for messages (older ones are only counted).
const RECENT_LINES: usize = 1 << 16;

impl<R: Read> Lines<R> {
    fn new(inner: R) -> Self {
        Lines {
            inner,
            total: Default::default(),
            before: 0,
            recent: Default::default(),
            run: 0,
        }
    }

    /// `line N` of byte offset `pos`, or `byte N` when its line is no longer known.
    fn place(&self, pos: u64) -> String {
        match self.recent.front() {
            Some(&first) if pos <= first && self.before > 0 => format!("byte {pos}"),
            _ => {
                let ends = self.recent.partition_point(|&e| e < pos) as u64;
                format!("line {}", 1 + self.before + ends)
            }
        }
    }
}

impl<R: Read> Read for Lines<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        let start = self.total.get();
        self.run = match buf[..n].iter().rposition(|&b| b == b'<' || b == b'>') {
            Some(i) => (n - 1 - i) as u64,
            None => self.run + n as u64,
        };
        if self.run > MAX_TEXT_RUN {
            return Err(std::io::Error::other(format!(
                "more than {MAX_TEXT_RUN} bytes without any XML tag near byte {start} \
                 (a zip bomb of padding?)"
            )));
        }
        for (i, _) in buf[..n].iter().enumerate().filter(|(_, &b)| b == b'\n') {
            if self.recent.len() == RECENT_LINES {
                self.recent.pop_front();
                self.before += 1;
            }
            self.recent.push_back(start + i as u64);
        }
        self.total.set(start + n as u64);
        Ok(n)
    }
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

/// `a` then `b`, for row vectors: `p · A · B`.
fn then(a: &Affine, b: &Affine) -> Affine {
    let mut m = [[0.0; 3]; 4];
    for r in 0..4 {
        for c in 0..3 {
            m[r][c] =
                (0..3).map(|k| a[r][k] * b[k][c]).sum::<f64>() + if r == 3 { b[3][c] } else { 0.0 };
        }
    }
    m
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

/// A 3MF package of the mesh as one object and one build item with `transform` (12
/// numbers, row-vector convention) in `unit`: for tests and for slicers.
pub fn to_bytes(mesh: &Mesh, unit: LengthUnit, transform: Option<[f64; 12]>) -> Vec<u8> {
    let name = match unit {
        LengthUnit::M => "meter",
        LengthUnit::Cm => "centimeter",
        LengthUnit::Mm => "millimeter",
        LengthUnit::Um => "micron",
        LengthUnit::In => "inch",
        LengthUnit::Ft => "foot",
    };
    let mut model = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model unit=\"{name}\" xml:lang=\"en-US\" \
         xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n<resources>\n\
         <object id=\"1\" type=\"model\" name=\"part\">\n<mesh>\n<vertices>\n"
    );
    for p in mesh.vertices.chunks_exact(3) {
        model.push_str(&format!(
            "<vertex x=\"{:?}\" y=\"{:?}\" z=\"{:?}\"/>\n",
            p[0], p[1], p[2]
        ));
    }
    model.push_str("</vertices>\n<triangles>\n");
    for f in mesh.faces.chunks_exact(3) {
        model.push_str(&format!(
            "<triangle v1=\"{}\" v2=\"{}\" v3=\"{}\"/>\n",
            f[0], f[1], f[2]
        ));
    }
    let t = transform
        .map(|t| format!(" transform=\"{}\"", t.map(|x| format!("{x:?}")).join(" ")))
        .unwrap_or_default();
    model.push_str(&format!(
        "</triangles>\n</mesh>\n</object>\n</resources>\n<build>\n<item objectid=\"1\"{t}/>\n</build>\n</model>\n"
    ));
    package(&model)
}

/// A 3MF package holding `model` as its model part.
fn package(model: &str) -> Vec<u8> {
    use std::io::Write;
    let rels = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Relationships \
        xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\"><Relationship \
        Target=\"/3D/3dmodel.model\" Id=\"rel0\" \
        Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/></Relationships>";
    let types = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Types \
        xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\"><Default \
        Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\
        <Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/></Types>";
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut w = zip::ZipWriter::new(&mut buf);
        let opt = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        for (n, body) in [
            ("[Content_Types].xml", types),
            ("_rels/.rels", rels),
            ("3D/3dmodel.model", model),
        ] {
            // writing to memory cannot fail
            let _ = w.start_file(n, opt);
            let _ = w.write_all(body.as_bytes());
        }
        let _ = w.finish();
    }
    buf.into_inner()
}

#[cfg(test)]
mod tests {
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
