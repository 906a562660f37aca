//! COLLADA 1.4 / 1.5 (`.dae`), the format most robot descriptions ship their meshes in.
//!
//! The geometry of `<library_geometries>` (`<triangles>`, `<polylist>`, `<polygons>`,
//! `<trifans>` and `<tristrips>`; polygons fanned into triangles), placed by the node tree
//! of the scene's `<visual_scene>` (`<matrix>`, `<translate>`, `<rotate>`, `<scale>`
//! composed in document order, `<instance_geometry>`, `<instance_node>` of
//! `<library_nodes>`, `<instance_controller>` of a skin with its bind-shape matrix), in
//! f64. Each instanced geometry becomes a [`crate::Part`] named after its node, split by
//! material where its primitives have several. `<lines>` and `<linestrips>` bound no
//! solid and are skipped.
//!
//! **Units and axes.** `<asset><unit meter>` is kept as the declared unit when it is one
//! massprop names (metre, centimetre, millimetre, inch, foot...), else the coordinates
//! are scaled to metres. `<up_axis>` is read but, by default, not applied: the
//! coordinates stay in the file's own axes, which is how RViz, Gazebo and MoveIt place a
//! robot's meshes (they drop the root transform an importer adds for `Y_UP`), so a robot
//! link's inertia comes out in the frame those tools draw it in. [`parse_with`] and
//! [`UpAxis::ToZ`] give the specification's reading, rotated so that the file's up axis
//! is +z.
use std::collections::HashMap;

use crate::io::text::excerpt;
use crate::mesh::affine::{
    from_column_vector_rows, rotation, scaling, then, translation, Affine, IDENTITY,
};
use crate::mesh::budget::PLACEMENT_BYTES;
use crate::mesh::scene::{Material, Placement, Scene, Shape};
use crate::mesh::units::LengthUnit;
use crate::Mesh;

mod geometry;
mod tree;
mod write;

use geometry::{matrix, numbers, read_geometry, Polys};

use tree::Doc;
pub use write::to_text;

/// What the reader does with `<up_axis>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UpAxis {
    /// Keep the file's axes (RViz, Gazebo, MoveIt).
    #[default]
    AsStored,
    /// Rotate so that the declared up axis becomes +z (the specification's reading
    /// for a z-up application: `Y_UP` turns about +x by 90°, `X_UP` about +y by -90°).
    ToZ,
}

/// The deepest node tree (or chain of `<instance_node>`s) that is followed.
pub(crate) const MAX_DEPTH: usize = 256;

/// Parses a COLLADA document, keeping the file's axes (see the module docs).
pub fn parse(bytes: &[u8]) -> Result<Mesh, String> {
    parse_with(bytes, UpAxis::AsStored)
}

/// Parses a COLLADA document, with `<up_axis>` handled as `up` says.
///
/// ```
/// let dae = br##"<COLLADA><asset><unit meter="0.001"/><up_axis>Y_UP</up_axis></asset>
///   <library_geometries><geometry id="g"><mesh>
///     <source id="p"><float_array id="a" count="9">0 0 0 1 0 0 0 1 0</float_array>
///       <technique_common><accessor source="#a" count="3" stride="3"/></technique_common>
///     </source>
///     <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
///     <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
///   </mesh></geometry></library_geometries></COLLADA>"##;
/// use massprop::io::collada::{parse_with, UpAxis};
/// let kept = parse_with(dae, UpAxis::AsStored).unwrap();
/// assert_eq!(kept.unit, Some(massprop::LengthUnit::Mm));
/// assert_eq!(&kept.vertices[6..9], &[0.0, 1.0, 0.0]);
/// let turned = parse_with(dae, UpAxis::ToZ).unwrap();
/// assert_eq!(&turned.vertices[6..9], &[0.0, 0.0, 1.0]); // +y up became +z
/// ```
pub fn parse_with(bytes: &[u8], up: UpAxis) -> Result<Mesh, String> {
    scene_with(bytes, up)?.expand(crate::io::triangle_limit())
}

/// The document's scene, its `<up_axis>` handled as `up` says: each geometry (under each
/// binding of its materials) a [`Shape`] read once, each `<instance_geometry>` reached
/// through the nodes a placement of it and an item of its own.
pub fn scene_with(bytes: &[u8], up: UpAxis) -> Result<Scene, String> {
    let text = crate::io::text::decode(bytes);
    let doc = Doc::parse(&text)?;
    let root = doc.root;
    if !doc.is(root, "COLLADA") {
        return Err(format!(
            "the root element is <{}>, not <COLLADA>",
            excerpt(&doc.nodes[root].name)
        ));
    }
    let ids = doc.ids();
    let (unit, scale) = unit_of(&doc, root)?;
    let mut top = scaling([scale; 3]);
    if up == UpAxis::ToZ {
        top = then(&top, &up_rotation(&doc, root)?);
    }
    let mut out = Placer {
        doc: &doc,
        ids: &ids,
        scene: Scene {
            unit: Some(unit),
            ..Scene::default()
        },
        shape_of: HashMap::new(),
        read: HashMap::new(),
    };
    match scene_root(&doc, root, &ids)? {
        Some(scene) => {
            // count before placing: <instance_node> may reuse a node many times per level
            let mut memo = HashMap::new();
            let (mut triangles, mut placements) = (0u64, 0u64);
            for node in doc.children(scene, "node") {
                let (t, p) = out.count(node, 0, &mut memo)?;
                triangles = triangles.saturating_add(t);
                placements = placements.saturating_add(p);
            }
            crate::mesh::budget::reserve(placements.saturating_mul(PLACEMENT_BYTES), || {
                format!(
                    "the scene places geometries {placements} times ({triangles} triangles \
                     in all); those placements"
                )
            })?;
            for node in doc.children(scene, "node") {
                out.node(node, &top, 0)?;
            }
        }
        // no scene: every geometry where it was modelled
        None => {
            for lib in doc.children(root, "library_geometries") {
                for g in doc.children(lib, "geometry") {
                    let name = doc
                        .attr(g, "name")
                        .or(doc.attr(g, "id"))
                        .unwrap_or("geometry");
                    out.geometry(g, name, &top, &HashMap::new())?;
                }
            }
        }
    }
    if out.scene.expanded_triangles() == 0 {
        return Err("the document has no triangles (no instanced <triangles>, \
                    <polylist> or <polygons> with faces)"
            .into());
    }
    Ok(out.scene)
}

/// The declared unit, and the factor to metres when it is not one massprop names.
fn unit_of(doc: &Doc, root: usize) -> Result<(LengthUnit, f64), String> {
    let Some(asset) = doc.child(root, "asset") else {
        return Ok((LengthUnit::M, 1.0));
    };
    let Some(unit) = doc.child(asset, "unit") else {
        return Ok((LengthUnit::M, 1.0));
    };
    let meter = doc.attr(unit, "meter").unwrap_or("1");
    let m: f64 = meter
        .trim()
        .parse()
        .ok()
        .filter(|m: &f64| m.is_finite() && *m > 0.0)
        .ok_or_else(|| format!("<unit meter='{}'> is not a positive number", excerpt(meter)))?;
    // 0.0254 written as 0.025400 or 2.54e-2 is still the inch
    match LengthUnit::ALL
        .iter()
        .find(|u| (u.metres() - m).abs() <= 1e-12 * m)
    {
        Some(u) => Ok((*u, 1.0)),
        None => Ok((LengthUnit::M, m)),
    }
}

fn up_rotation(doc: &Doc, root: usize) -> Result<Affine, String> {
    let axis = doc
        .child(root, "asset")
        .and_then(|a| doc.child(a, "up_axis"))
        .map(|u| doc.nodes[u].text.trim().to_string())
        .unwrap_or_else(|| "Y_UP".into());
    Ok(match axis.as_str() {
        "Z_UP" => IDENTITY,
        // +y → +z, +z → -y
        "Y_UP" => from_column_vector_rows([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, -1.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
        ]),
        // +x → +z, +z → -x
        "X_UP" => from_column_vector_rows([
            [0.0, 0.0, -1.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
        ]),
        other => {
            return Err(format!(
                "<up_axis> '{}' is not X_UP, Y_UP or Z_UP",
                excerpt(other)
            ))
        }
    })
}

/// The `<visual_scene>` the `<scene>` instances, else the first one.
fn scene_root(doc: &Doc, root: usize, ids: &HashMap<&str, usize>) -> Result<Option<usize>, String> {
    if let Some(url) = doc
        .child(root, "scene")
        .and_then(|s| doc.child(s, "instance_visual_scene"))
        .and_then(|i| doc.attr(i, "url"))
    {
        return Ok(Some(doc.target(ids, url, "visual_scene")?));
    }
    Ok(doc
        .children(root, "library_visual_scenes")
        .flat_map(|l| doc.children(l, "visual_scene"))
        .next())
}

/// Places the scene's geometry.
struct Placer<'d> {
    doc: &'d Doc,
    ids: &'d HashMap<&'d str, usize>,
    scene: Scene,
    /// The shape each geometry became under each binding of its materials.
    shape_of: HashMap<(usize, Vec<Option<Material>>), usize>,
    /// Per geometry, its triangles as position indices, read once.
    read: HashMap<usize, std::rc::Rc<Vec<Polys>>>,
}

impl Placer<'_> {
    /// The triangles a node expands to and the placements of geometries that makes
    /// (saturating), its instances' included; a node reached again while it is being
    /// counted is a cycle.
    fn count(
        &mut self,
        node: usize,
        depth: usize,
        memo: &mut HashMap<usize, Option<(u64, u64)>>,
    ) -> Result<(u64, u64), String> {
        if depth > MAX_DEPTH {
            return Err(format!("the nodes nest more than {MAX_DEPTH} deep"));
        }
        match memo.get(&node) {
            Some(Some(n)) => return Ok(*n),
            Some(None) => {
                let name = self
                    .doc
                    .attr(node, "id")
                    .or(self.doc.attr(node, "name"))
                    .unwrap_or("?");
                return Err(format!(
                    "node '{}' instances itself through <instance_node> (a cycle)",
                    excerpt(name)
                ));
            }
            None => {}
        }
        memo.insert(node, None);
        let doc = self.doc;
        let mut n = (0u64, 0u64);
        for &c in &doc.nodes[node].children {
            let url = doc.attr(c, "url").unwrap_or("");
            let geometry = |this: &mut Self, g: usize| -> Result<(u64, u64), String> {
                let t: u64 = this
                    .primitives(g)?
                    .iter()
                    .map(|p| p.triangles.len() as u64)
                    .sum();
                Ok((t, 1))
            };
            let more = match doc.nodes[c].name.as_str() {
                "node" => self.count(c, depth + 1, memo)?,
                "instance_node" => {
                    let target = doc.target(self.ids, url, "node")?;
                    self.count(target, depth + 1, memo)?
                }
                "instance_geometry" => {
                    let g = doc.target(self.ids, url, "geometry")?;
                    geometry(self, g)?
                }
                "instance_controller" => match skin_geometry(doc, self.ids, url)? {
                    Some((g, _)) => geometry(self, g)?,
                    None => (0, 0),
                },
                _ => (0, 0),
            };
            n = (n.0.saturating_add(more.0), n.1.saturating_add(more.1));
        }
        memo.insert(node, Some(n));
        Ok(n)
    }

    /// A geometry's primitives, read once.
    fn primitives(&mut self, g: usize) -> Result<std::rc::Rc<Vec<Polys>>, String> {
        if let Some(p) = self.read.get(&g) {
            return Ok(p.clone());
        }
        let id = self.doc.attr(g, "id").unwrap_or("?");
        let p = std::rc::Rc::new(
            read_geometry(self.doc, self.ids, g)
                .map_err(|e| format!("geometry '{}': {e}", excerpt(id)))?,
        );
        self.read.insert(g, p.clone());
        Ok(p)
    }

    fn node(&mut self, node: usize, parent: &Affine, depth: usize) -> Result<(), String> {
        if depth > MAX_DEPTH {
            return Err(format!(
                "the nodes nest more than {MAX_DEPTH} deep (or <instance_node>s form a cycle)"
            ));
        }
        let doc = self.doc;
        let mut t = *parent;
        let name = doc
            .attr(node, "name")
            .or(doc.attr(node, "id"))
            .unwrap_or("node")
            .to_string();
        for &c in &doc.nodes[node].children {
            let step = match doc.nodes[c].name.as_str() {
                "matrix" => Some(matrix(doc, c)?),
                "translate" => Some(translation(numbers::<3>(doc, c)?)),
                "scale" => Some(scaling(numbers::<3>(doc, c)?)),
                "rotate" => {
                    let [x, y, z, degrees] = numbers::<4>(doc, c)?;
                    Some(rotation([x, y, z], degrees).ok_or("<rotate> about a zero axis")?)
                }
                "lookat" | "skew" => {
                    return Err(format!(
                        "node '{}': <{}> transforms are not read",
                        excerpt(&name),
                        doc.nodes[c].name
                    ))
                }
                _ => None,
            };
            if let Some(s) = step {
                // the node's matrix is its transforms' product in document order: the
                // later one acts on a point first
                t = then(&s, &t);
            }
        }
        for &c in &doc.nodes[node].children {
            match doc.nodes[c].name.as_str() {
                "node" => self.node(c, &t, depth + 1)?,
                "instance_node" => {
                    let url = doc.attr(c, "url").unwrap_or("");
                    let target = doc.target(self.ids, url, "node")?;
                    self.node(target, &t, depth + 1)?;
                }
                "instance_geometry" => {
                    let url = doc.attr(c, "url").unwrap_or("");
                    let g = doc.target(self.ids, url, "geometry")?;
                    self.geometry(g, &name, &t, &bound_materials(doc, c))?;
                }
                "instance_controller" => {
                    let url = doc.attr(c, "url").unwrap_or("");
                    if let Some((g, bind)) = skin_geometry(doc, self.ids, url)? {
                        self.geometry(g, &name, &then(&bind, &t), &bound_materials(doc, c))?;
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    fn geometry(
        &mut self,
        g: usize,
        name: &str,
        t: &Affine,
        materials: &HashMap<String, String>,
    ) -> Result<(), String> {
        let polys = self.primitives(g)?;
        // each primitive's material as this instance binds it
        let symbols: Vec<Option<Material>> = polys
            .iter()
            .map(|p| {
                p.material
                    .as_ref()
                    .map(|s| materials.get(s).unwrap_or(s).as_str().into())
            })
            .collect();
        let key = (g, symbols);
        let shape = match self.shape_of.get(&key) {
            Some(&s) => s,
            None => {
                let stored = self.scene.stored_triangles()
                    + polys.iter().map(|p| p.triangles.len() as u64).sum::<u64>();
                if stored > crate::io::triangle_limit() {
                    return Err(crate::io::too_many_triangles(stored, "the scene"));
                }
                let mut shape = Shape::default();
                for (p, symbol) in polys.iter().zip(&key.1) {
                    let base = (shape.vertices.len() / 3) as u32;
                    shape.vertices.extend(p.positions.iter().flatten());
                    for tri in &p.triangles {
                        shape.faces.extend(tri.map(|i| base + i));
                        shape.materials.push(symbol.clone());
                    }
                }
                self.scene.shapes.push(shape);
                self.shape_of.insert(key, self.scene.shapes.len() - 1);
                self.scene.shapes.len() - 1
            }
        };
        self.scene.placements.push(Placement {
            shape,
            transform: *t,
            item: self.scene.items.len(),
        });
        self.scene.items.push(name.to_string());
        Ok(())
    }
}

/// The geometry a controller's `<skin>` deforms, and its bind-shape matrix (`None` for
/// a morph, which has no geometry of its own to place).
fn skin_geometry(
    doc: &Doc,
    ids: &HashMap<&str, usize>,
    url: &str,
) -> Result<Option<(usize, Affine)>, String> {
    let ctrl = doc.target(ids, url, "controller")?;
    let Some(skin) = doc.child(ctrl, "skin") else {
        return Ok(None);
    };
    let g = doc.target(ids, doc.attr(skin, "source").unwrap_or(""), "geometry")?;
    let bind = match doc.child(skin, "bind_shape_matrix") {
        Some(b) => matrix(doc, b)?,
        None => IDENTITY,
    };
    Ok(Some((g, bind)))
}

/// `<bind_material>`'s symbols → the names of the materials they stand for.
fn bound_materials(doc: &Doc, instance: usize) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let Some(bind) = doc.child(instance, "bind_material") else {
        return out;
    };
    for tc in doc.children(bind, "technique_common") {
        for im in doc.children(tc, "instance_material") {
            if let (Some(sym), Some(target)) = (doc.attr(im, "symbol"), doc.attr(im, "target")) {
                out.insert(sym.to_string(), target.trim_start_matches('#').to_string());
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit cube's 8 corners and 6 quads, as a polylist.
    fn cube(extra_node: &str, unit: &str) -> String {
        format!(
            r##"<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset>{unit}<up_axis>Z_UP</up_axis></asset>
 <library_geometries><geometry id="cube" name="cube"><mesh>
  <source id="pos"><float_array id="pos-a" count="24">0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1</float_array>
   <technique_common><accessor source="#pos-a" count="8" stride="3">
    <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
   </accessor></technique_common></source>
  <source id="nrm"><float_array id="nrm-a" count="3">0 0 1</float_array>
   <technique_common><accessor source="#nrm-a" count="1" stride="3"/></technique_common></source>
  <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
  <polylist count="6" material="steel">
   <input semantic="VERTEX" source="#verts" offset="0"/>
   <input semantic="NORMAL" source="#nrm" offset="1"/>
   <vcount>4 4 4 4 4 4</vcount>
   <p>0 0 3 0 2 0 1 0  4 0 5 0 6 0 7 0  0 0 1 0 5 0 4 0  1 0 2 0 6 0 5 0  2 0 3 0 7 0 6 0  3 0 0 0 4 0 7 0</p>
  </polylist>
 </mesh></geometry></library_geometries>
 <library_nodes><node id="lib-cube" name="lib-cube"><instance_geometry url="#cube"/></node></library_nodes>
 <library_visual_scenes><visual_scene id="scene">
  <node name="a"><translate>10 0 0</translate><instance_geometry url="#cube"/></node>
  {extra_node}
 </visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>"##
        )
    }

    fn signed_volume(v: crate::MeshView<'_>) -> f64 {
        (0..v.face_count())
            .map(|f| {
                let [a, b, c] = v.triangle(f);
                let cross = [
                    b[1] * c[2] - b[2] * c[1],
                    b[2] * c[0] - b[0] * c[2],
                    b[0] * c[1] - b[1] * c[0],
                ];
                (a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]) / 6.0
            })
            .sum()
    }

    fn volume(m: &Mesh) -> f64 {
        signed_volume(m.view())
    }

    #[test]
    fn what_is_written_reads_back_bit_for_bit_with_its_parts() {
        let mut m = crate::shapes::uv_sphere(5, 7).map_vertices(|p| p.map(|c| c * 0.1 + 1e-3));
        let n = m.faces.len() / 3;
        m.parts = vec![
            crate::Part {
                name: "top & <cap>".into(),
                faces: 0..n / 2,
            },
            crate::Part {
                name: "rest".into(),
                faces: n / 2..n,
            },
        ];
        m.unit = Some(LengthUnit::In);
        let back = parse(to_text(&m).as_bytes()).unwrap();
        assert_eq!(back.unit, Some(LengthUnit::In));
        assert_eq!(back.parts.len(), 2);
        assert_eq!(back.parts[0].name, "top & <cap>");
        assert_eq!(back.parts[1].faces, n / 2..n);
        for f in 0..n {
            assert_eq!(back.view().triangle(f), m.view().triangle(f));
        }
    }

    #[test]
    fn a_polylist_cube_is_placed_by_its_node() {
        let m = parse(cube("", "").as_bytes()).unwrap();
        assert_eq!(m.faces.len() / 3, 12);
        assert!((volume(&m) - 1.0).abs() < 1e-14);
        let xs: Vec<f64> = m.vertices.chunks(3).map(|p| p[0]).collect();
        assert!(xs.iter().all(|&x| x == 10.0 || x == 11.0));
        assert_eq!(m.parts.len(), 1);
        assert_eq!(m.parts[0].name, "a");
        assert_eq!(m.unit, Some(LengthUnit::M));
    }

    #[test]
    fn nodes_compose_in_document_order_and_mirrors_keep_the_outside_out() {
        // rotate 90° about z, then scale x by -2: a mirrored, stretched cube of volume 2
        let extra = r##"<node name="b"><rotate>0 0 1 90</rotate><scale>-2 1 1</scale>
            <instance_node url="#lib-cube"/></node>"##;
        let m = parse(cube(extra, "").as_bytes()).unwrap();
        assert_eq!(m.parts.len(), 2);
        let b = m.part_view(&m.parts[1]).unwrap();
        let vol = signed_volume(b);
        assert!((vol - 2.0).abs() < 1e-15, "{vol}");
        // p = R · S · p0: (1, 0, 0) → S → (-2, 0, 0) → R → (0, -2, 0)
        let corners: Vec<[f64; 3]> = (0..b.face_count()).flat_map(|f| b.triangle(f)).collect();
        let lo = [0, 1, 2].map(|k| corners.iter().map(|p| p[k]).fold(f64::MAX, f64::min));
        let hi = [0, 1, 2].map(|k| corners.iter().map(|p| p[k]).fold(f64::MIN, f64::max));
        assert!(
            (lo[1] + 2.0).abs() < 1e-15 && hi[1].abs() < 1e-15,
            "{lo:?} {hi:?}"
        );
        // (0, 1, 0) → S → (0, 1, 0) → R → (-1, 0, 0)
        assert!(
            (lo[0] + 1.0).abs() < 1e-15 && hi[0].abs() < 1e-15,
            "{lo:?} {hi:?}"
        );
    }

    #[test]
    fn the_unit_is_declared_or_applied() {
        let mm = parse(cube("", r#"<unit name="millimeter" meter="0.001"/>"#).as_bytes()).unwrap();
        assert_eq!(mm.unit, Some(LengthUnit::Mm));
        assert!((volume(&mm) - 1.0).abs() < 1e-14);
        let odd = parse(cube("", r#"<unit name="span" meter="0.5"/>"#).as_bytes()).unwrap();
        assert_eq!(odd.unit, Some(LengthUnit::M));
        assert!((volume(&odd) - 0.125).abs() < 1e-15);
    }

    #[test]
    fn cycles_and_bad_references_are_refused_with_a_reason() {
        let cyc = cube(
            r##"<node id="loop" name="loop"><instance_node url="#loop"/></node>"##,
            "",
        );
        assert!(parse(cyc.as_bytes()).unwrap_err().contains("cycle"));
        let bad = cube("", "").replace("#verts", "#nowhere");
        assert!(parse(bad.as_bytes())
            .unwrap_err()
            .contains("names no element"));
        let past = cube("", "").replace("3 0 7 0 6 0", "3 0 7 0 9 0");
        assert!(parse(past.as_bytes())
            .unwrap_err()
            .contains("past the 8 positions"));
        let cut = &cube("", "")[..900];
        assert!(parse(cut.as_bytes()).is_err());
        assert!(parse(b"<robot/>").unwrap_err().contains("not <COLLADA>"));
    }

    #[test]
    fn triangles_strips_fans_and_polygons_all_close_the_cube() {
        let tris = "<triangles count=\"12\"><input semantic=\"VERTEX\" source=\"#verts\" offset=\"0\"/>\
            <p>0 3 2 0 2 1 4 5 6 4 6 7 0 1 5 0 5 4 1 2 6 1 6 5 2 3 7 2 7 6 3 0 4 3 4 7</p></triangles>";
        let polys = "<polygons count=\"6\"><input semantic=\"VERTEX\" source=\"#verts\" offset=\"0\"/>\
            <p>0 3 2 1</p><p>4 5 6 7</p><p>0 1 5 4</p><p>1 2 6 5</p><p>2 3 7 6</p><p>3 0 4 7</p></polygons>";
        // strips: 0 3 1 2 → (0 3 1) (1 3 2) wound alternately = the bottom quad
        let strips = "<tristrips count=\"6\"><input semantic=\"VERTEX\" source=\"#verts\" offset=\"0\"/>\
            <p>0 3 1 2</p><p>4 5 7 6</p><p>0 1 4 5</p><p>1 2 5 6</p><p>2 3 6 7</p><p>3 0 7 4</p></tristrips>";
        for prim in [tris, polys, strips] {
            let doc = cube("", "");
            let start = doc.find("<polylist").unwrap();
            let end = doc.find("</polylist>").unwrap() + "</polylist>".len();
            let m = parse(format!("{}{prim}{}", &doc[..start], &doc[end..]).as_bytes()).unwrap();
            assert_eq!(m.faces.len() / 3, 12, "{prim}");
            assert!((volume(&m) - 1.0).abs() < 1e-14, "{prim}");
        }
    }
}
