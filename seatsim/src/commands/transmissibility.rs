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
    let estimates: Vec<fig8::Curve> = experiments::parallel_map(
        &cases,
        sim.threads(),
        &|case: &Case| {
            let (_, rec) = experiments::run_case(case, &settings)?;
            Ok(fig8::curve(
                case.kind,
                case.body_mass,
                &rec,
                settings.settle,
                settings.step,
            ))
        },
        &|_: &Case| bar.inc(1),
    )?;
    bar.finish_and_clear();
    let curves: Vec<plot::Curve> = estimates
        .iter()
        .map(|c| {
            (
                format!("{} {} kg", c.kind, c.mass),
                c.f.clone(),
                c.h.clone(),
                c.coherence.clone(),
            )
        })
        .collect();
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let path = out.join("transmissibility.csv");
    let fail = |e| Error::csv(&path, e);
    let mut w = csv::Writer::from_path(&path).map_err(fail)?;
    let mut header = vec!["f_hz".to_owned()];
    header.extend(curves.iter().map(|c| c.0.clone()));
    header.extend(curves.iter().map(|c| format!("{} coherence", c.0)));
    header.extend(curves.iter().map(|c| format!("{} error", c.0)));
    w.write_record(&header).map_err(fail)?;
    for (i, f) in curves[0].1.iter().enumerate() {
        if (0.5..=20.0).contains(f) {
            let mut row = vec![format!("{f}")];
            row.extend(curves.iter().map(|c| format!("{:.5}", c.2[i])));
            row.extend(estimates.iter().map(|c| format!("{:.3}", c.coherence[i])));
            row.extend(estimates.iter().map(|c| format!("{:.3}", c.error[i])));
            w.write_record(&row).map_err(fail)?;
        }
    }
    w.flush().map_err(|e| Error::io(&path, e))?;
    for mass in masses {
        let png = out.join(format!("transmissibility_{mass}kg.png"));
        let mine: Vec<plot::Curve> = curves
            .iter()
            .filter(|c| c.0.ends_with(&format!(" {mass} kg")))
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
    for ((case, (name, f, h, _)), e) in cases.iter().zip(&curves).zip(&estimates) {
        let c = report::CurveSummary::new(case.kind, case.body_mass, f, h);
        println!(
            "{name:>22}: peak {:.2} at {:.1} Hz, mean {:.2} over 0.5-4 Hz, {:.2} over 4-20 Hz; \
             random error <= {} in {:.0} % of the bins 0.5-2.5 Hz, {:.0} % of 2.5-20 Hz",
            c.peak,
            c.peak_hz,
            c.mean_low,
            c.mean_high,
            fig8::ERROR_MAX,
            100.0 * e.usable_share(fig8::LOW),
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
    if !checks.is_empty() {
        let json = out.join("fig8.json");
        fig8::write_json(&json, &checks)?;
        eprintln!("wrote {}", json.display());
    }
    Ok(Figure8 { summaries, checks })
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
