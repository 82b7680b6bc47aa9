//! `seatsim classes`: the ISO 7096 input spectral classes.

use super::prelude::*;

/// `seatsim classes`: the ISO 7096 input spectral classes.
pub fn classes() {
    println!("class  machines                        high-pass (order, Hz)  low-pass (order, Hz)  G_0    a_P* [m/s2]  band [Hz]");
    for c in &CLASSES {
        println!(
            "{:<6} {:<31} {} / {:<4}               {} / {:<4}              {:<6.2} {:<12.2} {}-{}",
            c.name,
            c.machines,
            c.high_pass.order,
            c.high_pass.corner_hz,
            c.low_pass.order,
            c.low_pass.corner_hz,
            c.g0,
            c.a_p,
            c.band.0,
            c.band.1
        );
    }
}
