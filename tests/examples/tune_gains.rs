//! How the default gains were found: a grid over K_a1 x K_a2 on EM5 (seed 1, 60 s, 1 ms), both
//! operators; the choice is the lowest mean TFE_z among the gains whose s_tz stays within the
//! passive seat's at both masses (isolation must not be bought with more stroke).
//!
//! cargo run --release -p integration-tests --example tune_gains -- semi-active|active
use fmi_master::Value;
use integration_tests::{criteria, seat_system};

fn run(kind: &str, mass: f64, gains: Option<(f64, f64)>) -> (f64, f64) {
    let mut sys = seat_system(kind, mass, 5, 1);
    if let Some((k1, k2)) = gains {
        sys.parameter("control", "K_a1", Value::Real(k1)).unwrap();
        sys.parameter("control", "K_a2", Value::Real(k2)).unwrap();
    }
    criteria(
        &sys.run(0.0, 60.0, 1e-3, &["floor.a_s", "seat.a_1", "seat.r"])
            .unwrap(),
    )
}

fn main() {
    let kind = std::env::args().nth(1).expect("semi-active or active");
    let passive = [run("passive", 55.0, None), run("passive", 98.0, None)];
    println!(
        "passive: 55 kg TFE {:.3} s_tz {:.1} mm, 98 kg TFE {:.3} s_tz {:.1} mm",
        passive[0].0,
        1e3 * passive[0].1,
        passive[1].0,
        1e3 * passive[1].1
    );
    let mut best: Option<(f64, f64, f64)> = None;
    println!("| K_a1 [N/m] | K_a2 [N s/m] | TFE 55 kg | s_tz 55 kg [mm] | TFE 98 kg | s_tz 98 kg [mm] | within passive stroke |");
    println!("|---|---|---|---|---|---|---|");
    for k1 in [0.0, -1_000.0, -3_000.0, -6_000.0, -10_000.0] {
        for k2 in [-300.0, -600.0, -1_000.0, -2_000.0, -4_000.0, -8_000.0] {
            let r = [
                run(&kind, 55.0, Some((k1, k2))),
                run(&kind, 98.0, Some((k1, k2))),
            ];
            let ok = r[0].1 <= passive[0].1 && r[1].1 <= passive[1].1;
            let mean = 0.5 * (r[0].0 + r[1].0);
            println!(
                "| {k1} | {k2} | {:.3} | {:.1} | {:.3} | {:.1} | {} |",
                r[0].0,
                1e3 * r[0].1,
                r[1].0,
                1e3 * r[1].1,
                if ok { "yes" } else { "no" }
            );
            if ok && best.is_none_or(|b| mean < b.2) {
                best = Some((k1, k2, mean));
            }
        }
    }
    match best {
        Some((k1, k2, mean)) => {
            println!("chosen for {kind}: K_a1 = {k1}, K_a2 = {k2} (mean TFE_z {mean:.3})")
        }
        None => println!("no gains keep {kind} within the passive stroke"),
    }
}
