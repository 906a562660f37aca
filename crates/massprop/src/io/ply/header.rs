//! The PLY header: the encoding, and each element with its count and typed properties
//! (scalars and lists), read up to `end_header`.
use crate::io::text::excerpt;

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    pub(super) fn parse(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    pub(super) fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

#[derive(Debug)]
pub(super) struct Property {
    pub(super) name: String,
    /// `Some(count type)` for a list property.
    pub(super) list: Option<Scalar>,
    pub(super) value: Scalar,
}

#[derive(Debug)]
pub(super) struct Element {
    pub(super) name: String,
    pub(super) count: usize,
    pub(super) properties: Vec<Property>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Encoding {
    Ascii,
    Little,
    Big,
}

pub(super) struct Header {
    pub(super) encoding: Encoding,
    pub(super) elements: Vec<Element>,
    /// Byte offset of the first data byte.
    pub(super) data_start: usize,
    /// Lines in the header, so ASCII data lines can be numbered.
    pub(super) lines: usize,
}

pub(super) fn parse_header(bytes: &[u8]) -> Result<Header, String> {
    let end_marker = b"end_header";
    let end = bytes
        .windows(end_marker.len())
        .take(1 << 20)
        .position(|w| w == end_marker)
        .ok_or("not a PLY file: no 'end_header' in the first MiB")?;
    let mut data_start = end + end_marker.len();
    // the header ends with the newline after end_header (\n or \r\n)
    if bytes.get(data_start) == Some(&b'\r') {
        data_start += 1;
    }
    if bytes.get(data_start) == Some(&b'\n') {
        data_start += 1;
    }
    // comments may be Latin-1: only the keywords matter
    let text = String::from_utf8_lossy(&bytes[..end]);
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, l)) if l.trim() == "ply" => {}
        _ => return Err("not a PLY file: it does not start with 'ply'".into()),
    }
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut count = 1;
    for (i, line) in lines {
        count = i + 1;
        let lineno = i + 1;
        let tok: Vec<&str> = line.split_whitespace().collect();
        match tok.as_slice() {
            [] | ["comment", ..] | ["obj_info", ..] => {}
            ["format", f, _version] => {
                encoding = Some(match *f {
                    "ascii" => Encoding::Ascii,
                    "binary_little_endian" => Encoding::Little,
                    "binary_big_endian" => Encoding::Big,
                    other => {
                        return Err(format!(
                            "line {lineno}: unknown PLY format '{}'",
                            excerpt(other)
                        ))
                    }
                })
            }
            ["element", name, n] => {
                let count = n.parse::<usize>().map_err(|_| {
                    format!(
                        "line {lineno}: element count '{}' is not a number",
                        excerpt(n)
                    )
                })?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    properties: Vec::new(),
                });
            }
            ["property", "list", ct, vt, name] => {
                let el = elements
                    .last_mut()
                    .ok_or(format!("line {lineno}: property before any element"))?;
                let (Some(c), Some(v)) = (Scalar::parse(ct), Scalar::parse(vt)) else {
                    return Err(format!("line {lineno}: unknown list types '{ct} {vt}'"));
                };
                if matches!(c, Scalar::F32 | Scalar::F64) {
                    return Err(format!(
                        "line {lineno}: a list length cannot be '{}'",
                        excerpt(ct)
                    ));
                }
                el.properties.push(Property {
                    name: name.to_string(),
                    list: Some(c),
                    value: v,
                });
            }
            ["property", t, name] => {
                let el = elements
                    .last_mut()
                    .ok_or(format!("line {lineno}: property before any element"))?;
                let v = Scalar::parse(t).ok_or(format!(
                    "line {lineno}: unknown property type '{}'",
                    excerpt(t)
                ))?;
                el.properties.push(Property {
                    name: name.to_string(),
                    list: None,
                    value: v,
                });
            }
            _ => {
                return Err(format!(
                    "line {lineno}: unexpected header line '{}'",
                    excerpt(line)
                ))
            }
        }
    }
    let encoding = encoding.ok_or("the PLY header has no 'format' line")?;
    Ok(Header {
        encoding,
        elements,
        data_start,
        lines: count + 1,
    })
}
