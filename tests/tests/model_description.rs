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

#[test]
fn plant_and_excitation_outputs_declare_no_direct_feedthrough() {
    // Their outputs depend on the state only: masters must see no algebraic loop.
    for id in ["SeatPlant", "SeatExcitation"] {
        let xml = std::fs::read_to_string(xtask::committed_description(id)).unwrap();
        let md = fmi_master::ModelDescription::parse(&xml).unwrap();
        let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
        let n = outputs.matches("<Unknown ").count();
        assert_eq!(n, md.outputs().count());
        assert_eq!(
            outputs.matches("dependencies=\"\"").count(),
            n,
            "{id}: {outputs}"
        );
    }
    // The controllers' outputs depend on exactly the inputs their laws use.
    let xml =
        std::fs::read_to_string(xtask::committed_description("SemiActiveController")).unwrap();
    let md = fmi_master::ModelDescription::parse(&xml).unwrap();
    let index = |name: &str| md.variables.iter().position(|v| v.name == name).unwrap() + 1;
    let unknown = |name: &str| {
        let tag = format!("<Unknown index=\"{}\" dependencies=\"", index(name));
        let start = xml.find(&tag).unwrap() + tag.len();
        xml[start..start + xml[start..].find('"').unwrap()].to_owned()
    };
    assert_eq!(unknown("F_az"), format!("{} {}", index("r"), index("v_1")));
    assert_eq!(
        unknown("u_mr"),
        format!("{} {} {}", index("r"), index("r_dot"), index("v_1"))
    );
}
