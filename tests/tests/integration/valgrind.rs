//! Memcheck of a C host (tests/c/host.c, and tests/c/host3.c through the FMI 3.0 functions of
//! the same binary) driving every FMU's shared library through instantiate / step / FMU state /
//! corrupted state / reset / free cycles, with a stale state and a double free of the instance
//! (and, in FMI 3.0, refused calls): valgrind must report no error. Needs `cc` and `valgrind`
//! (CI installs them); fails, never skips, without them.

use std::process::Command;

use integration_tests::{fmu_path, run_command, scratch_dir};

#[test]
fn valgrind_finds_no_memory_error_in_a_c_host() {
    memcheck("host.c", "valgrind");
}

#[test]
fn valgrind_finds_no_memory_error_in_an_fmi3_c_host() {
    memcheck("host3.c", "valgrind3");
}

/// Builds `tests/c/<source>` and runs it under memcheck on every FMU's library.
fn memcheck(source: &str, scratch: &str) {
    fmu_path("SeatPlant");
    let dir = scratch_dir(scratch);
    let host = dir.join("host");
    run_command(
        Command::new("cc")
            .args(["-O1", "-g", "-o"])
            .arg(&host)
            .arg(xtask::workspace_root().join("tests").join("c").join(source))
            .arg("-ldl"),
    );
    for f in xtask::FMUS {
        let fmu = fmi_master::Fmu::open(fmu_path(f.model_identifier)).unwrap();
        let lib = xtask::library_path(&xtask::default_build_dir(), f);
        let mut cmd = Command::new("valgrind");
        cmd.args([
            "--error-exitcode=99",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
        ])
        .arg(&host)
        .arg(&lib)
        .arg(&fmu.description.guid)
        .arg("10");
        if f.model_identifier == "ActiveController" {
            // Alone, without a plant, it needs its static pressure as a parameter.
            let vr = fmu.description.variable("p_as0").unwrap().value_reference;
            cmd.arg(format!("{vr}=300000"));
        }
        let out = cmd
            .output()
            .unwrap_or_else(|e| panic!("cannot run valgrind ({e}): apt-get install -y valgrind"));
        let stderr = String::from_utf8_lossy(&out.stderr);
        let stdout = String::from_utf8_lossy(&out.stdout);
        let summary = stderr
            .lines()
            .find(|l| l.contains("ERROR SUMMARY"))
            .unwrap_or_else(|| panic!("{}: no ERROR SUMMARY:\n{stderr}", f.model_identifier));
        println!("{}: {} | {}", f.model_identifier, stdout.trim(), summary);
        assert!(
            out.status.success() && summary.contains("ERROR SUMMARY: 0 errors"),
            "{}: {stdout}\n{stderr}",
            f.model_identifier
        );
        assert!(stdout.contains("0 unexpected statuses"), "{stdout}");
    }
}
