//! Mass properties as a frozen Python value around the core's.
use massprop::Region;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyType};

use crate::arrays::{mat3, py_result, vec3, vector};
use crate::counters::crossing;
use crate::errors::bad_argument;
use crate::report::CheckReport;

/// The Python subclass results are made as (`massprop.MassProperties`, which adds the
/// exporters); the base class until the package registers it.
static RESULT_CLASS: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// The arrays of a result, made on first use (so that a caller that only prints the
/// numbers, such as the command line, never loads numpy), then shared.
struct Arrays {
    center_of_mass: Py<PyAny>,
    inertia: Py<PyAny>,
    principal_moments: Py<PyAny>,
    principal_axes: Py<PyAny>,
    central_third: Py<PyAny>,
}

/// Mass properties of a homogeneous solid, or of a thin shell (see
/// ``massprop.MassProperties`` for the attributes and their units).
#[pyclass(frozen, subclass, module = "massprop._core", name = "MassProperties")]
pub(crate) struct MassProperties {
    pub(crate) inner: massprop::MassProperties,
    check: Option<Py<CheckReport>>,
    arrays: PyOnceLock<Arrays>,
}

impl Arrays {
    fn of(py: Python<'_>, p: &massprop::MassProperties) -> PyResult<Self> {
        Ok(Arrays {
            center_of_mass: vec3(py, &p.center_of_mass)?,
            inertia: mat3(py, &p.inertia)?,
            principal_moments: vec3(py, &p.principal.moments)?,
            principal_axes: mat3(py, &p.principal.axes)?,
            central_third: vector(py, &p.central_third)?,
        })
    }

    fn clone_ref(&self, py: Python<'_>) -> Self {
        Arrays {
            center_of_mass: self.center_of_mass.clone_ref(py),
            inertia: self.inertia.clone_ref(py),
            principal_moments: self.principal_moments.clone_ref(py),
            principal_axes: self.principal_axes.clone_ref(py),
            central_third: self.central_third.clone_ref(py),
        }
    }
}

impl MassProperties {
    /// The core's record of this result, with the check it ran.
    pub(crate) fn record(&self) -> massprop::record::value::Value {
        let check = self.check.as_ref().map(|c| &c.get().inner);
        massprop::record::result::properties(&self.inner, check)
    }

    fn build(inner: massprop::MassProperties, check: Option<Py<CheckReport>>) -> PyResult<Self> {
        Ok(MassProperties {
            inner,
            check,
            arrays: PyOnceLock::new(),
        })
    }

    /// The arrays, made now if they were not yet.
    fn arrays(&self, py: Python<'_>) -> PyResult<&Arrays> {
        self.arrays
            .get_or_try_init(py, || Arrays::of(py, &self.inner))
    }

    /// A result as an instance of the registered class.
    pub(crate) fn new_object(
        py: Python<'_>,
        inner: massprop::MassProperties,
        check: Option<Py<CheckReport>>,
    ) -> PyResult<Py<PyAny>> {
        let base = Bound::new(py, Self::build(inner, check)?)?;
        match RESULT_CLASS.get(py) {
            Some(cls) => Ok(cls.bind(py).call1((base,))?.unbind()),
            None => Ok(base.into_any().unbind()),
        }
    }

    fn derived(&self, py: Python<'_>, inner: massprop::MassProperties) -> PyResult<Py<PyAny>> {
        let check = self.check.as_ref().map(|c| c.clone_ref(py));
        Self::new_object(py, inner, check)
    }

    fn shell(&self) -> bool {
        self.inner.region == Region::Surface
    }
}

#[pymethods]
impl MassProperties {
    /// A copy of ``other`` (how the package makes its subclass's instances): the same
    /// values and the same read-only arrays.
    #[new]
    fn py_new(py: Python<'_>, other: PyRef<'_, MassProperties>) -> Self {
        let arrays = PyOnceLock::new();
        if let Some(a) = other.arrays.get(py) {
            let _ = arrays.set(py, a.clone_ref(py));
        }
        MassProperties {
            inner: other.inner.clone(),
            check: other.check.as_ref().map(|c| c.clone_ref(py)),
            arrays,
        }
    }

    /// An assembly's parts, each on its own, as rows (see ``massprop.PartProperties``);
    /// empty unless parts were asked for.
    #[getter]
    fn _parts(&self, py: Python<'_>) -> PyResult<Vec<crate::parts::PartRow>> {
        crate::parts::rows(py, &self.inner.parts)
    }
    /// ``L³``; for a shell area × thickness, None when no thickness was given.
    #[getter]
    fn volume(&self) -> Option<f64> {
        (!self.shell() || self.inner.volume > 0.0).then_some(self.inner.volume)
    }
    /// Certified bounds on the error of each result (``massprop.ErrorBounds``), when
    /// they were asked for and the body is one solid; else None.
    #[getter]
    fn error_bounds(&self) -> Option<crate::bounds::Uncertainty> {
        self.inner
            .error_bounds
            .map(|inner| crate::bounds::Uncertainty { inner })
    }
    /// How far each result can move with the coordinates uncertain by the precision
    /// they were stored with (``massprop.InputSensitivity``), when it was asked for.
    #[getter]
    fn input_sensitivity(&self) -> Option<crate::bounds::Uncertainty> {
        self.inner
            .input_sensitivity
            .map(|inner| crate::bounds::Uncertainty { inner })
    }
    /// Surface area, ``L²``.
    #[getter]
    fn area(&self) -> f64 {
        self.inner.area
    }
    /// ``M``.
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// ``M/L³`` (``M/L²`` for a shell).
    #[getter]
    fn density(&self) -> f64 {
        self.inner.density
    }
    /// (3,) float: mesh frame, ``L``.
    #[getter]
    fn center_of_mass(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(self.arrays(py)?.center_of_mass.clone_ref(py))
    }
    /// (3, 3) float: about the centre of mass, mesh axes, ``M·L²``; ``I[0, 1] = −∫ x y dm``.
    #[getter]
    fn inertia(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(self.arrays(py)?.inertia.clone_ref(py))
    }
    /// (3,) float: eigenvalues of ``inertia``, ascending.
    #[getter]
    fn principal_moments(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(self.arrays(py)?.principal_moments.clone_ref(py))
    }
    /// (3, 3) float: columns are the principal axes, a proper rotation.
    #[getter]
    fn principal_axes(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(self.arrays(py)?.principal_axes.clone_ref(py))
    }
    /// (10,) float: central third moments per unit density (xxx, xxy, ... zzz).
    #[getter]
    fn central_third(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(self.arrays(py)?.central_third.clone_ref(py))
    }
    /// (3,) float: ``sqrt(λ_k / mass)``, ``L``.
    #[getter]
    fn radii_of_gyration(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.inner.radii_of_gyration())
    }
    /// What was assumed or repaired, as sentences.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings.clone()
    }
    /// (λ0 ≈ λ1, λ1 ≈ λ2), relative 1e-10.
    #[getter]
    fn repeated(&self) -> (bool, bool) {
        let r = self.inner.principal.repeated;
        (r[0], r[1])
    }
    /// How each axis's sign was chosen.
    #[getter]
    fn sign_rule(&self) -> (&'static str, &'static str, &'static str) {
        let r = &self.inner.principal.sign_rule;
        (
            massprop::record::result::sign_rule(&r[0]),
            massprop::record::result::sign_rule(&r[1]),
            massprop::record::result::sign_rule(&r[2]),
        )
    }
    /// The principal moments are all positive.
    #[getter]
    fn positive_definite(&self) -> bool {
        self.inner.validity().positive_definite
    }
    /// Each principal moment is at most the sum of the other two.
    #[getter]
    fn triangle_inequality(&self) -> bool {
        self.inner.validity().triangle_inequality
    }
    /// ``"solid"`` or ``"shell"``.
    #[getter]
    fn mode(&self) -> &'static str {
        if self.shell() {
            "shell"
        } else {
            "solid"
        }
    }
    /// ``"m"`` when the figures are SI, None for mesh units.
    #[getter]
    fn unit(&self) -> Option<&'static str> {
        self.inner.unit.map(|_| "m")
    }
    /// The mesh's declared unit.
    #[getter]
    fn input_unit(&self) -> Option<&'static str> {
        self.inner.unit.map(|u| u.unit.symbol())
    }
    /// Where the unit came from: ``"argument"`` or ``"file"``.
    #[getter]
    fn unit_source(&self) -> Option<&'static str> {
        self.inner.unit.map(|u| u.source.name())
    }
    /// The shell thickness, ``L``.
    #[getter]
    fn thickness(&self) -> Option<f64> {
        self.inner.thickness
    }
    /// These are the properties of the convex hull of the vertices.
    #[getter]
    fn hull(&self) -> bool {
        self.inner.repairs.hull.is_some()
    }
    /// Counts of what was repaired.
    #[getter]
    fn repairs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = &self.inner.repairs;
        let d = PyDict::new(py);
        d.set_item("holes_closed", r.holes_closed)?;
        d.set_item("faces_added", r.faces_added)?;
        d.set_item("area_added", r.area_added)?;
        d.set_item("faces_reoriented", r.faces_reoriented)?;
        d.set_item("components_flipped", r.components_flipped)?;
        d.set_item("hull", r.hull)?;
        Ok(d)
    }
    /// The surface check the computation ran (None when unchecked).
    #[getter]
    fn check(&self, py: Python<'_>) -> Option<Py<CheckReport>> {
        self.check.as_ref().map(|c| c.clone_ref(py))
    }

    /// (3, 3) float: the inertia about ``point`` (mesh frame, ``L``), mesh axes.
    fn inertia_at(&self, py: Python<'_>, point: Vec<f64>) -> PyResult<Py<PyAny>> {
        crossing();
        let p: [f64; 3] = point.as_slice().try_into().map_err(|_| {
            bad_argument(format!(
                "point must have 3 coordinates, got {}",
                point.len()
            ))
        })?;
        mat3(py, &self.inner.inertia_wrt_point(p))
    }

    /// The same body with another density (``M/L³``, ``M/L²`` for a shell).
    fn with_density(&self, py: Python<'_>, density: f64) -> PyResult<Py<PyAny>> {
        crossing();
        py_result(massprop::Error::check_positive("density", density))?;
        self.derived(py, self.inner.with_fresh_frame().scaled_density(density))
    }

    /// The same body with the given mass (``M``); the density follows.
    fn with_mass(&self, py: Python<'_>, mass: f64) -> PyResult<Py<PyAny>> {
        crossing();
        let p = py_result(self.inner.with_fresh_frame().with_mass(mass))?;
        self.derived(py, p)
    }

    /// The body made of both (disjoint, same frame): the parallel-axis theorem.
    /// ``0 + p`` is ``p``, so ``sum(parts)`` is the body made of them.
    fn __radd__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        if other.extract::<i64>().is_ok_and(|x| x == 0) {
            return Ok(slf.clone().into_any().unbind());
        }
        slf.get().__add__(py, other)
    }

    /// Equal when every value is (the same body, units, warnings and parts).
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<MassProperties>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    /// A hash of the values `==` compares (mass, centre of mass, inertia, volume).
    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let p = &self.inner;
        let mut h = std::collections::hash_map::DefaultHasher::new();
        for x in [p.mass, p.volume, p.area, p.density]
            .iter()
            .chain(&p.center_of_mass)
            .chain(p.inertia.iter().flatten())
        {
            // +0.0 and -0.0 are equal, so they hash alike
            (x + 0.0).to_bits().hash(&mut h);
        }
        h.finish()
    }

    fn __add__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let Ok(other) = other.cast::<MassProperties>() else {
            return Ok(py.NotImplemented());
        };
        crossing();
        let both = py_result(self.inner.combined(&other.get().inner))?;
        MassProperties::new_object(py, both, None)
    }

    /// The unit of every figure, as the reports print them.
    fn units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let entries = self.inner.unit_names();
        for (k, v) in entries {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// The bare symbols of length and mass (``m``, ``kg``; ``L``, ``M`` in mesh units),
    /// for text that puts the unit after a number.
    fn unit_symbols<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (length, mass) = if self.inner.unit.is_some() {
            ("m", "kg")
        } else {
            ("L", "M")
        };
        let d = PyDict::new(py);
        d.set_item("length", length)?;
        d.set_item("mass", mass)?;
        Ok(d)
    }

    /// JSON-ready dict; ``principal_axes`` is the list of the three axes (columns). The
    /// keys are the core's one result record (``massprop::record::result``), as the
    /// JavaScript package's answers.
    pub(crate) fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        crate::values::record(py, &self.record())
    }

    fn __repr__(&self) -> String {
        let p = &self.inner;
        let unit = match self.unit() {
            Some(u) => format!("'{u}'"),
            None => "None".into(),
        };
        format!(
            "MassProperties(mode='{}', mass={:e}, center_of_mass=[{:e}, {:e}, {:e}], unit={unit})",
            self.mode(),
            p.mass,
            p.center_of_mass[0],
            p.center_of_mass[1],
            p.center_of_mass[2],
        )
    }
}

/// _register_result_class(cls): results are made as instances of ``cls`` (a subclass
/// of MassProperties) from now on.
#[pyfunction]
pub(crate) fn _register_result_class(py: Python<'_>, cls: Bound<'_, PyType>) -> PyResult<()> {
    if !cls.is_subclass_of::<MassProperties>()? {
        return Err(PyTypeError::new_err("not a subclass of MassProperties"));
    }
    RESULT_CLASS
        .set(py, cls.unbind())
        .map_err(|_| PyTypeError::new_err("the result class is already registered"))
}
