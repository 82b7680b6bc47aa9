//! The Python package (`python/`, issue 30): `cargo xtask wheel` builds the wheel with the FMUs
//! inside, it installs into a fresh venv, and its pytest suite (`python/tests/`) runs there
//! against the installed package: package data in fmpy, `run` against the CLI to the bit, the
//! GIL, bad input, and sweeps on local threads and on a real Dask cluster (a scheduler and
//! two workers on 127.0.0.1, one of them killed in the middle).

use std::process::Command;

use integration_tests::{python, run_command, scratch_dir, seatsim};

#[test]
fn the_python_package_s_tests_pass_on_its_installed_wheel() {
    let wheels = scratch_dir("python_wheels");
    // The FMUs this process packaged (once, for every test), as `cargo xtask wheel` does.
    let fmus = integration_tests::fmu_dir();
    let wheel = xtask::wheel_of(&fmus, &xtask::default_build_dir(), &wheels, &python())
        .unwrap_or_else(|e| panic!("cargo xtask wheel: {e}"));
    let name = wheel.file_name().unwrap().to_str().unwrap().to_owned();
    // An abi3 manylinux wheel for CPython >= 3.9 (maturin checked the manylinux policy).
    assert!(
        name.starts_with("seat_vibration_fmu-0.1.0-cp39-abi3-manylinux_")
            && name.ends_with("_x86_64.whl"),
        "{name}"
    );
    // The README names the wheel as built (its manylinux tag follows the glibc symbols used).
    let readme = std::fs::read_to_string(xtask::workspace_root().join("README.md")).unwrap();
    assert!(readme.contains(&name), "README.md does not name {name}");
    // A fresh venv that sees the pinned test packages (fmpy, Dask, ...) but not the package.
    let venv = scratch_dir("python_venv");
    let _ = std::fs::remove_dir_all(&venv);
    run_command(
        Command::new(python())
            .args(["-m", "venv", "--system-site-packages"])
            .arg(&venv),
    );
    let py = venv.join("bin").join("python");
    run_command(
        Command::new(&py)
            .args(integration_tests::PIP_INSTALL)
            .args(["--no-deps", "--force-reinstall"])
            .arg(&wheel),
    );
    // Outside the source tree, so that `import seat_vibration_fmu` is the installed package.
    let out = run_command(
        Command::new(&py)
            .current_dir(scratch_dir("python_cwd"))
            .args([
                "-m",
                "pytest",
                "-q",
                "-p",
                "no:cacheprovider",
                "--import-mode=importlib",
            ])
            .arg(xtask::workspace_root().join("python").join("tests"))
            .env("SEATSIM", seatsim())
            .env(
                "SEAT_VIBRATION_FMU_README",
                xtask::workspace_root().join("README.md"),
            )
            .env("PYTHONDONTWRITEBYTECODE", "1"),
    );
    println!("{out}");
    let summary = out.lines().last().unwrap_or("");
    assert!(
        summary.contains(" passed") && !summary.contains("skipped") && !summary.contains("failed"),
        "pytest: {summary}"
    );
}
