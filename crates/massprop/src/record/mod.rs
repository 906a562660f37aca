//! What the front ends exchange with the core, written once: a request's keys (their
//! names in Python and JavaScript, their types, the rules between them) and a result's
//! fields, as trees of [`value::Value`] that each binding only translates (a Python
//! dict, a JavaScript object, JSON); and the outputs derived from a result that every
//! front end writes the same (robot descriptions, the lines drawn over a mesh, the batch
//! record's flat columns).
pub mod figures;
pub mod flat;
pub mod overlay;
pub mod readable;
pub mod request;
pub mod result;
pub mod robot;
pub mod value;
