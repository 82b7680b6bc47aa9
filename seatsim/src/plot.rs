//! PNG plots of transmissibility curves (plotters, bitmap backend).

use std::path::Path;

use plotters::prelude::*;

use crate::{Error, Result};

/// One curve: label, frequencies [Hz], |H|, and the coherence of the estimate at each.
pub type Curve = (String, Vec<f64>, Vec<f64>, Vec<f64>);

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
/// coherence of each estimate below (where it is low the curve is noise).
pub fn transmissibility_png(path: &Path, title: &str, curves: &[Curve]) -> Result<()> {
    register_font()?;
    let err = |e: &dyn std::fmt::Display| Error::Plot {
        path: path.to_owned(),
        message: e.to_string(),
    };
    let root = BitMapBackend::new(path, (900, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (top, bottom) = root.split_vertically(540);
    let in_band = |f: &f64| BAND.contains(f);
    let y_max = curves
        .iter()
        .flat_map(|(_, f, h, _)| f.iter().zip(h).filter(|(f, _)| in_band(f)).map(|(_, h)| *h))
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
    for (i, (label, f, h, _)) in curves.iter().enumerate() {
        let color = colors[i % colors.len()];
        let points = f
            .iter()
            .zip(h)
            .filter(|(f, _)| in_band(f))
            .map(|(f, h)| (*f, *h));
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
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
    for (i, (_, f, _, c)) in curves.iter().enumerate() {
        let color = colors[i % colors.len()];
        let points = f
            .iter()
            .zip(c)
            .filter(|(f, _)| in_band(f))
            .map(|(f, c)| (*f, *c));
        coherence
            .draw_series(LineSeries::new(points, color.stroke_width(1)))
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))
}
