//! The 3MF package as read: the model part named by the relationships, each entry inflated under a cap against zip bombs, and the model text handed over in bounded lines.

use super::*;
use quick_xml::events::Event;
use std::io::{Read, Seek};

pub(super) fn model_part_name<R: Read + Seek>(
    zip: &mut zip::ZipArchive<R>,
) -> Result<String, String> {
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

pub(super) fn read_entry<R: Read + Seek>(
    zip: &mut zip::ZipArchive<R>,
    name: &str,
) -> Result<Vec<u8>, String> {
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
pub(super) fn inflate_cap(compressed: u64) -> u64 {
    MAX_MODEL_BYTES.min(MAX_RATIO.saturating_mul(compressed.max(1 << 20)))
}

pub(super) fn bomb(name: &str, cap: u64, compressed: u64) -> String {
    format!(
        "'{name}' inflates past {cap} bytes from {compressed} compressed (more than \
         {MAX_RATIO} times, or past {MAX_MODEL_BYTES} bytes): refused as a zip bomb"
    )
}

/// The inflated model part as it streams to the XML parser, counting bytes and keeping
/// where the lines of the last stretch start, so a message can name the line of an
/// error without the whole part in memory.
pub(super) struct Lines<R> {
    pub(super) inner: R,
    pub(super) total: std::rc::Rc<std::cell::Cell<u64>>,
    /// Lines before `recent`'s first entry, and the offsets of recent line ends.
    pub(super) before: u64,
    pub(super) recent: std::collections::VecDeque<u64>,
    /// Bytes since the last `<` or `>`: a run of text the parser would buffer whole.
    pub(super) run: u64,
}

/// The longest text between two tags a model part may hold (3MF has none to speak of;
/// a bomb of whitespace would otherwise be buffered whole by the parser).
pub(super) const MAX_TEXT_RUN: u64 = 16 << 20;

/// Line ends remembered for messages (older ones are only counted).
pub(super) const RECENT_LINES: usize = 1 << 16;

impl<R: Read> Lines<R> {
    pub(super) fn new(inner: R) -> Self {
        Lines {
            inner,
            total: Default::default(),
            before: 0,
            recent: Default::default(),
            run: 0,
        }
    }

    /// `line N` of byte offset `pos`, or `byte N` when its line is no longer known.
    pub(super) fn place(&self, pos: u64) -> String {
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
