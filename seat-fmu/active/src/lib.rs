//! `ActiveSeat`: the calibrated active seat and its controller with the seated operator as one FMU (the model is `seat_fmu::ActiveSeat`).

fmu_src::export_fmi!(seat_fmu::ActiveSeat);
