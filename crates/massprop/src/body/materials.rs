//! Named materials and the density a request asks for.
//!
//! Nominal room-temperature densities in kg/m³; real alloys and print settings vary by a
//! few per cent, so pass a number when it matters. A material's density is per m³, so it
//! needs the mesh's length unit: applied per mesh unit³ it would silently be off by the
//! unit's cube.
use crate::mesh::units::UnitChoice;
use crate::{Error, Result};

/// Nominal densities, kg/m³, by name (lower case, words joined by `-`).
pub const MATERIALS: [(&str, f64); 25] = [
    ("steel", 7850.0),
    ("stainless-steel", 8000.0),
    ("cast-iron", 7200.0),
    ("aluminium", 2700.0),
    ("aluminum", 2700.0),
    ("titanium", 4430.0),
    ("copper", 8960.0),
    ("brass", 8500.0),
    ("bronze", 8800.0),
    ("lead", 11340.0),
    ("gold", 19300.0),
    ("pla", 1240.0),
    ("abs", 1040.0),
    ("petg", 1270.0),
    ("nylon", 1140.0),
    ("polycarbonate", 1200.0),
    ("resin", 1180.0),
    ("tpu", 1210.0),
    ("water", 1000.0),
    ("ice", 917.0),
    ("oak", 750.0),
    ("pine", 500.0),
    ("concrete", 2400.0),
    ("glass", 2500.0),
    ("cfrp", 1600.0),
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
        .find(|(k, _)| *k == key)
        .map(|&(_, rho)| rho)
        .ok_or_else(|| {
            let mut known: Vec<&str> = MATERIALS.iter().map(|(k, _)| *k).collect();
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
