//! The element rows after the header, read value by value: binary (either byte order)
//! or ASCII (a row a line), each with the errors that say where the data ran out or went
//! on past the header's counts.
use super::header::{Header, Scalar};
use crate::io::text::excerpt;

/// Reads element rows value by value.
pub(super) trait Rows {
    fn start_row(&mut self, element: &str, row: usize) -> Result<(), String>;
    fn value(&mut self, t: Scalar, element: &str, row: usize) -> Result<f64, String>;
    fn end_row(&mut self, element: &str, row: usize) -> Result<(), String>;
    fn finish(&mut self) -> Result<(), String>;
}

pub(super) struct BinaryRows<'a> {
    bytes: &'a [u8],
    pos: usize,
    big: bool,
}

impl<'a> BinaryRows<'a> {
    /// The rows of `bytes` after `h`'s header, big-endian when `big`.
    pub(super) fn new(bytes: &'a [u8], h: &Header, big: bool) -> Self {
        BinaryRows {
            bytes,
            pos: h.data_start,
            big,
        }
    }
}

impl Rows for BinaryRows<'_> {
    fn start_row(&mut self, _: &str, _: usize) -> Result<(), String> {
        Ok(())
    }

    fn value(&mut self, t: Scalar, element: &str, row: usize) -> Result<f64, String> {
        let n = t.size();
        let Some(b) = self.bytes.get(self.pos..self.pos + n) else {
            return Err(format!(
                "truncated: the file ends at byte {} inside {element} {row} (the header's \
                 counts promise more data)",
                self.bytes.len()
            ));
        };
        self.pos += n;
        let mut a = [0u8; 8];
        a[..n].copy_from_slice(b);
        if self.big {
            a[..n].reverse();
        }
        Ok(match t {
            Scalar::I8 => a[0] as i8 as f64,
            Scalar::U8 => a[0] as f64,
            Scalar::I16 => i16::from_le_bytes([a[0], a[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([a[0], a[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(a),
        })
    }

    fn end_row(&mut self, _: &str, _: usize) -> Result<(), String> {
        Ok(())
    }

    fn finish(&mut self) -> Result<(), String> {
        let rest = self.bytes.len() - self.pos;
        // a trailing newline or two is common and harmless
        if rest > 2 {
            return Err(format!(
                "{rest} bytes follow the last element declared in the header (from byte {}): \
                 the header's counts are wrong",
                self.pos
            ));
        }
        Ok(())
    }
}

pub(super) struct AsciiRows<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    first_line: usize,
    lineno: usize,
    tokens: std::str::SplitWhitespace<'a>,
    bad_utf8: Option<usize>,
}

impl<'a> AsciiRows<'a> {
    pub(super) fn new(bytes: &'a [u8], h: &Header) -> Self {
        let data = &bytes[h.data_start.min(bytes.len())..];
        let (text, bad_utf8) = match std::str::from_utf8(data) {
            Ok(t) => (t, None),
            Err(e) => (
                // read what is valid; report the rest when it is reached
                std::str::from_utf8(&data[..e.valid_up_to()]).unwrap_or(""),
                Some(h.data_start + e.valid_up_to()),
            ),
        };
        AsciiRows {
            lines: text.lines().enumerate(),
            first_line: h.lines + 1,
            lineno: h.lines,
            tokens: "".split_whitespace(),
            bad_utf8,
        }
    }

    fn ended(&self, element: &str, row: usize) -> String {
        match self.bad_utf8 {
            Some(b) => format!("byte {b}: ASCII PLY data is not text (in {element} {row})"),
            None => format!(
                "the file ends at line {} before {element} {row} (the header's counts \
                 promise more rows)",
                self.lineno
            ),
        }
    }
}

impl Rows for AsciiRows<'_> {
    fn start_row(&mut self, element: &str, row: usize) -> Result<(), String> {
        loop {
            let Some((i, line)) = self.lines.next() else {
                return Err(self.ended(element, row));
            };
            self.lineno = self.first_line + i;
            if !line.trim().is_empty() {
                self.tokens = line.split_whitespace();
                return Ok(());
            }
        }
    }

    fn value(&mut self, t: Scalar, element: &str, row: usize) -> Result<f64, String> {
        let lineno = self.lineno;
        let tok = self
            .tokens
            .next()
            .ok_or_else(|| format!("line {lineno}: {element} {row} has too few values"))?;
        let v: f64 = tok
            .parse()
            .map_err(|_| format!("line {lineno}: '{}' is not a number", excerpt(tok)))?;
        if !matches!(t, Scalar::F32 | Scalar::F64) && v.fract() != 0.0 {
            return Err(format!(
                "line {lineno}: '{}' is not an integer",
                excerpt(tok)
            ));
        }
        Ok(v)
    }

    fn end_row(&mut self, _: &str, _: usize) -> Result<(), String> {
        // values past the declared properties (an undeclared colour, say) are skipped,
        // as other readers do; a row is one line
        Ok(())
    }

    fn finish(&mut self) -> Result<(), String> {
        for (i, line) in self.lines.by_ref() {
            if !line.trim().is_empty() {
                return Err(format!(
                    "line {}: data after the last element declared in the header: the \
                     header's counts are wrong",
                    self.first_line + i
                ));
            }
        }
        Ok(())
    }
}
