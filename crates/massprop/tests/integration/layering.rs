//! The core's layers import downwards only: numeric < mesh < kernels < surface < body < record < io.
//!
//! Every `crate::` path in every source file (test modules included, comments excluded)
//! is resolved to the layer it names, root re-exports included, and must not name a layer
//! above the file's own. `error.rs` and `lib.rs` sit outside the layers; the error type
//! carries the surface check's report, so `surface/report.rs` must import nothing.
use std::fs;
use std::path::{Path, PathBuf};

const LAYERS: [&str; 7] = [
    "numeric", "mesh", "kernels", "surface", "body", "record", "io",
];

/// The layer of a name at the crate root: a layer itself, or a re-export of one.
fn root_layer(name: &str) -> Option<usize> {
    let layer = match name {
        "Error" | "Remedy" | "Result" | "error" => return None,
        "Mesh" | "MeshView" | "FaceIndex" | "Part" | "LengthUnit" | "shapes" => "mesh",
        "Moments" | "Region" => "kernels",
        "CheckReport" | "Repairs" | "SolidOptions" => "surface",
        "MassProperties"
        | "EquivalentPrimitive"
        | "Match"
        | "Shape"
        | "PrincipalFrame"
        | "SignRule"
        | "Validity"
        | "Request"
        | "Outcome"
        | "compute" => "body",
        other => other,
    };
    Some(
        LAYERS
            .iter()
            .position(|l| *l == layer)
            .unwrap_or_else(|| panic!("crate::{name} is not a known layer or re-export")),
    )
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The first path segment of every `crate::` path in `code` (`crate::{a, b::c}` gives
/// `a` and `b`).
fn crate_paths(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        rest = &rest[at + "crate::".len()..];
        let ident = |s: &str| -> String {
            s.trim_start()
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect()
        };
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            out.extend(group[..end].split(',').map(ident).filter(|s| !s.is_empty()));
        } else {
            out.push(ident(rest));
        }
    }
    out
}

fn code_lines(text: &str) -> String {
    text.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn lower_layers_never_import_higher_ones() {
    // the scanner must see grouped and nested paths and the root's re-exports, or the
    // check below would pass on a tree it cannot read
    let paths = crate_paths("use crate::{Error, body::x, Mesh};\nlet a = crate::kernels::f();");
    assert_eq!(paths, ["Error", "body", "Mesh", "kernels"]);
    assert_eq!(root_layer("MassProperties"), Some(4));
    assert_eq!(root_layer("Result"), None);
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let mut violations = Vec::new();
    let mut checked = 0;
    let mut imports = 0;
    for file in &files {
        let rel = file.strip_prefix(&src).unwrap();
        let top = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_str()
            .unwrap();
        let code = code_lines(&fs::read_to_string(file).unwrap());
        if rel == Path::new("surface/report.rs") {
            assert!(
                crate_paths(&code).is_empty(),
                "surface/report.rs must import nothing: the error type depends on it"
            );
            continue;
        }
        let Some(own) = LAYERS.iter().position(|l| *l == top) else {
            assert!(
                top == "lib.rs" || top == "error.rs",
                "{} is outside every layer",
                rel.display()
            );
            continue;
        };
        checked += 1;
        for name in crate_paths(&code) {
            imports += 1;
            if let Some(layer) = root_layer(&name) {
                if layer > own {
                    violations.push(format!(
                        "{} ({}) imports crate::{name} ({})",
                        rel.display(),
                        LAYERS[own],
                        LAYERS[layer]
                    ));
                }
            }
        }
    }
    assert!(
        checked > 20,
        "only {checked} layered files found under {src:?}"
    );
    assert!(
        imports > 100,
        "only {imports} crate:: paths seen in {checked} files"
    );
    assert!(violations.is_empty(), "{}", violations.join("\n"));
}
