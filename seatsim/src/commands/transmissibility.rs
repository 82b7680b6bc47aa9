//! `seatsim transmissibility`: the Fig. 8 curves and statements.

use super::prelude::*;

/// The Fig. 8 curves and their summaries, and the Fig. 8 statements for each mass.
pub struct Figure8 {
    pub summaries: Vec<report::CurveSummary>,
    pub checks: Vec<(f64, Vec<fig8::Statement>)>,
}

pub fn transmissibility(
    sim: &Sim,
    out: &std::path::Path,
    class: i32,
    masses: &[f64],
) -> Result<Figure8> {
    let settings = sim.settings()?;
    let cases: Vec<Case> = masses
        .iter()
        .flat_map(|&m| {
            Kind::ALL.into_iter().map(move |k| Case {
                kind: k,
                class,
                body_mass: m,
            })
        })
        .collect();
    let bar = progress_bar(cases.len());
    bar.set_prefix("transmissibility");
    let pairs: Vec<(fig8::Curve, fig8::Curve)> = experiments::parallel_map(
        &cases,
        sim.threads(),
        &|case: &Case| {
            let (_, rec) = experiments::run_case(case, &settings)?;
            let at = |f: fn(Kind, f64, &fmi_master::Recording, f64, f64) -> fig8::Curve| {
                f(
                    case.kind,
                    case.body_mass,
                    &rec,
                    settings.settle,
                    settings.step,
                )
            };
            Ok((at(fig8::curve), at(fig8::resonance)))
        },
        &|_: &Case| bar.inc(1),
    )?;
    bar.finish_and_clear();
    let (estimates, resonances): (Vec<fig8::Curve>, Vec<fig8::Curve>) = pairs.into_iter().unzip();
    let bins = |c: &fig8::Curve| plot::Bins {
        f: c.f.clone(),
        h: c.h.clone(),
        coherence: c.coherence.clone(),
    };
    let label = |c: &fig8::Curve| format!("{} {} kg", c.kind, c.mass);
    let curves: Vec<plot::Curve> = estimates
        .iter()
        .zip(&resonances)
        .map(|(c, r)| plot::Curve {
            label: label(c),
            bins: bins(c),
            fine: Some(bins(r)),
        })
        .collect();
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let path = out.join("transmissibility.csv");
    write_csv(&path, &estimates, |f| (0.5..=20.0).contains(&f))?;
    let fine_path = out.join("transmissibility_fine.csv");
    write_csv(&fine_path, &resonances, |_| true)?;
    for mass in masses {
        let png = out.join(format!("transmissibility_{mass}kg.png"));
        let mine: Vec<plot::Curve> = curves
            .iter()
            .filter(|c| c.label.ends_with(&format!(" {mass} kg")))
            .cloned()
            .collect();
        plot::transmissibility_png(
            &png,
            &format!("Transmissibility, EM{class}, {mass} kg operator"),
            &mine,
        )?;
        eprintln!("wrote {}", png.display());
    }
    let mut summaries = Vec::new();
    for ((case, e), r) in cases.iter().zip(&estimates).zip(&resonances) {
        let c = report::CurveSummary::new(case.kind, case.body_mass, &e.f, &e.h).with_resonance(r);
        let fine = c.resonance_text();
        println!(
            "{:>22}: peak {:.2} at {:.1} Hz, in {} Hz bins {fine}; mean {:.2} over 0.5-4 Hz, \
             {:.2} over 4-20 Hz; random error <= {} in {:.0} % of the bins 0.5-2.5 Hz ({:.0} % \
             of the {} Hz ones), {:.0} % of 2.5-20 Hz",
            label(e),
            c.peak,
            c.peak_hz,
            fig8::FINE_BIN,
            c.mean_low,
            c.mean_high,
            fig8::ERROR_MAX,
            100.0 * e.usable_share(fig8::LOW),
            100.0 * r.usable_share(fig8::LOW),
            fig8::FINE_BIN,
            100.0 * e.usable_share(fig8::HIGH)
        );
        summaries.push(c);
    }
    let mut checks = Vec::new();
    // The paper's Fig. 8 statements are of EM5 at 55 and 98 kg.
    let paper = class == 5;
    for &mass in masses.iter().filter(|m| paper && [55.0, 98.0].contains(*m)) {
        let get = |k: Kind| estimates.iter().find(|c| c.kind == k && c.mass == mass);
        if let (Some(p), Some(s), Some(a)) =
            (get(Kind::Passive), get(Kind::SemiActive), get(Kind::Active))
        {
            let statements = fig8::check(p, s, a);
            for st in &statements {
                println!(
                    "{mass} kg, {}: {} ({})",
                    st.what,
                    if st.holds { "holds" } else { "does not hold" },
                    st.measured
                );
            }
            checks.push((mass, statements));
        }
    }
    eprintln!("wrote {}", path.display());
    eprintln!("wrote {}", fine_path.display());
    if !checks.is_empty() {
        let json = out.join("fig8.json");
        fig8::write_json(&json, &checks)?;
        eprintln!("wrote {}", json.display());
    }
    Ok(Figure8 { summaries, checks })
}

/// `f_hz`, then each curve's |H|, coherence and random error, at the frequencies `keep` keeps.
fn write_csv(
    path: &std::path::Path,
    curves: &[fig8::Curve],
    keep: impl Fn(f64) -> bool,
) -> Result<()> {
    let fail = |e| Error::csv(path, e);
    let mut w = csv::Writer::from_path(path).map_err(fail)?;
    let names: Vec<String> = curves
        .iter()
        .map(|c| format!("{} {} kg", c.kind, c.mass))
        .collect();
    let mut header = vec!["f_hz".to_owned()];
    header.extend(names.iter().cloned());
    header.extend(names.iter().map(|n| format!("{n} coherence")));
    header.extend(names.iter().map(|n| format!("{n} error")));
    w.write_record(&header).map_err(fail)?;
    for (i, &f) in curves[0].f.iter().enumerate() {
        if keep(f) {
            let mut row = vec![format!("{f}")];
            row.extend(curves.iter().map(|c| format!("{:.5}", c.h[i])));
            row.extend(curves.iter().map(|c| format!("{:.3}", c.coherence[i])));
            row.extend(curves.iter().map(|c| format!("{:.3}", c.error[i])));
            w.write_record(&row).map_err(fail)?;
        }
    }
    w.flush().map_err(|e| Error::io(path, e))
}

/// `seatsim transmissibility`: 55 and 98 kg unless masses are given.
pub fn transmissibility_command(
    sim: &Sim,
    out: &std::path::Path,
    class: i32,
    mass: Vec<f64>,
) -> Result<()> {
    let masses = if mass.is_empty() {
        vec![55.0, 98.0]
    } else {
        mass
    };
    transmissibility(sim, out, class, &masses).map(|_| ())
}
