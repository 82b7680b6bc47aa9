//! `seatsim bound`: the frictionless seat's Fig. 8 bound.

use super::prelude::*;

/// `seatsim bound`: the frictionless seat's bound, or (`forms`) the linear seat forms.
pub fn bound(sim: &Sim, range_factor: f64, forms: bool) -> Result<()> {
    if forms {
        crate::bound::forms(sim.threads(), range_factor)
    } else {
        sim.settings()
            .and_then(|s| crate::bound::run(&s, sim.threads(), range_factor))
    }
}
