//! Hostile files are refused before they cost memory or time: exponential instancing
//! (3MF components, glTF nodes), cycles, devices, buffers outside the glTF's folder or
//! shorter than they say, and zip bombs. Each is generated here, small.
use massprop::io::{self, threemf};
use massprop::shapes::box_mesh;
use massprop::LengthUnit;
use std::io::Write;

/// A 3MF package holding `model` (the XML of the model part).
fn package(model: &str, padding: u64) -> Vec<u8> {
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut w = zip::ZipWriter::new(&mut buf);
        let opt = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .large_file(padding > u32::MAX as u64 / 2);
        w.start_file("3D/3dmodel.model", opt).unwrap();
        w.write_all(model.as_bytes()).unwrap();
        let spaces = vec![b' '; 1 << 20];
        for _ in 0..padding >> 20 {
            w.write_all(&spaces).unwrap();
        }
        w.finish().unwrap();
    }
    buf.into_inner()
}

fn box_object(id: u32) -> String {
    let b = box_mesh([0.5; 3], [1.0; 3]);
    let v: String = b
        .vertices
        .chunks_exact(3)
        .map(|p| format!("<vertex x=\"{}\" y=\"{}\" z=\"{}\"/>", p[0], p[1], p[2]))
        .collect();
    let t: String = b
        .faces
        .chunks_exact(3)
        .map(|f| {
            format!(
                "<triangle v1=\"{}\" v2=\"{}\" v3=\"{}\"/>",
                f[0], f[1], f[2]
            )
        })
        .collect();
    format!("<object id=\"{id}\" type=\"model\"><mesh><vertices>{v}</vertices><triangles>{t}</triangles></mesh></object>")
}

fn model(objects: &str, item: u32) -> String {
    format!(
        "<?xml version=\"1.0\"?><model unit=\"millimeter\" \
         xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\"><resources>\
         {objects}</resources><build><item objectid=\"{item}\"/></build></model>"
    )
}

#[test]
fn exponential_3mf_components_and_cycles_are_refused_before_expanding() {
    // 40 levels, each placing the next object twice: 12 × 2^40 triangles from 3 KB
    let mut objects = box_object(41);
    for k in 1..=40 {
        objects.push_str(&format!(
            "<object id=\"{k}\" type=\"model\"><components><component objectid=\"{n}\"/>\
             <component objectid=\"{n}\"/></components></object>",
            n = k + 1
        ));
    }
    let bytes = package(&model(&objects, 1), 0);
    assert!(bytes.len() < 8_000);
    let t = std::time::Instant::now();
    let e = threemf::parse(&bytes).unwrap_err();
    // the placements alone would not fit: refused before they are made
    assert!(e.contains("places meshes 1099511627776 times"), "{e}");
    assert!(e.contains("13194139533312 triangles in all"), "{e}");
    assert!(e.contains("MASSPROP_MAX_MEMORY"), "{e}");
    assert!(t.elapsed().as_secs_f64() < 1.0);
    // a cycle of components
    let cyc = "<object id=\"1\" type=\"model\"><components><component objectid=\"2\"/>\
               <component objectid=\"2\"/></components></object><object id=\"2\" \
               type=\"model\"><components><component objectid=\"1\"/></components></object>";
    let e = threemf::parse(&package(&model(cyc, 1), 0)).unwrap_err();
    assert!(e.contains("lead back to it (a cycle)"), "{e}");
    // an ordinary nest is fine
    let fine = format!(
        "{}<object id=\"1\" type=\"model\"><components><component objectid=\"2\"/>\
         <component objectid=\"2\" transform=\"1 0 0 0 1 0 0 0 1 5 0 0\"/></components></object>",
        box_object(2)
    );
    assert_eq!(
        threemf::parse(&package(&model(&fine, 1), 0))
            .unwrap()
            .faces
            .len(),
        72
    );
}

#[test]
fn a_zip_bomb_is_refused_by_its_ratio() {
    // 12 triangles, then 201 MiB of spaces: about 200 KiB compressed
    let b = box_mesh([0.5; 3], [1.0; 3]);
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(threemf::to_bytes(
        &b,
        LengthUnit::Mm,
        None,
    )))
    .unwrap();
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("3D/3dmodel.model").unwrap(), &mut xml).unwrap();
    let bomb = package(&xml, 201 << 20);
    assert!(bomb.len() < 2 << 20, "{} bytes", bomb.len());
    let e = threemf::parse(&bomb).unwrap_err();
    assert!(e.contains("zip bomb"), "{e}");
}

#[test]
fn gltf_nodes_with_two_parents_and_buffers_outside_the_folder_are_refused() {
    let doc = |nodes: &str, uri: &str, length: usize| {
        format!(
            r#"{{"asset":{{"version":"2.0"}},"scenes":[{{"nodes":[0]}}],"scene":0,"nodes":{nodes},
            "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}}}}]}}],
            "buffers":[{{"byteLength":{length},"uri":"{uri}"}}],
            "bufferViews":[{{"buffer":0,"byteLength":{length}}}],
            "accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}}]}}"#
        )
    };
    let dir = std::env::temp_dir().join(format!("massprop-hostile-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("inner")).unwrap();
    std::fs::write(dir.join("tri.bin"), [0u8; 36]).unwrap();
    let parse = |text: String, at: &std::path::Path| {
        let path = at.join("scene.gltf");
        std::fs::write(&path, text).unwrap();
        io::load(&path)
            .map(|m| m.faces.len() / 3)
            .map_err(|e| e.to_string())
    };
    assert_eq!(parse(doc(r#"[{"mesh":0}]"#, "tri.bin", 36), &dir), Ok(1));
    // a node listed twice as a child: invalid glTF, and exponential when nested
    let twice = r#"[{"children":[1,1]},{"mesh":0}]"#;
    let e = parse(doc(twice, "tri.bin", 36), &dir).unwrap_err();
    assert!(e.contains("node 1 has two parents"), "{e}");
    // buffers outside the folder, absolute or climbing out
    for uri in ["../tri.bin", "/etc/passwd", "a/../../tri.bin"] {
        let e = parse(doc(r#"[{"mesh":0}]"#, uri, 36), &dir.join("inner")).unwrap_err();
        assert!(e.contains("outside the glTF's folder"), "{uri}: {e}");
    }
    // a path that goes down and up again stays inside: read
    assert_eq!(
        parse(doc(r#"[{"mesh":0}]"#, "inner/../tri.bin", 36), &dir),
        Ok(1)
    );
    // a declared length past the real size: said before anything is read
    let e = parse(doc(r#"[{"mesh":0}]"#, "tri.bin", 1 << 40), &dir).unwrap_err();
    assert!(
        e.contains("has 36 bytes but the buffer declares byteLength"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[cfg(unix)]
#[test]
fn devices_are_not_read() {
    let e = io::load("/dev/zero").unwrap_err().to_string();
    assert!(e.contains("not a regular file"), "{e}");
}

#[test]
fn a_gltf_declaring_more_triangles_than_the_limit_is_refused_before_reading() {
    // one node, one primitive whose index accessor declares 3 billion indices
    let json = r#"{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,
        "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
        "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                     {"bufferView":0,"componentType":5125,"count":3000000000,"type":"SCALAR"}]}"#;
    let t = std::time::Instant::now();
    let e = io::parse("big.gltf", json.as_bytes())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("the scene expands to 1000000000 triangles"),
        "{e}"
    );
    assert!(t.elapsed().as_secs_f64() < 1.0);
}
