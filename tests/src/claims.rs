//! The README's figures that the tests assert on fresh runs, in one place. Each constant
//! quotes the text that states it; `table1_regression.rs` checks that the text still does.

/// README (Status, Results): "16 of the paper's 18 simulated TFE_z within 10 %".
pub const TFE_ROWS: usize = 16;
pub const TFE_WITHIN: f64 = 0.10;
/// "15 of 18 s_tz within 15 % or 5 mm" (whichever is larger).
pub const S_TZ_ROWS: usize = 15;
pub const S_TZ_WITHIN: (f64, f64) = (0.15, 5.0);
/// "active < semi-active < passive: 6 of 6 input/mass pairs" (EM3, EM5, EM6 x 55, 98 kg).
pub const ORDERED_PAIRS: usize = 6;
/// "Against the measured columns (never used: the check) 15 of 18 TFE_z are within 15 %".
pub const MEASURED_TFE_ROWS: usize = 15;
pub const MEASURED_TFE_WITHIN: f64 = 0.15;

/// "All 8 checks hold", each with at least this margin [%] (`fig8::Statement::margin`), 55 /
/// 98 kg, in the order of `seatsim/src/fig8.rs`: the passive peak, semi-active, active lowest,
/// active's reduction.
pub const FIG8_MARGINS_PCT: [(f64, f64); 4] = [(8.5, 11.9), (10.2, 21.5), (21.3, 3.9), (23.2, 4.6)];

/// README (In any FMI master), docs/masters.md: over the 18 rows `plain` and `plain-step-first`
/// within 0.25 % TFE_z and 0.33 mm s_tz of the default; at 0.125 ms the default moves by at most
/// 0.25 %, and plain is within 0.47 % of it.
pub const COUPLING_TFE_PCT: f64 = 0.25;
pub const COUPLING_S_TZ_MM: f64 = 0.33;
pub const EIGHTH_STEP_TFE_PCT: f64 = 0.25;
pub const PLAIN_VS_EIGHTH_TFE_PCT: f64 = 0.47;

/// docs/fmus.md (SeatPlant): the calibrated seats at 1 ms take one RK4 substep in at least 96 %
/// of the steps of every Table 1 row and never more than two.
pub const ONE_SUBSTEP_PCT: f64 = 96.0;
pub const MOST_SUBSTEPS: usize = 2;
/// How the docs write [`MOST_SUBSTEPS`].
pub const MOST_SUBSTEPS_WORD: &str = "two";

/// A document of the repository with every run of whitespace made one space, so that a
/// sentence is found across its line breaks.
pub fn prose(relative: &str) -> String {
    let path = xtask::workspace_root().join(relative);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}
