//! How each Table 1 row answers each free parameter around the calibrated values, and what a
//! linear model of that table can reach (`seatsim sensitivity`).

use std::path::Path;

use super::catalogue::{assignments, free_parameters};
use super::earlier_values;
use crate::experiments::{
    kind_cases, paper, run_parallel, s_tz_tolerance_mm, Case, Settings, TFE_TOLERANCE,
};
use crate::{Kind, Result};

/// A number with four significant digits and no trailing zeros, for parameter tables.
pub fn sig(x: f64) -> String {
    fn trim(s: String) -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        }
    }
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    if x.abs() < 0.01 || x.abs() >= 1e5 {
        let text = format!("{x:.3e}");
        let (mantissa, exponent) = text.split_once('e').expect("exponent form");
        return format!("{}e{exponent}", trim(mantissa.to_owned()));
    }
    let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    trim(format!("{x:.decimals$}"))
}

/// The linearized rows: `base` deviations (TFE_z [%], s_tz [mm]) plus, per parameter, the
/// change from its low to its high value; `t` in [0, 1] places each parameter between them
/// (`t0` is the calibrated point). Returns how many rows meet both targets.
pub fn rows_within_targets_linear(
    base: &[(f64, f64)],
    tolerance_mm: &[f64],
    jacobian: &[Vec<(f64, f64)>],
    t0: &[f64],
    t: &[f64],
) -> usize {
    (0..base.len())
        .filter(|&r| {
            let (mut dt, mut ds) = base[r];
            for (k, col) in jacobian.iter().enumerate() {
                dt += col[r].0 * (t[k] - t0[k]);
                ds += col[r].1 * (t[k] - t0[k]);
            }
            dt.abs() <= 100.0 * TFE_TOLERANCE && ds.abs() <= tolerance_mm[r]
        })
        .count()
}

/// The largest number of rows the linear model lets meet both targets, over a grid of
/// `levels` points per parameter in [0, 1], and the first grid point that reaches it.
pub fn best_linear_count(
    base: &[(f64, f64)],
    tolerance_mm: &[f64],
    jacobian: &[Vec<(f64, f64)>],
    t0: &[f64],
    levels: usize,
) -> (usize, Vec<f64>) {
    let n = jacobian.len();
    let total = levels.pow(n as u32);
    let mut best = (0, t0.to_vec());
    let mut t = vec![0.0; n];
    for index in 0..total {
        let mut k = index;
        for x in t.iter_mut() {
            *x = (k % levels) as f64 / (levels - 1) as f64;
            k /= levels;
        }
        let c = rows_within_targets_linear(base, tolerance_mm, jacobian, t0, &t);
        if c > best.0 {
            best = (c, t.clone());
        }
    }
    best
}

/// How each row of `kind` answers each free parameter around the values in `dir/<kind>.json`:
/// every parameter is moved down and up by `delta` of its value (at least 1 % of its range,
/// within its bounds), and the change of each row's TFE_z deviation [percentage points] and
/// s_tz [mm] is tabulated, as Markdown, with what a linear model of the table can reach. This
/// is the evidence for what one parameter set can and cannot reach.
pub fn sensitivity(
    kind: Kind,
    s: &Settings,
    threads: usize,
    dir: &Path,
    delta: f64,
) -> Result<String> {
    let free = free_parameters(kind);
    let values = earlier_values(kind, &free, dir)?;
    let cases = kind_cases(kind);
    let run = |values: &[f64]| {
        let mut settings = s.clone();
        settings.overrides.extend(assignments(&free, values));
        run_parallel(&cases, &settings, threads, &|_: &Case| {})
    };
    let dev = |c: &Case, r: &crate::experiments::Criteria| {
        let (tfe, s_tz, _, _) = paper(c.kind, c.class, c.body_mass).expect("Table 1 row");
        (100.0 * (r.tfe / tfe - 1.0), r.s_tz_mm - s_tz)
    };
    let tolerance_mm: Vec<f64> = cases
        .iter()
        .map(|c| {
            let (_, s_tz, _, _) = paper(c.kind, c.class, c.body_mass).expect("Table 1 row");
            s_tz_tolerance_mm(s_tz)
        })
        .collect();
    let base: Vec<(f64, f64)> = cases
        .iter()
        .zip(&run(&values)?)
        .map(|(c, r)| dev(c, r))
        .collect();
    let mut md = format!(
        "Sensitivity of the {kind} seat around `calibration/{kind}.json` ({} s records, seed {}): each free \
         parameter moved from {:.0} % below its value to as much above (at least 1 % of its range, within \
         its bounds); entries are the change, from the low to the high value, of TFE_z's deviation from the \
         paper's simulated value [percentage points] / of s_tz [mm]. Made by `seatsim sensitivity --kind \
         {kind}`.\n\n| |",
        s.duration - s.settle,
        s.seed,
        100.0 * delta
    );
    for c in &cases {
        md.push_str(&format!(" EM{} {} kg |", c.class, c.body_mass));
    }
    md.push_str("\n|---|");
    md.push_str(&"---|".repeat(cases.len()));
    md.push_str("\n| deviation at the calibrated values |");
    for (t, s) in &base {
        md.push_str(&format!(" {t:+.1} % / {s:+.1} mm |"));
    }
    let mut jacobian = Vec::new();
    let mut t0 = Vec::new();
    let mut ranges = Vec::new();
    for (i, p) in free.iter().enumerate() {
        let step = (delta * values[i].abs()).max(0.01 * (p.upper - p.lower));
        let lo = (values[i] - step).max(p.lower);
        let hi = (values[i] + step).min(p.upper);
        let with = |x: f64| {
            let mut v = values.clone();
            v[i] = x;
            run(&v)
        };
        let (a, b) = (with(lo)?, with(hi)?);
        md.push_str(&format!(
            "\n| {} {} .. {} {} |",
            p.name,
            sig(lo),
            sig(hi),
            p.unit
        ));
        let mut col = Vec::new();
        for ((c, ra), rb) in cases.iter().zip(&a).zip(&b) {
            let ((ta, sa), (tb, sb)) = (dev(c, ra), dev(c, rb));
            md.push_str(&format!(" {:+.1} / {:+.1} |", tb - ta, sb - sa));
            col.push((tb - ta, sb - sa));
        }
        jacobian.push(col);
        t0.push((values[i] - lo) / (hi - lo));
        ranges.push((lo, hi));
        eprintln!("  {kind}: {} done", p.name);
    }
    let now = rows_within_targets_linear(&base, &tolerance_mm, &jacobian, &t0, &t0);
    // A full grid: as many levels (3-21) as keep it within about 20 million points.
    let levels = (3..=21usize)
        .rev()
        .find(|l| (*l as f64).powi(free.len() as i32) <= 2.0e7)
        .unwrap_or(3);
    let (best, t) = best_linear_count(&base, &tolerance_mm, &jacobian, &t0, levels);
    let at: Vec<String> = free
        .iter()
        .zip(&t)
        .zip(&ranges)
        .map(|((p, t), (lo, hi))| format!("{} {}", p.name, sig(lo + t * (hi - lo))))
        .collect();
    md.push_str(&format!(
        "\n\nRows meeting both targets: {now} of {} at the calibrated values; the linear model of this table, \
         every parameter anywhere between its low and high value ({levels} levels each), reaches at most \
         {best} (first at {}).\n",
        cases.len(),
        at.join(", ")
    ));
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sig_keeps_four_significant_digits() {
        assert_eq!(sig(2547.5185), "2548");
        assert_eq!(sig(-14925.02), "-14925");
        assert_eq!(sig(0.12353774), "0.1235");
        assert_eq!(sig(0.06), "0.06");
        assert_eq!(sig(2.6764232688e-5), "2.676e-5");
        assert_eq!(sig(2e-6), "2e-6");
        assert_eq!(sig(1400.0), "1400");
        assert_eq!(sig(0.0), "0");
    }

    #[test]
    fn linear_search_counts_rows_within_targets() {
        // Two rows; one parameter lowers row 0's TFE_z deviation and raises row 1's.
        let base = [(12.0, 0.0), (4.0, 0.0)];
        let tol = [5.0, 5.0];
        let j = vec![vec![(-8.0, 0.0), (8.0, 0.0)]];
        assert_eq!(
            rows_within_targets_linear(&base, &tol, &j, &[0.0], &[0.0]),
            1
        );
        // t = 0.5: 8 % and 8 %, both inside.
        assert_eq!(
            rows_within_targets_linear(&base, &tol, &j, &[0.0], &[0.5]),
            2
        );
        let (best, t) = best_linear_count(&base, &tol, &j, &[0.0], 11);
        assert_eq!(best, 2);
        assert!((0.25..=0.75).contains(&t[0]), "{t:?}");
        // A conflict no setting resolves: both rows need opposite moves past their room.
        let base = [(15.0, 0.0), (-15.0, 0.0)];
        let j = vec![vec![(-1.0, 0.0), (-1.0, 0.0)]];
        assert_eq!(best_linear_count(&base, &tol, &j, &[0.5], 21).0, 0);
        // s_tz uses the row's tolerance in mm.
        let j = vec![vec![(0.0, -10.0), (0.0, 0.0)]];
        let base = [(0.0, 8.0), (0.0, 0.0)];
        assert_eq!(
            rows_within_targets_linear(&base, &[5.0, 5.0], &j, &[0.0], &[0.5]),
            2
        );
    }
}
