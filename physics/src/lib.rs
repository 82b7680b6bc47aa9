//! Physics of the operator-seat system (docs/model.md 1-3) and of the cab it stands on: the ISO
//! 5982-type body, the scissor seat's air spring, dampers, friction and end-stops, the MR damper
//! and the valves, the inverse models the controllers use, and the cab on its mounts. No FMI
//! here: the FMU crates wrap these functions.

pub mod cabin;
pub mod control;
pub mod floor;
pub mod integrate;
pub mod math;
pub mod mr;
pub mod plant;
pub mod pneumatics;

pub use cabin::{Cab, CabState};
pub use floor::{FloorHistory, FloorPath, InputConsistency};
pub use integrate::{Mode, StepError, StepRule, Stepper, Tolerance};
pub use mr::MrDamper;
pub use nalgebra::Complex;
pub use plant::{
    BodyCoefficients, Controls, Floor, Forces, Kind, Plant, State, Suspension, N_MASS, N_STATE,
};
pub use pneumatics::{Pneumatics, SpringGeometry};
