//! `PassiveSeat`: the calibrated passive seat with the seated operator as one FMU (the model is `seat_fmu::PassiveSeat`).

fmu_src::export_fmi!(seat_fmu::PassiveSeat);
