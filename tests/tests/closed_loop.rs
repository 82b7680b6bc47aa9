//! The three seat systems, read from their SSP files and run in the Rust master: the
//! controllable seats isolate better than the passive one, the active best, within the stroke.

use fmi_master::{SspSystem, Value};
use integration_tests::{criteria, fmu_path};

fn run_ssp(kind: &str, body_mass: f64, stop: f64) -> (f64, f64) {
    fmu_path("SeatPlant");
    let path = xtask::default_out_dir().join(format!("{kind}.ssp"));
    let mut ssp = SspSystem::open(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(ssp.experiment.stop_time, Some(180.0));
    assert_eq!(ssp.name, format!("{kind}-seat"));
    ssp.system
        .parameter("seat", "bodyMass", Value::Real(body_mass))
        .unwrap();
    let rec = ssp
        .system
        .run(
            0.0,
            stop,
            1e-3,
            &["floor.a_s", "seat.a_1", "seat.r", "seat.p_as", "seat.i_mr"],
        )
        .unwrap_or_else(|e| panic!("{kind}, {body_mass} kg: {e}"));
    assert!(
        rec.columns.iter().all(|c| c.iter().all(|x| x.is_finite())),
        "{kind}: non-finite output"
    );
    if kind == "semi-active" {
        assert!(
            rec.column("seat.i_mr").unwrap().iter().any(|&i| i > 0.1),
            "the MR damper was never energized"
        );
    }
    criteria(&rec)
}

#[test]
fn controllable_seats_isolate_better_em5_both_masses() {
    for mass in [55.0, 98.0] {
        let results: Vec<(f64, f64)> = ["passive", "semi-active", "active"]
            .iter()
            .map(|k| run_ssp(k, mass, 120.0))
            .collect();
        for (k, (tfe, s)) in ["passive", "semi-active", "active"].iter().zip(&results) {
            println!(
                "EM5, {mass} kg, {k}: TFE_z {tfe:.3}, s_tz {:.1} mm",
                1e3 * s
            );
            assert!(
                *s < 0.1,
                "{k}, {mass} kg: s_tz {s} m exceeds the 100 mm stroke"
            );
        }
        let (p, sa, a) = (results[0].0, results[1].0, results[2].0);
        assert!(
            sa < p,
            "{mass} kg: semi-active {sa} is not below passive {p}"
        );
        assert!(
            a < sa,
            "{mass} kg: active {a} is not below semi-active {sa}"
        );
    }
}

#[test]
fn an_ssp_file_that_asks_for_unsupported_features_is_refused() {
    fmu_path("SeatPlant");
    let dir = integration_tests::scratch_dir("ssp");
    let ssd =
        std::fs::read_to_string(xtask::workspace_root().join("ssp").join("passive.ssd")).unwrap();
    let broken = ssd.replace(
        "<ssd:ParameterBinding>",
        "<ssd:ParameterBinding source=\"params.ssv\">",
    );
    let path = dir.join("external.ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    zip.start_file("SystemStructure.ssd", opts).unwrap();
    std::io::Write::write_all(&mut zip, broken.as_bytes()).unwrap();
    for fmu in ["SeatExcitation", "SeatPlant"] {
        zip.start_file(format!("resources/{fmu}.fmu"), opts)
            .unwrap();
        std::io::Write::write_all(&mut zip, &std::fs::read(fmu_path(fmu)).unwrap()).unwrap();
    }
    zip.finish().unwrap();
    let e = SspSystem::open(&path).err().expect("refused").to_string();
    assert!(e.contains("external parameter files"), "{e}");
}

#[test]
fn fmpy_runs_the_semi_active_closed_loop_like_the_rust_master() {
    let out = integration_tests::scratch_dir("ssp").join("fmpy_semi_active.csv");
    integration_tests::run_command(
        integration_tests::fmpy_seat_example()
            .args([
                "--kind",
                "semi-active",
                "--mass",
                "98",
                "--stop",
                "30",
                "--out",
            ])
            .arg(&out)
            .arg("--ssp")
            .arg(xtask::default_out_dir().join("semi-active.ssp")),
    );
    let mut reader = csv::Reader::from_path(&out).unwrap();
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    let rms = |i: usize| (rows.iter().map(|r| r[i] * r[i]).sum::<f64>() / rows.len() as f64).sqrt();
    let fmpy_tfe = rms(2) / rms(1);
    let (ours, _) = run_ssp("semi-active", 98.0, 30.0);
    println!("semi-active, EM5, 98 kg, 30 s: TFE_z fmpy {fmpy_tfe:.5}, Rust master {ours:.5}");
    assert!(
        (fmpy_tfe / ours - 1.0).abs() < 0.01,
        "fmpy {fmpy_tfe} vs master {ours}"
    );
}

#[test]
fn gauss_seidel_stepping_converges_to_the_jacobi_result() {
    fmu_path("SeatPlant");
    // Under Gauss-Seidel the plant holds the floor at t + h over [t, t + h] (first order,
    // derivatives unused); Jacobi passes the floor's derivatives. Both converge together.
    // The FMUs' default parameters: this is about the stepping, not the calibration.
    let run = |stepping: fmi_master::Stepping, h: f64| {
        let mut sys = integration_tests::seat_system("semi-active", 75.0, 5, 1);
        sys.stepping = stepping;
        criteria(
            &sys.run(0.0, 20.0, h, &["floor.a_s", "seat.a_1", "seat.r"])
                .unwrap(),
        )
        .0
    };
    use fmi_master::Stepping::{GaussSeidel, Jacobi};
    let gap = |h: f64| (run(GaussSeidel, h) / run(Jacobi, h) - 1.0).abs();
    let (coarse, fine) = (gap(1e-3), gap(2.5e-4));
    println!(
        "semi-active, EM5, 75 kg: Gauss-Seidel vs Jacobi TFE_z {:.2} % at 1 ms, {:.2} % at 0.25 ms",
        100.0 * coarse,
        100.0 * fine
    );
    // Measured: 6.6 % at 1 ms, 4.9 % at 0.25 ms: the semi-active seat is sensitive to the
    // floor's timing, so Jacobi with derivatives is the default.
    assert!(fine < coarse && fine < 0.06, "{coarse} then {fine}");
}

#[test]
fn halving_the_communication_step_changes_tfe_by_under_one_percent() {
    // The SSP files fix the controllers' sample period at 1 ms, so a finer communication step
    // refines only the coupling; the semi-active seat on EM6 was the most sensitive row.
    fmu_path("SeatPlant");
    let run = |h: f64| {
        let mut ssp = SspSystem::open(xtask::default_out_dir().join("semi-active.ssp")).unwrap();
        ssp.system
            .parameter("floor", "spectralClass", Value::Integer(6))
            .unwrap();
        ssp.system
            .parameter("seat", "bodyMass", Value::Real(98.0))
            .unwrap();
        criteria(
            &ssp.system
                .run(0.0, 40.0, h, &["floor.a_s", "seat.a_1", "seat.r"])
                .unwrap(),
        )
        .0
    };
    let (coarse, fine) = (run(1e-3), run(5e-4));
    println!("semi-active, EM6, 98 kg, 40 s: TFE_z {coarse:.5} at 1 ms, {fine:.5} at 0.5 ms");
    assert!((fine / coarse - 1.0).abs() < 0.01, "{coarse} vs {fine}");
}
