//! Python bindings of the massprop core (`massprop._core`): frozen values around the
//! core's results (`MassProperties`, `CheckReport`, `Moments`, `EquivalentPrimitive`)
//! with read-only numpy arrays, the GIL released around every computation, one crossing
//! per user call, and each core error mapped to its own Python exception. The
//! user-facing API is the package `python/massprop`.
//!
//! One module per concern: `errors` (exceptions and the spelling of remedies),
//! `arrays` (numpy in and out), `request` (the `compute` entry point), `properties`
//! (its result), `parts` (an assembly's), `report`, `moments`, `primitives`, `part`, `surface`, `io`, `units`,
//! `counters`.
use pyo3::prelude::*;

mod arrays;
mod batch;
mod bounds;
mod counters;
mod display;
mod errors;
mod gradients;
mod io;
mod moments;
mod orientation;
mod part;
mod parts;
mod primitives;
mod properties;
mod readable;
mod report;
mod request;
mod robot;
mod surface;
mod units;
mod values;

/// The code path of the integration kernel in use: "avx512", "avx2" or "portable"
/// (AVX2 when the CPU has it, unless the MASSPROP_ISA environment variable names another).
#[pyfunction]
fn simd_path() -> &'static str {
    massprop::kernels::simd::Isa::active().name()
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("MassPropError", py.get_type::<errors::MassPropError>())?;
    m.add("MeshError", py.get_type::<errors::MeshError>())?;
    m.add("MeshFormatError", py.get_type::<errors::MeshFormatError>())?;
    m.add("__version__", massprop::VERSION)?;
    m.add_class::<properties::MassProperties>()?;
    m.add_class::<bounds::Uncertainty>()?;
    // one record, under the names results have always used
    let uncertainty = m.getattr("Uncertainty")?;
    m.add("ErrorBounds", &uncertainty)?;
    m.add("InputSensitivity", &uncertainty)?;
    m.add_class::<report::CheckReport>()?;
    m.add_class::<moments::Moments>()?;
    m.add_class::<primitives::EquivalentPrimitive>()?;
    m.add_class::<part::Part>()?;
    m.add_function(wrap_pyfunction!(request::compute, m)?)?;
    m.add_function(wrap_pyfunction!(request::compute_file, m)?)?;
    m.add_function(wrap_pyfunction!(request::validate_request, m)?)?;
    m.add_function(wrap_pyfunction!(request::request_keys, m)?)?;
    m.add_function(wrap_pyfunction!(parts::parts, m)?)?;
    m.add_function(wrap_pyfunction!(properties::_register_result_class, m)?)?;
    m.add_function(wrap_pyfunction!(report::check, m)?)?;
    m.add_function(wrap_pyfunction!(report::_check_report_from_dict, m)?)?;
    m.add_function(wrap_pyfunction!(primitives::equivalent_primitive, m)?)?;
    m.add_function(wrap_pyfunction!(moments::exponents, m)?)?;
    m.add_function(wrap_pyfunction!(gradients::gradients, m)?)?;
    m.add_function(wrap_pyfunction!(gradients::vjp, m)?)?;
    m.add_function(wrap_pyfunction!(gradients::moment_gradients, m)?)?;
    m.add_function(wrap_pyfunction!(surface::validate, m)?)?;
    m.add_function(wrap_pyfunction!(surface::body_labels, m)?)?;
    m.add_function(wrap_pyfunction!(surface::boundary_edges, m)?)?;
    m.add_function(wrap_pyfunction!(surface::convex_hull, m)?)?;
    m.add_function(wrap_pyfunction!(io::load, m)?)?;
    m.add_function(wrap_pyfunction!(io::parse, m)?)?;
    m.add_function(wrap_pyfunction!(io::encode, m)?)?;
    m.add_function(wrap_pyfunction!(io::supported_extensions, m)?)?;
    m.add_function(wrap_pyfunction!(io::writable_extensions, m)?)?;
    m.add_function(wrap_pyfunction!(io::reserve_memory, m)?)?;
    m.add_function(wrap_pyfunction!(orientation::rpy_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(robot::robot_document, m)?)?;
    m.add_function(wrap_pyfunction!(display::display_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(display::overlays, m)?)?;
    m.add_function(wrap_pyfunction!(display::arrow_tips, m)?)?;
    m.add_function(wrap_pyfunction!(display::center_in_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(display::primitive_segments, m)?)?;
    m.add_function(wrap_pyfunction!(display::overlay_colors, m)?)?;
    m.add_function(wrap_pyfunction!(robot::inertial_element, m)?)?;
    m.add_function(wrap_pyfunction!(robot::format_exact, m)?)?;
    m.add_function(wrap_pyfunction!(robot::simulator_meshes, m)?)?;
    m.add_function(wrap_pyfunction!(batch::batch_columns, m)?)?;
    m.add_function(wrap_pyfunction!(batch::batch_fields, m)?)?;
    m.add_function(wrap_pyfunction!(readable::readable, m)?)?;
    m.add_function(wrap_pyfunction!(readable::readable_parts, m)?)?;
    m.add_function(wrap_pyfunction!(readable::parse_report_units, m)?)?;
    m.add_function(wrap_pyfunction!(readable::report_units, m)?)?;
    m.add("batch_statuses", massprop::record::flat::STATUSES.to_vec())?;
    m.add_function(wrap_pyfunction!(orientation::quat_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(units::unit, m)?)?;
    m.add_function(wrap_pyfunction!(units::units, m)?)?;
    m.add_function(wrap_pyfunction!(units::materials, m)?)?;
    m.add_function(wrap_pyfunction!(units::modes, m)?)?;
    m.add_function(wrap_pyfunction!(units::material_density, m)?)?;
    m.add_function(wrap_pyfunction!(counters::_counters, m)?)?;
    m.add_function(wrap_pyfunction!(simd_path, m)?)?;
    Ok(())
}
