//! The integration tests, one binary: each module is a topic (the file of the
//! same name); `common` holds the test-written reference models they share.
//! `cargo test --test suite NAME::` runs one topic (docs/developing.md).

mod common;

mod analysis;
mod bearingless;
mod blade;
mod damped_light;
mod docs_tables;
mod energy_by_part;
mod enriched_basis;
mod enriched_grid;
mod every_element;
mod flexbeam;
mod flexbeam_mass;
mod fuzz_regressions;
mod ground_resonance;
mod hardware;
mod hover;
mod input_faults;
mod offsets;
mod placement;
mod properties;
mod retention;
mod rigid_limits;
mod sensitivity;
mod table_scales;
