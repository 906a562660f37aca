//! The mass properties as a person reads them, once for the command line, the HTML
//! report and the browser page: in report units (a length and a mass unit), each block
//! of figures in one notation ([`super::figures`]), units written `mm³` and `g·mm²`
//! (`mm^3` and `g*mm^2` in ASCII), and the same table as tab-separated values for a
//! spreadsheet. JSON, batch records and robot files keep SI with every digit.
//!
//! The default report units, when the result has a unit: lengths in the mesh's unit
//! (given or declared by the file), and grams below one kilogram, kilograms from one
//! kilogram up (so the mass reads between 0.001 and 1000 for anything from a milligram
//! to a tonne; pounds only when asked). Without a unit, the mesh units `L` and `M`.
//!
//! ```
//! use massprop::record::readable::{table, Style};
//! use massprop::record::result::properties;
//! let cube = massprop::shapes::box_mesh([0.0; 3], [2.0; 3]);
//! let p = massprop::MassProperties::from_mesh(&cube.view(), 1.0).unwrap();
//! let t = table(&properties(&p, None), None, false, Style::Unicode).unwrap();
//! assert!(t.text().contains("volume              8  L³"));
//! assert!(t.text().contains("surface area       24  L²"));
//! ```
use super::figures::{aligned, block, block_at_scale, trimmed, Block, Digits, DEFAULT_DIGITS};
use super::value::Value;
use crate::mesh::units::LengthUnit;
use crate::numeric::decimal::significant;
use crate::{Error, Result};

/// A unit of mass for what a person reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MassUnit {
    /// Kilogram.
    Kg,
    /// Gram.
    G,
    /// Avoirdupois pound, 0.45359237 kg exactly.
    Lb,
}

impl MassUnit {
    /// Kilograms per unit.
    pub fn kilograms(self) -> f64 {
        match self {
            MassUnit::Kg => 1.0,
            MassUnit::G => 1e-3,
            MassUnit::Lb => 0.45359237,
        }
    }

    /// The symbol: `kg`, `g`, `lb`.
    pub fn symbol(self) -> &'static str {
        match self {
            MassUnit::Kg => "kg",
            MassUnit::G => "g",
            MassUnit::Lb => "lb",
        }
    }

    fn parse(name: &str) -> Option<MassUnit> {
        Some(match name.trim().to_ascii_lowercase().as_str() {
            "kg" | "kilogram" | "kilograms" => MassUnit::Kg,
            "g" | "gram" | "grams" => MassUnit::G,
            "lb" | "lbs" | "pound" | "pounds" => MassUnit::Lb,
            _ => return None,
        })
    }
}

/// The units a person reads the results in; either may be left to the default.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ReportUnits {
    /// The length unit (default: the mesh's).
    pub length: Option<LengthUnit>,
    /// The mass unit (default: g below 1 kg, else kg).
    pub mass: Option<MassUnit>,
}

impl ReportUnits {
    /// Parses `mm,g`, `in lb`, `g` (a length and a mass unit in either order,
    /// separated by a comma or spaces; either may be left out).
    pub fn parse(text: &str) -> Result<ReportUnits> {
        let mut out = ReportUnits::default();
        let words: Vec<&str> = text
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|w| !w.is_empty())
            .collect();
        if words.is_empty() {
            return Err(bad(text, "it names no unit"));
        }
        for w in words {
            if let Some(m) = MassUnit::parse(w) {
                if out.mass.replace(m).is_some() {
                    return Err(bad(text, "it names two mass units"));
                }
            } else if let Ok(l) = LengthUnit::parse(w) {
                if out.length.replace(l).is_some() {
                    return Err(bad(text, "it names two length units"));
                }
            } else {
                return Err(bad(text, &format!("'{w}' is not one of them")));
            }
        }
        Ok(out)
    }
}

fn bad(text: &str, why: &str) -> Error {
    let lengths: Vec<&str> = LengthUnit::ALL.iter().map(|u| u.symbol()).collect();
    Error::InvalidArgument(format!(
        "report units '{text}': {why} (give a length unit, {}, and a mass unit, kg, g, lb, \
         such as 'mm,g')",
        lengths.join(", ")
    ))
}

/// How units are written: `mm³`, `g·mm²` (terminals, HTML) or `mm^3`, `g*mm^2` (logs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Superscripts and the middle dot.
    Unicode,
    /// ASCII only.
    Ascii,
}

impl Style {
    /// `Unicode` when `unicode`, else `Ascii`.
    pub fn of(unicode: bool) -> Style {
        if unicode {
            Style::Unicode
        } else {
            Style::Ascii
        }
    }
}

/// One line of a table.
#[derive(Debug, Clone, PartialEq)]
pub enum Line {
    /// A labelled row of figures and their unit (its power of ten included).
    Figures {
        /// What they are (`volume`); empty for a matrix's row.
        label: String,
        /// The figures, padded so that the block lines up.
        shown: Vec<String>,
        /// The same figures as numbers a spreadsheet reads.
        plain: Vec<String>,
        /// The block's power of ten (`×10⁻⁶`), empty for none.
        scale: String,
        /// The unit (`kg·m²`).
        unit: String,
    },
    /// A line of text: a heading, a note, a warning.
    Text(String),
}

/// A result as a person reads it.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The length unit the table uses, as a symbol (`mm`, `um`; `L` in mesh units).
    pub length: String,
    /// The mass unit (`g`, or `M`).
    pub mass: String,
    /// Its lines.
    pub lines: Vec<Line>,
}

impl Table {
    /// The table as text: a label column, the figures right-aligned, the unit.
    pub fn text(&self) -> String {
        // a run of rows shares its label column (18 wide, or its longest label)
        let mut label_width = vec![18; self.lines.len()];
        let mut start = 0;
        for end in 0..=self.lines.len() {
            if end == self.lines.len() || matches!(self.lines[end], Line::Text(_)) {
                let widest = self.lines[start..end]
                    .iter()
                    .map(|l| match l {
                        Line::Figures { label, .. } => label.chars().count(),
                        Line::Text(_) => 0,
                    })
                    .fold(18, usize::max);
                label_width[start..end].iter_mut().for_each(|w| *w = widest);
                start = end + 1;
            }
        }
        let mut out = Vec::new();
        for (line, &lw) in self.lines.iter().zip(&label_width) {
            match line {
                Line::Text(t) => out.push(format!("  {t}")),
                Line::Figures {
                    label,
                    shown,
                    scale,
                    unit,
                    ..
                } => {
                    let width = shown.iter().map(|s| s.chars().count()).max().unwrap_or(0);
                    let figures: Vec<String> = shown
                        .iter()
                        .map(|s| {
                            format!(
                                "{s:>w$}",
                                w = if shown.len() > 1 {
                                    width.max(12)
                                } else {
                                    width
                                }
                            )
                        })
                        .collect();
                    let head = if label.is_empty() {
                        "    ".to_string()
                    } else {
                        format!("  {label:<lw$} ")
                    };
                    let unit = format!("{scale} {unit}");
                    let line = format!("{head}{}  {}", figures.join("  "), unit.trim());
                    out.push(line.trim_end().to_string());
                }
            }
        }
        out.join("\n")
    }

    /// The table as tab-separated values: label, figures, unit per row; text lines as
    /// one cell.
    pub fn tsv(&self) -> String {
        let mut out = Vec::new();
        for line in &self.lines {
            match line {
                Line::Text(t) => out.push(t.replace('\t', " ")),
                Line::Figures {
                    label, plain, unit, ..
                } => {
                    let mut cells = vec![label.clone()];
                    cells.extend(plain.iter().cloned());
                    cells.push(unit.clone());
                    out.push(cells.join("\t"));
                }
            }
        }
        out.join("\n") + "\n"
    }

    /// The table as an HTML `<table class="figures">`: a row per line, the figures in
    /// cells of class `num` (the page and the HTML report draw this).
    pub fn html(&self) -> String {
        let columns = self
            .lines
            .iter()
            .map(|l| match l {
                Line::Figures { shown, .. } => shown.len(),
                Line::Text(_) => 0,
            })
            .max()
            .unwrap_or(0)
            + 2;
        let mut out = String::from("<table class=\"figures\">\n");
        for line in &self.lines {
            match line {
                Line::Text(t) => out.push_str(&format!(
                    "<tr><td colspan=\"{columns}\" class=\"note\">{}</td></tr>\n",
                    escape(t)
                )),
                Line::Figures {
                    label,
                    shown,
                    scale,
                    unit,
                    ..
                } => {
                    out.push_str(&format!("<tr><th>{}</th>", escape(label)));
                    for f in shown {
                        out.push_str(&format!("<td class=\"num\">{}</td>", escape(f.trim())));
                    }
                    // a short row (a vector beside a part's six figures) ends with one cell
                    let span = columns - 1 - shown.len();
                    let unit = format!("{scale} {unit}");
                    out.push_str(&format!(
                        "<td colspan=\"{span}\" class=\"unit\">{}</td></tr>\n",
                        escape(unit.trim())
                    ));
                }
            }
        }
        out.push_str("</table>");
        out
    }

    /// The table as a record: its units and lines (for the page, which draws it as HTML).
    pub fn to_value(&self) -> Value {
        let lines: Vec<Value> = self
            .lines
            .iter()
            .map(|line| match line {
                Line::Text(t) => Value::map([("text", t.clone().into())]),
                Line::Figures {
                    label,
                    shown,
                    plain,
                    scale,
                    unit,
                } => Value::map([
                    ("label", label.clone().into()),
                    ("figures", shown.clone().into()),
                    ("plain", plain.clone().into()),
                    ("scale", scale.clone().into()),
                    ("unit", unit.clone().into()),
                ]),
            })
            .collect();
        Value::map([
            ("length", self.length.clone().into()),
            ("mass", self.mass.clone().into()),
            ("lines", Value::List(lines)),
            ("text", self.text().into()),
            ("tsv", self.tsv().into()),
            ("html", self.html().into()),
        ])
    }
}

/// `t` as HTML text.
fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The units of a result's figures: `(factor, unit text)` for each dimension.
struct Units {
    /// The length unit as the figures' units write it (`µm` in Unicode).
    length: String,
    /// Its symbol (`um`), and the mass unit's (`g`): what the table says it used.
    length_symbol: String,
    mass: String,
    /// Report units per result unit: of a length, and of a mass.
    per_length: f64,
    per_mass: f64,
    style: Style,
}

impl Units {
    fn of(record: &Value, given: Option<&str>, style: Style) -> Result<Units> {
        let si = record.get("unit").and_then(Value::as_str) == Some("m");
        let given = given.map(ReportUnits::parse).transpose()?;
        if !si {
            if given.is_some() {
                return Err(Error::InvalidArgument(
                    "report units need the mesh's length unit (give the unit the mesh is in); \
                     without it the results are in mesh units"
                        .into(),
                ));
            }
            return Ok(Units {
                length: "L".into(),
                length_symbol: "L".into(),
                mass: "M".into(),
                per_length: 1.0,
                per_mass: 1.0,
                style,
            });
        }
        let given = given.unwrap_or_default();
        let input = record
            .get("input_unit")
            .and_then(Value::as_str)
            .and_then(|u| LengthUnit::parse(u).ok());
        let length = given.length.or(input).unwrap_or(LengthUnit::M);
        let mass_kg = record.get("mass").and_then(Value::as_f64).unwrap_or(1.0);
        let mass = given.mass.unwrap_or(if mass_kg.abs() < 1.0 {
            MassUnit::G
        } else {
            MassUnit::Kg
        });
        let length_text = match (length, style) {
            (LengthUnit::Um, Style::Unicode) => "µm".to_string(),
            (l, _) => l.symbol().to_string(),
        };
        Ok(Units {
            length: length_text,
            length_symbol: length.symbol().into(),
            mass: mass.symbol().into(),
            per_length: 1.0 / length.metres(),
            per_mass: 1.0 / mass.kilograms(),
            style,
        })
    }

    /// The unit text and the factor of a quantity of `mass` to the power `m` and length
    /// to the power `l`.
    fn dim(&self, m: i32, l: i32) -> (String, f64) {
        let unicode = self.style == Style::Unicode;
        let power = |u: &str, p: i32| match (p, unicode) {
            (1, _) => u.to_string(),
            (2, true) => format!("{u}²"),
            (3, true) => format!("{u}³"),
            (p, _) => format!("{u}^{p}"),
        };
        let text = match (m, l) {
            (0, l) => power(&self.length, l),
            (1, 0) => self.mass.clone(),
            (1, l) if l > 0 => {
                let dot = if unicode { "·" } else { "*" };
                format!("{}{dot}{}", self.mass, power(&self.length, l))
            }
            (1, l) => format!("{}/{}", self.mass, power(&self.length, -l)),
            _ => unreachable!("no quantity of another dimension"),
        };
        let factor = int_power(self.per_mass, m) * int_power(self.per_length, l);
        (text, factor)
    }
}

/// `x` to a small whole power, by products (the same bits on every target).
fn int_power(x: f64, n: i32) -> f64 {
    let p = (0..n.abs()).fold(1.0, |p, _| p * x);
    if n < 0 {
        1.0 / p
    } else {
        p
    }
}

/// A field of the record as numbers (a number, a vector, a matrix's rows flattened).
fn numbers(record: &Value, key: &str) -> Vec<f64> {
    fn flat(v: &Value, out: &mut Vec<f64>) {
        match v {
            Value::List(items) => items.iter().for_each(|x| flat(x, out)),
            Value::Null => out.push(f64::INFINITY),
            other => out.push(other.as_f64().unwrap_or(f64::NAN)),
        }
    }
    let mut out = Vec::new();
    if let Some(v) = record.get(key) {
        flat(v, &mut out);
    }
    out
}

/// The uncertainty of each figure of `key`: the larger of its certified error bound and
/// its input sensitivity (nothing when neither was computed).
fn uncertainty(record: &Value, key: &str, n: usize) -> Vec<f64> {
    let mut out = vec![0.0f64; n];
    for suffix in ["error_bound", "input_sensitivity"] {
        for (k, u) in numbers(record, &format!("{key}_{suffix}"))
            .into_iter()
            .enumerate()
        {
            if k < n {
                out[k] = out[k].max(u);
            }
        }
    }
    out
}

/// Builds a table's lines.
struct Builder<'a> {
    record: &'a Value,
    units: Units,
    meaningful: bool,
    lines: Vec<Line>,
}

impl Builder<'_> {
    fn digits(&self, key: &str, n: usize) -> Digits {
        if self.meaningful {
            Digits::Meaningful(uncertainty(self.record, key, n))
        } else {
            Digits::Significant(DEFAULT_DIGITS)
        }
    }

    /// A row of the record's vector `key` in the units of dimension (m, l), one block
    /// on the scale of `reference` (in the record's units) at least.
    fn figures(&mut self, label: &str, key: &str, dim: (i32, i32), digits: Digits, reference: f64) {
        let (unit, factor) = self.units.dim(dim.0, dim.1);
        let values: Vec<f64> = numbers(self.record, key)
            .iter()
            .map(|x| x * factor)
            .collect();
        let digits = scaled(digits, factor);
        self.push_block(label, &values, &unit, 1, &digits, reference * factor);
    }

    fn push_block(
        &mut self,
        label: &str,
        values: &[f64],
        unit: &str,
        rows: usize,
        d: &Digits,
        reference: f64,
    ) {
        let b = block_at_scale(values, d, reference);
        let scale = b.scale(self.units.style == Style::Unicode);
        let cols = values.len() / rows.max(1);
        let shown = aligned_columns(&b.figures, cols);
        let plain = b.plain();
        for r in 0..rows.max(1) {
            let at = r * cols..(r + 1) * cols;
            self.lines.push(Line::Figures {
                label: if r == 0 && rows == 1 {
                    label.into()
                } else {
                    String::new()
                },
                shown: shown[at.clone()].to_vec(),
                plain: plain[at].to_vec(),
                scale: if rows == 1 {
                    scale.clone()
                } else {
                    String::new()
                },
                unit: if rows == 1 {
                    unit.to_string()
                } else {
                    String::new()
                },
            });
        }
    }

    fn text(&mut self, t: impl Into<String>) {
        self.lines.push(Line::Text(t.into()));
    }
}

/// The unit after a block's power of ten: `×10⁻⁶ kg·m²`.
fn unit_after(b: &Block, unit: &str, style: Style) -> String {
    let scale = b.scale(style == Style::Unicode);
    if scale.is_empty() {
        unit.into()
    } else {
        format!("{scale} {unit}")
    }
}

/// Each column of a row-major block of `cols` columns aligned at the point.
fn aligned_columns(figures: &[String], cols: usize) -> Vec<String> {
    let cols = cols.max(1);
    let mut out = figures.to_vec();
    for c in 0..cols {
        let column: Vec<String> = figures.iter().skip(c).step_by(cols).cloned().collect();
        for (r, f) in aligned(&column).into_iter().enumerate() {
            out[r * cols + c] = f;
        }
    }
    out
}

/// The table of a properties record ([`super::result::properties`]) in `units` (a
/// [`ReportUnits`] text; None: the defaults), each figure to the default digits or,
/// with `meaningful`, to the decimal place of its uncertainty (its error bound and
/// input sensitivity, where the record has them).
pub fn table(record: &Value, units: Option<&str>, meaningful: bool, style: Style) -> Result<Table> {
    let units = Units::of(record, units, style)?;
    let (length, mass) = (units.length_symbol.clone(), units.mass.clone());
    let mut b = Builder {
        record,
        units,
        meaningful,
        lines: Vec::new(),
    };
    let text = |k: &str| record.get(k).and_then(Value::as_str).map(str::to_string);
    let shell = text("mode").as_deref() == Some("shell");
    let hull = matches!(record.get("hull"), Some(Value::Bool(true)));
    let what = if hull {
        "convex hull of the vertices".to_string()
    } else {
        text("mode").unwrap_or_default()
    };
    let unit_note = match text("input_unit") {
        Some(u) => {
            let how = if text("unit_source").as_deref() == Some("file") {
                "declared by the file"
            } else {
                "given"
            };
            format!("; mesh unit {u} ({how}), shown in {length} and {mass}")
        }
        None => "; mesh units (no unit given)".into(),
    };
    b.text(format!("{:<18} {what}{unit_note}", "body"));
    scalars(&mut b, shell);
    // the body's size: a coordinate a rounding error from zero is zero on its scale
    let size = numbers(record, "radii_of_gyration")
        .into_iter()
        .filter(|r| r.is_finite())
        .fold(0.0, f64::max);
    let digits = b.digits("center_of_mass", 3);
    b.figures("centre of mass", "center_of_mass", (0, 1), digits, size);
    let (unit, factor) = b.units.dim(1, 2);
    let tensor: Vec<f64> = numbers(record, "inertia")
        .iter()
        .map(|x| x * factor)
        .collect();
    let digits = scaled(b.digits("inertia", 9), factor);
    // a product of inertia a rounding error from zero is zero on the moments' scale
    let largest_moment = numbers(record, "principal_moments")
        .into_iter()
        .filter(|x| x.is_finite())
        .fold(0.0, |m: f64, x| m.max(x.abs()))
        * factor;
    let tensor_block = block_at_scale(&tensor, &digits, largest_moment);
    b.text(format!(
        "inertia about the centre of mass, mesh axes, {} (off-diagonal = {}):",
        unit_after(&tensor_block, &unit, style),
        if style == Style::Unicode {
            "−∫xy dm"
        } else {
            "-integral of xy dm"
        }
    ));
    b.push_block("", &tensor, &unit, 3, &digits, largest_moment);
    let moments_digits = b.digits("principal_moments", 3);
    b.figures(
        "principal moments",
        "principal_moments",
        (1, 2),
        moments_digits,
        0.0,
    );
    if let Some(Line::Figures { unit, .. }) = b.lines.last_mut() {
        unit.push_str(" (ascending)");
    }
    b.text("principal axes (one per row, a right-handed frame):");
    let axes = numbers(record, "principal_axes");
    let digits = if meaningful {
        Digits::Meaningful((0..9).map(|i| axis_uncertainty(record, i / 3)).collect())
    } else {
        Digits::Significant(DEFAULT_DIGITS)
    };
    b.push_block("", &axes, "", 3, &digits, 1.0);
    let digits = if meaningful {
        // in the record's units: `figures` converts them with the radii
        Digits::Meaningful((0..3).map(|k| radius_uncertainty(record, k)).collect())
    } else {
        Digits::Significant(DEFAULT_DIGITS)
    };
    b.figures(
        "radii of gyration",
        "radii_of_gyration",
        (0, 1),
        digits,
        0.0,
    );
    notes(&mut b, meaningful);
    if let Some(Value::List(parts)) = record.get("parts") {
        parts_lines(&mut b, parts, size);
    }
    Ok(Table {
        length,
        mass,
        lines: b.lines,
    })
}

/// The length and mass units a table of `record` uses with `units` (None: the
/// defaults), as symbols (`mm`, `g`; `L`, `M` in mesh units): what a JSON record says
/// its text used, without making the table.
pub fn report_units(record: &Value, units: Option<&str>) -> Result<(String, String)> {
    let u = Units::of(record, units, Style::Ascii)?;
    Ok((u.length_symbol, u.mass))
}

/// The table of an assembly's parts alone ([`super::result::part`] records), for when
/// the whole has no properties: in the units its parts' figures take.
pub fn parts_table(parts: &[Value], units: Option<&str>, style: Style) -> Result<Table> {
    let first = parts.iter().find(|p| p.get("error").is_none());
    let mass: f64 = parts
        .iter()
        .filter_map(|p| p.get("mass").and_then(Value::as_f64))
        .sum();
    let mut record = Value::map([("mass", mass.into())]);
    for key in ["unit", "input_unit"] {
        let v = first
            .and_then(|p| p.get(key))
            .cloned()
            .unwrap_or(Value::Null);
        record.set(key, v);
    }
    let units = Units::of(&record, units, style)?;
    let (length, mass) = (units.length_symbol.clone(), units.mass.clone());
    let mut b = Builder {
        record: &record,
        units,
        meaningful: false,
        lines: Vec::new(),
    };
    parts_lines(&mut b, parts, 0.0);
    Ok(Table {
        length,
        mass,
        lines: b.lines,
    })
}

/// One row per part: density, volume, mass and centre of mass, each column one block
/// (the centres on the scale of `size` at least); a part without properties says why on
/// its row. A shell's parts have an areal density, and no volume without a thickness.
fn parts_lines(b: &mut Builder<'_>, parts: &[Value], size: f64) {
    let ok: Vec<&Value> = parts.iter().filter(|p| p.get("error").is_none()).collect();
    let shell = ok
        .iter()
        .any(|p| p.get("mode").and_then(Value::as_str) == Some("shell"));
    let (density_label, density_dim) = if shell {
        ("areal density", (1, -2))
    } else {
        ("density", (1, -3))
    };
    let (d_unit, d) = b.units.dim(density_dim.0, density_dim.1);
    let (v_unit, v) = b.units.dim(0, 3);
    let (m_unit, m) = b.units.dim(1, 0);
    let (l_unit, l) = b.units.dim(0, 1);
    // a figure a part's record does not have (a shell's volume) is NaN: shown as such
    let one = |p: &Value, k: &str| p.get(k).and_then(Value::as_f64).unwrap_or(f64::NAN);
    let column = |k: &str, f: f64| -> Vec<f64> { ok.iter().map(|p| one(p, k) * f).collect() };
    let digits = Digits::Significant(DEFAULT_DIGITS);
    let density = block(&column("density", d), &digits);
    let volume = block(&column("volume", v), &digits);
    let mass = block(&column("mass", m), &digits);
    let coms: Vec<f64> = ok
        .iter()
        .flat_map(|p| {
            let c = numbers(p, "center_of_mass");
            if c.len() == 3 {
                c
            } else {
                vec![f64::NAN; 3]
            }
        })
        .map(|x| x * l)
        .collect();
    let com = block_at_scale(&coms, &digits, size * l);
    let style = b.units.style;
    b.text(format!(
        "{} part(s): {density_label} ({}), volume ({}), mass ({}), centre of mass ({}):",
        parts.len(),
        unit_after(&density, &d_unit, style),
        unit_after(&volume, &v_unit, style),
        unit_after(&mass, &m_unit, style),
        unit_after(&com, &l_unit, style)
    ));
    let shown_coms = aligned_columns(&com.figures, 3);
    let plain_coms = com.plain();
    let (densities, volumes, masses) = (
        aligned(&density.figures),
        aligned(&volume.figures),
        aligned(&mass.figures),
    );
    let mut k = 0;
    for p in parts {
        let name = p.get("name").and_then(Value::as_str).unwrap_or("?");
        let faces = p.get("faces").and_then(Value::as_f64).unwrap_or(0.0);
        let material = match p.get("material").and_then(Value::as_str) {
            Some(m) => format!(", {m}"),
            None => String::new(),
        };
        let label = format!("'{name}' ({faces} faces{material})");
        if let Some(error) = p.get("error").and_then(Value::as_str) {
            // a row of its own, so that the rows around it keep their label column
            b.lines.push(Line::Figures {
                label,
                shown: Vec::new(),
                plain: Vec::new(),
                scale: String::new(),
                unit: format!("not integrated: {error}"),
            });
            continue;
        }
        let mut shown = vec![densities[k].clone(), volumes[k].clone(), masses[k].clone()];
        shown.extend_from_slice(&shown_coms[3 * k..3 * k + 3]);
        let mut plain = vec![
            density.plain()[k].clone(),
            volume.plain()[k].clone(),
            mass.plain()[k].clone(),
        ];
        plain.extend_from_slice(&plain_coms[3 * k..3 * k + 3]);
        b.lines.push(Line::Figures {
            label,
            shown,
            plain,
            scale: String::new(),
            unit: String::new(),
        });
        k += 1;
    }
}

fn scaled(d: Digits, factor: f64) -> Digits {
    match d {
        Digits::Meaningful(u) => Digits::Meaningful(u.iter().map(|x| x * factor).collect()),
        d => d,
    }
}

/// Volume, area, thickness, density and mass: one figure each, their points aligned.
fn scalars(b: &mut Builder<'_>, shell: bool) {
    let record = b.record;
    let one = |k: &str| numbers(record, k).first().copied();
    let mut rows: Vec<(String, f64, (i32, i32), Digits)> = Vec::new();
    if let Some(v) = one("volume").filter(|v| v.is_finite()) {
        let label = if shell { "material volume" } else { "volume" };
        rows.push((label.into(), v, (0, 3), b.digits("volume", 1)));
    }
    if let Some(a) = one("area") {
        rows.push((
            "surface area".into(),
            a,
            (0, 2),
            Digits::Significant(DEFAULT_DIGITS),
        ));
    }
    let thickness = one("thickness").filter(|t| t.is_finite());
    if let Some(t) = thickness {
        rows.push((
            "wall thickness".into(),
            t,
            (0, 1),
            Digits::Significant(DEFAULT_DIGITS),
        ));
    }
    let density = one("density").unwrap_or(f64::NAN);
    let densities: Vec<f64> = match record.get("parts") {
        Some(Value::List(parts)) => parts
            .iter()
            .filter_map(|p| p.get("density").and_then(Value::as_f64))
            .collect(),
        _ => Vec::new(),
    };
    let mixed = densities.windows(2).any(|w| w[0] != w[1]);
    let (label, dim) = if shell {
        ("areal density", (1, -2))
    } else if mixed {
        ("mean density", (1, -3))
    } else {
        ("density", (1, -3))
    };
    rows.push((
        label.into(),
        density,
        dim,
        Digits::Significant(DEFAULT_DIGITS),
    ));
    if let Some(m) = one("mass") {
        rows.push(("mass".into(), m, (1, 0), b.digits("mass", 1)));
    }
    // each figure its own block (its own power of ten), then the points aligned
    let mut shown = Vec::new();
    let mut out = Vec::new();
    for (label, x, dim, digits) in rows {
        let (unit, factor) = b.units.dim(dim.0, dim.1);
        // one figure to significant digits: its trailing zeros say nothing
        let trim = matches!(digits, Digits::Significant(_));
        let blk = block(&[x * factor], &scaled(digits, factor));
        let figure = &blk.figures[0];
        shown.push(if trim {
            trimmed(figure)
        } else {
            figure.clone()
        });
        let scale = blk.scale(b.units.style == Style::Unicode);
        let mut unit = unit;
        if label == "mean density" {
            unit.push_str(" (parts below)");
        }
        if label == "areal density" {
            if let Some(t) = thickness {
                let (_, f) = b.units.dim(1, -3);
                let bulk = block(&[density / t * f], &Digits::Significant(DEFAULT_DIGITS));
                let (u, _) = b.units.dim(1, -3);
                unit.push_str(&format!(
                    " (= density {} {} x thickness)",
                    bulk.plain()[0],
                    u
                ));
            }
        }
        let plain = blk.plain()[0].clone();
        out.push((
            label,
            if trim { trimmed(&plain) } else { plain },
            scale,
            unit,
        ));
    }
    for ((label, plain, scale, unit), shown) in out.into_iter().zip(aligned(&shown)) {
        b.lines.push(Line::Figures {
            label,
            shown: vec![shown],
            plain: vec![plain],
            scale,
            unit,
        });
    }
}

/// The angle principal axis `k` is known to: the certified one plus the first-order
/// turn `‖ΔI‖_F / gap` the input precision can give it.
fn axis_uncertainty(record: &Value, k: usize) -> f64 {
    let bound = numbers(record, "principal_axes_error_bound");
    let mut angle = bound.get(k).copied().unwrap_or(0.0);
    let sens = numbers(record, "inertia_input_sensitivity");
    if !sens.is_empty() {
        let lam = numbers(record, "principal_moments");
        let at = |j: usize| lam.get(j).copied().unwrap_or(f64::NAN);
        let gap = (0..3)
            .filter(|&j| j != k)
            .map(|j| (at(k) - at(j)).abs())
            .fold(f64::INFINITY, f64::min);
        let norm = sens.iter().map(|x| x * x).sum::<f64>().sqrt();
        angle += if gap > 0.0 { norm / gap } else { f64::INFINITY };
    }
    angle
}

/// Radius of gyration `k` is known to `δr = r (δλ/λ + δm/m) / 2`.
fn radius_uncertainty(record: &Value, k: usize) -> f64 {
    let lam = numbers(record, "principal_moments")
        .get(k)
        .copied()
        .unwrap_or(0.0);
    let r = numbers(record, "radii_of_gyration")
        .get(k)
        .copied()
        .unwrap_or(0.0);
    let m = numbers(record, "mass").first().copied().unwrap_or(0.0);
    if lam <= 0.0 || m <= 0.0 {
        return f64::INFINITY;
    }
    let dl = uncertainty(record, "principal_moments", 3)[k];
    let dm = uncertainty(record, "mass", 1)[0];
    0.5 * r * (dl / lam + dm / m)
}

/// The notes and warnings under the figures; with `meaningful`, what limits the digits.
fn notes(b: &mut Builder<'_>, meaningful: bool) {
    let record = b.record;
    if matches!(record.get("repeated_moments"), Some(Value::List(r)) if r.contains(&Value::Bool(true)))
    {
        b.text("note: repeated principal moments; their axes are any basis of the eigenspace");
    }
    let valid = |k: &str| matches!(record.get(k), Some(Value::Bool(true)));
    if !(valid("positive_definite") && valid("triangle_inequality")) {
        b.text("WARNING: the inertia is not physically valid");
    }
    if let Some(Value::List(w)) = record.get("warnings") {
        for w in w.iter().filter_map(Value::as_str) {
            b.text(format!("warning: {w}"));
        }
    }
    if !meaningful {
        return;
    }
    let (l_unit, l) = b.units.dim(0, 1);
    let (v_unit, v) = b.units.dim(0, 3);
    let one = |k: &str| numbers(record, k).first().copied();
    let sens = one("volume_input_sensitivity");
    if let (Some(c), Some(dv)) = (one("coordinate_precision"), sens) {
        let how = match record.get("coordinate_storage").and_then(Value::as_str) {
            Some("float32") => "as float32 (binary STL, glTF, binary PLY float)",
            Some("float64") => "as float64",
            Some("text") => "as printed digits",
            _ => "with the precision given",
        };
        b.text(format!(
            "{:<18} coordinates stored {how}: each known to ±{} {l_unit}; volume ±{} {v_unit}",
            "input precision",
            significant(c * l, 2),
            significant(dv * v, 2)
        ));
    }
    let bound = one("volume_error_bound");
    if let Some(e) = bound {
        b.text(format!(
            "{:<18} certified error bound of the volume ±{} {v_unit}",
            "arithmetic",
            significant(e * v, 2)
        ));
    }
    if let (Some(dv), Some(e)) = (sens, bound) {
        b.text(if dv > e {
            "note: the file's own precision, not the arithmetic, limits these results; the \
             digits printed are those it leaves meaningful"
        } else {
            "note: the arithmetic, not the file's precision, limits these results"
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::inertia::MassProperties;
    use crate::mesh::shapes::box_mesh;
    use crate::record::result::properties;

    /// A box of 10 × 20 × 30 mm of steel, as SI (the record a `--unit mm` result has).
    fn steel_box() -> Value {
        let b = box_mesh([0.0; 3], [0.01, 0.02, 0.03]);
        let p = MassProperties::from_mesh(&b.view(), 7850.0).unwrap();
        let mut r = properties(&p, None);
        r.set("unit", "m".into());
        r.set("input_unit", "mm".into());
        r
    }

    #[test]
    fn a_millimetre_part_reads_in_millimetres_and_grams() {
        let t = table(&steel_box(), None, false, Style::Unicode).unwrap();
        assert_eq!((t.length.as_str(), t.mass.as_str()), ("mm", "g"));
        let text = t.text();
        // 6000 mm³ of 0.00785 g/mm³ is 47.1 g
        assert!(
            text.contains("volume             6000        mm³\n"),
            "{text}"
        );
        assert!(
            text.contains("density               0.00785  g/mm³\n"),
            "{text}"
        );
        assert!(
            text.contains("mass                 47.1      g\n"),
            "{text}"
        );
        // a centre of mass a rounding error from the origin is zero on the body's scale
        assert!(
            text.contains("centre of mass           0.0000        0.0000"),
            "{text}"
        );
        // Izz = m (a² + b²) / 12 = 47.1 · 500 / 12 g·mm²
        let izz = 47.1 * 500.0 / 12.0;
        assert!(text.contains(&format!("{izz:.2}")), "{text}");
        assert!(text.contains("g·mm²"));
    }

    #[test]
    fn units_given_override_the_defaults_and_ascii_stays_ascii() {
        let t = table(&steel_box(), Some("in, lb"), false, Style::Ascii).unwrap();
        let text = t.text();
        assert!(text.is_ascii(), "{text}");
        assert!(text.contains("in^3") && text.contains("lb*in^2"), "{text}");
        // 6000 mm³ = 0.366142 in³
        assert!(text.contains("0.366142"), "{text}");
        let e = table(&steel_box(), Some("mm, furlong"), false, Style::Ascii).unwrap_err();
        assert!(
            e.to_string().contains("'furlong' is not one of them"),
            "{e}"
        );
        let e = ReportUnits::parse("g kg").unwrap_err();
        assert!(e.to_string().contains("two mass units"), "{e}");
    }

    #[test]
    fn the_html_escapes_and_holds_every_figure() {
        let mut r = steel_box();
        r.set("warnings", Value::List(vec!["a <b> & c".into()]));
        let t = table(&r, None, false, Style::Unicode).unwrap();
        let html = t.html();
        assert!(html.contains("a &lt;b&gt; &amp; c"), "{html}");
        assert!(
            html.contains("<th>mass</th><td class=\"num\">47.1</td>"),
            "{html}"
        );
        let figures: usize = t
            .lines
            .iter()
            .map(|l| match l {
                Line::Figures { shown, .. } => shown.len(),
                Line::Text(_) => 0,
            })
            .sum();
        assert_eq!(html.matches("class=\"num\"").count(), figures);
    }

    #[test]
    fn mesh_units_stay_mesh_units() {
        let b = box_mesh([0.0; 3], [1.0; 3]);
        let p = MassProperties::from_mesh(&b.view(), 1.0).unwrap();
        let r = properties(&p, None);
        let t = table(&r, None, false, Style::Ascii).unwrap();
        assert!(t.text().contains("M*L^2"), "{}", t.text());
        assert!(table(&r, Some("mm,g"), false, Style::Ascii).is_err());
    }

    #[test]
    fn the_tsv_holds_the_numbers_a_spreadsheet_reads() {
        let t = table(&steel_box(), Some("m,kg"), false, Style::Unicode).unwrap();
        let tsv = t.tsv();
        let row = tsv.lines().find(|l| l.starts_with("volume\t")).unwrap();
        let cells: Vec<&str> = row.split('\t').collect();
        let v: f64 = cells[1].parse().unwrap();
        assert!((v - 6e-6).abs() < 1e-12, "{row}");
        assert_eq!(cells[2], "m³");
        assert!(t.text().contains("×10⁻⁶ m³"), "{}", t.text());
    }
}
