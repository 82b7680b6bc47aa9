//! The criteria of docs/model.md section 5: TFE_z (eq. 24), s_tz (eq. 25), the transmissibility
//! |q_1''(f) / q_s''(f)| (H1 estimator over Welch-averaged spectra), and, as ISO 7096 does it,
//! SEAT with the ISO 2631-1 W_k weighting and the vibration dose value VDV; `iso2631` adds
//! W_d, W_b, MTVV, the crest factor and the daily exposures.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

pub mod iso2631;
pub mod welch;

pub use iso2631::Weighting;

pub fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt()
}

/// TFE_z = rms(q_1'') / rms(q_s'') (eq. 24).
pub fn tfe(seat_acceleration: &[f64], floor_acceleration: &[f64]) -> f64 {
    rms(seat_acceleration) / rms(floor_acceleration)
}

/// s_tz = max(q_1 - q_s) - min(q_1 - q_s) (eq. 25).
pub fn s_tz(deflection: &[f64]) -> f64 {
    let max = deflection.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = deflection.iter().cloned().fold(f64::INFINITY, f64::min);
    max - min
}

/// The ISO 2631-1 W_k frequency weighting at `f` Hz (docs/model.md section 5).
pub fn w_k(f: f64) -> Complex<f64> {
    Weighting::Wk.at(f)
}

/// The W_k-weighted time signal, by weighting the spectrum of the whole record (sampled at
/// `fs`, treated as periodic: use records much longer than the 2.5 s of the 0.4 Hz high-pass).
pub fn weighted(x: &[f64], fs: f64) -> Vec<f64> {
    weighted_with(Weighting::Wk, x, fs)
}

/// The record weighted with `w`, as `weighted` does with W_k.
pub fn weighted_with(w: Weighting, x: &[f64], fs: f64) -> Vec<f64> {
    weighted_pair_with(w, x, &[], fs).0
}

/// `weighted_pair_with` with W_k.
pub fn weighted_pair(x: &[f64], y: &[f64], fs: f64) -> (Vec<f64>, Vec<f64>) {
    weighted_pair_with(Weighting::Wk, x, y, fs)
}

/// Two records of one length weighted at once: `x + i y` through one forward and one inverse
/// FFT. The weightings are Hermitian (W(-f) = conj W(f)), so the weighted records stay real
/// and come back as the real and imaginary parts. An empty `y` counts as zeros.
pub fn weighted_pair_with(
    weighting: Weighting,
    x: &[f64],
    y: &[f64],
    fs: f64,
) -> (Vec<f64>, Vec<f64>) {
    let [pair] = weighted_pairs([weighting], x, y, fs);
    pair
}

/// `weighted_pair_with` for several weightings from one forward FFT: each pair is
/// bit-identical to `weighted_pair_with`'s.
pub fn weighted_pairs<const N: usize>(
    weightings: [Weighting; N],
    x: &[f64],
    y: &[f64],
    fs: f64,
) -> [(Vec<f64>, Vec<f64>); N] {
    let n = x.len();
    assert!(y.is_empty() || y.len() == n, "records of different lengths");
    if n == 0 {
        return std::array::from_fn(|_| (Vec::new(), Vec::new()));
    }
    let mut planner = FftPlanner::new();
    let mut spectrum: Vec<Complex<f64>> = (0..n)
        .map(|k| Complex::new(x[k], y.get(k).copied().unwrap_or(0.0)))
        .collect();
    planner.plan_fft_forward(n).process(&mut spectrum);
    let inverse = planner.plan_fft_inverse(n);
    let scale = 1.0 / n as f64;
    std::array::from_fn(|i| {
        let weighting = weightings[i];
        // The last weighting takes the spectrum itself: one pair copies nothing.
        let mut buf = if i + 1 == N {
            std::mem::take(&mut spectrum)
        } else {
            spectrum.clone()
        };
        for k in 0..=n / 2 {
            // Bin k is +k fs/n; bin n - k its negative frequency, weighted by the conjugate.
            let w = weighting.at(k as f64 * fs / n as f64);
            buf[k] *= w;
            if k != 0 && n - k != k {
                buf[n - k] *= w.conj();
            }
        }
        inverse.process(&mut buf);
        let re = buf.iter().map(|c| c.re * scale).collect();
        let im = if y.is_empty() {
            Vec::new()
        } else {
            buf.iter().map(|c| c.im * scale).collect()
        };
        (re, im)
    })
}

/// W_k-weighted rms a_w of an acceleration record.
pub fn weighted_rms(x: &[f64], fs: f64) -> f64 {
    weighted_rms_with(Weighting::Wk, x, fs)
}

/// Frequency-weighted rms a_w of an acceleration record, weighting `w`.
pub fn weighted_rms_with(w: Weighting, x: &[f64], fs: f64) -> f64 {
    rms(&weighted_with(w, x, fs))
}

/// SEAT = a_w,seat / a_w,floor (ISO 7096, W_k weighting).
pub fn seat_value(seat_acceleration: &[f64], floor_acceleration: &[f64], fs: f64) -> f64 {
    let (seat, floor) = weighted_pair(seat_acceleration, floor_acceleration, fs);
    rms(&seat) / rms(&floor)
}

/// VDV = (integral of a_w^4 dt)^(1/4) [m/s^1.75], W_k.
pub fn vdv(x: &[f64], fs: f64) -> f64 {
    vdv_with(Weighting::Wk, x, fs)
}

/// VDV with weighting `w`.
pub fn vdv_with(w: Weighting, x: &[f64], fs: f64) -> f64 {
    dose(&weighted_with(w, x, fs), fs)
}

/// The VDV of a record already weighted.
pub fn dose(weighted: &[f64], fs: f64) -> f64 {
    (weighted.iter().map(|a| a.powi(4)).sum::<f64>() / fs).powf(0.25)
}

/// A transmissibility estimate per Welch bin.
#[derive(Debug, Clone, PartialEq)]
pub struct Transmissibility {
    pub f: Vec<f64>,
    /// |H1(f)| = |P_xy / P_xx|.
    pub h: Vec<f64>,
    /// The ordinary coherence |P_xy|^2 / (P_xx P_yy), 0..1: the share of the output's power at f
    /// that is linearly explained by the input. Where it is low (little input power, or the
    /// seat's friction and end-stops acting nonlinearly) |H1| is not a sound estimate.
    pub coherence: Vec<f64>,
    /// Independent averages behind each bin: the record over the segment length (the half
    /// overlap is not counted, so the error below is on the safe side).
    pub averages: f64,
}

impl Transmissibility {
    /// Normalized random error of |H1| in bin `i` (Bendat & Piersol, eq. 9.90):
    /// sqrt(1 - coherence) / (sqrt(coherence) sqrt(2 averages)). About 2x it is the half
    /// width of the 95 % interval; low coherence is affordable with many averages.
    pub fn error(&self, i: usize) -> f64 {
        h1_error(self.coherence[i], self.averages)
    }
}

/// Normalized random error of an H1 magnitude from `averages` averages at `coherence`.
pub fn h1_error(coherence: f64, averages: f64) -> f64 {
    if coherence <= 0.0 || averages <= 0.0 {
        return f64::INFINITY;
    }
    ((1.0 - coherence.min(1.0)) / coherence).sqrt() / (2.0 * averages).sqrt()
}

/// Transmissibility from input `x` to output `y`, Welch segments of `n`.
pub fn transmissibility(x: &[f64], y: &[f64], fs: f64, n: usize) -> Transmissibility {
    let c = welch::cross_spectra(x, y, fs, n);
    let h = c
        .pxy
        .iter()
        .zip(&c.pxx)
        .map(|(pxy, pxx)| pxy.norm() / pxx)
        .collect();
    let coherence = c
        .pxy
        .iter()
        .zip(c.pxx.iter().zip(&c.pyy))
        .map(|(pxy, (pxx, pyy))| {
            let g = pxy.norm_sqr() / (pxx * pyy);
            if g.is_finite() {
                g
            } else {
                0.0
            }
        })
        .collect();
    Transmissibility {
        f: c.f,
        h,
        coherence,
        averages: (x.len() / n) as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Uniform white noise in [-1, 1) from a seed (a 64-bit LCG: reproducible, no crate).
    fn white_noise(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    #[test]
    fn w_k_matches_the_reference_magnitudes() {
        for (f, m) in [
            (0.5, 0.418),
            (1.0, 0.482),
            (5.0, 1.039),
            (6.3, 1.054),
            (20.0, 0.636),
        ] {
            let got = w_k(f).norm();
            assert!(
                (got - m).abs() < 0.0015,
                "|W_k({f})| = {got}, reference {m}"
            );
        }
    }

    fn sine(a: f64, f: f64, fs: f64, seconds: f64) -> Vec<f64> {
        (0..(seconds * fs) as usize)
            .map(|i| a * (2.0 * std::f64::consts::PI * f * i as f64 / fs).sin())
            .collect()
    }

    #[test]
    fn seat_and_vdv_of_pure_sines_equal_the_analytic_values() {
        let fs = 1000.0;
        // A 5 Hz sine of amplitude 2 m/s2: a_w = |W_k(5)| 2 / sqrt(2).
        let x = sine(2.0, 5.0, fs, 60.0);
        let aw = weighted_rms(&x, fs);
        let analytic = w_k(5.0).norm() * 2.0 / 2f64.sqrt();
        assert!((aw / analytic - 1.0).abs() < 1e-9, "a_w {aw} vs {analytic}");
        // SEAT of a seat sine of amplitude 0.7 over a floor sine of 2 at 5 Hz: 0.35.
        let y = sine(0.7, 5.0, fs, 60.0);
        assert!((seat_value(&y, &x, fs) - 0.35).abs() < 1e-9);
        // Another frequency on the seat: the weighting no longer cancels.
        let z = sine(0.7, 2.0, fs, 60.0);
        let expected = 0.7 * w_k(2.0).norm() / (2.0 * w_k(5.0).norm());
        assert!((seat_value(&z, &x, fs) / expected - 1.0).abs() < 1e-9);
        // VDV of a sine: (T * 3/8 a_w,peak^4)^(1/4).
        let peak = w_k(5.0).norm() * 2.0;
        let vdv_analytic = (60.0 * 0.375 * peak.powi(4)).powf(0.25);
        assert!(
            (vdv(&x, fs) / vdv_analytic - 1.0).abs() < 1e-6,
            "{} vs {vdv_analytic}",
            vdv(&x, fs)
        );
    }

    #[test]
    fn weighted_pairs_share_one_forward_fft_and_equal_single_weightings() {
        // An odd, non-power-of-two length exercises the unpaired middle bins.
        let mut noise = white_noise(7);
        let x: Vec<f64> = (0..6001).map(|_| noise()).collect();
        let y: Vec<f64> = (0..6001).map(|_| noise()).collect();
        let fs = 500.0;
        let all = weighted_pairs([Weighting::Wk, Weighting::Wb, Weighting::Wd], &x, &y, fs);
        for (w, pair) in [Weighting::Wk, Weighting::Wb, Weighting::Wd]
            .into_iter()
            .zip(&all)
        {
            // Bit-identical to the pair alone, which the committed results were computed with.
            assert_eq!(pair, &weighted_pair_with(w, &x, &y, fs));
            // The pair trick: each part is its record weighted alone, within rounding
            // (measured 3e-15 of the rms).
            let scale = rms(&pair.0).max(rms(&pair.1));
            let (wx, wy) = (weighted_with(w, &x, fs), weighted_with(w, &y, fs));
            for k in 0..x.len() {
                assert!((pair.0[k] - wx[k]).abs() < 3e-14 * scale, "{w:?} x at {k}");
                assert!((pair.1[k] - wy[k]).abs() < 3e-14 * scale, "{w:?} y at {k}");
            }
        }
        assert_ne!(all[0].0, all[1].0, "W_k and W_b differ");
    }

    #[test]
    fn transmissibility_of_a_known_filter() {
        // y = 0.5 x delayed by one sample: |H| = 0.5 at every frequency.
        let fs = 200.0;
        let x: Vec<f64> = (0..40_000u64)
            .map(|i| ((i.wrapping_mul(2_654_435_761) % 1000) as f64 / 500.0) - 1.0)
            .collect();
        let y: Vec<f64> = (0..x.len())
            .map(|i| if i == 0 { 0.0 } else { 0.5 * x[i - 1] })
            .collect();
        let t = transmissibility(&x, &y, fs, 400);
        for ((fi, hi), gi) in t.f.iter().zip(&t.h).zip(&t.coherence) {
            if *fi > 0.5 && *fi < 20.0 {
                assert!((hi - 0.5).abs() < 0.01, "|H({fi})| = {hi}");
                assert!(*gi > 0.99, "coherence {gi} at {fi} Hz of a linear system");
            }
        }
        // White input, and the output half the input's, half independent noise: coherence 1/2.
        let mut white = white_noise(0x9e37_79b9_7f4a_7c15);
        let x: Vec<f64> = (0..40_000).map(|_| white()).collect();
        let z: Vec<f64> = (0..x.len())
            .map(|i| 0.5 * if i == 0 { 0.0 } else { x[i - 1] } + 0.5 * white())
            .collect();
        let t = transmissibility(&x, &z, fs, 400);
        let mean_g =
            t.f.iter()
                .zip(&t.coherence)
                .filter(|(f, _)| **f > 0.5 && **f < 20.0)
                .map(|(_, g)| *g)
                .sum::<f64>()
                / t.f.iter().filter(|f| **f > 0.5 && **f < 20.0).count() as f64;
        assert!((mean_g - 0.5).abs() < 0.1, "mean coherence {mean_g}");
        assert_eq!(tfe(&y, &x), rms(&y) / rms(&x));
        assert_eq!(s_tz(&[0.01, -0.02, 0.005]), 0.03);
    }

    #[test]
    fn the_h1_error_bounds_the_scatter_of_a_noisy_estimate() {
        assert!((h1_error(0.5, 50.0) - 0.1).abs() < 1e-12);
        assert_eq!(h1_error(0.0, 50.0), f64::INFINITY);
        // White input, output 0.5 x plus independent noise of twice its power: coherence 1/3.
        // Bins of white noise are independent repetitions, so their scatter measures the error.
        let mut white = white_noise(0x2545_f491_4f6c_dd1d);
        let x: Vec<f64> = (0..200_000).map(|_| white()).collect();
        let y: Vec<f64> = x
            .iter()
            .map(|&v| 0.5 * v + 0.5 * 2f64.sqrt() * white())
            .collect();
        let t = transmissibility(&x, &y, 1000.0, 1000);
        assert_eq!(t.averages, 200.0);
        let idx: Vec<usize> = (5..t.f.len() - 5).collect();
        let mean = idx.iter().map(|&i| t.h[i]).sum::<f64>() / idx.len() as f64;
        let spread = (idx.iter().map(|&i| (t.h[i] - mean).powi(2)).sum::<f64>() / idx.len() as f64)
            .sqrt()
            / mean;
        let predicted = idx.iter().map(|&i| t.error(i)).sum::<f64>() / idx.len() as f64;
        assert!((mean - 0.5).abs() < 0.01, "mean |H1| {mean}");
        // The half overlap adds averages the error does not count: the scatter is below it,
        // but of its order.
        assert!(
            spread < predicted && spread > 0.5 * predicted,
            "scatter {spread}, predicted {predicted}"
        );
    }
}
