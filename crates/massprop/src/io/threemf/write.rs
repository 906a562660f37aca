//! The 3MF writer: a mesh (with its unit and an optional build transform) as a 3MF package.

use crate::mesh::units::LengthUnit;
use crate::Mesh;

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
pub(super) fn package(model: &str) -> Vec<u8> {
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
