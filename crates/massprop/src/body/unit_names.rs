//! The unit of every figure of a result, as the reports print them: SI once a length
//! unit was given, else the mesh's own length `L` and the density's mass `M`.
use crate::{MassProperties, Region};

impl MassProperties {
    /// `(quantity, unit)` for length, area, volume, mass, density and inertia.
    ///
    /// ```
    /// let b = massprop::shapes::box_mesh([0.0; 3], [1.0; 3]);
    /// let p = massprop::MassProperties::from_mesh(&b.view(), 1.0).unwrap();
    /// assert_eq!(p.unit_names()[5], ("inertia", "M*L^2"));
    /// ```
    pub fn unit_names(&self) -> [(&'static str, &'static str); 6] {
        let shell = self.region == Region::Surface;
        if self.unit.is_some() {
            return [
                ("length", "m"),
                ("area", "m^2"),
                ("volume", "m^3"),
                ("mass", "kg"),
                ("density", if shell { "kg/m^2" } else { "kg/m^3" }),
                ("inertia", "kg*m^2"),
            ];
        }
        [
            ("length", "L (mesh unit)"),
            ("area", "L^2"),
            ("volume", "L^3"),
            (
                "mass",
                if shell {
                    "M (density unit x L^2)"
                } else {
                    "M (density unit x L^3)"
                },
            ),
            ("density", if shell { "M/L^2" } else { "M/L^3" }),
            ("inertia", "M*L^2"),
        ]
    }
}
