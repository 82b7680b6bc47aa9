//! The integration tests, one module per subject, in one test binary (issue 28): each file
//! used to be a binary of its own linking the whole stack. In one process the FMUs are packaged,
//! `seatsim` built and the C probes compiled once (`integration_tests::fmu_path`, ...), and all
//! modules' tests share the test threads, so each module keeps its scratch directories apart
//! from the others'. A test that needs process-global state of its own has a binary of its
//! own: `tests/tests/archive_fuzz.rs`, whose counting `#[global_allocator]` bounds the peak
//! allocation of the whole process while it reads an archive (here every other test's
//! allocations would count).

mod cabin;
mod ci;
mod closed_loop;
mod controllers;
mod defaults;
mod excitation;
mod extreme_values;
mod fmi3;
mod fmi_crate;
mod fmi_plant;
mod fmpy_interop;
mod fuzz;
mod hardening;
mod harness;
mod importer;
mod master;
mod model_description;
mod plant_physics;
mod python_package;
mod readme;
mod readme_claims;
mod seat_fmus;
mod seatsim_cli;
mod step_rule;
mod table1_regression;
mod valgrind;
