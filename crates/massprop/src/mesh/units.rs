//! Length units a mesh can be declared in, and their size in metres.
//!
//! The core integrates in mesh units; a declared unit lets results be reported in SI
//! (m, kg, kg·m²) by scaling them afterwards (see [`crate::MassProperties::scaled`]),
//! so the integrated geometry is never rounded by a unit conversion.
use crate::numeric::accumulate::Sum2;
use crate::{Error, Result};

/// A length unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LengthUnit {
    /// Metre.
    M,
    /// Centimetre, 0.01 m.
    Cm,
    /// Millimetre, 0.001 m.
    Mm,
    /// Micrometre, 1e-6 m.
    Um,
    /// Inch, 0.0254 m exactly.
    In,
    /// Foot, 0.3048 m exactly.
    Ft,
}

impl LengthUnit {
    /// Every unit, in the order of [`LengthUnit::symbol`] listings.
    pub const ALL: [LengthUnit; 6] = [
        LengthUnit::M,
        LengthUnit::Cm,
        LengthUnit::Mm,
        LengthUnit::Um,
        LengthUnit::In,
        LengthUnit::Ft,
    ];

    /// The unit's length in metres.
    ///
    /// ```
    /// assert_eq!(massprop::LengthUnit::In.metres(), 0.0254);
    /// ```
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::M => 1.0,
            LengthUnit::Cm => 0.01,
            LengthUnit::Mm => 0.001,
            LengthUnit::Um => 1e-6,
            LengthUnit::In => 0.0254,
            LengthUnit::Ft => 0.3048,
        }
    }

    /// The size of the unit in metres exactly, as a double-double (`metres` rounds
    /// 1/1000 and 0.0254 to the nearest float; the error bounds need the exact ratio).
    pub fn metres_exact(self) -> Sum2 {
        let (num, den) = match self {
            LengthUnit::M => (1.0, 1.0),
            LengthUnit::Cm => (1.0, 100.0),
            LengthUnit::Mm => (1.0, 1000.0),
            LengthUnit::Um => (1.0, 1e6),
            LengthUnit::In => (254.0, 10000.0),
            LengthUnit::Ft => (3048.0, 10000.0),
        };
        Sum2::new(num) / Sum2::new(den)
    }

    /// The short symbol (`m`, `cm`, `mm`, `um`, `in`, `ft`), as `--unit` takes it.
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::M => "m",
            LengthUnit::Cm => "cm",
            LengthUnit::Mm => "mm",
            LengthUnit::Um => "um",
            LengthUnit::In => "in",
            LengthUnit::Ft => "ft",
        }
    }

    /// Parses a symbol or a spelled-out name (`millimeter`, `inch`, as 3MF writes them).
    pub fn parse(name: &str) -> Result<Self> {
        let n = name.trim().to_ascii_lowercase();
        let unit = match n.as_str() {
            "m" | "meter" | "metre" | "meters" | "metres" => LengthUnit::M,
            "cm" | "centimeter" | "centimetre" | "centimeters" | "centimetres" => LengthUnit::Cm,
            "mm" | "millimeter" | "millimetre" | "millimeters" | "millimetres" => LengthUnit::Mm,
            "um" | "µm" | "micron" | "micrometer" | "micrometre" | "microns" => LengthUnit::Um,
            "in" | "inch" | "inches" => LengthUnit::In,
            "ft" | "foot" | "feet" => LengthUnit::Ft,
            _ => {
                let known: Vec<_> = Self::ALL.iter().map(|u| u.symbol()).collect();
                return Err(Error::InvalidArgument(format!(
                    "unknown length unit '{name}' (known: {})",
                    known.join(", ")
                )));
            }
        };
        Ok(unit)
    }
}

impl std::fmt::Display for LengthUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.symbol())
    }
}

/// Where the length unit of a result came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitSource {
    /// The caller named it.
    Argument,
    /// The file declared it (glTF is in metres, 3MF names its unit).
    File,
}

impl UnitSource {
    /// `argument` or `file`, as reports write it.
    pub fn name(self) -> &'static str {
        match self {
            UnitSource::Argument => "argument",
            UnitSource::File => "file",
        }
    }
}

/// The length unit a mesh is in, and where that was learnt. Results computed with one
/// are SI (m, kg, kg·m²).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UnitChoice {
    /// The mesh's unit.
    pub unit: LengthUnit,
    /// Who said so.
    pub source: UnitSource,
}

impl UnitChoice {
    /// The unit the caller gives (parsed by [`LengthUnit::parse`]), else the one the file
    /// declares, else none (results in mesh units).
    ///
    /// ```
    /// use massprop::mesh::units::{UnitChoice, UnitSource};
    /// use massprop::LengthUnit;
    /// let u = UnitChoice::resolve(Some("millimetre"), Some(LengthUnit::M)).unwrap().unwrap();
    /// assert_eq!((u.unit, u.source), (LengthUnit::Mm, UnitSource::Argument));
    /// assert_eq!(UnitChoice::resolve(None, None).unwrap(), None);
    /// ```
    pub fn resolve(given: Option<&str>, declared: Option<LengthUnit>) -> Result<Option<Self>> {
        if let Some(name) = given {
            return Ok(Some(UnitChoice {
                unit: LengthUnit::parse(name)?,
                source: UnitSource::Argument,
            }));
        }
        Ok(declared.map(|unit| UnitChoice {
            unit,
            source: UnitSource::File,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_symbols_and_names() {
        for u in LengthUnit::ALL {
            assert_eq!(LengthUnit::parse(u.symbol()).unwrap(), u);
        }
        assert_eq!(LengthUnit::parse("Millimeter").unwrap(), LengthUnit::Mm);
        assert_eq!(LengthUnit::parse("inch").unwrap(), LengthUnit::In);
        let e = LengthUnit::parse("furlong").unwrap_err().to_string();
        assert!(e.contains("furlong") && e.contains("mm"), "{e}");
    }
}
