//! The README's snippets, taken from the README itself (so a changed README is tested): every
//! Python block runs as written and prints what its `# prints:` comments say; every shell
//! block of `seatsim` examples runs with `seatsim` on the PATH and prints what the `#` lines
//! under each command say. The blocks of install and cargo commands are what these tests
//! stand on, and are not run.

use std::path::Path;
use std::process::Command;

use integration_tests::{fmu_dir, python, seatsim};

/// (language, lines) of every fenced block, its indentation removed.
fn blocks(readme: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    let mut current: Option<(String, usize, Vec<String>)> = None;
    for line in readme.lines() {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        match (&mut current, trimmed.strip_prefix("```")) {
            (None, Some(lang)) => current = Some((lang.to_owned(), indent, Vec::new())),
            (Some(_), Some("")) => {
                let (lang, _, lines) = current.take().expect("in a block");
                out.push((lang, lines));
            }
            (Some((_, ind, lines)), _) => lines.push(line.get(*ind..).unwrap_or("").to_owned()),
            (None, None) => {}
        }
    }
    out
}

/// The import that marks a snippet of the Python package.
const PACKAGE_IMPORT: &str = "import seat_vibration_fmu";

#[test]
fn the_python_package_s_snippets_are_left_to_its_own_tests() {
    let package: Vec<_> = blocks(&readme())
        .into_iter()
        .filter(|(l, b)| l == "python" && b.iter().any(|l| l.contains(PACKAGE_IMPORT)))
        .collect();
    assert_eq!(
        package.len(),
        1,
        "python/tests/test_package.py runs exactly this one"
    );
}

fn readme() -> String {
    std::fs::read_to_string(xtask::workspace_root().join("README.md")).unwrap()
}

#[test]
fn every_python_snippet_runs_and_prints_what_the_readme_says() {
    fmu_dir();
    // The Python package's snippets run where it is installed (python_package.rs, pytest).
    let python_blocks: Vec<Vec<String>> = blocks(&readme())
        .into_iter()
        .filter(|(l, b)| l == "python" && !b.iter().any(|l| l.contains(PACKAGE_IMPORT)))
        .map(|(_, b)| b)
        .collect();
    assert!(
        python_blocks.len() >= 3,
        "{} Python blocks",
        python_blocks.len()
    );
    for block in python_blocks {
        let code = block.join("\n");
        let out = Command::new(python())
            .args(["-c", &code])
            .current_dir(xtask::workspace_root())
            .output()
            .unwrap();
        let printed = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{code}\nfailed:\n{printed}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        for line in &block {
            if let Some((_, expected)) = line.split_once("# prints: ") {
                assert!(
                    printed.contains(expected.trim()),
                    "{code}\nprinted:\n{printed}\nnot: {expected}"
                );
            }
        }
    }
}

#[test]
fn every_seatsim_example_prints_what_the_readme_says() {
    let dir = xtask::workspace_root().join("target").join("readme-tests");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("bin")).unwrap();
    std::os::unix::fs::symlink(seatsim(), dir.join("bin").join("seatsim")).unwrap();
    std::fs::copy(integration_tests::probe_fmu(), dir.join("HarnessProbe.fmu")).unwrap();
    let path = format!(
        "{}:{}",
        dir.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let runnable = |b: &[String]| {
        b.iter()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .all(|l| (l.starts_with("seatsim ") || l.starts_with("printf ")) && !l.contains(" ["))
    };
    let mut ran = 0;
    for (_, block) in blocks(&readme())
        .into_iter()
        .filter(|(l, b)| l == "sh" && runnable(b))
    {
        let mut output = String::new();
        for line in &block {
            if let Some(expected) = line.strip_prefix("# ") {
                let expected = expected.strip_prefix("... ").unwrap_or(expected);
                assert!(
                    output.contains(expected),
                    "{block:?}: the output\n{output}\nlacks: {expected}"
                );
                continue;
            }
            let out = run_line(line, &dir, &path);
            output = out;
            ran += 1;
        }
    }
    assert!(ran >= 3, "{ran} commands run");
}

fn run_line(line: &str, dir: &Path, path: &str) -> String {
    let out = Command::new("bash")
        .args(["-c", line])
        .current_dir(dir)
        .env("PATH", path)
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "{line}: {text}");
    text
}
