//! `cargo xtask fmu` packages every FMU into target/fmu/; `cargo xtask seatsim` builds the
//! tool and links it as target/seatsim (as `cargo xtask table1` does);
//! `cargo xtask model-descriptions` rewrites modelDescription/*.xml from the code;
//! `cargo xtask cross-check [DIR]` writes the FMI Cross-Check tree of the FMUs;
//! `cargo xtask wheel [DIR]` builds the Python package (maturin) with the FMUs inside.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let build_dir = xtask::default_build_dir();
    let result = match args.first().map(String::as_str) {
        Some("seatsim") => xtask::build_tool(&build_dir).map(|tool| {
            println!("{} -> {}", xtask::tool_link().display(), tool.display());
        }),
        Some("fmu") => xtask::package(&build_dir, &xtask::default_out_dir()).map(|paths| {
            for p in &paths {
                println!("wrote {}", p.display());
            }
            for f in xtask::FMUS {
                for fmi in [xtask::Fmi::V2, xtask::Fmi::V3] {
                    let path = match fmi {
                        xtask::Fmi::V2 => xtask::committed_description(f.model_identifier),
                        xtask::Fmi::V3 => xtask::committed_description3(f.model_identifier),
                    };
                    let committed = std::fs::read_to_string(&path).ok();
                    let (generated, _) =
                        xtask::generated_texts_of(&xtask::library_path(&build_dir, f), fmi)
                            .unwrap_or_default();
                    if committed.as_deref() != Some(generated.as_str()) {
                        eprintln!(
                            "warning: {} differs from the code; run `cargo xtask model-descriptions` and commit it",
                            path.display()
                        );
                    }
                }
            }
        }),
        // The FMI Cross-Check layout of the eight FMUs, under target/cross-check (or the
        // directory given).
        Some("cross-check") => xtask::package(&build_dir, &xtask::default_out_dir()).and_then(|_| {
            let out = args
                .get(1)
                .map(std::path::PathBuf::from)
                .unwrap_or_else(|| xtask::workspace_root().join("target/cross-check"));
            let dirs = xtask::cross_check::write_tree(&xtask::default_out_dir(), &out)?;
            for d in &dirs {
                println!("wrote {}", d.display());
            }
            Ok(())
        }),
        // The Python wheel (maturin) with the FMUs inside, under target/wheels (or DIR).
        Some("wheel") => {
            let out = args
                .get(1)
                .map(std::path::PathBuf::from)
                .unwrap_or_else(|| xtask::workspace_root().join("target/wheels"));
            let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
            xtask::wheel(&build_dir, &out, &python).map(|w| println!("wrote {}", w.display()))
        }
        Some("model-descriptions") => xtask::update_descriptions(&build_dir).map(|paths| {
            for p in &paths {
                println!("wrote {}", p.display());
            }
        }),
        // The main job: build everything it needs, then reproduce Table 1.
        Some("table1") => xtask::package(&build_dir, &xtask::default_out_dir()).and_then(|_| {
            let tool = xtask::build_tool(&build_dir)?;
            eprintln!(
                "seatsim is {} (a link to {}); the README's commands use it",
                xtask::tool_link().display(),
                tool.display()
            );
            let status = std::process::Command::new(tool)
                .current_dir(xtask::workspace_root())
                .arg("table1")
                .arg("--fmu-dir")
                .arg(xtask::default_out_dir())
                .args(&args[1..])
                .status()
                .map_err(|e| format!("cannot run seatsim: {e}"))?;
            if status.success() {
                Ok(())
            } else {
                Err(format!("seatsim table1 failed ({status})"))
            }
        }),
        _ => Err("usage: cargo xtask fmu | cargo xtask table1 [seatsim options] | cargo xtask seatsim | cargo xtask model-descriptions | cargo xtask cross-check [DIR] | cargo xtask wheel [DIR]".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
