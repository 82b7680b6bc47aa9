//! PNG plots of transmissibility curves (plotters, bitmap backend).

use std::path::Path;

use plotters::prelude::*;

use crate::{Error, Result};

/// One estimate: frequencies [Hz], |H| and the coherence at each.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Bins {
    pub f: Vec<f64>,
    pub h: Vec<f64>,
    pub coherence: Vec<f64>,
}

/// One curve: its label, the estimate over the whole band and, optionally, a finer one over
/// part of it. Where the finer one is, it is the line and the other's bins are markers.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub label: String,
    pub bins: Bins,
    pub fine: Option<Bins>,
}

impl Curve {
    /// The finer estimate's band and the bin widths of both in it [Hz], rounded for a label.
    fn widths(&self) -> Option<(f64, f64, f64, f64)> {
        let fine = self.fine.as_ref()?;
        let (a, b) = (*fine.f.first()?, *fine.f.last()?);
        let step = |f: &[f64]| {
            f.windows(2)
                .next()
                .map(|w| (1e3 * (w[1] - w[0])).round() / 1e3)
        };
        let inside: Vec<f64> = self
            .bins
            .f
            .iter()
            .copied()
            .filter(|f| (a..=b).contains(f))
            .collect();
        Some((a, b, step(&fine.f)?, step(&inside)?))
    }

    /// (line, markers): the points the line joins and those drawn as markers, as (f, value)
    /// with `value` |H| or the coherence.
    fn points(&self, value: impl Fn(&Bins, usize) -> f64) -> (Points, Points) {
        let all = |b: &Bins| -> Points {
            (0..b.f.len())
                .filter(|&i| BAND.contains(&b.f[i]))
                .map(|i| (b.f[i], value(b, i)))
                .collect()
        };
        let coarse = all(&self.bins);
        let Some(fine) = self.fine.as_ref().filter(|b| !b.f.is_empty()) else {
            return (coarse, Vec::new());
        };
        let (a, b) = (fine.f[0], fine.f[fine.f.len() - 1]);
        let (inside, mut line): (Vec<_>, Vec<_>) =
            coarse.into_iter().partition(|p| (a..=b).contains(&p.0));
        line.extend(all(fine));
        line.sort_by(|p, q| p.0.total_cmp(&q.0));
        (line, inside)
    }
}

type Points = Vec<(f64, f64)>;

/// The frequency axis: 0.5 to 20 Hz.
const BAND: std::ops::RangeInclusive<f64> = 0.5..=20.0;

/// DejaVu Sans (Bitstream Vera licence, `assets/DejaVuSans-LICENSE.txt`), built in so that
/// plotting needs no system font library.
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Registers the built-in font as plotters' "sans-serif", once.
fn register_font() -> Result<()> {
    static LOADED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let loaded = LOADED.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok()
    });
    if *loaded {
        Ok(())
    } else {
        Err(Error::Font)
    }
}

/// Plots `curves` between 0.5 and 20 Hz on a log frequency axis into `path`: |H| (the H1
/// estimate) above, with the line |H| = 1 that separates amplification from isolation, and the
/// coherence of each estimate below (where it is low the curve is noise). A curve's finer
/// estimate is the line over its band, the coarser bins there circles.
pub fn transmissibility_png(path: &Path, title: &str, curves: &[Curve]) -> Result<()> {
    register_font()?;
    let err = |e: &dyn std::fmt::Display| Error::Plot {
        path: path.to_owned(),
        message: e.to_string(),
    };
    let root = BitMapBackend::new(path, (900, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (top, bottom) = root.split_vertically(540);
    let h = |b: &Bins, i: usize| b.h[i];
    let y_max = curves
        .iter()
        .flat_map(|c| {
            let (line, markers) = c.points(h);
            line.into_iter().chain(markers)
        })
        .map(|(_, h)| h)
        .fold(1.0f64, f64::max)
        * 1.1;
    // Decade ticks alone leave nothing below 1 Hz; these are the ones a seat engineer reads.
    const TICKS: [f64; 12] = [
        0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 7.0, 10.0, 15.0, 20.0,
    ];
    let x_axis = || {
        (0.5f64..20.0f64)
            .log_scale()
            .with_key_points(TICKS.to_vec())
    };
    let mut chart = ChartBuilder::on(&top)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(x_axis(), 0.0..y_max)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_label_formatter(&|f| format!("{f}"))
        .y_desc("|H| (H1): seat / floor acceleration")
        .draw()
        .map_err(|e| err(&e))?;
    chart
        .draw_series(LineSeries::new(
            [(0.5, 1.0), (20.0, 1.0)],
            BLACK.mix(0.6).stroke_width(1),
        ))
        .map_err(|e| err(&e))?
        .label("|H| = 1")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.6)));
    let colors = [RED, BLUE, GREEN, MAGENTA, CYAN, BLACK];
    for (i, c) in curves.iter().enumerate() {
        let color = colors[i % colors.len()];
        let (line, markers) = c.points(h);
        chart
            .draw_series(LineSeries::new(line, color.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(c.label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        chart
            .draw_series(markers.into_iter().map(|p| Circle::new(p, 4, color)))
            .map_err(|e| err(&e))?;
    }
    // What the line and the circles are, once, where a curve has a finer estimate.
    if let Some((a, b, fine, coarse)) = curves.iter().find_map(Curve::widths) {
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(|e| err(&e))?
            .label(format!(
                "{a}-{b} Hz: line {fine} Hz bins, circles {coarse} Hz bins"
            ))
            .legend(|(x, y)| Circle::new((x + 10, y), 4, BLACK));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| err(&e))?;
    let mut coherence = ChartBuilder::on(&bottom)
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(x_axis(), 0.0..1.05)
        .map_err(|e| err(&e))?;
    coherence
        .configure_mesh()
        .x_label_formatter(&|f| format!("{f}"))
        .x_desc("frequency [Hz]")
        .y_desc("coherence")
        .y_labels(6)
        .draw()
        .map_err(|e| err(&e))?;
    let g = |b: &Bins, i: usize| b.coherence[i];
    for (i, c) in curves.iter().enumerate() {
        let color = colors[i % colors.len()];
        let (line, markers) = c.points(g);
        coherence
            .draw_series(LineSeries::new(line, color.stroke_width(1)))
            .map_err(|e| err(&e))?;
        coherence
            .draw_series(markers.into_iter().map(|p| Circle::new(p, 3, color)))
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bins(width: f64, to: f64, from: f64) -> Bins {
        let f: Vec<f64> = (1..=(to / width).round() as usize)
            .map(|i| i as f64 * width)
            .filter(|&f| f >= from)
            .collect();
        Bins {
            h: f.iter().map(|f| 1.0 / f).collect(),
            coherence: vec![0.9; f.len()],
            f,
        }
    }

    #[test]
    fn the_fine_bins_are_the_line_in_their_band_and_the_coarse_ones_circles() {
        let c = Curve {
            label: "passive 98 kg".into(),
            bins: bins(0.2, 20.0, 0.0),
            fine: Some(bins(0.05, 2.5, 0.5)),
        };
        let (line, markers) = c.points(|b, i| b.h[i]);
        // 0.6-2.4 Hz in 0.2 Hz bins are circles; the line has 0.5-2.5 Hz in 0.05 Hz bins and
        // the 0.2 Hz bins outside, in order.
        assert_eq!(markers.len(), 10);
        assert_eq!(line.len(), 41 + (100 - 12));
        assert!(line.windows(2).all(|w| w[1].0 > w[0].0));
        assert_eq!(c.widths(), Some((0.5, 2.5, 0.05, 0.2)));
        let path = std::env::temp_dir().join(format!("seatsim-plot-{}.png", std::process::id()));
        transmissibility_png(&path, "test", &[c]).unwrap();
        let png = std::fs::read(&path).unwrap();
        let _ = std::fs::remove_file(&path);
        assert_eq!(&png[1..4], b"PNG");
    }
}
