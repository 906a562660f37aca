//! The core's integration tests, one binary: each file is a module, so the tests are
//! linked once and the core's generics instantiated once, not once per file (which was
//! most of the tests' build time in `make test`). `cargo test --test integration
//! readers::` runs one file's tests.
#![allow(clippy::needless_range_loop)]

mod common;

mod assemblies;
mod closed_forms;
mod copies;
mod given;
mod gradients;
mod hostile;
mod instances;
mod layering;
mod policies;
mod precision;
mod properties;
mod readers;
