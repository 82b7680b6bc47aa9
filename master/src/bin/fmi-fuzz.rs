//! `fmi-fuzz fuzz N FMU... [--seed S]`: N random FMI call sequences against each FMU, judged
//! by the oracle of `fmi_master::fuzz`; exits non-zero on any violation.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: fmi-fuzz fuzz N FMU... [--seed S]";
    let (Some("fuzz"), Some(n)) = (args.first().map(String::as_str), args.get(1)) else {
        eprintln!("{usage}");
        return ExitCode::from(2);
    };
    let Ok(n) = n.parse::<usize>() else {
        eprintln!("{usage}");
        return ExitCode::from(2);
    };
    let mut seed = 1u64;
    let mut fmus = Vec::new();
    let mut rest = args[2..].iter();
    while let Some(a) = rest.next() {
        if a == "--seed" {
            match rest.next().and_then(|s| s.parse().ok()) {
                Some(s) => seed = s,
                None => {
                    eprintln!("{usage}");
                    return ExitCode::from(2);
                }
            }
        } else {
            fmus.push(a.clone());
        }
    }
    let mut clean = true;
    for path in &fmus {
        let fmu = match fmi_master::Fmu::open(path) {
            Ok(f) => f,
            Err(e) => {
                eprintln!("{path}: {e}");
                return ExitCode::from(2);
            }
        };
        let start = std::time::Instant::now();
        match fmi_master::fuzz::fuzz(&fmu, seed, n, fmi_master::fuzz::SLOW) {
            Ok(r) => {
                println!(
                    "{}: {} sequences, {} calls in {:.1} s; slowest call {:?} ({}); {} violations, \
                     {} of {} corrupted states accepted, {} non-finite outputs with fmi2OK, {} values \
                     out of range with fmi2OK, {} panics",
                    fmu.description.model_identifier,
                    r.sequences,
                    r.calls,
                    start.elapsed().as_secs_f64(),
                    r.slowest,
                    r.slowest_call,
                    r.violation_count,
                    r.corrupted_accepted,
                    r.corrupted_tried,
                    r.nonfinite_with_ok,
                    r.out_of_range_with_ok,
                    r.panics
                );
                for v in &r.violations {
                    println!("  {v}");
                }
                clean &= r.violations.is_empty() && r.panics == 0;
            }
            Err(e) => {
                eprintln!("{path}: {e}");
                clean = false;
            }
        }
    }
    if clean {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
