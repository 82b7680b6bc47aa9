//! What the test models of these test binaries share.

use fmu_src::{DefaultExperiment, ModelInfo};

/// A test model's `Model::INFO`: its name, what it is for, its default step.
pub const fn info(name: &'static str, description: &'static str, step_size: f64) -> ModelInfo {
    ModelInfo {
        model_identifier: name,
        model_name: name,
        description,
        author: "tests",
        version: "1",
        documentation_html: "<p>test</p>",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size,
        },
    }
}
