//! The paper's Fig. 8 statements as quantitative targets: "the conventional passive system
//! increased the vibration amplitudes by about 50 % in a frequency range around the natural
//! frequency", then isolated; the semi-active seat lower at low frequencies and not worse
//! above; the active seat the lowest over the whole range, most effective below 4 Hz.
//!
//! The curves are H1 estimates from the EM5 records (seat over floor acceleration, Welch,
//! Hann, half overlap), as the paper's. The friction, the end-stops and the MR damper's
//! switching make the seats nonlinear, and EM5 has little power below about 0.6 Hz, so the
//! coherence drops (to 0.1-0.2 above 4 Hz for the semi-active seat): part of the seat's
//! acceleration there does not follow linearly from the floor's. H1 is still the best linear
//! estimate; what low coherence costs is random error, which averages buy back. So every
//! figure uses only the bins whose normalized random error ([`Transmissibility::error`],
//! Bendat & Piersol) is at most [`ERROR_MAX`] (for a comparison, in every curve compared), and
//! above [`SPLIT`] the bins are 1 Hz wide (five times the averages of the 0.2 Hz bins below,
//! where the peak needs the resolution).
//!
//! A second curve, [`resonance`], has [`FINE_BIN`] bins over [`LOW`] for where and how high
//! the peak is: the checks stay on the 0.2 Hz bins, which have four times the averages.

use seat_criteria::Transmissibility;

use crate::Kind;

/// The largest normalized random error of |H1| a bin may have to count (its 95 % interval
/// about +-20 %).
pub const ERROR_MAX: f64 = 0.1;
/// Around the seats' natural frequency (1.2-1.3 Hz with the body as a rigid load).
pub const LOW: (f64, f64) = (0.5, 2.5);
/// Above it, to the end of Fig. 8.
pub const HIGH: (f64, f64) = (2.5, 20.0);
/// "Most effective below 4 Hz"; also where the bins widen from 0.2 to 1 Hz.
pub const SPLIT: f64 = 4.0;
/// "About 50 %": the passive peak |H| within this range.
pub const PEAK: (f64, f64) = (1.35, 1.65);
/// The passive seat must isolate (|H| < 1) from here to 20 Hz.
pub const ISOLATION_FROM: f64 = 3.0;
/// "Not worse above": the semi-active seat within this factor of the passive one.
pub const NOT_WORSE: f64 = 1.05;
/// Bin widths below and above [`SPLIT`] [Hz].
pub const BINS: (f64, f64) = (0.2, 1.0);

/// The H1 estimate of a run's recording (floor.a_s to seat.a_1, from `settle`): 0.2 Hz bins
/// below [`SPLIT`] (about 70 independent averages in 360 s), 1 Hz bins from it (about 360).
pub fn curve(kind: Kind, mass: f64, rec: &fmi_master::Recording, settle: f64, step: f64) -> Curve {
    let (x, y) = signals(rec, settle);
    curve_of(kind, mass, x, y, 1.0 / step)
}

/// Bin width of the resonance curve [Hz]: 20 s Welch segments, 18 independent averages in
/// 360 s. Measured (EM5, seeds 1-5): at the passive peaks coherence 0.990-0.996 and random
/// error 0.011-0.017, near the 0.2 Hz bins' 0.010-0.012 (72 averages, but coherence 0.98:
/// a 0.2 Hz bin is wide against the peak); at the controlled seats' maxima, at 0.5-0.8 Hz
/// where EM5 is weak, coherence 0.75-0.92 and error 0.05-0.10.
pub const FINE_BIN: f64 = 0.05;

/// The resonance curve: the same recording as [`curve`] in [`FINE_BIN`] bins over [`LOW`]
/// (both ends). Four times the resolution for a quarter of the averages, so twice the random
/// error at equal coherence.
pub fn resonance(
    kind: Kind,
    mass: f64,
    rec: &fmi_master::Recording,
    settle: f64,
    step: f64,
) -> Curve {
    let (x, y) = signals(rec, settle);
    resonance_of(kind, mass, x, y, 1.0 / step)
}

fn signals(rec: &fmi_master::Recording, settle: f64) -> (&[f64], &[f64]) {
    let i0 = rec.time.iter().position(|&t| t >= settle).unwrap_or(0);
    (
        &rec.column("floor.a_s").expect("recorded")[i0..],
        &rec.column("seat.a_1").expect("recorded")[i0..],
    )
}

/// Welch segments of 1 / `width` seconds (at most the record).
fn estimate(x: &[f64], y: &[f64], fs: f64, width: f64) -> Transmissibility {
    let n = (fs / width).round() as usize;
    seat_criteria::transmissibility(x, y, fs, n.min(x.len()))
}

/// Fig. 8's curve of a floor and a seat acceleration sampled at `fs` over the observation period
/// (a run's, or measured data): |H1|, coherence and random error per bin; `kind` and `mass`
/// only label it.
pub fn curve_of(kind: Kind, mass: f64, x: &[f64], y: &[f64], fs: f64) -> Curve {
    Curve::merged(
        kind,
        mass,
        &estimate(x, y, fs, BINS.0),
        &estimate(x, y, fs, BINS.1),
    )
}

fn resonance_of(kind: Kind, mass: f64, x: &[f64], y: &[f64], fs: f64) -> Curve {
    Curve::band(kind, mass, &estimate(x, y, fs, FINE_BIN), LOW)
}

/// The calibration's Fig. 8 term: for every statement of both masses whose margin is below
/// [`MARGIN`], (MARGIN - margin) / MARGIN squared; 0 when all hold with that margin. A
/// statement without any usable bin adds nothing (no parameter can be judged by it).
pub fn penalty(checks: &[Vec<Statement>]) -> f64 {
    checks
        .iter()
        .flatten()
        .filter_map(|s| s.margin)
        .map(|m| {
            let short = (MARGIN - m).max(0.0) / MARGIN;
            short * short
        })
        .sum()
}

/// The margin the calibration asks of each statement (in the statements' relative units).
pub const MARGIN: f64 = 0.05;

/// One seat's transmissibility: |H1|, coherence and the random error of every bin.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub kind: Kind,
    pub mass: f64,
    pub f: Vec<f64>,
    pub h: Vec<f64>,
    pub coherence: Vec<f64>,
    pub error: Vec<f64>,
}

impl Curve {
    /// The bins of `fine` below [`SPLIT`] and those of `coarse` from it.
    pub fn merged(
        kind: Kind,
        mass: f64,
        fine: &Transmissibility,
        coarse: &Transmissibility,
    ) -> Curve {
        let mut c = Curve {
            kind,
            mass,
            f: Vec::new(),
            h: Vec::new(),
            coherence: Vec::new(),
            error: Vec::new(),
        };
        let below = (0..fine.f.len())
            .filter(|&i| fine.f[i] < SPLIT)
            .map(|i| (fine, i));
        let above = (0..coarse.f.len())
            .filter(|&i| coarse.f[i] >= SPLIT)
            .map(|i| (coarse, i));
        for (t, i) in below.chain(above) {
            c.f.push(t.f[i]);
            c.h.push(t.h[i]);
            c.coherence.push(t.coherence[i]);
            c.error.push(t.error(i));
        }
        c
    }

    /// The bins of `t` in [a, b] (both ends: the band's edges are bins). A record shorter
    /// than two segments has no usable bin: the coherence of one is 1 whatever the seat does.
    pub fn band(kind: Kind, mass: f64, t: &Transmissibility, (a, b): (f64, f64)) -> Curve {
        let keep: Vec<usize> = (0..t.f.len())
            .filter(|&i| t.f[i] >= a - 1e-9 && t.f[i] <= b + 1e-9)
            .collect();
        let error = |i: usize| {
            if t.averages >= 2.0 {
                t.error(i)
            } else {
                f64::INFINITY
            }
        };
        Curve {
            kind,
            mass,
            f: keep.iter().map(|&i| t.f[i]).collect(),
            h: keep.iter().map(|&i| t.h[i]).collect(),
            coherence: keep.iter().map(|&i| t.coherence[i]).collect(),
            error: keep.iter().map(|&i| error(i)).collect(),
        }
    }

    fn usable(&self, i: usize) -> bool {
        self.error[i] <= ERROR_MAX
    }

    /// Bin indices in [a, b) usable in this curve and every one of `others` (same bins).
    fn bins<'a>(
        &'a self,
        (a, b): (f64, f64),
        others: &'a [&Curve],
    ) -> impl Iterator<Item = usize> + 'a {
        (0..self.f.len()).filter(move |&i| {
            let f = self.f[i];
            f >= a && f < b && self.usable(i) && others.iter().all(|o| o.usable(i))
        })
    }

    /// Mean |H| over [a, b) on the bins usable here and in `others`.
    pub fn mean(&self, band: (f64, f64), others: &[&Curve]) -> Option<f64> {
        let v: Vec<f64> = self.bins(band, others).map(|i| self.h[i]).collect();
        (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
    }

    /// The largest |H| over [a, b) on usable bins, and its frequency.
    pub fn peak(&self, band: (f64, f64)) -> Option<(f64, f64)> {
        self.peak_bin(band).map(|i| (self.f[i], self.h[i]))
    }

    /// The bin of [`Curve::peak`].
    pub fn peak_bin(&self, band: (f64, f64)) -> Option<usize> {
        self.bins(band, &[]).fold(None, |b, i| match b {
            Some(j) if self.h[j] >= self.h[i] => b,
            _ => Some(i),
        })
    }

    /// The frequencies of the first and last usable bins in [a, b) whose |H| the peak's does
    /// not exceed by more than `k` standard errors of the difference: how flat the top is,
    /// which one record cannot tell from noise.
    pub fn level_with_peak(&self, band: (f64, f64), k: f64) -> Option<(f64, f64)> {
        let p = self.peak_bin(band)?;
        let sigma = |i: usize| self.error[i] * self.h[i];
        let level: Vec<f64> = self
            .bins(band, &[])
            .filter(|&i| self.h[p] - self.h[i] <= k * sigma(p).hypot(sigma(i)))
            .map(|i| self.f[i])
            .collect();
        Some((level[0], level[level.len() - 1]))
    }

    /// The share of bins in [a, b) that are usable.
    pub fn usable_share(&self, (a, b): (f64, f64)) -> f64 {
        let all = self.f.iter().filter(|&&f| f >= a && f < b).count();
        self.bins((a, b), &[]).count() as f64 / all.max(1) as f64
    }
}

/// One statement of Fig. 8 evaluated: what was measured, whether it holds, and a margin
/// (positive when it holds, in relative units, over the parts that have usable bins; None
/// where no part has). A statement holds only if every part of it could be judged.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Statement {
    pub what: &'static str,
    pub measured: String,
    pub holds: bool,
    pub margin: Option<f64>,
}

/// The statements per operator mass as `fig8.json`: one object per statement with the mass,
/// so that the margins can be read (and tested) without parsing the printed text.
pub fn write_json(path: &std::path::Path, checks: &[(f64, Vec<Statement>)]) -> crate::Result<()> {
    #[derive(serde::Serialize)]
    struct Judged<'a> {
        mass_kg: f64,
        #[serde(flatten)]
        statement: &'a Statement,
    }
    let all: Vec<Judged> = checks
        .iter()
        .flat_map(|(mass, s)| {
            s.iter().map(|statement| Judged {
                mass_kg: *mass,
                statement,
            })
        })
        .collect();
    let json = serde_json::to_string_pretty(&all).map_err(|e| crate::Error::json(path, e))?;
    std::fs::write(path, json + "\n").map_err(|e| crate::Error::io(path, e))
}

fn statement(what: &'static str, measured: String, margin: Option<f64>) -> Statement {
    judged(what, measured, margin, true)
}

fn judged(what: &'static str, measured: String, margin: Option<f64>, complete: bool) -> Statement {
    Statement {
        what,
        measured,
        holds: complete && margin.is_some_and(|m| m > 0.0),
        margin,
    }
}

fn f2(x: Option<f64>) -> String {
    x.map_or("-".into(), |x| format!("{x:.2}"))
}

/// The four statements for one operator mass.
pub fn check(passive: &Curve, semi: &Curve, active: &Curve) -> Vec<Statement> {
    // 1. Passive resonance about 1.5, isolation above.
    let peak = passive.peak(LOW);
    let above = passive.peak((ISOLATION_FROM, HIGH.1));
    let mid = 0.5 * (PEAK.0 + PEAK.1);
    let half = 0.5 * (PEAK.1 - PEAK.0);
    let s1 = statement(
        "passive: peak |H| 1.35-1.65 in 0.5-2.5 Hz, |H| < 1 from 3 Hz",
        format!(
            "peak {} at {} Hz; largest from 3 Hz {}",
            f2(peak.map(|p| p.1)),
            peak.map_or("-".into(), |p| format!("{:.1}", p.0)),
            f2(above.map(|p| p.1))
        ),
        peak.zip(above)
            .map(|((_, h), (_, a))| ((half - (h - mid).abs()) / half).min(1.0 - a)),
    );
    // 2. Semi-active lower at low frequencies, not worse above.
    let (sl, pl) = (semi.mean(LOW, &[passive]), passive.mean(LOW, &[semi]));
    let (sh, ph) = (semi.mean(HIGH, &[passive]), passive.mean(HIGH, &[semi]));
    let s2 = statement(
        "semi-active: below passive over 0.5-2.5 Hz, within 5 % of it above",
        format!(
            "mean |H| 0.5-2.5 Hz {} vs {}; 2.5-20 Hz {} vs {}",
            f2(sl),
            f2(pl),
            f2(sh),
            f2(ph)
        ),
        match (sl, pl, sh, ph) {
            (Some(sl), Some(pl), Some(sh), Some(ph)) => {
                Some((1.0 - sl / pl).min(NOT_WORSE - sh / ph))
            }
            _ => None,
        },
    );
    // 3. Active lowest in every band.
    let bands = [(LOW.0, LOW.1), (LOW.1, SPLIT), (SPLIT, HIGH.1)];
    let mut margins = Vec::new();
    let mut measured = Vec::new();
    for band in bands {
        let a = active.mean(band, &[passive, semi]);
        let p = passive.mean(band, &[active, semi]);
        let s = semi.mean(band, &[active, passive]);
        measured.push(format!(
            "{}-{} Hz: {} / {} / {}",
            band.0,
            band.1,
            f2(a),
            f2(s),
            f2(p)
        ));
        margins.push(match (a, p, s) {
            (Some(a), Some(p), Some(s)) => Some(1.0 - a / p.min(s)),
            _ => None,
        });
    }
    let judged_bands: Vec<f64> = margins.iter().flatten().copied().collect();
    let s3 = judged(
        "active: the lowest in 0.5-2.5, 2.5-4 and 4-20 Hz",
        format!(
            "mean |H| active / semi-active / passive, {}",
            measured.join("; ")
        ),
        (!judged_bands.is_empty())
            .then(|| judged_bands.iter().copied().fold(f64::INFINITY, f64::min)),
        judged_bands.len() == margins.len(),
    );
    // 4. Active most effective below 4 Hz.
    let reduction = |band: (f64, f64)| {
        active
            .mean(band, &[passive])
            .zip(passive.mean(band, &[active]))
            .map(|(a, p)| 1.0 - a / p)
    };
    let (rl, rh) = (reduction((LOW.0, SPLIT)), reduction((SPLIT, HIGH.1)));
    let s4 = statement(
        "active: its reduction against passive larger below 4 Hz than above",
        format!(
            "reduction 0.5-4 Hz {}, 4-20 Hz {}",
            rl.map_or("-".into(), |r| format!("{:.0} %", 100.0 * r)),
            rh.map_or("-".into(), |r| format!("{:.0} %", 100.0 * r))
        ),
        rl.zip(rh).map(|(l, h)| l - h),
    );
    vec![s1, s2, s3, s4]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A curve on the 0.2 / 1 Hz grid with `averages` independent averages in every bin.
    fn curve_with(
        kind: Kind,
        h: impl Fn(f64) -> f64,
        coherence: impl Fn(f64) -> f64,
        averages: f64,
    ) -> Curve {
        let t = |width: f64| {
            let f: Vec<f64> = (0..=(20.0 / width) as usize)
                .map(|i| i as f64 * width)
                .collect();
            Transmissibility {
                h: f.iter().map(|&x| h(x)).collect(),
                coherence: f.iter().map(|&x| coherence(x)).collect(),
                f,
                averages,
            }
        };
        Curve::merged(kind, 55.0, &t(BINS.0), &t(BINS.1))
    }

    fn curve(kind: Kind, h: impl Fn(f64) -> f64, coherence: impl Fn(f64) -> f64) -> Curve {
        curve_with(kind, h, coherence, 70.0)
    }

    /// A base-excited oscillator's transmissibility at natural frequency `fn_hz`, damping `z`.
    fn oscillator(fn_hz: f64, z: f64) -> impl Fn(f64) -> f64 {
        move |f| {
            let r = f / fn_hz;
            ((1.0 + (2.0 * z * r).powi(2)) / ((1.0 - r * r).powi(2) + (2.0 * z * r).powi(2))).sqrt()
        }
    }

    /// Semi-active and active curves of the paper's shape: lower at low frequencies, the active
    /// one everywhere and most below 4 Hz.
    fn controlled() -> (Curve, Curve) {
        let all = |_: f64| 0.95;
        (
            curve(
                Kind::SemiActive,
                |f| oscillator(1.3, 0.42)(f) * if f < 2.5 { 0.8 } else { 1.0 },
                all,
            ),
            curve(
                Kind::Active,
                |f| oscillator(1.3, 0.42)(f) * if f < 4.0 { 0.4 } else { 0.8 },
                all,
            ),
        )
    }

    #[test]
    fn the_paper_s_shape_meets_all_four_and_an_overdamped_passive_seat_fails_the_first() {
        let all = |_: f64| 0.95;
        let passive = curve(Kind::Passive, oscillator(1.3, 0.42), all);
        let (semi, active) = controlled();
        let s = check(&passive, &semi, &active);
        assert!(s.iter().all(|s| s.holds), "{s:#?}");
        let over = curve(Kind::Passive, oscillator(1.3, 0.9), all);
        let s = check(&over, &semi, &active);
        assert!(!s[0].holds, "{:?}", s[0]);
    }

    #[test]
    fn the_penalty_vanishes_with_margin_and_grows_with_the_shortfall() {
        let all = |_: f64| 0.95;
        let (semi, active) = controlled();
        let at = |z: f64| {
            let passive = curve(Kind::Passive, oscillator(1.3, z), all);
            penalty(&[check(&passive, &semi, &active)])
        };
        // Peak 1.56 (z 0.42) is within the band with margin; overdamped seats fall short by
        // more and more.
        assert!(at(0.42) < 1e-9, "{}", at(0.42));
        assert!(
            at(0.6) > 0.0 && at(0.9) > at(0.6),
            "{} {}",
            at(0.6),
            at(0.9)
        );
    }

    #[test]
    fn bins_with_a_large_random_error_are_left_out() {
        // A spurious peak of 3 where the coherence is 0.1 (error 0.25 with 70 averages) does
        // not count.
        let passive = curve(
            Kind::Passive,
            |f| {
                if f < 0.7 {
                    3.0
                } else {
                    oscillator(1.3, 0.42)(f)
                }
            },
            |f| if f < 0.7 { 0.1 } else { 0.95 },
        );
        let (f, h) = passive.peak(LOW).unwrap();
        assert!(f > 0.7 && (h - 1.5).abs() < 0.2, "{f} {h}");
        assert!(passive.usable_share(LOW) < 1.0);
        let none = curve(Kind::Passive, |_| 1.0, |_| 0.1);
        assert_eq!(none.peak(LOW), None);
        assert!(!check(&none, &none, &none)[0].holds);
        // The same coherence with enough averages is a sound estimate.
        let many = curve_with(Kind::Passive, |_| 1.0, |_| 0.1, 500.0);
        assert_eq!(many.usable_share(LOW), 1.0);
    }

    /// Uniform white noise in [-1, 1) from a seed (a 64-bit LCG: reproducible, no crate).
    fn white_noise(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    /// Where a base-excited oscillator's |H| peaks, over its natural frequency.
    fn peak_ratio(z: f64) -> f64 {
        ((1.0 + 8.0 * z * z).sqrt() - 1.0).sqrt() / (2.0 * z)
    }

    /// (floor, seat) accelerations of a base-excited oscillator whose |H| peaks at `f_peak`
    /// (damping `z`), on white floor acceleration, `seconds` at `fs`; the seat signal has
    /// independent white noise of `noise` times the floor's rms added (the coherence below 1
    /// of the real seats). The filter is the bilinear transform of
    /// (2 z w s + w^2) / (s^2 + 2 z w s + w^2), exact to 1e-4 in frequency at these rates.
    fn oscillator_record(
        f_peak: f64,
        z: f64,
        seconds: f64,
        fs: f64,
        noise: f64,
        seed: u64,
    ) -> (Vec<f64>, Vec<f64>) {
        let w = 2.0 * std::f64::consts::PI * f_peak / peak_ratio(z);
        let (b1, b0, a1, a0) = (2.0 * z * w, w * w, 2.0 * z * w, w * w);
        let k = 2.0 * fs;
        let n = [b1 * k + b0, 2.0 * b0, b0 - b1 * k];
        let d = [
            k * k + a1 * k + a0,
            2.0 * a0 - 2.0 * k * k,
            k * k - a1 * k + a0,
        ];
        let (mut floor, mut other) = (white_noise(seed), white_noise(seed ^ 0x5851_f42d));
        let x: Vec<f64> = (0..(seconds * fs) as usize).map(|_| floor()).collect();
        let mut y = vec![0.0; x.len()];
        for i in 2..x.len() {
            y[i] = (n[0] * x[i] + n[1] * x[i - 1] + n[2] * x[i - 2]
                - d[1] * y[i - 1]
                - d[2] * y[i - 2])
                / d[0];
        }
        let seat = y.iter().map(|v| v + noise * other()).collect();
        (x, seat)
    }

    #[test]
    fn the_resonance_curve_has_0_05_hz_bins_across_the_band_from_18_averages() {
        // A default run: 360 s observed at 1 ms.
        let (x, y) = oscillator_record(1.10, 0.35, 360.0, 1000.0, 0.1, 1);
        let r = resonance_of(Kind::Passive, 75.0, &x, &y, 1000.0);
        assert_eq!((r.f[0], r.f[r.f.len() - 1]), LOW);
        assert!(r.f.windows(2).all(|w| w[1] - w[0] <= FINE_BIN + 1e-12));
        assert_eq!(r.f.len(), 41);
        // 20 s segments: 18 independent averages in every bin.
        for i in 0..r.f.len() {
            assert_eq!(r.error[i], seat_criteria::h1_error(r.coherence[i], 18.0));
        }
        // Against the ten 0.2 Hz bins of the Fig. 8 curve in the band.
        let c = curve_of(Kind::Passive, 75.0, &x, &y, 1000.0);
        assert_eq!(
            c.f.iter().filter(|f| (LOW.0..=LOW.1).contains(*f)).count(),
            10
        );
    }

    #[test]
    fn the_resonance_curve_finds_a_peak_between_the_0_2_hz_bins() {
        // |H| peaks at 1.10 Hz, midway between two 0.2 Hz bins; the noise makes the coherence
        // at the peak about 0.993 (random error 0.014 from 18 averages), the passive seat's
        // 0.994-0.996 (0.011-0.013).
        let (z, f_peak, fs) = (0.35, 1.10, 200.0);
        let exact = oscillator(f_peak / peak_ratio(z), z)(f_peak);
        let seeds = 10;
        let (mut fine_sum, mut coarse_sum) = (0.0, 0.0);
        for seed in 1..=seeds {
            let (x, y) = oscillator_record(f_peak, z, 360.0, fs, 0.1, seed);
            let fine = resonance_of(Kind::Passive, 75.0, &x, &y, fs);
            let coarse = curve_of(Kind::Passive, 75.0, &x, &y, fs);
            let i = fine.peak_bin(LOW).unwrap();
            let (f, h) = (fine.f[i], fine.h[i]);
            let (cf, ch) = coarse.peak(LOW).unwrap();
            // Within one bin in 40 of 40 seeds (24 in the bin at 1.10 Hz); the 0.2 Hz curve
            // can only say 1.0 or 1.2.
            assert!((f - f_peak).abs() <= FINE_BIN + 1e-9, "seed {seed}: {f} Hz");
            assert!((cf - f_peak).abs() >= 0.1 - 1e-9, "seed {seed}: {cf} Hz");
            // |H| within 3 random errors of the exact peak (at most 1.6 over 40 seeds).
            assert!(
                (h / exact - 1.0).abs() <= 3.0 * fine.error[i],
                "seed {seed}: {h} vs {exact}, error {}",
                fine.error[i]
            );
            let (lo, hi) = fine.level_with_peak(LOW, 2.0).unwrap();
            assert!(lo <= f_peak && f_peak <= hi, "seed {seed}: {lo}-{hi} Hz");
            fine_sum += h / exact;
            coarse_sum += ch / exact;
        }
        // On average the fine peak is the exact one (0.9995 over 40 seeds); the 0.2 Hz peak is
        // 6.5 % low (0.935): 2.5 % from missing 1.10 Hz, the rest the smoothing of its bins.
        let (fine_mean, coarse_mean) = (fine_sum / seeds as f64, coarse_sum / seeds as f64);
        assert!((fine_mean - 1.0).abs() < 0.01, "{fine_mean}");
        assert!(coarse_mean < 0.95, "{coarse_mean}");
    }

    #[test]
    fn the_merged_curve_has_fine_bins_below_the_split_and_coarse_ones_above() {
        let c = curve(Kind::Passive, oscillator(1.3, 0.42), |_| 0.95);
        let below = c.f.iter().filter(|&&f| f < SPLIT).count();
        let above = c.f.iter().filter(|&&f| f >= SPLIT).count();
        assert_eq!((below, above), (20, 17));
        assert!(c.f.windows(2).all(|w| w[1] > w[0]));
    }
}
