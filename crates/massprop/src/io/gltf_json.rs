//! The parts of a glTF document the reader uses, deserialized into small structs.
//!
//! A generic JSON tree costs a B-tree map per object: about 1.2 kB for a primitive like
//! `{"attributes":{"POSITION":0},"indices":1}`, so an 8 MB file of 200 000 primitives
//! took 250 MB before a triangle was read. The nodes and the meshes' primitives, the
//! arrays that grow with a scene, are read here into structs holding only the fields the
//! reader looks at (about 130 bytes a primitive); every other field is skipped unread.
//! Each field keeps the JSON value as given, so the reader checks it and words its error
//! as for the rest of the document; the small top-level arrays (accessors, buffer views,
//! buffers, materials, scenes) stay JSON values.
use serde::Deserialize;
use serde_json::{Map, Value};

/// A JSON value (a field of a node or primitive) by name, as `Value::get` gives it.
pub(crate) trait Fields {
    /// The field `key`, if the object has it (a JSON `null` counts as absent).
    fn field(&self, key: &str) -> Option<&Value>;
}

impl Fields for Value {
    fn field(&self, key: &str) -> Option<&Value> {
        self.get(key)
    }
}

/// The document: nodes and meshes typed, the rest as JSON values.
#[derive(Deserialize, Default)]
#[serde(default)]
pub(crate) struct Document {
    pub nodes: Vec<Node>,
    pub meshes: Vec<MeshDef>,
    asset: Value,
    scene: Option<Value>,
    scenes: Value,
    materials: Value,
    accessors: Value,
    #[serde(rename = "bufferViews")]
    buffer_views: Value,
    buffers: Value,
    #[serde(rename = "extensionsRequired")]
    extensions_required: Value,
}

impl Document {
    /// Splits off the nodes and meshes; the rest as one JSON object, keyed as in the file.
    pub(crate) fn split(self) -> (Vec<Node>, Vec<MeshDef>, Value) {
        let mut rest = Map::new();
        let fields = [
            ("asset", self.asset),
            ("scenes", self.scenes),
            ("materials", self.materials),
            ("accessors", self.accessors),
            ("bufferViews", self.buffer_views),
            ("buffers", self.buffers),
            ("extensionsRequired", self.extensions_required),
        ];
        for (key, v) in fields {
            if !v.is_null() {
                rest.insert(key.into(), v);
            }
        }
        if let Some(s) = self.scene {
            rest.insert("scene".into(), s);
        }
        (self.nodes, self.meshes, Value::Object(rest))
    }
}

/// A node: what places it and what it holds.
#[derive(Deserialize, Default)]
#[serde(default)]
pub(crate) struct Node {
    mesh: Option<Value>,
    children: Option<Value>,
    matrix: Option<Value>,
    translation: Option<Value>,
    rotation: Option<Value>,
    scale: Option<Value>,
    name: Option<Value>,
    extensions: Option<Value>,
}

impl Fields for Node {
    fn field(&self, key: &str) -> Option<&Value> {
        match key {
            "mesh" => self.mesh.as_ref(),
            "children" => self.children.as_ref(),
            "matrix" => self.matrix.as_ref(),
            "translation" => self.translation.as_ref(),
            "rotation" => self.rotation.as_ref(),
            "scale" => self.scale.as_ref(),
            "name" => self.name.as_ref(),
            "extensions" => self.extensions.as_ref(),
            _ => None,
        }
    }
}

/// A mesh: its primitives and name.
#[derive(Deserialize, Default)]
#[serde(default)]
pub(crate) struct MeshDef {
    pub primitives: Vec<Primitive>,
    pub name: Option<Value>,
}

/// A primitive: its mode, positions, indices and material.
#[derive(Deserialize, Default)]
#[serde(default)]
pub(crate) struct Primitive {
    attributes: Attributes,
    indices: Option<Value>,
    mode: Option<Value>,
    material: Option<Value>,
}

/// Of a primitive's attributes, the one that places it.
#[derive(Deserialize, Default)]
#[serde(default)]
struct Attributes {
    #[serde(rename = "POSITION")]
    position: Option<Value>,
}

impl Primitive {
    /// The `POSITION` attribute's accessor.
    pub(crate) fn position(&self) -> Option<&Value> {
        self.attributes.position.as_ref()
    }
}

impl Fields for Primitive {
    fn field(&self, key: &str) -> Option<&Value> {
        match key {
            "indices" => self.indices.as_ref(),
            "mode" => self.mode.as_ref(),
            "material" => self.material.as_ref(),
            _ => None,
        }
    }
}
