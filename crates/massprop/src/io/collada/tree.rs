//! A small element tree of a COLLADA document over quick-xml: names without their
//! namespace prefix, attributes, text and children, which the reader walks by index.

use std::collections::HashMap;

use quick_xml::events::Event;

use super::MAX_DEPTH;
use crate::io::text::excerpt;

/// A small element tree of the document (names without namespace prefix).
pub(super) struct Doc {
    pub(super) nodes: Vec<Element>,
    pub(super) root: usize,
}

pub(super) struct Element {
    pub(super) name: String,
    pub(super) attrs: Vec<(String, String)>,
    pub(super) text: String,
    pub(super) children: Vec<usize>,
}

impl Doc {
    pub(super) fn parse(text: &str) -> Result<Doc, String> {
        let mut reader = quick_xml::Reader::from_str(text);
        let mut nodes: Vec<Element> = Vec::new();
        let mut stack: Vec<usize> = Vec::new();
        let mut root = None;
        let open = |e: &quick_xml::events::BytesStart,
                    nodes: &mut Vec<Element>|
         -> Result<usize, String> {
            let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
            let mut attrs = Vec::new();
            for a in e.attributes() {
                let a = a.map_err(|err| format!("bad attribute in <{}>: {err}", excerpt(&name)))?;
                let value = a
                    .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                    .map_err(|err| format!("bad attribute value in <{}>: {err}", excerpt(&name)))?;
                attrs.push((
                    String::from_utf8_lossy(a.key.local_name().as_ref()).into_owned(),
                    value.into_owned(),
                ));
            }
            nodes.push(Element {
                name,
                attrs,
                text: String::new(),
                children: Vec::new(),
            });
            Ok(nodes.len() - 1)
        };
        loop {
            let at = reader.buffer_position();
            let event = reader
                .read_event()
                .map_err(|e| format!("not well-formed XML near byte {at}: {e}"))?;
            match event {
                Event::Start(e) | Event::Empty(e) if stack.is_empty() && root.is_some() => {
                    let _ = e;
                    return Err("more than one root element".into());
                }
                Event::Start(e) => {
                    if stack.len() > 4 * MAX_DEPTH {
                        return Err(format!("elements nest more than {} deep", 4 * MAX_DEPTH));
                    }
                    let k = open(&e, &mut nodes)?;
                    attach(&mut nodes, &stack, k, &mut root);
                    stack.push(k);
                }
                Event::Empty(e) => {
                    let k = open(&e, &mut nodes)?;
                    attach(&mut nodes, &stack, k, &mut root);
                }
                Event::End(_) => {
                    stack.pop();
                }
                Event::Text(t) => {
                    if let Some(&top) = stack.last() {
                        let s = t.decode().map_err(|e| format!("bad text: {e}"))?;
                        nodes[top].text.push_str(&s);
                    }
                }
                Event::CData(t) => {
                    if let Some(&top) = stack.last() {
                        nodes[top].text.push_str(&String::from_utf8_lossy(&t));
                    }
                }
                Event::Eof => break,
                _ => {}
            }
        }
        if !stack.is_empty() {
            return Err("the document ends inside an element (truncated?)".into());
        }
        let root = root.ok_or_else(|| "not XML: no root element".to_string())?;
        Ok(Doc { nodes, root })
    }

    pub(super) fn is(&self, e: usize, name: &str) -> bool {
        self.nodes[e].name == name
    }

    pub(super) fn attr(&self, e: usize, name: &str) -> Option<&str> {
        self.nodes[e]
            .attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    pub(super) fn children<'a>(
        &'a self,
        e: usize,
        name: &'a str,
    ) -> impl Iterator<Item = usize> + 'a {
        self.nodes[e]
            .children
            .iter()
            .copied()
            .filter(move |&c| self.nodes[c].name == name)
    }

    pub(super) fn child(&self, e: usize, name: &str) -> Option<usize> {
        self.children(e, name).next()
    }

    /// Every element by its `id`.
    pub(super) fn ids(&self) -> HashMap<&str, usize> {
        let mut out = HashMap::new();
        for (k, n) in self.nodes.iter().enumerate() {
            if let Some((_, id)) = n.attrs.iter().find(|(a, _)| a == "id") {
                out.entry(id.as_str()).or_insert(k);
            }
        }
        out
    }

    /// The element a `#id` URL points to.
    pub(super) fn target_any(
        &self,
        ids: &HashMap<&str, usize>,
        url: &str,
    ) -> Result<usize, String> {
        let Some(id) = url.strip_prefix('#') else {
            return Err(format!(
                "reference '{}' is not to this document ('#id'): external references are not read",
                excerpt(url)
            ));
        };
        ids.get(id)
            .copied()
            .ok_or_else(|| format!("reference '{}' names no element", excerpt(url)))
    }

    /// [`Doc::target_any`], which must be a `<kind>`.
    pub(super) fn target(
        &self,
        ids: &HashMap<&str, usize>,
        url: &str,
        kind: &str,
    ) -> Result<usize, String> {
        let t = self.target_any(ids, url)?;
        if !self.is(t, kind) {
            return Err(format!(
                "reference '{}' names a <{}>, not a <{kind}>",
                excerpt(url),
                self.nodes[t].name
            ));
        }
        Ok(t)
    }
}

fn attach(nodes: &mut [Element], stack: &[usize], k: usize, root: &mut Option<usize>) {
    match stack.last() {
        Some(&parent) => nodes[parent].children.push(k),
        None => *root = Some(k),
    }
}
