//! The text of a text format as programs write it: UTF-8 with or without a byte-order
//! mark, UTF-16 with one (Windows tools), or bytes that are not UTF-8 at all (Latin-1
//! names and comments): only keywords and numbers matter, so bad bytes become U+FFFD.
use std::borrow::Cow;

/// The file's text.
pub(crate) fn decode(bytes: &[u8]) -> Cow<'_, str> {
    if let Some(rest) = bytes.strip_prefix(b"\xef\xbb\xbf") {
        return String::from_utf8_lossy(rest);
    }
    let utf16 = |big: bool, rest: &[u8]| -> Cow<'_, str> {
        let units: Vec<u16> = rest
            .chunks_exact(2)
            .map(|c| {
                if big {
                    u16::from_be_bytes([c[0], c[1]])
                } else {
                    u16::from_le_bytes([c[0], c[1]])
                }
            })
            .collect();
        Cow::Owned(String::from_utf16_lossy(&units))
    };
    if let Some(rest) = bytes.strip_prefix(b"\xff\xfe") {
        return utf16(false, rest);
    }
    if let Some(rest) = bytes.strip_prefix(b"\xfe\xff") {
        return utf16(true, rest);
    }
    String::from_utf8_lossy(bytes)
}

/// At most this many characters of a value read from a file are quoted in a message.
const EXCERPT: usize = 40;

/// A value read from a file as a message quotes it: at most [`EXCERPT`] characters,
/// control and other unprintable characters escaped, and how long it really was when
/// it was cut (a 50 MB token must not become a 50 MB message).
pub(crate) fn excerpt(value: &str) -> String {
    let mut out: String = value
        .chars()
        .take(EXCERPT)
        .flat_map(char::escape_debug)
        .collect();
    let n = value.chars().count();
    if n > EXCERPT {
        out.push_str(&format!("… ({n} characters)"));
    }
    out
}

/// The lines of `text` with `\`-continued lines joined (OBJ), each with the number of
/// its first line.
/// The three coordinates that follow a keyword (`v` in OBJ, `vertex` in ASCII STL) on
/// line `lineno`: each a number and finite, else the reason, naming the line.
pub(crate) fn three_coordinates<'a>(
    tok: &mut impl Iterator<Item = &'a str>,
    keyword: &str,
    lineno: usize,
) -> Result<[f64; 3], String> {
    let mut p = [0.0; 3];
    for c in p.iter_mut() {
        let t = tok
            .next()
            .ok_or_else(|| format!("line {lineno}: '{keyword}' needs 3 coordinates"))?;
        *c = t
            .parse::<f64>()
            .map_err(|_| format!("line {lineno}: '{}' is not a number", excerpt(t)))?;
        if !c.is_finite() {
            return Err(format!(
                "line {lineno}: non-finite coordinate '{}'",
                excerpt(t)
            ));
        }
    }
    Ok(p)
}

pub(crate) fn logical_lines(text: &str) -> impl Iterator<Item = (usize, Cow<'_, str>)> {
    let mut lines = text.lines().enumerate().peekable();
    std::iter::from_fn(move || {
        let (i, first) = lines.next()?;
        if !first.trim_end().ends_with('\\') {
            return Some((i + 1, Cow::Borrowed(first)));
        }
        let mut joined = String::new();
        let mut line = first;
        loop {
            let t = line.trim_end();
            match t.strip_suffix('\\') {
                Some(head) => {
                    joined.push_str(head);
                    joined.push(' ');
                    match lines.next() {
                        Some((_, next)) => line = next,
                        None => break,
                    }
                }
                None => {
                    joined.push_str(line);
                    break;
                }
            }
        }
        Some((i + 1, Cow::Owned(joined)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn byte_order_marks_and_continued_lines() {
        assert_eq!(decode(b"\xef\xbb\xbfv 1 2 3"), "v 1 2 3");
        let utf16: Vec<u8> = [0xff, 0xfe]
            .into_iter()
            .chain("v 1 2 3".encode_utf16().flat_map(|u| u.to_le_bytes()))
            .collect();
        assert_eq!(decode(&utf16), "v 1 2 3");
        assert_eq!(decode(b"# caf\xe9\nv 1"), "# caf\u{fffd}\nv 1");
        let lines: Vec<_> = logical_lines("f 1 2 \\\n  3 4\nv 0 0 0\n")
            .map(|(n, l)| (n, l.into_owned()))
            .collect();
        assert_eq!(
            lines,
            [(1, "f 1 2    3 4".to_string()), (3, "v 0 0 0".to_string())]
        );
    }
}
