//! What CI counts as green: every test ran and passed, with the Python masters at pinned
//! versions.

use std::process::Command;

use integration_tests::scratch_dir;

/// `.ci/summarize` on a log: its exit status and its line.
fn summarize(log: &str) -> (bool, String) {
    let dir = scratch_dir("ci_summarize");
    let path = dir.join("test.log");
    std::fs::write(&path, log).unwrap();
    let out = Command::new(xtask::workspace_root().join(".ci/summarize"))
        .arg(&path)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).trim().to_owned(),
    )
}

#[test]
fn an_ignored_or_failed_test_fails_ci_and_the_counts_are_summed() {
    let ok = "test result: ok. 3 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out\n";
    let ignored = "test result: ok. 2 passed; 0 failed; 1 ignored; 0 measured; 0 filtered out\n";
    let failed = "test result: FAILED. 2 passed; 1 failed; 0 ignored; 0 measured; 0 filtered out\n";
    assert_eq!(
        summarize(&format!("{ok}{ok}")),
        (true, "cargo test: 6 passed, 0 failed, 0 ignored".into())
    );
    assert_eq!(
        summarize(&format!("{ok}{ignored}")),
        (false, "cargo test: 5 passed, 0 failed, 1 ignored".into())
    );
    assert!(!summarize(&format!("{failed}{ok}")).0);
    // A log with no result at all (the build failed) is not green either.
    assert!(!summarize("error: could not compile\n").0);
}

#[test]
fn no_test_is_ignored_in_the_source() {
    let root = xtask::workspace_root();
    let mut found = Vec::new();
    let mut stack = vec![root.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if path.is_dir() {
                if !name.starts_with('.') && name != "target" {
                    stack.push(path);
                }
            } else if name.ends_with(".rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                // Written split so that this file does not find itself.
                if text.contains(concat!("#[", "ignore")) {
                    found.push(path);
                }
            }
        }
    }
    assert!(found.is_empty(), "ignored tests in {found:?}");
}

#[test]
fn the_python_masters_are_pinned() {
    let text =
        std::fs::read_to_string(xtask::workspace_root().join("tests/requirements.txt")).unwrap();
    let packages: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect();
    for name in [
        "fmpy",
        "libcosimpy",
        "numpy",
        "maturin",
        "pytest",
        "distributed",
    ] {
        assert!(
            packages.iter().any(|l| l.starts_with(&format!("{name}=="))),
            "{name} is not pinned in {packages:?}"
        );
    }
    for l in &packages {
        assert!(l.contains("=="), "{l} is not pinned");
    }
}
