//! `SemiActiveSeat`: the calibrated semi-active seat and its controller with the seated operator as one FMU (the model is `seat_fmu::SemiActiveSeat`).

fmu_src::export_fmi!(seat_fmu::SemiActiveSeat);
