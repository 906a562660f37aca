//! Named materials and the density a request asks for.
//!
//! Nominal room-temperature densities in kg/m³; real alloys and print settings vary by a
//! few per cent, so pass a number when it matters. A material's density is per m³, so it
//! needs the mesh's length unit: applied per mesh unit³ it would silently be off by the
//! unit's cube.
use crate::mesh::units::UnitChoice;
use crate::{Error, Result};

/// A named material: its nominal density, kg/m³, and where the value comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Lower case, words joined by `-`.
    pub name: &'static str,
    /// kg/m³.
    pub density: f64,
    /// The reference the value is taken from.
    pub source: &'static str,
}

/// Nominal densities, kg/m³, by name (lower case, words joined by `-`), each with its
/// source (also listed in `docs/materials.md`).
pub const MATERIALS: &[Material] = &[
    Material {
        name: "steel",
        density: 7850.0,
        source: "carbon steel, the usual engineering value (Eurocode 3, EN 1993-1-1)",
    },
    Material {
        name: "cast-carbon-steel",
        density: 7800.0,
        source: "cast carbon steel (MatWeb, ASTM A27 cast steel)",
    },
    Material {
        name: "alloy-steel",
        density: 7700.0,
        source: "low-alloy steel, as CAD material libraries give it (MatWeb, AISI 4130/4340: 7.70–7.85 g/cm³)",
    },
    Material {
        name: "stainless-steel",
        density: 8000.0,
        source: "austenitic stainless steel (MatWeb, AISI 304)",
    },
    Material {
        name: "stainless-steel-304",
        density: 8000.0,
        source: "AISI 304 (MatWeb)",
    },
    Material {
        name: "stainless-steel-316",
        density: 8000.0,
        source: "AISI 316 (MatWeb)",
    },
    Material {
        name: "cast-iron",
        density: 7200.0,
        source: "grey cast iron (MatWeb, ASTM A48 class 30)",
    },
    Material {
        name: "aluminium",
        density: 2700.0,
        source: "aluminium alloys in general (MatWeb)",
    },
    Material {
        name: "aluminum",
        density: 2700.0,
        source: "US spelling of aluminium",
    },
    Material {
        name: "aluminium-1060",
        density: 2705.0,
        source: "1060 aluminium (MatWeb, 1060-O)",
    },
    Material {
        name: "aluminium-6061",
        density: 2700.0,
        source: "6061 aluminium (MatWeb, 6061-T6)",
    },
    Material {
        name: "aluminium-7075",
        density: 2810.0,
        source: "7075 aluminium (MatWeb, 7075-T6)",
    },
    Material {
        name: "magnesium",
        density: 1740.0,
        source: "pure magnesium (CRC Handbook of Chemistry and Physics)",
    },
    Material {
        name: "titanium",
        density: 4430.0,
        source: "Ti-6Al-4V (MatWeb, grade 5)",
    },
    Material {
        name: "copper",
        density: 8960.0,
        source: "pure copper (CRC Handbook)",
    },
    Material {
        name: "brass",
        density: 8500.0,
        source: "yellow brass (MatWeb, C26000 cartridge brass: 8.53 g/cm³)",
    },
    Material {
        name: "bronze",
        density: 8800.0,
        source: "tin bronze (MatWeb, C90500: 8.72–8.8 g/cm³)",
    },
    Material {
        name: "nickel",
        density: 8900.0,
        source: "pure nickel (CRC Handbook)",
    },
    Material {
        name: "zinc",
        density: 7140.0,
        source: "pure zinc (CRC Handbook)",
    },
    Material {
        name: "lead",
        density: 11340.0,
        source: "pure lead (CRC Handbook)",
    },
    Material {
        name: "silver",
        density: 10490.0,
        source: "pure silver (CRC Handbook)",
    },
    Material {
        name: "gold",
        density: 19300.0,
        source: "pure gold (CRC Handbook)",
    },
    Material {
        name: "tungsten",
        density: 19300.0,
        source: "pure tungsten (CRC Handbook)",
    },
    Material {
        name: "pla",
        density: 1240.0,
        source: "polylactic acid, solid (NatureWorks Ingeo 4043D data sheet)",
    },
    Material {
        name: "abs",
        density: 1040.0,
        source: "acrylonitrile butadiene styrene (MatWeb, general purpose ABS: 1.03–1.06 g/cm³)",
    },
    Material {
        name: "petg",
        density: 1270.0,
        source: "PETG (Eastman Spectar data sheet)",
    },
    Material {
        name: "nylon",
        density: 1140.0,
        source: "nylon 6/6 (MatWeb)",
    },
    Material {
        name: "polycarbonate",
        density: 1200.0,
        source: "polycarbonate (MatWeb, Lexan)",
    },
    Material {
        name: "pvc",
        density: 1380.0,
        source: "rigid PVC (MatWeb, unplasticized: 1.30–1.45 g/cm³)",
    },
    Material {
        name: "hdpe",
        density: 950.0,
        source: "high-density polyethylene (MatWeb)",
    },
    Material {
        name: "polypropylene",
        density: 905.0,
        source: "polypropylene homopolymer (MatWeb)",
    },
    Material {
        name: "acetal",
        density: 1410.0,
        source: "POM, acetal homopolymer (DuPont Delrin data sheet)",
    },
    Material {
        name: "acrylic",
        density: 1180.0,
        source: "PMMA (MatWeb)",
    },
    Material {
        name: "ptfe",
        density: 2200.0,
        source: "PTFE (MatWeb)",
    },
    Material {
        name: "resin",
        density: 1180.0,
        source: "cured photopolymer resin for SLA printing (Formlabs Standard Resin data sheet)",
    },
    Material {
        name: "tpu",
        density: 1210.0,
        source: "thermoplastic polyurethane filament (MatWeb, shore 95A)",
    },
    Material {
        name: "rubber",
        density: 1100.0,
        source: "filled natural or synthetic rubber, as in tool grips (MatWeb: 0.92–1.5 g/cm³; unfilled natural rubber 930)",
    },
    Material {
        name: "natural-rubber",
        density: 930.0,
        source: "unfilled natural rubber (MatWeb)",
    },
    Material {
        name: "water",
        density: 1000.0,
        source: "water near 4 °C (CRC Handbook)",
    },
    Material {
        name: "ice",
        density: 917.0,
        source: "ice at 0 °C (CRC Handbook)",
    },
    Material {
        name: "oak",
        density: 750.0,
        source: "oak, air-dry (USDA Wood Handbook, red and white oaks: 0.63–0.75 specific gravity at 12 % moisture)",
    },
    Material {
        name: "pine",
        density: 500.0,
        source: "pine, air-dry (USDA Wood Handbook)",
    },
    Material {
        name: "plywood",
        density: 600.0,
        source: "softwood plywood (APA, typical)",
    },
    Material {
        name: "concrete",
        density: 2400.0,
        source: "normal-weight concrete (Eurocode 1, EN 1991-1-1)",
    },
    Material {
        name: "glass",
        density: 2500.0,
        source: "soda-lime glass (MatWeb)",
    },
    Material {
        name: "granite",
        density: 2700.0,
        source: "granite (Engineering ToolBox, 2.6–2.8 g/cm³)",
    },
    Material {
        name: "cfrp",
        density: 1600.0,
        source: "carbon-fibre epoxy laminate, ~60 % fibre volume (MatWeb)",
    },
];

/// The density of a named material, kg/m³ (case, spaces and underscores ignored).
///
/// ```
/// assert_eq!(massprop::body::materials::material_density("Stainless steel").unwrap(), 8000.0);
/// assert!(massprop::body::materials::material_density("unobtainium").is_err());
/// ```
pub fn material_density(name: &str) -> Result<f64> {
    let key = name.trim().to_lowercase().replace([' ', '_'], "-");
    MATERIALS
        .iter()
        .find(|m| m.name == key)
        .map(|m| m.density)
        .ok_or_else(|| {
            let mut known: Vec<&str> = MATERIALS.iter().map(|m| m.name).collect();
            known.sort_unstable();
            Error::InvalidArgument(format!(
                "unknown material '{name}' (known: {}); or give a density number",
                known.join(", ")
            ))
        })
}

/// A density as a request gives it.
#[derive(Debug, Clone, PartialEq)]
pub enum Density {
    /// Mass per length³ of the result's units (kg/m³ with a unit).
    Value(f64),
    /// A number written as text, or a material name from [`MATERIALS`].
    Named(String),
}

impl Default for Density {
    fn default() -> Self {
        Density::Value(1.0)
    }
}

impl Density {
    /// The positive density value: a number as given, or a material's kg/m³, which needs
    /// a unit ([`Error::MaterialNeedsUnit`] without one).
    pub fn resolve(&self, unit: Option<UnitChoice>) -> Result<f64> {
        let value = match self {
            Density::Value(x) => *x,
            Density::Named(text) => match text.trim().parse::<f64>() {
                Ok(x) => x,
                Err(_) => {
                    let density = material_density(text)?;
                    if unit.is_none() {
                        return Err(Error::MaterialNeedsUnit {
                            material: text.clone(),
                            density,
                        });
                    }
                    return Ok(density);
                }
            },
        };
        Error::check_positive("density", value)
    }
}
