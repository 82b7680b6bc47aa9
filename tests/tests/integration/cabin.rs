//! The cab systems (issue 13): the seat two-way coupled to the cab it stands on. Co-simulation
//! against a monolithic reference (cab, seat and body as one ODE, from `seat-physics`), the
//! static equilibrium, energy with the frame at rest, and fmpy's SSP master.

use floor_excitation::Generator;
use fmi_master::{Coupling, Instance, Recording, Value};
use integration_tests::{
    fmu_path, instance, open, open_ssp, python, python_script, run_command, scratch_dir,
    settled_criteria,
};
use seat_physics::plant::{default_carried_mass, P_AS};
use seat_physics::{
    BodyCoefficients, Cab, Controls, Floor, Kind, MrDamper, Plant, Pneumatics, State, StepRule,
    Suspension, N_MASS,
};

const KINDS: [&str; 3] = ["passive", "semi-active", "active"];
const RECORD: [&str; 5] = ["floor.a_s", "cab.a_s", "seat.a_1", "seat.r", "cab.q_s"];

/// The packaged system's parameters (its calibrated parameter set), `component.name` -> value.
fn parameters(system: &str) -> Vec<(String, Value)> {
    xtask::calibrated_parameters(system).unwrap().parameters
}

/// A cab of `m_c` tuned to 10 Hz and 0.15 with `m_seat`, as parameter overrides.
fn cab_overrides(m_c: f64, m_seat: f64) -> Vec<(String, Value)> {
    let c = Cab::tuned(m_c, m_seat, 10.0, 0.15);
    [
        ("m_c", c.m_c),
        ("k_m", c.k_m),
        ("d_m", c.d_m),
        ("m_seat", m_seat),
    ]
    .iter()
    .map(|(n, x)| (format!("cab.{n}"), Value::Real(*x)))
    .collect()
}

/// One run's settings.
#[derive(Clone)]
struct Run {
    kind: &'static str,
    body_mass: f64,
    m_c: f64,
    duration: f64,
    step: f64,
    gain: f64,
    extra: Vec<(String, Value)>,
}

impl Run {
    fn new(kind: &'static str, m_c: f64) -> Run {
        Run {
            kind,
            body_mass: 75.0,
            m_c,
            duration: 30.0,
            step: 1e-3,
            gain: 1.0,
            extra: vec![],
        }
    }

    fn overrides(&self) -> Vec<(String, Value)> {
        let mut o = vec![
            ("seat.bodyMass".into(), Value::Real(self.body_mass)),
            ("floor.gain".into(), Value::Real(self.gain)),
        ];
        o.extend(cab_overrides(
            self.m_c,
            default_carried_mass(self.body_mass),
        ));
        o.extend(self.extra.iter().cloned());
        o
    }

    fn cosim(&self, coupling: Coupling) -> Recording {
        let mut ssp = open_ssp(&format!("cabin-{}", self.kind));
        ssp.system.coupling = coupling;
        for (path, v) in self.overrides() {
            let (c, n) = path.split_once('.').unwrap();
            ssp.system.parameter(c, n, v).unwrap();
        }
        let mut record = RECORD.to_vec();
        record.extend([
            "seat.E_mech",
            "cab.v_s",
            "cab.delta_m",
            "cab.F_mount",
            "seat.F_base",
        ]);
        ssp.system
            .run(0.0, self.duration, self.step, &record)
            .unwrap_or_else(|e| panic!("{}: {e}", self.kind))
    }
}

/// The same cab, seat and body integrated as one ODE (RK4, 20 substeps per communication step,
/// the frame exact at every stage), with the system's controller FMU sampled at the same
/// communication points as in the co-simulation. What differs from the co-simulation is only
/// the coupling of cab and seat: each FMU's inputs over the step.
fn monolithic(run: &Run) -> Recording {
    let system = format!("cabin-{}", run.kind);
    let mut params = parameters(&system);
    params.extend(run.overrides());
    let real = |path: &str, default: f64| {
        params
            .iter()
            .rev()
            .find(|(n, _)| n == path)
            .map_or(default, |(_, v)| match v {
                Value::Real(x) => *x,
                Value::Integer(i) => *i as f64,
                _ => panic!("{path}"),
            })
    };
    // SeatPlant's parameters: the system's values over the model description's start values.
    let plant_fmu = open("SeatPlant");
    let start = |name: &str| -> f64 {
        let v = plant_fmu.description.variable(name).unwrap();
        real(
            &format!("seat.{name}"),
            v.start.as_deref().unwrap().parse().unwrap(),
        )
    };
    let body = BodyCoefficients::from_parameters(start);
    let susp = Suspension::from_parameters(start);
    let g = start("g");
    let kind = Kind::from_code(start("suspension") as i32).unwrap();
    let plant = Plant::new(susp, body.scaled(start("bodyMass")), start("m_1"), g).with_kind(
        kind,
        MrDamper::from_parameters(|n| start(n)),
        Pneumatics::from_parameters(|n| start(n)),
    );
    let cab = Cab {
        m_c: real("cab.m_c", 0.0),
        k_m: real("cab.k_m", 0.0),
        d_m: real("cab.d_m", 0.0),
        m_seat: real("cab.m_seat", 0.0),
        g: 9.81,
    };
    let mut generator = Generator::new(
        real("floor.spectralClass", 5.0) as i32,
        real("floor.seed", 1.0) as u32 as u64,
        real("floor.gain", 1.0),
    )
    .unwrap();
    let fade = real("floor.fadeIn", 1.0);
    let mut frame = |t: f64| {
        let s = generator.motion(t).unwrap().faded_in(t, fade);
        (Floor { q_s: s.q, v_s: s.v }, s.a)
    };
    // The controller FMU, parameterized as in the system.
    let mut control: Option<Instance> = match run.kind {
        "passive" => None,
        k => {
            let id = if k == "active" {
                "ActiveController"
            } else {
                "SemiActiveController"
            };
            let mut c = instance(&open(id), "control");
            c.setup_experiment(0.0, Some(run.duration)).unwrap();
            c.enter_initialization_mode().unwrap();
            for (path, v) in &params {
                if let Some(n) = path.strip_prefix("control.") {
                    c.set_by_name(n, v).unwrap();
                }
            }
            Some(c)
        }
    };
    let (f0, _) = frame(0.0);
    let mut x: State = plant.equilibrium(f0, start("r_0"));
    let mut y = cab.equilibrium(f0, -g * cab.m_seat);
    let mut u = Controls {
        u_mr: 0.0,
        u_i: 0.0,
        u_e: 0.0,
    };
    // Outputs at the state: what the plant's and cab's FMUs would report.
    let outputs = |x: &State, y: &[f64; 2], u: Controls, fr: Floor| {
        let floor = Floor {
            q_s: y[0],
            v_s: y[1],
        };
        let (dx, f) = plant.rhs(x, floor, u);
        let a_c = cab.acceleration(y, fr, plant.floor_force(&f, g));
        (dx, f, a_c, floor)
    };
    let controller_io =
        |c: &mut Instance, x: &State, dx: &State, f: &seat_physics::Forces, floor: Floor| {
            let names = ["r", "r_dot", "v_1", "a_1", "seatKind"];
            let values = [
                x[0] - floor.q_s,
                x[N_MASS] - floor.v_s,
                x[N_MASS],
                dx[N_MASS],
                kind as i32 as f64,
            ];
            for (n, v) in names.iter().zip(values) {
                c.set_by_name(n, &Value::Real(v)).unwrap();
            }
            if kind == Kind::Active {
                c.set_by_name("p_as", &Value::Real(f.p_as)).unwrap();
            }
        };
    let read_u = |c: &mut Instance| -> Controls {
        let mut r = |n: &str| c.real_by_name(n).unwrap();
        match kind {
            Kind::SemiActive => Controls {
                u_mr: r("u_mr"),
                u_i: 0.0,
                u_e: 0.0,
            },
            _ => Controls {
                u_mr: 0.0,
                u_i: r("u_I"),
                u_e: r("u_E"),
            },
        }
    };
    if let Some(c) = control.as_mut() {
        let (dx, f, _, floor) = outputs(&x, &y, u, f0);
        controller_io(c, &x, &dx, &f, floor);
        c.exit_initialization_mode().unwrap();
        u = read_u(c);
    }
    let n = (run.duration / run.step).round() as usize;
    let mut rec = Recording::new(RECORD.iter().map(|s| s.to_string()).collect(), n + 1);
    let sub = 20;
    assert!(run.step / sub as f64 <= 0.5 * StepRule::of(&plant).stable_step);
    for k in 0..=n {
        let t = k as f64 * run.step;
        let (fr, a_f) = frame(t);
        let (dx, f, a_c, floor) = outputs(&x, &y, u, fr);
        rec.push(t, &[a_f, a_c, dx[N_MASS], x[0] - floor.q_s, y[0]]);
        if k == n {
            break;
        }
        // The controller samples now; its output holds over the next step (as in the system).
        if let Some(c) = control.as_mut() {
            u = read_u(c);
            controller_io(c, &x, &dx, &f, floor);
            c.do_step(t, run.step).unwrap();
        }
        let dt = run.step / sub as f64;
        for i in 0..sub {
            let tau = t + i as f64 * dt;
            let rhs =
                |tau: f64, x: &State, y: &[f64; 2], frame: &mut dyn FnMut(f64) -> (Floor, f64)| {
                    let (fr, _) = frame(tau);
                    let (dx, _, a_c, _) = outputs(x, y, u, fr);
                    (dx, [y[1], a_c])
                };
            let add = |x: &State, y: &[f64; 2], k: &(State, [f64; 2]), h: f64| {
                let mut x1 = *x;
                for (xi, ki) in x1.iter_mut().zip(&k.0) {
                    *xi += h * ki;
                }
                (x1, [y[0] + h * k.1[0], y[1] + h * k.1[1]])
            };
            let k1 = rhs(tau, &x, &y, &mut frame);
            let (x2, y2) = add(&x, &y, &k1, 0.5 * dt);
            let k2 = rhs(tau + 0.5 * dt, &x2, &y2, &mut frame);
            let (x3, y3) = add(&x, &y, &k2, 0.5 * dt);
            let k3 = rhs(tau + 0.5 * dt, &x3, &y3, &mut frame);
            let (x4, y4) = add(&x, &y, &k3, dt);
            let k4 = rhs(tau + dt, &x4, &y4, &mut frame);
            for (j, xj) in x.iter_mut().enumerate() {
                *xj += dt / 6.0 * (k1.0[j] + 2.0 * k2.0[j] + 2.0 * k3.0[j] + k4.0[j]);
            }
            for (j, yj) in y.iter_mut().enumerate() {
                *yj += dt / 6.0 * (k1.1[j] + 2.0 * k2.1[j] + 2.0 * k3.1[j] + k4.1[j]);
            }
        }
        assert!(x[P_AS] > 0.0 && x.iter().all(|v| v.is_finite()));
    }
    rec
}

/// TFE_z frame -> seat and s_tz [m] from the settle time on.
fn frame_criteria(rec: &Recording) -> (f64, f64) {
    let col = |n: &str| rec.column(n).unwrap();
    settled_criteria(&rec.time, col("floor.a_s"), col("seat.a_1"), col("seat.r"))
}

#[test]
fn two_way_cosimulation_matches_the_monolithic_reference() {
    // The default cab (600 kg) and a light one (300 kg), where the seat's force matters most.
    for kind in KINDS {
        for m_c in [600.0, 300.0] {
            let run = Run::new(kind, m_c);
            let reference = frame_criteria(&monolithic(&run));
            for coupling in [Coupling::Propagating, Coupling::Plain] {
                let co = frame_criteria(&run.cosim(coupling));
                let dt = co.0 / reference.0 - 1.0;
                let ds = co.1 - reference.1;
                println!(
                    "{kind}, cab {m_c} kg, {}: TFE_z {:.5} vs reference {:.5} ({:+.3} %), s_tz {:.2} vs {:.2} mm",
                    coupling.name(),
                    co.0,
                    reference.0,
                    100.0 * dt,
                    1e3 * co.1,
                    1e3 * reference.1
                );
                // Measured at most 0.24 % TFE_z and 0.02 mm s_tz (active, 300 kg cab, plain).
                assert!(
                    dt.abs() < 0.005 && ds.abs() < 1e-4,
                    "{kind}, {m_c} kg, {}: {co:?} vs {reference:?}",
                    coupling.name()
                );
            }
        }
    }
}

#[test]
fn the_cab_with_the_seated_operator_settles_where_the_weights_say() {
    // The frame at rest, the cab told no seat load (m_seat = 0): it starts 75 kg too high and
    // must sink by g m_carried / k_m, the mounts compressed by the whole weight.
    let mut run = Run::new("passive", 600.0);
    run.gain = 0.0;
    run.duration = 3.0;
    run.extra = vec![("cab.m_seat".into(), Value::Real(0.0))];
    let rec = run.cosim(Coupling::Propagating);
    let last = |n: &str| *rec.column(n).unwrap().last().unwrap();
    let cab = Cab::tuned(600.0, default_carried_mass(75.0), 10.0, 0.15);
    let g = 9.81;
    let m = default_carried_mass(75.0);
    assert!((m - 75.0).abs() < 1e-12);
    let compression = g * (600.0 + m) / cab.k_m;
    println!(
        "rest: mount compression {:.6} mm (weights say {:.6}), floor {:.6} mm, F_base {:.3} N",
        1e3 * last("cab.delta_m"),
        1e3 * compression,
        1e3 * last("cab.q_s"),
        last("seat.F_base")
    );
    assert!((last("cab.delta_m") / compression - 1.0).abs() < 1e-6);
    assert!((last("cab.q_s") + g * m / cab.k_m).abs() < 1e-9);
    assert!((last("seat.F_base") + g * m).abs() < 1e-3 * g * m);
    // The mounts carry cab and seat: F_mount is their whole weight, positive up.
    assert!((last("cab.F_mount") / (g * (600.0 + m)) - 1.0).abs() < 1e-6);
    // It did move: it started at the frame.
    assert!(rec.column("cab.q_s").unwrap()[0].abs() < 1e-12);
}

#[test]
fn energy_does_not_grow_with_the_frame_at_rest() {
    // The seat released 20 mm off ride height on a cab at rest: the energy of seat, body and cab
    // (the active seat's open spring not counted) must not grow, up to 5 ms steps.
    for kind in KINDS {
        for step in [1e-3, 2e-3, 5e-3] {
            for m_c in [300.0, 600.0] {
                let mut run = Run::new(kind, m_c);
                run.gain = 0.0;
                run.duration = 4.0;
                run.step = step;
                run.extra = vec![("seat.r_0".into(), Value::Real(0.02))];
                let rec = run.cosim(Coupling::Plain);
                let cab = Cab::tuned(m_c, default_carried_mass(75.0), 10.0, 0.15);
                let e: Vec<f64> = (0..rec.time.len())
                    .map(|i| {
                        let col = |n: &str| rec.column(n).unwrap()[i];
                        col("seat.E_mech")
                            + cab.energy(
                                &[col("cab.q_s"), col("cab.v_s")],
                                Floor { q_s: 0.0, v_s: 0.0 },
                            )
                    })
                    .collect();
                let e0 = e[0];
                let growth = e.windows(2).map(|w| w[1] - w[0]).fold(f64::MIN, f64::max);
                let end = *e.last().unwrap();
                println!(
                    "{kind}, {m_c} kg cab, {} ms: E {e0:.4} -> {end:.3e} J, largest rise per step {growth:.2e} J",
                    1e3 * step
                );
                if kind == "active" {
                    // Its open spring trades energy with the supply, and E_mech leaves it out:
                    // judge the motion instead. The seat settles where its controller's
                    // pressure balance puts it (a few mm off ride height); the envelope of the
                    // motion about that must shrink, to under 0.2 mm in the last half second.
                    let r = rec.column("seat.r").unwrap();
                    let r_end = *r.last().unwrap();
                    let per = (0.5 / step).round() as usize;
                    let envelope: Vec<f64> = r[1..]
                        .chunks_exact(per)
                        .map(|c| c.iter().fold(0.0f64, |m, x| m.max((x - r_end).abs())))
                        .collect();
                    println!(
                        "  active |r| envelope per 0.5 s [mm]: {:.3?}",
                        envelope.iter().map(|x| 1e3 * x).collect::<Vec<_>>()
                    );
                    assert!(
                        envelope.windows(2).all(|w| w[1] <= w[0] * 1.05 + 1e-5),
                        "{kind}, {step}: {envelope:?}"
                    );
                    assert!(
                        *envelope.last().unwrap() < 2e-4,
                        "{kind}, {step}: {envelope:?}"
                    );
                    continue;
                }
                assert!(e.iter().all(|&x| x <= e0 * (1.0 + 1e-6)), "{kind} {step}");
                assert!(
                    growth <= 1e-6 * e0,
                    "{kind}, {step}: energy rose by {growth}"
                );
                assert!(end < 0.05 * e0, "{kind}, {step}: {end} of {e0} left");
            }
        }
    }
}

#[test]
fn fmpy_simulate_ssp_runs_the_cabin_systems_like_the_rust_master() {
    fmu_path("Cabin");
    for kind in KINDS {
        let ssp = xtask::default_out_dir().join(format!("cabin-{kind}.ssp"));
        let out = scratch_dir("cabin").join(format!("fmpy_{kind}.csv"));
        run_command(
            std::process::Command::new(python())
                .arg(python_script("fmpy_ssp.py"))
                .arg(&ssp)
                .arg(&out)
                .args(["20", "0.001", "seat.bodyMass=75"]),
        );
        let mut reader = csv::Reader::from_path(&out).unwrap();
        let rows: Vec<Vec<f64>> = reader
            .records()
            .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 20_000);
        let col = |i: usize| rows.iter().map(|r| r[i]).collect::<Vec<f64>>();
        let fmpy = settled_criteria(&col(0), &col(1), &col(2), &col(3));
        let mut run = Run::new(kind, 600.0);
        run.duration = 20.0;
        let ours = frame_criteria(&run.cosim(Coupling::Propagating));
        println!(
            "cabin-{kind}, 20 s: TFE_z fmpy {:.5}, ours {:.5}; s_tz {:.2} / {:.2} mm",
            fmpy.0,
            ours.0,
            1e3 * fmpy.1,
            1e3 * ours.1
        );
        // fmpy holds the inputs and steps before it copies; measured within 0.07 % TFE_z and
        // 0.05 mm s_tz of our default coupling.
        assert!(
            (fmpy.0 / ours.0 - 1.0).abs() < 0.002 && (fmpy.1 - ours.1).abs() < 1.5e-4,
            "cabin-{kind}: fmpy {fmpy:?}, ours {ours:?}"
        );
    }
}

#[test]
fn the_cabin_study_shows_the_coupling_on_the_light_cab_and_little_on_the_heavy_one() {
    fmu_path("Cabin");
    let out = scratch_dir("cabin_study");
    run_command(
        std::process::Command::new(integration_tests::seatsim())
            .args(["cabin", "--duration", "32", "--out"])
            .arg(&out)
            .arg("--fmu-dir")
            .arg(xtask::default_out_dir()),
    );
    let mut reader = csv::Reader::from_path(out.join("cabin.csv")).unwrap();
    let rows: Vec<Vec<String>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    assert_eq!(rows.len(), 12, "3 seats x 2 cabs x 2 operators");
    let x = |r: &Vec<String>, i: usize| r[i].parse::<f64>().unwrap();
    for kind in KINDS {
        let effect = |cab: f64| {
            rows.iter()
                .filter(|r| r[0] == kind && x(r, 1) == cab)
                .map(|r| (x(r, 3) / x(r, 4) - 1.0).abs())
                .fold(0.0, f64::max)
        };
        let (light, heavy) = (effect(300.0), effect(1500.0));
        println!("{kind}: two-way vs one-way TFE_z from the frame, light cab {light:.4}, heavy {heavy:.4}");
        // Full study (362 s): 1.1-2.1 % on the light cab; this 30 s record gives about 1 %.
        assert!(
            light > 0.007 && heavy < 0.5 * light,
            "{kind}: {light} vs {heavy}"
        );
    }
    assert!(std::fs::read_to_string(out.join("cabin.md"))
        .unwrap()
        .contains("| passive | 300 | 98 |"));
}

#[test]
fn the_cab_alone_moves_as_the_analytic_oscillator_in_fmpy_and_in_the_rust_master() {
    // No seat on it (m_seat = 0, F_seat = 0): base excitation of one mass on a spring and a
    // damper. Steady state at 5 Hz: a_s = T a_f, T = (k + i d w) / (k - m w^2 + i d w).
    let fmu = open("Cabin");
    let frame = integration_tests::SineFloor { amp: 1e-3, f: 5.0 };
    let (stop, step) = (3.0, 1e-3);
    let exp = fmi_master::Experiment::new(stop, step).real("m_seat", 0.0);
    let cab = Cab {
        m_seat: 0.0,
        ..Cab::DEFAULT
    };
    let w = frame.w();
    let (re, im) = (cab.k_m - cab.m_c * w * w, cab.d_m * w);
    let t_abs = ((cab.k_m.powi(2) + (cab.d_m * w).powi(2)) / (re * re + im * im)).sqrt();
    let amplitude = |t: &[f64], a: &[f64]| {
        let tail: Vec<f64> = t
            .iter()
            .zip(a)
            .filter(|(t, _)| **t >= 2.0)
            .map(|(_, a)| *a)
            .collect();
        (2.0 * tail.iter().map(|x| x * x).sum::<f64>() / tail.len() as f64).sqrt()
    };
    let expected = t_abs * frame.amp * w * w;
    // Ours: held inputs (the plain way) and with input derivatives.
    for derivatives in [false, true] {
        let mut inst = instance(&fmu, "cab");
        let mut e = exp.clone().inputs(&["q_f", "v_f"]).outputs(&["a_s", "q_s"]);
        e.input_derivatives = derivatives;
        let rec = e.run(&mut inst, frame.input()).unwrap();
        let got = amplitude(&rec.time, rec.column("a_s").unwrap());
        println!(
            "cab alone, 5 Hz, derivatives {derivatives}: |a_s| {got:.5} vs analytic {expected:.5}"
        );
        assert!((got / expected - 1.0).abs() < 2e-3, "{got} vs {expected}");
    }
    // fmpy's simulate_fmu, inputs from a CSV (it holds them over each step).
    let dir = scratch_dir("cabin_fmpy");
    let input = dir.join("input.csv");
    let mut csv = String::from("time,q_f,v_f\n");
    for k in 0..=exp.steps() {
        let t = exp.time(k);
        csv.push_str(&format!("{t:e},{:e},{:e}\n", frame.q(t), frame.v(t)));
    }
    std::fs::write(&input, csv).unwrap();
    let output = dir.join("fmpy.csv");
    run_command(
        std::process::Command::new(python())
            .arg(python_script("fmpy_simulate.py"))
            .arg(fmu_path("Cabin"))
            .arg(&input)
            .arg(&output)
            .arg(stop.to_string())
            .arg(step.to_string())
            .arg("a_s,q_s")
            .arg("m_seat=0.0"),
    );
    let mut reader = csv::Reader::from_path(&output).unwrap();
    let header = reader.headers().unwrap().clone();
    let at = |name: &str| header.iter().position(|h| h == name).unwrap();
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    let t: Vec<f64> = rows.iter().map(|r| r[at("time")]).collect();
    let a: Vec<f64> = rows.iter().map(|r| r[at("a_s")]).collect();
    let got = amplitude(&t, &a);
    println!("cab alone in fmpy simulate_fmu: |a_s| {got:.5} vs analytic {expected:.5}");
    assert!(
        (got / expected - 1.0).abs() < 2e-3,
        "fmpy: {got} vs {expected}"
    );
}
