//! Quick closed-loop figures: cargo run -p integration-tests --example closed_loop -- KIND MASS CLASS SECONDS [PARAM=VALUE ...]
use fmi_master::Value;
use integration_tests::{criteria, seat_system};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let mut sys = seat_system(&a[0], a[1].parse().unwrap(), a[2].parse().unwrap(), 1);
    for kv in &a[4..] {
        let (k, v) = kv.split_once('=').unwrap();
        let (comp, var) = k.split_once('.').unwrap();
        sys.parameter(comp, var, Value::Real(v.parse().unwrap()))
            .unwrap();
    }
    let rec = sys
        .run(
            0.0,
            a[3].parse().unwrap(),
            1e-3,
            &["floor.a_s", "seat.a_1", "seat.r"],
        )
        .unwrap();
    let (tfe, s) = criteria(&rec);
    println!(
        "{} {} kg EM{}: TFE {:.3} s_tz {:.1} mm",
        a[0],
        a[1],
        a[2],
        tfe,
        1e3 * s
    );
}
