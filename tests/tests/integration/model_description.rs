//! The committed modelDescription/*.xml is exactly what the code generates, and what the
//! packaged FMU carries.

use std::io::Read;

#[test]
fn committed_model_descriptions_equal_the_generated_ones() {
    for f in xtask::FMUS {
        let fmu = integration_tests::fmu_path(f.model_identifier);
        let (generated, documentation) =
            xtask::generated_texts(&xtask::library_path(&xtask::default_build_dir(), f)).unwrap();
        let committed = std::fs::read_to_string(xtask::committed_description(f.model_identifier))
            .expect("modelDescription/<id>.xml is committed");
        assert!(
            committed == generated,
            "modelDescription/{}.xml is stale: run `cargo xtask model-descriptions` and commit it",
            f.model_identifier
        );
        let mut zip = zip_archive(&fmu);
        let mut packaged = String::new();
        zip.by_name("modelDescription.xml")
            .unwrap()
            .read_to_string(&mut packaged)
            .unwrap();
        assert_eq!(packaged, generated);
        let mut html = String::new();
        zip.by_name("documentation/index.html")
            .unwrap()
            .read_to_string(&mut html)
            .unwrap();
        assert_eq!(html, documentation);
        // The documentation lists every variable with its unit.
        let md = fmi_master::ModelDescription::parse(&generated).unwrap();
        for v in &md.variables {
            assert!(
                html.contains(&format!("<code>{}</code>", v.name)),
                "{} undocumented",
                v.name
            );
        }
        assert!(zip
            .by_name(&format!("binaries/linux64/{}.so", f.model_identifier))
            .is_ok());
    }
}

fn zip_archive(path: &std::path::Path) -> zip::ZipArchive<std::fs::File> {
    zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap()
}

/// Outputs with direct feedthrough and the inputs each depends on.
type Feedthrough<'a> = &'a [(&'a str, &'a [&'a str])];

/// Outputs depend on the state only (the controllers publish each sample one period later),
/// except the seat's force on the floor and the cab's acceleration and mount outputs, which
/// follow their inputs directly; no pair of them closes a loop (the cab's q_s, v_s that the
/// seat reads are states).
const FEEDTHROUGH: &[(&str, Feedthrough)] = &[
    ("SeatPlant", &[("F_base", &["q_s", "v_s"])]),
    ("SeatExcitation", &[]),
    ("SemiActiveController", &[]),
    ("ActiveController", &[]),
    (
        "Cabin",
        &[
            ("a_s", &["q_f", "v_f", "F_seat"]),
            ("delta_m", &["q_f"]),
            ("F_mount", &["q_f", "v_f"]),
        ],
    ),
    ("PassiveSeat", &[("F_base", &["q_s", "v_s"])]),
    ("SemiActiveSeat", &[("F_base", &["q_s", "v_s"])]),
    ("ActiveSeat", &[("F_base", &["q_s", "v_s"])]),
];

#[test]
fn direct_feedthrough_is_only_where_declared() {
    let expected = FEEDTHROUGH;
    assert_eq!(expected.len(), xtask::FMUS.len());
    for (id, feedthrough) in expected {
        let xml = std::fs::read_to_string(xtask::committed_description(id)).unwrap();
        let md = fmi_master::ModelDescription::parse(&xml).unwrap();
        let index = |name: &str| {
            1 + md
                .variables
                .iter()
                .position(|v| v.name == name)
                .unwrap_or_else(|| panic!("{id}: {name}"))
        };
        let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
        let n = outputs.matches("<Unknown ").count();
        assert_eq!(n, md.outputs().count());
        for o in md.outputs() {
            let line = format!("<Unknown index=\"{}\" dependencies=\"", index(&o.name));
            let deps = outputs[outputs.find(&line).unwrap() + line.len()..]
                .split('"')
                .next()
                .unwrap();
            let want = feedthrough.iter().find(|(name, _)| *name == o.name).map_or(
                String::new(),
                |(_, inputs)| {
                    let mut i: Vec<usize> = inputs.iter().map(|n| index(n)).collect();
                    i.sort();
                    i.iter()
                        .map(|k| k.to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                },
            );
            assert_eq!(deps, want, "{id}.{}", o.name);
        }
    }
}

/// An instance of `id` in step mode after five steps of 1 ms from its defaults.
fn after_five_steps(fmu: &std::sync::Arc<fmi_master::Fmu>, id: &str) -> fmi_master::Instance {
    let mut inst = integration_tests::instance(fmu, "stepped");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    if id == "ActiveController" {
        // Standalone, its p_as input must be an air spring pressure (the plant's, 75 kg).
        let p_as = fmi_master::Value::Real(327_709.6);
        inst.set_by_name("p_as", &p_as).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    for k in 0..5 {
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    inst
}

#[test]
fn direct_feedthrough_is_what_the_fmus_do() {
    // The behaviour behind the declaration: after a few steps, each Real input changed alone
    // (no step) changes exactly the outputs declared to depend on it.
    use fmi_master::Value;
    for (id, feedthrough) in FEEDTHROUGH {
        let fmu = integration_tests::open(id);
        let md = fmu.description.clone();
        let mut inst = after_five_steps(&fmu, id);
        let outputs: Vec<&str> = md.outputs().map(|v| v.name.as_str()).collect();
        let read = |inst: &mut fmi_master::Instance| -> Vec<f64> {
            outputs
                .iter()
                .map(|n| inst.real_by_name(n).unwrap())
                .collect()
        };
        let before = read(&mut inst);
        let inputs: Vec<&fmi_master::ScalarVariable> = md
            .variables
            .iter()
            .filter(|v| {
                v.causality == fmi_master::Causality::Input
                    && v.variability == fmi_master::Variability::Continuous
            })
            .collect();
        assert!(!inputs.is_empty() || *id == "SeatExcitation", "{id}");
        for input in inputs {
            let x = inst.real_by_name(&input.name).unwrap();
            // 0.06: beyond the seats' free travel (0.046 m), where the active seat's end-stops
            // act (off them its force on the floor does not follow the floor's position).
            let dx = 0.06 + 0.01 * x.abs();
            inst.set_by_name(&input.name, &Value::Real(x + dx)).unwrap();
            let after = read(&mut inst);
            inst.set_by_name(&input.name, &Value::Real(x)).unwrap();
            let changed: Vec<&str> = outputs
                .iter()
                .zip(before.iter().zip(&after))
                .filter(|(_, (a, b))| a != b)
                .map(|(n, _)| *n)
                .collect();
            let mut declared: Vec<&str> = feedthrough
                .iter()
                .filter(|(_, ins)| ins.contains(&input.name.as_str()))
                .map(|(o, _)| *o)
                .collect();
            declared.sort();
            let mut changed = changed;
            changed.sort();
            assert_eq!(
                changed, declared,
                "{id}: outputs moved by {} alone",
                input.name
            );
        }
        // Restored, the outputs are what they were.
        assert_eq!(read(&mut inst), before, "{id}");
    }
}

/// The `<Unknown>` elements of one ModelStructure section (`Outputs`, `InitialUnknowns`):
/// each unknown's index with its dependencies (1-based indices, as the XML writes them).
fn unknowns(xml: &str, section: &str) -> Vec<(usize, Vec<usize>)> {
    let open = format!("<{section}>");
    let body =
        &xml[xml.find(&open).unwrap() + open.len()..xml.find(&format!("</{section}>")).unwrap()];
    body.split("<Unknown ")
        .skip(1)
        .map(|u| {
            let attr = |name: &str| {
                let key = format!("{name}=\"");
                let from = u.find(&key).unwrap_or_else(|| panic!("{section}: {u}")) + key.len();
                u[from..].split('"').next().unwrap().to_owned()
            };
            let deps = attr("dependencies")
                .split_whitespace()
                .map(|d| d.parse().unwrap())
                .collect();
            (attr("index").parse().unwrap(), deps)
        })
        .collect()
}

/// A valid value near `x` for the known `v`: 1 % off (at zero, 0.1 % of its range), the next
/// integer, the other boolean; inside the declared range.
fn perturbed(v: &fmi_master::ScalarVariable, x: &fmi_master::Value) -> fmi_master::Value {
    use fmi_master::Value;
    let (lo, hi) = (v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX));
    let inside = |y: f64| (lo..=hi).contains(&y);
    match *x {
        Value::Real(x) => {
            let dx = if x != 0.0 {
                0.01 * x.abs()
            } else if hi < f64::MAX && lo > f64::MIN {
                1e-3 * (hi - lo)
            } else {
                1e-3
            };
            let y = if inside(x + dx) { x + dx } else { x - dx };
            assert!(inside(y), "{}: no valid value near {x}", v.name);
            Value::Real(y)
        }
        Value::Integer(k) => {
            let k = if inside(f64::from(k) + 1.0) {
                k + 1
            } else {
                k - 1
            };
            assert!(inside(f64::from(k)), "{}: no valid integer near it", v.name);
            Value::Integer(k)
        }
        Value::Boolean(b) => Value::Boolean(!b),
        ref other => panic!("{}: no perturbation for {other:?}", v.name),
    }
}

/// Points at which each FMU's declared initial dependencies are all at work somewhere: the
/// defaults alone leave some of them without effect (the seat at rest at ride height, the
/// floor at rest; the excitation faded in from rest; the active controller's p_as0 = 0 says
/// "take the first sample", so p_ref is 0 whatever the parameters are), and stableStep
/// follows only the fastest mode, which each point makes another one.
type Point<'a> = &'a [(&'a str, f64)];
const INITIAL_POINTS: &[(&str, &[Point])] = &[
    (
        "SeatPlant",
        &[
            &[],
            &[
                ("suspension", 2.0),
                ("r_0", 0.02),
                ("q_s", 0.01),
                ("v_s", 0.1),
                ("u_mr", 2.0),
            ],
            // On the compression buffer (r_free = 0.046 m): k_es and r_free act.
            &[
                ("suspension", 3.0),
                ("r_0", -0.05),
                ("q_s", -0.02),
                ("v_s", 0.3),
                ("u_I", 3.0),
                ("u_E", 1.0),
            ],
            // c_d above c_d_rebound, and a carried mass off m_cd_ref, so that n_cd acts; on
            // the rebound buffer.
            &[("bodyMass", 90.0), ("c_d", 4000.0), ("r_0", 0.05)],
            // The fastest mode: the MR driver's lag, the valve flow, each valve's lag.
            &[("suspension", 2.0), ("t_mr", 1e-5)],
            &[("suspension", 3.0), ("A_max", 1e-2)],
            &[("suspension", 3.0), ("t_I", 1e-5)],
            &[("suspension", 3.0), ("t_E", 1e-5)],
        ],
    ),
    ("SeatExcitation", &[&[], &[("fadeIn", 0.0)]]),
    (
        "SemiActiveController",
        &[
            &[],
            &[("r", 0.01), ("r_dot", 0.1), ("v_1", 0.2), ("seatKind", 2.0)],
        ],
    ),
    (
        "ActiveController",
        &[
            &[],
            &[
                ("p_as0", 327_709.6),
                ("p_as", 330_000.0),
                ("r", 0.01),
                ("v_1", 0.2),
            ],
        ],
    ),
    (
        "Cabin",
        &[&[], &[("q_f", 0.01), ("v_f", 0.1), ("F_seat", -900.0)]],
    ),
    // The seat FMUs: SeatPlant's points, their kind fixed and the control inputs wired.
    (
        "PassiveSeat",
        &[
            &[],
            &[("r_0", 0.02), ("q_s", 0.01), ("v_s", 0.1)],
            &[("r_0", -0.05), ("q_s", -0.02), ("v_s", 0.3)],
            &[("bodyMass", 90.0), ("c_d", 4000.0), ("r_0", 0.05)],
            // A light seat without friction or damper: its mode on the buffer is the fastest.
            &[
                ("m_1", 0.1),
                ("F_c", 0.0),
                ("F_st", 0.0),
                ("c_d", 0.0),
                ("c_d_rebound", 0.0),
            ],
        ],
    ),
    (
        "SemiActiveSeat",
        &[
            &[],
            &[("r_0", 0.02), ("q_s", 0.01), ("v_s", 0.1)],
            &[("r_0", -0.05), ("q_s", -0.02), ("v_s", 0.3)],
            &[("bodyMass", 90.0), ("r_0", 0.05)],
            &[("m_1", 0.1), ("F_c", 0.0), ("F_st", 0.0)],
            &[("t_mr", 1e-5)],
        ],
    ),
    (
        "ActiveSeat",
        &[
            &[],
            &[("r_0", 0.02), ("q_s", 0.01), ("v_s", 0.1)],
            &[("r_0", -0.05), ("q_s", -0.02), ("v_s", 0.3)],
            &[("bodyMass", 90.0), ("c_d", 4000.0), ("r_0", 0.05)],
            &[("A_max", 1e-2)],
            &[("t_I", 1e-5)],
            &[("t_E", 1e-5)],
        ],
    ),
];

/// Knowns whose 0 means something else than small, and a valid value to change it to.
const AT_ZERO: &[(&str, &str, f64)] = &[
    // 0: the first sample of p_as; another value must lie between p_0 and p_s.
    ("ActiveController", "p_as0", 327_709.6),
];

#[test]
fn initial_dependencies_are_what_the_fmus_do() {
    // In initialization mode, each input and parameter changed alone changes exactly the
    // initial unknowns (outputs, calculated parameters) declared to depend on it, at one of
    // the points at least; and none that are not declared, at any.
    use std::collections::BTreeSet;
    assert_eq!(INITIAL_POINTS.len(), xtask::FMUS.len());
    let mut mismatches = Vec::new();
    for (id, points) in INITIAL_POINTS {
        let fmu = integration_tests::open(id);
        let md = fmu.description.clone();
        let xml = std::fs::read_to_string(xtask::committed_description(id)).unwrap();
        let declared = unknowns(&xml, "InitialUnknowns");
        let unknown: Vec<&fmi_master::ScalarVariable> =
            declared.iter().map(|(i, _)| &md.variables[i - 1]).collect();
        // Every output and calculated parameter is an initial unknown here (none is exact).
        let expected: Vec<&str> = md
            .variables
            .iter()
            .filter(|v| {
                v.causality == fmi_master::Causality::Output
                    || v.causality == fmi_master::Causality::CalculatedParameter
            })
            .map(|v| v.name.as_str())
            .collect();
        let names: Vec<&str> = unknown.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, expected, "{id}");
        assert!(unknown.iter().all(|v| v.ty == fmi_master::VarType::Real));
        let vrs: Vec<u32> = unknown.iter().map(|v| v.value_reference).collect();
        let knowns: Vec<(usize, &fmi_master::ScalarVariable)> = md
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.causality == fmi_master::Causality::Input
                    || v.causality == fmi_master::Causality::Parameter
            })
            .map(|(i, v)| (i + 1, v))
            .collect();
        // responded[k]: the knowns (by index) that moved unknown k, at any point.
        let mut responded = vec![BTreeSet::new(); unknown.len()];
        for point in *points {
            let mut inst = integration_tests::instance(&fmu, "initial");
            inst.setup_experiment(0.0, None).unwrap();
            inst.enter_initialization_mode().unwrap();
            for (name, x) in *point {
                inst.set_by_name(name, &fmi_master::Value::Real(*x))
                    .unwrap();
            }
            let read = |inst: &mut fmi_master::Instance| {
                let mut out = vec![0.0; vrs.len()];
                inst.get_real(&vrs, &mut out)
                    .unwrap_or_else(|e| panic!("{id} at {point:?}: {e}"));
                out
            };
            let base = read(&mut inst);
            for &(index, known) in &knowns {
                let vr = [known.value_reference];
                let x = inst.get_values(known.ty.api(), &vr).unwrap().remove(0);
                let y = match AT_ZERO.iter().find(|(f, n, _)| f == id && *n == known.name) {
                    Some((_, _, y)) if x == fmi_master::Value::Real(0.0) => {
                        fmi_master::Value::Real(*y)
                    }
                    _ => perturbed(known, &x),
                };
                inst.set_values(known.ty.api(), &vr, &[y]).unwrap();
                let moved = read(&mut inst);
                inst.set_values(known.ty.api(), &vr, &[x]).unwrap();
                for (k, (a, b)) in base.iter().zip(&moved).enumerate() {
                    // Above rounding: r = q_1 - q_s is r_0 only to the last bits when q_1 is
                    // q_s + r_0, so q_s moves r, p_as, F_s, ... by up to 4e-15 relative (the
                    // cab's delta_m likewise); the weakest real response is about 1e-12 (c_45 on
                    // stableStep, at one point).
                    if (a - b).abs() > 1e-13 * a.abs().max(b.abs()) {
                        responded[k].insert(index);
                    }
                }
            }
            // Restored, the unknowns are what they were.
            assert_eq!(read(&mut inst), base, "{id} at {point:?}");
            inst.exit_initialization_mode().unwrap();
        }
        let name = |i: &usize| md.variables[i - 1].name.as_str();
        for (k, (_, deps)) in declared.iter().enumerate() {
            let declared: Vec<&str> = deps.iter().map(name).collect();
            let actual: Vec<&str> = responded[k].iter().map(name).collect();
            if actual != declared {
                mismatches.push(format!(
                    "{id}.{}: responds to {actual:?}, declares {declared:?}",
                    unknown[k].name
                ));
            }
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

#[test]
fn parameters_set_in_step_mode_move_only_declared_outputs() {
    // A tunable parameter set between steps moves at once exactly the outputs whose Outputs
    // dependencies name it (none else before the next step); a fixed one is refused and
    // moves nothing. (None of these FMUs has a tunable parameter today; fmu-src's
    // a_tunable_parameter_acts_from_the_next_step_on checks the layer with one.)
    let mut mismatches = Vec::new();
    for f in xtask::FMUS {
        let id = f.model_identifier;
        let fmu = integration_tests::open(id);
        let md = fmu.description.clone();
        let xml = std::fs::read_to_string(xtask::committed_description(id)).unwrap();
        let outputs = unknowns(&xml, "Outputs");
        let vrs: Vec<u32> = outputs
            .iter()
            .map(|(i, _)| md.variables[i - 1].value_reference)
            .collect();
        let read = |inst: &mut fmi_master::Instance| {
            let mut out = vec![0.0; vrs.len()];
            inst.get_real(&vrs, &mut out).unwrap();
            out
        };
        let parameters = md
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == fmi_master::Causality::Parameter);
        for (i, p) in parameters {
            let mut inst = after_five_steps(&fmu, id);
            let before = read(&mut inst);
            let vr = [p.value_reference];
            let x = inst.get_values(p.ty.api(), &vr).unwrap().remove(0);
            let set = inst.set_values(p.ty.api(), &vr, &[perturbed(p, &x)]);
            let after = read(&mut inst);
            let moved: Vec<&str> = outputs
                .iter()
                .zip(before.iter().zip(&after))
                .filter(|(_, (a, b))| a.to_bits() != b.to_bits())
                .map(|((o, _), _)| md.variables[o - 1].name.as_str())
                .collect();
            let declared: Vec<&str> = if p.variability == fmi_master::Variability::Tunable {
                assert!(set.is_ok(), "{id}.{}: tunable but refused: {set:?}", p.name);
                outputs
                    .iter()
                    .filter(|(_, deps)| deps.contains(&(i + 1)))
                    .map(|(o, _)| md.variables[o - 1].name.as_str())
                    .collect()
            } else {
                assert!(
                    set.is_err(),
                    "{id}.{} is {} but set in step mode",
                    p.name,
                    p.variability
                );
                vec![]
            };
            if moved != declared {
                mismatches.push(format!(
                    "{id}.{} moved {moved:?}, declares {declared:?}",
                    p.name
                ));
            }
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

#[test]
fn every_real_input_and_output_has_a_range() {
    // Importers take min and max as the physical range, and fmu-src refuses inputs outside it
    // and fails a step whose output leaves it. Calculated parameters are left out: they follow
    // from range-checked parameters at initialization, and nothing checks a range on them.
    let mut unbounded = Vec::new();
    for f in xtask::FMUS {
        let id = f.model_identifier;
        let xml = std::fs::read_to_string(xtask::committed_description(id)).unwrap();
        let md = fmi_master::ModelDescription::parse(&xml).unwrap();
        let ranged = md.variables.iter().filter(|v| {
            v.ty == fmi_master::VarType::Real
                && (v.causality == fmi_master::Causality::Input
                    || v.causality == fmi_master::Causality::Output)
        });
        for v in ranged {
            match (v.min, v.max) {
                (Some(lo), Some(hi)) if lo.is_finite() && hi.is_finite() && lo < hi => {}
                range => unbounded.push(format!("{id}.{} ({}): {range:?}", v.name, v.causality)),
            }
        }
    }
    assert!(unbounded.is_empty(), "{}", unbounded.join("\n"));
}
