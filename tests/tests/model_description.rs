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

#[test]
fn direct_feedthrough_is_what_the_fmus_do() {
    // The behaviour behind the declaration: after a few steps, each Real input changed alone
    // (no step) changes exactly the outputs declared to depend on it.
    use fmi_master::Value;
    for (id, feedthrough) in FEEDTHROUGH {
        let fmu = integration_tests::open(id);
        let md = fmu.description.clone();
        let mut inst = integration_tests::instance(&fmu, "feedthrough");
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        if *id == "ActiveController" {
            // Standalone, its p_as input must be an air spring pressure (the plant's, 75 kg).
            inst.set_by_name("p_as", &Value::Real(327_709.6)).unwrap();
        }
        inst.exit_initialization_mode().unwrap();
        for k in 0..5 {
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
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
            .filter(|v| v.causality == "input" && v.variability == "continuous")
            .collect();
        assert!(!inputs.is_empty() || *id == "SeatExcitation", "{id}");
        for input in inputs {
            let x = inst.real_by_name(&input.name).unwrap();
            let dx = 0.01 + 0.01 * x.abs();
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
