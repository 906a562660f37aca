//! The COLLADA writer: a mesh (and its parts) as a COLLADA 1.4.1 document.

use std::collections::HashMap;

use crate::mesh::units::LengthUnit;
use crate::Mesh;

/// The mesh as a COLLADA 1.4.1 document: a `<geometry>` and a `<node>` per part (the
/// whole mesh when it has none), coordinates written to round-trip exactly, the
/// declared unit (metre when none) in `<unit meter>`, `Z_UP`.
pub fn to_text(mesh: &Mesh) -> String {
    use std::fmt::Write;
    let unit = mesh.unit.unwrap_or(LengthUnit::M);
    let whole = [crate::Part {
        name: "mesh".into(),
        faces: 0..mesh.faces.len() / 3,
    }];
    let parts = if mesh.parts.is_empty() {
        &whole[..]
    } else {
        &mesh.parts[..]
    };
    let mut geometries = String::new();
    let mut nodes = String::new();
    for (k, part) in parts.iter().enumerate() {
        let faces = &mesh.faces[3 * part.faces.start..3 * part.faces.end];
        // the part's own vertices, in order of first use
        let mut local = HashMap::new();
        let mut points = String::new();
        let mut p = String::new();
        for &v in faces {
            let next = local.len();
            let i = *local.entry(v).or_insert_with(|| {
                let q = &mesh.vertices[3 * v as usize..3 * v as usize + 3];
                let _ = write!(points, "{:?} {:?} {:?} ", q[0], q[1], q[2]);
                next
            });
            let _ = write!(p, "{i} ");
        }
        let name = xml_escape(&part.name);
        let n = local.len();
        let _ = write!(
            geometries,
            "  <geometry id=\"g{k}\" name=\"{name}\"><mesh>\n   <source id=\"g{k}-p\"><float_array \
             id=\"g{k}-a\" count=\"{}\">{}</float_array>\n    <technique_common><accessor \
             source=\"#g{k}-a\" count=\"{n}\" stride=\"3\"><param name=\"X\" type=\"float\"/><param \
             name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common>\n   \
             </source>\n   <vertices id=\"g{k}-v\"><input semantic=\"POSITION\" source=\"#g{k}-p\"/></vertices>\n   \
             <triangles count=\"{}\"><input semantic=\"VERTEX\" source=\"#g{k}-v\" offset=\"0\"/><p>{}</p></triangles>\n  \
             </mesh></geometry>\n",
            3 * n,
            points.trim_end(),
            faces.len() / 3,
            p.trim_end()
        );
        let _ = writeln!(
            nodes,
            "   <node id=\"n{k}\" name=\"{name}\"><instance_geometry url=\"#g{k}\"/></node>"
        );
    }
    format!(
        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" \
         version=\"1.4.1\">\n <asset><contributor><authoring_tool>massprop</authoring_tool></contributor>\
         <unit name=\"{}\" meter=\"{:?}\"/><up_axis>Z_UP</up_axis></asset>\n <library_geometries>\n{geometries} \
         </library_geometries>\n <library_visual_scenes><visual_scene id=\"scene\">\n{nodes} \
         </visual_scene></library_visual_scenes>\n <scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n",
        unit.symbol(),
        unit.metres()
    )
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
