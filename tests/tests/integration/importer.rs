//! The master and `seatsim` as importers of archives someone else made (issue 25): hostile
//! SSP and FMU archives, built here (no committed binaries), each refused with a clear error,
//! nothing read or written outside the unpack directory (a canary directory beside it is
//! checked), no temporary directory left, exit code 1 from the command line, in bounded time
//! (a wait with a deadline) and memory (`ulimit -v`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use fmi_master::archive::Limits;
use fmi_master::{Fmu, OpenOptions, SspArchive, Validation};
use integration_tests::hostile::{bomb, entries_of, zip, Entry, DIRECTORY, FIFO};
use integration_tests::{fmu_dir, fmu_path, seatsim};

/// A scratch directory of one case: `tmp/` (where archives are unpacked: TMPDIR for the
/// command line), `canary/` (files a hostile archive points at) and the archive itself.
struct Scratch {
    root: PathBuf,
}

impl Scratch {
    fn new(name: &str) -> Scratch {
        let root = xtask::workspace_root()
            .join("target")
            .join("importer-tests")
            .join(name);
        let _ = std::fs::remove_dir_all(&root);
        std::fs::create_dir_all(root.join("tmp")).unwrap();
        std::fs::create_dir_all(root.join("canary")).unwrap();
        let canary = root.join("canary");
        std::fs::write(canary.join("secret.ssv"), ssv("seat.bodyMass", "12345")).unwrap();
        std::fs::write(canary.join("secret.ssd"), base_ssd()).unwrap();
        std::fs::copy(fmu_path("SeatPlant"), canary.join("SeatPlant.fmu")).unwrap();
        std::fs::write(canary.join("SeatPlant.so"), plant_binary()).unwrap();
        Scratch { root }
    }

    fn canary(&self, file: &str) -> String {
        self.root.join("canary").join(file).display().to_string()
    }

    fn tmp(&self) -> PathBuf {
        self.root.join("tmp")
    }

    /// Every file under the root with its contents.
    fn snapshot(&self) -> BTreeMap<PathBuf, Vec<u8>> {
        fn walk(dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
            for e in std::fs::read_dir(dir).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    out.insert(p.clone(), Vec::new());
                    walk(&p, out);
                } else {
                    out.insert(p.clone(), std::fs::read(&p).unwrap());
                }
            }
        }
        let mut out = BTreeMap::new();
        walk(&self.root, &mut out);
        out
    }

    fn write(&self, name: &str, bytes: &[u8]) -> PathBuf {
        let p = self.root.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    }

    fn options(&self) -> OpenOptions {
        OpenOptions {
            parent: self.tmp(),
            ..OpenOptions::default()
        }
    }
}

fn plant_binary() -> Vec<u8> {
    let fmu = std::fs::read(fmu_path("SeatPlant")).unwrap();
    entries_of(&fmu)
        .into_iter()
        .find(|e| e.name.ends_with(b".so"))
        .unwrap()
        .data
}

fn ssv(name: &str, value: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p">
  <ssv:Parameters>
    <ssv:Parameter name="{name}"><ssv:Real value="{value}"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#
    )
}

/// A one-component system: the seat plant, its parameters from `resources/parameters.ssv`.
fn base_ssd() -> String {
    ssd("resources/SeatPlant.fmu", "resources/parameters.ssv")
}

fn ssd(fmu: &str, parameters: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="hostile">
  <ssd:System name="root">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="{parameters}"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="seat" type="application/x-fmu-sharedlibrary" source="{fmu}"/>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.1"/>
</ssd:SystemStructureDescription>"#
    )
}

/// The entries of a valid one-component system.
fn base_ssp() -> Vec<Entry> {
    vec![
        Entry::file("SystemStructure.ssd", base_ssd()),
        Entry::file("resources/parameters.ssv", ssv("seat.bodyMass", "80")),
        Entry::file(
            "resources/SeatPlant.fmu",
            std::fs::read(fmu_path("SeatPlant")).unwrap(),
        ),
    ]
}

fn base_fmu() -> Vec<Entry> {
    entries_of(&std::fs::read(fmu_path("SeatPlant")).unwrap())
}

/// `entries` with the one named `name` replaced by `by` (or added).
fn with(mut entries: Vec<Entry>, name: &str, by: Entry) -> Vec<Entry> {
    entries.retain(|e| e.name != name.as_bytes());
    entries.insert(0, by);
    entries
}

fn md_with(f: impl Fn(&str) -> String) -> Vec<Entry> {
    let fmu = base_fmu();
    let md = fmu
        .iter()
        .find(|e| e.name == b"modelDescription.xml")
        .unwrap();
    let text = f(&String::from_utf8(md.data.clone()).unwrap());
    with(
        fmu,
        "modelDescription.xml",
        Entry::file("modelDescription.xml", text),
    )
}

/// Opens `bytes` as an SSP (or FMU) through the library and returns the error's text, after
/// checking that it failed in bounded time, left nothing in the unpack directory and changed
/// nothing else in the scratch directory.
fn refused_by_library(s: &Scratch, file: &str, bytes: &[u8], o: &OpenOptions) -> String {
    let path = s.write(file, bytes);
    let before = s.snapshot();
    let start = Instant::now();
    let result = if file.ends_with(".ssp") {
        SspArchive::open_opts(&path, o).map(|_| ())
    } else {
        Fmu::open_opts(&path, o).map(|_| ())
    };
    let elapsed = start.elapsed();
    let e = match result {
        Ok(()) => panic!("{file} was accepted"),
        Err(e) => e.to_string(),
    };
    // Hangs and unbounded unpacking are what this catches (a refusal takes milliseconds; the
    // bound allows a loaded CI machine and a debug build).
    assert!(
        elapsed < Duration::from_secs(20),
        "{file}: {elapsed:?}: {e}"
    );
    assert_eq!(
        std::fs::read_dir(s.tmp()).unwrap().count(),
        0,
        "{file}: a temporary directory is left: {e}"
    );
    assert_eq!(s.snapshot(), before, "{file}: files changed outside: {e}");
    e
}

/// Runs `seatsim ARGS` with TMPDIR in the scratch directory, at most 4 GiB of address space
/// and a deadline; returns (exit code, stdout, stderr).
fn cli(s: &Scratch, args: &[&str], deadline: Duration) -> (i32, String, String) {
    let mut child = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 4194304 && exec \"$0\" \"$@\"")
        .arg(seatsim())
        .args(args)
        .current_dir(&s.root)
        .env("TMPDIR", s.tmp())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > deadline {
            child.kill().unwrap();
            panic!("seatsim {args:?} ran past {deadline:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `seatsim simulate FILE` refuses with exit code 1 and `needle` in its message, leaving no
/// temporary directory and nothing changed.
fn refused_by_cli(s: &Scratch, file: &str, extra: &[&str], needle: &str) {
    let before = s.snapshot();
    let mut args = vec!["simulate", file];
    args.extend(extra);
    let (code, stdout, stderr) = cli(s, &args, Duration::from_secs(60));
    assert_eq!(code, 1, "{args:?}: {stdout}\n{stderr}");
    assert!(
        stderr.contains(needle),
        "{args:?}: {stderr:?} lacks {needle:?}"
    );
    assert!(stderr.len() < 2000, "{args:?}: a long message: {stderr}");
    assert_eq!(std::fs::read_dir(s.tmp()).unwrap().count(), 0, "{args:?}");
    assert_eq!(s.snapshot(), before, "{args:?}: files changed");
}

fn check(s: &Scratch, file: &str, entries: &[Entry], needle: &str) {
    let e = refused_by_library(s, file, &zip(entries), &s.options());
    assert!(e.contains(needle), "{file}: {e:?} lacks {needle:?}");
    refused_by_cli(s, file, &[], needle);
}

#[test]
fn the_base_archives_of_these_tests_open() {
    // Without this the refusals below could be of something else.
    let s = Scratch::new("base");
    let ssp = s.write("ok.ssp", &zip(&base_ssp()));
    let a = SspArchive::open_opts(&ssp, &s.options()).unwrap();
    let mut sys = a.instantiate().unwrap();
    let rec = sys.system.run(0.0, 0.01, 1e-3, &["seat.a_1"]).unwrap();
    assert_eq!(rec.time.len(), 11);
    drop(sys);
    drop(a);
    let fmu = s.write("ok.fmu", &zip(&base_fmu()));
    drop(Fmu::open_opts(&fmu, &s.options()).unwrap());
    assert_eq!(std::fs::read_dir(s.tmp()).unwrap().count(), 0);
    let (code, out, err) = cli(&s, &["simulate", "ok.ssp"], Duration::from_secs(60));
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(std::fs::read_dir(s.tmp()).unwrap().count(), 0);
}

#[test]
fn zip_bombs_are_stopped_while_inflating() {
    let s = Scratch::new("bombs");
    // 3 GiB of zeros in a few kB: the ratio is checked after the first MiB.
    let huge = with(
        base_ssp(),
        "resources/huge.bin",
        bomb("resources/huge.bin", 3072, None),
    );
    let bytes = zip(&huge);
    assert!(bytes.len() < 8 << 20, "{} bytes", bytes.len());
    check(&s, "bomb.ssp", &huge, "times its compressed size");
    // ... and stopped after about its first MiB.
    let e = refused_by_library(&s, "bomb.ssp", &bytes, &s.options());
    let written: u64 = e
        .split("times its compressed size (")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("{e}"));
    assert!(written < 2 << 20, "{written} bytes inflated: {e}");
    // The header says 1000 bytes: the count while inflating is what counts.
    let lying = with(
        base_fmu(),
        "resources/huge.bin",
        bomb("resources/huge.bin", 64, Some(1000)),
    );
    let e = refused_by_library(&s, "lying.fmu", &zip(&lying), &s.options());
    assert!(
        e.contains("times its compressed size") || e.contains("resources/huge.bin"),
        "{e}"
    );
    // Many entries each under the ratio, more than the total: the total is the limit.
    let random: Vec<u8> = {
        let mut r = integration_tests::hostile::Rng(7);
        // Digits: they compress about 2.4 times, far under the ratio limit.
        (0..3 << 20)
            .map(|_| b'0' + (r.next_u64() % 10) as u8)
            .collect()
    };
    let mut many = base_ssp();
    for k in 0..4 {
        many.push(Entry::file(&format!("resources/r{k}.bin"), random.clone()));
    }
    let small = OpenOptions {
        limits: Limits {
            bytes: 8 << 20,
            ..Limits::default()
        },
        ..s.options()
    };
    let e = refused_by_library(&s, "total.ssp", &zip(&many), &small);
    assert!(e.contains("more than 8388608 bytes (the limit"), "{e}");
    // Many small entries: the count is the limit.
    let mut entries = base_ssp();
    for k in 0..10_001 {
        entries.push(Entry::file(&format!("resources/e{k}"), Vec::new()));
    }
    check(&s, "entries.ssp", &entries, "more than 10000 entries");
}

#[test]
fn symbolic_links_and_special_entries_are_refused() {
    let s = Scratch::new("links");
    let cases: Vec<(&str, Vec<Entry>)> = vec![
        (
            "ssd.ssp",
            with(
                base_ssp(),
                "SystemStructure.ssd",
                Entry::symlink("SystemStructure.ssd", &s.canary("secret.ssd")),
            ),
        ),
        (
            "ssv.ssp",
            with(
                base_ssp(),
                "resources/parameters.ssv",
                Entry::symlink("resources/parameters.ssv", &s.canary("secret.ssv")),
            ),
        ),
        (
            "component.ssp",
            with(
                base_ssp(),
                "resources/SeatPlant.fmu",
                Entry::symlink("resources/SeatPlant.fmu", &s.canary("SeatPlant.fmu")),
            ),
        ),
        (
            "md.fmu",
            with(
                base_fmu(),
                "modelDescription.xml",
                Entry::symlink("modelDescription.xml", &s.canary("secret.ssd")),
            ),
        ),
        (
            "binary.fmu",
            with(
                base_fmu(),
                "binaries/linux64/SeatPlant.so",
                Entry::symlink("binaries/linux64/SeatPlant.so", &s.canary("SeatPlant.so")),
            ),
        ),
        (
            "relative.ssp",
            with(
                base_ssp(),
                "resources/parameters.ssv",
                Entry::symlink("resources/parameters.ssv", "../../canary/secret.ssv"),
            ),
        ),
    ];
    for (file, entries) in &cases {
        check(&s, file, entries, "is a symbolic link");
    }
    let fifo = with(
        base_ssp(),
        "resources/pipe",
        Entry::file("resources/pipe", Vec::new()).with_mode(FIFO),
    );
    check(&s, "fifo.ssp", &fifo, "is a FIFO");
    // A directory entry is fine.
    let dir = with(
        base_ssp(),
        "resources/",
        Entry::file("resources/", Vec::new()).with_mode(DIRECTORY),
    );
    drop(SspArchive::open_opts(s.write("dir.ssp", &zip(&dir)), &s.options()).unwrap());
}

#[test]
fn absolute_and_parent_paths_are_refused_in_entries_and_attributes() {
    let s = Scratch::new("paths");
    for (k, name) in [
        "/tmp/fmi-master-evil",
        "../evil",
        "resources/../../evil",
        "./SystemStructure.ssd",
        "C:/evil",
        "resources\\..\\..\\evil",
        "resources//evil",
    ]
    .iter()
    .enumerate()
    {
        let entries = with(base_ssp(), name, Entry::file(name, "x"));
        let e = refused_by_library(&s, &format!("entry{k}.ssp"), &zip(&entries), &s.options());
        assert!(e.starts_with("bad archive: "), "{name}: {e}");
        assert!(e.contains(&format!("entry {:?}", name)), "{name}: {e}");
    }
    refused_by_cli(&s, "entry1.ssp", &[], "has a . or .. component");
    let fmu = s.canary("SeatPlant.fmu");
    let ssv = s.canary("secret.ssv");
    let attributes = [
        (ssd(&fmu, "resources/parameters.ssv"), "is an absolute path"),
        (
            ssd("../canary/SeatPlant.fmu", "resources/parameters.ssv"),
            "has a . or .. component",
        ),
        (
            ssd(
                "resources/../../canary/SeatPlant.fmu",
                "resources/parameters.ssv",
            ),
            "has a . or .. component",
        ),
        (ssd("resources/SeatPlant.fmu", &ssv), "is an absolute path"),
        (
            ssd("resources/SeatPlant.fmu", "../canary/secret.ssv"),
            "has a . or .. component",
        ),
        (
            ssd("file:///etc/passwd", "resources/parameters.ssv"),
            "starts with a drive letter or a URI scheme",
        ),
        (
            ssd("resources/", "resources/parameters.ssv"),
            "is not a regular file",
        ),
        (
            ssd("resources/Missing.fmu", "resources/parameters.ssv"),
            "is not in the archive",
        ),
    ];
    for (k, (text, needle)) in attributes.iter().enumerate() {
        let entries = with(
            base_ssp(),
            "SystemStructure.ssd",
            Entry::file("SystemStructure.ssd", text.as_str()),
        );
        check(&s, &format!("attr{k}.ssp"), &entries, needle);
    }
    // A modelIdentifier that is a path: a hard error, also with validation off.
    for (k, id) in ["/tmp/evil", "../../../evil", "Seat Plant"]
        .iter()
        .enumerate()
    {
        let entries = md_with(|md| {
            md.replace(
                "modelIdentifier=\"SeatPlant\"",
                &format!("modelIdentifier=\"{id}\""),
            )
        });
        let off = OpenOptions {
            validation: Validation::Off,
            ..s.options()
        };
        let file = format!("id{k}.fmu");
        let e = refused_by_library(&s, &file, &zip(&entries), &off);
        assert!(e.contains("is not a C identifier"), "{id}: {e}");
        refused_by_cli(&s, &file, &[], "is not a C identifier");
    }
}

#[test]
fn duplicates_are_errors() {
    let s = Scratch::new("duplicates");
    let mut two = base_ssp();
    two.push(Entry::file(
        "SystemStructure.ssd",
        ssd("resources/SeatPlant.fmu", "resources/other.ssv"),
    ));
    check(
        &s,
        "two-ssd.ssp",
        &two,
        "two entries named \"SystemStructure.ssd\"",
    );
    let twice = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p"><ssv:Parameters>
<ssv:Parameter name="seat.bodyMass"><ssv:Real value="80"/></ssv:Parameter>
<ssv:Parameter name="seat.bodyMass"><ssv:Real value="55"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet>"#;
    let entries = with(
        base_ssp(),
        "resources/parameters.ssv",
        Entry::file("resources/parameters.ssv", twice),
    );
    check(
        &s,
        "two-params.ssp",
        &entries,
        "two-params.ssp: resources/parameters.ssv: the system: parameter seat.bodyMass is given twice",
    );
    let two_components = base_ssd().replace(
        "</ssd:Elements>",
        r#"<ssd:Component name="seat" source="resources/SeatPlant.fmu"/></ssd:Elements>"#,
    );
    let entries = with(
        base_ssp(),
        "SystemStructure.ssd",
        Entry::file("SystemStructure.ssd", two_components),
    );
    check(
        &s,
        "two-components.ssp",
        &entries,
        "two components named seat",
    );
    // A modelDescription: two variables of one value reference that cannot be aliases, and a
    // start value NaN: warned by default, refused with --strict.
    let entries = md_with(|md| {
        md.replace(
            r#"name="v_s" valueReference="1""#,
            r#"name="v_s" valueReference="0""#,
        )
        .replacen(r#"start="75""#, r#"start="NaN""#, 1)
    });
    let path = s.write("dup-vr.fmu", &zip(&entries));
    let fmu = Fmu::open_opts(&path, &s.options()).unwrap();
    let problems = fmu.problems.join("\n");
    assert!(
        problems
            .contains(r#""q_s" and "v_s" share the Real valueReference 0 but cannot be aliases"#),
        "{problems}"
    );
    assert!(problems.contains("start NaN is not finite"), "{problems}");
    drop(fmu);
    refused_by_cli(
        &s,
        "dup-vr.fmu",
        &["--strict"],
        "share the Real valueReference 0",
    );
}

#[test]
fn bad_nesting_and_bad_files_get_messages_naming_the_file() {
    let s = Scratch::new("nesting");
    // 100 000 nested elements would overflow the stack of a recursive mapping.
    let deep = format!(
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">{}",
        "<a>".repeat(100_000)
    );
    let entries = with(
        base_ssp(),
        "SystemStructure.ssd",
        Entry::file("SystemStructure.ssd", deep),
    );
    check(
        &s,
        "deep.ssp",
        &entries,
        "SystemStructure.ssd: elements nested more than 64 deep",
    );
    let deep_md = md_with(|md| {
        md.replace(
            "<ModelVariables>",
            &format!("<ModelVariables>{}", "<x>".repeat(100_000)),
        )
    });
    check(
        &s,
        "deep.fmu",
        &deep_md,
        "modelDescription.xml: elements nested more than 64 deep",
    );
    // An SSP as a component, an FMU that is no zip, a non-zip archive.
    let nested = base_ssd().replace(
        r#"type="application/x-fmu-sharedlibrary" source="resources/SeatPlant.fmu""#,
        r#"type="application/x-ssp-package" source="resources/inner.ssp""#,
    );
    let mut entries = with(
        base_ssp(),
        "SystemStructure.ssd",
        Entry::file("SystemStructure.ssd", nested),
    );
    entries.push(Entry::file("resources/inner.ssp", zip(&base_ssp())));
    check(&s, "nested.ssp", &entries, "is not an FMU");
    let entries = with(
        base_ssp(),
        "resources/SeatPlant.fmu",
        Entry::file("resources/SeatPlant.fmu", "not a zip"),
    );
    check(
        &s,
        "fake-fmu.ssp",
        &entries,
        "nested.ssp: resources/SeatPlant.fmu: not a zip archive"
            .replace("nested", "fake-fmu")
            .as_str(),
    );
    let path = s.write("text.ssp", b"this is not a zip file");
    let before = s.snapshot();
    let e = SspArchive::open_opts(&path, &s.options())
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.starts_with("bad archive: ") && e.contains("not a zip archive"),
        "{e}"
    );
    assert_eq!(s.snapshot(), before);
    // SSD and .ssv errors are labelled as such.
    let entries = with(
        base_ssp(),
        "SystemStructure.ssd",
        Entry::file(
            "SystemStructure.ssd",
            base_ssd().replace(
                "version=\"1.0\" name=\"hostile\"",
                "version=\"2.0\" name=\"hostile\"",
            ),
        ),
    );
    check(
        &s,
        "version.ssp",
        &entries,
        "version.ssp: SystemStructure.ssd: SSP version 2.0",
    );
    let entries = with(
        base_ssp(),
        "resources/parameters.ssv",
        Entry::file("resources/parameters.ssv", ssv("seat.bodyMass", "1e999")),
    );
    check(&s, "value.ssp", &entries, "value.ssp: resources/parameters.ssv: parameter seat.bodyMass: \"1e999\" is not a finite Real");
    // A corrupt binary is named as such, not as a missing file.
    let entries = with(
        base_fmu(),
        "binaries/linux64/SeatPlant.so",
        Entry::file("binaries/linux64/SeatPlant.so", vec![0x55u8; 4096]),
    );
    check(
        &s,
        "elf.fmu",
        &entries,
        "elf.fmu: binaries/linux64/SeatPlant.so: not an ELF shared library",
    );
    let truncated = {
        let mut b = plant_binary();
        b.truncate(200);
        b
    };
    let entries = with(
        base_fmu(),
        "binaries/linux64/SeatPlant.so",
        Entry::file("binaries/linux64/SeatPlant.so", truncated),
    );
    let e = refused_by_library(&s, "short.fmu", &zip(&entries), &s.options());
    assert!(
        e.contains("short.fmu: binaries/linux64/SeatPlant.so: ") && !e.contains("No such file"),
        "{e}"
    );
    let entries: Vec<Entry> = base_fmu()
        .into_iter()
        .filter(|e| !e.name.ends_with(b".so"))
        .collect();
    check(
        &s,
        "nobinary.fmu",
        &entries,
        "binaries/linux64/SeatPlant.so: no such binary for this platform",
    );
}

#[test]
fn experiments_past_the_limits_are_refused_before_they_start() {
    let s = Scratch::new("experiments");
    let fmu = fmi_master::Fmu::open_opts(fmu_path("SeatPlant"), &s.options()).unwrap();
    for (stop, step, needle) in [
        (1e5, 1e-3, "100000000 steps of 2 recorded values would take 2.2 GiB, more than the limit of 2.0 GiB"),
        (1e9, 1e-3, "start 0, stop 1000000000, step 0.001: 1000000000000 steps, more than"),
        (1e20, 1e-3, "steps, more than the limit of 1000000000"),
        (1e308, 1e-300, "stop 1e308, step 1e-300: inf steps, more than the limit"),
        (1.0, 1e-12, "steps, more than the limit"),
        (1.0, 10.0, "the step is longer than the run"),
        (f64::NAN, 1e-3, "every time must be finite"),
        (0.0, 1e-3, "the stop time must be after the start time"),
    ] {
        let mut inst = fmi_master::Instance::new(&fmu, "x", false).unwrap();
        let start = Instant::now();
        let e = fmi_master::Experiment::new(stop, step)
            .outputs(&["a_1", "r"])
            .run(&mut inst, |_, _, _| {})
            .err()
            .unwrap_or_else(|| panic!("stop {stop}, step {step} ran"))
            .to_string();
        assert!(e.starts_with("bad experiment: ") && e.contains(needle), "{e}");
        assert!(!e.contains("0000000000000"), "a long number: {e}");
        assert!(start.elapsed() < Duration::from_secs(5));
    }
    let mut sys = SspArchive::open_opts(fmu_dir().join("passive.ssp"), &s.options())
        .unwrap()
        .instantiate()
        .unwrap();
    let e = sys
        .system
        .run(0.0, 1e20, 1e-3, &["seat.a_1"])
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("steps, more than the limit"), "{e}");
    sys.system.limits.recording_bytes = 1 << 20;
    let e = sys
        .system
        .run(0.0, 100.0, 1e-3, &["seat.a_1"])
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains(
            "100000 steps of 1 recorded values would take 1.5 MiB, more than the limit of 1.0 MiB"
        ),
        "{e}"
    );
    drop(sys);
    drop(fmu);
    // From the command line: an error and exit code 1, not an abort (134) or a hang.
    std::fs::copy(fmu_path("SeatPlant"), s.root.join("SeatPlant.fmu")).unwrap();
    std::fs::copy(fmu_dir().join("passive.ssp"), s.root.join("passive.ssp")).unwrap();
    let fmu_dir = fmu_dir().display().to_string();
    for args in [
        &[
            "simulate",
            "SeatPlant.fmu",
            "--stop",
            "1e9",
            "--step",
            "1e-3",
        ][..],
        &[
            "simulate",
            "SeatPlant.fmu",
            "--stop",
            "1e308",
            "--step",
            "1e-300",
        ],
        &[
            "simulate",
            "SeatPlant.fmu",
            "--stop",
            "1",
            "--step",
            "1e-12",
        ],
        &[
            "simulate",
            "passive.ssp",
            "--stop",
            "1e20",
            "--step",
            "1e-3",
        ],
        &["simulate", "SeatPlant.fmu", "--stop", "1", "--step", "10"],
        &["iso7096", "--fmu-dir", &fmu_dir, "--duration", "1e7"],
        &[
            "iso7096",
            "--fmu-dir",
            &fmu_dir,
            "--duration",
            "5",
            "--step",
            "10",
        ],
        &["iso7096", "--fmu-dir", &fmu_dir, "--duration", "inf"],
        &["excitation", "--duration", "1e7", "--step", "1e-12"],
    ] {
        let (code, out, err) = cli(&s, args, Duration::from_secs(60));
        assert_eq!(code, 1, "{args:?}: {out}{err}");
        assert!(
            err.starts_with("seatsim: ") && !err.contains("0000000000000"),
            "{args:?}: {err}"
        );
        assert_eq!(std::fs::read_dir(s.tmp()).unwrap().count(), 0, "{args:?}");
    }
    // The limits are the user's to set.
    let (code, out, err) = cli(
        &s,
        &[
            "simulate",
            "SeatPlant.fmu",
            "--stop",
            "10",
            "--step",
            "1e-3",
            "--max-recording",
            "1",
        ],
        Duration::from_secs(60),
    );
    assert_eq!(code, 1, "{out}{err}");
    assert!(err.contains("more than the limit of 1.0 MiB"), "{err}");
    let (code, out, err) = cli(
        &s,
        &["simulate", "passive.ssp", "--max-unpacked", "1"],
        Duration::from_secs(60),
    );
    assert_eq!(code, 1, "{out}{err}");
    assert!(err.contains("bytes, more than the limit of"), "{err}");
    // A DefaultExperiment saying so.
    let entries = md_with(|md| {
        let i = md.find("<DefaultExperiment").unwrap();
        let j = i + md[i..].find("/>").unwrap() + 2;
        format!(
            "{}<DefaultExperiment startTime=\"0\" stopTime=\"1e9\" stepSize=\"1e-3\"/>{}",
            &md[..i],
            &md[j..]
        )
    });
    s.write("default.fmu", &zip(&entries));
    refused_by_cli(
        &s,
        "default.fmu",
        &[],
        "start 0, stop 1000000000, step 0.001: ",
    );
}

#[test]
fn input_csv_files_are_checked() {
    let s = Scratch::new("csv");
    std::fs::copy(fmu_path("SeatPlant"), s.root.join("SeatPlant.fmu")).unwrap();
    let run = |csv: &str, extra: &[&str]| {
        std::fs::write(s.root.join("in.csv"), csv).unwrap();
        let mut args = vec![
            "simulate",
            "SeatPlant.fmu",
            "--input",
            "in.csv",
            "--stop",
            "0.1",
            "--step",
            "1e-3",
        ];
        args.extend(extra);
        cli(&s, &args, Duration::from_secs(60))
    };
    for (csv, needle) in [
        (
            "time,q_s\n0,0\nNaN,0.01\n1,0\n",
            "row 3: time NaN is not finite",
        ),
        ("time,q_s\n0,0\ninf,0.01\n", "row 3: time inf is not finite"),
        (
            "time,q_s,q_s\n0,0,0\n1,0,0\n",
            "column 3 (q_s): given twice",
        ),
        (
            "time,bodyMass\n0,80\n1,80\n",
            "column 2 (bodyMass): a fixed parameter cannot be set during the run",
        ),
        (
            "time,a_1\n0,0\n1,0\n",
            "column 2 (a_1): a continuous output cannot be set during the run",
        ),
        (
            "time,q_s\n0,0\n0.5,abc\n",
            "row 3: q_s: \"abc\" is not a Real",
        ),
    ] {
        let (code, out, err) = run(csv, &[]);
        assert_eq!(code, 1, "{csv}: {out}{err}");
        assert!(err.contains(needle), "{csv}: {err}");
    }
    // Extra columns are ignored with one warning naming them, as fmpy ignores them: the CSV
    // that `seatsim excitation` writes drives SeatPlant directly.
    let (code, out, err) = cli(
        &s,
        &[
            "excitation",
            "--class",
            "5",
            "--duration",
            "1",
            "--out",
            "floor.csv",
        ],
        Duration::from_secs(60),
    );
    assert_eq!(code, 0, "{out}{err}");
    let (code, out, err) = cli(
        &s,
        &[
            "simulate",
            "SeatPlant.fmu",
            "--input",
            "floor.csv",
            "--stop",
            "1",
            "--step",
            "1e-3",
            "--output",
            "driven.csv",
        ],
        Duration::from_secs(60),
    );
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(out.matches("warning:").count(), 1, "{out}");
    assert!(
        out.contains("has no variables named a_s: those input columns are ignored"),
        "{out}"
    );
    let (code, out, err) = cli(
        &s,
        &[
            "simulate",
            "SeatPlant.fmu",
            "--stop",
            "1",
            "--step",
            "1e-3",
            "--output",
            "still.csv",
        ],
        Duration::from_secs(60),
    );
    assert_eq!(code, 0, "{out}{err}");
    let column = |file: &str, name: &str| -> Vec<f64> {
        let text = std::fs::read_to_string(s.root.join(file)).unwrap();
        let mut lines = text.lines();
        let k = lines
            .next()
            .unwrap()
            .split(',')
            .position(|c| c == name)
            .unwrap();
        lines
            .map(|l| l.split(',').nth(k).unwrap().parse().unwrap())
            .collect()
    };
    let driven = column("driven.csv", "r");
    let still = column("still.csv", "r");
    let moved = driven
        .iter()
        .zip(&still)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved > 1e-4, "the floor did not move the seat: {moved}");
}

#[test]
fn an_interrupted_run_leaves_no_temporary_directory() {
    let s = Scratch::new("signal");
    std::fs::copy(fmu_dir().join("passive.ssp"), s.root.join("passive.ssp")).unwrap();
    for signal in [libc_signal::SIGINT, libc_signal::SIGTERM] {
        let mut child = Command::new(seatsim())
            .args([
                "simulate",
                "passive.ssp",
                "--stop",
                "3000",
                "--step",
                "1e-3",
                "--output",
                "x.csv",
            ])
            .current_dir(&s.root)
            .env("TMPDIR", s.tmp())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let start = Instant::now();
        // The system's archive and its two FMUs are unpacked once it runs.
        while std::fs::read_dir(s.tmp()).unwrap().count() < 2 {
            assert!(
                start.elapsed() < Duration::from_secs(30),
                "nothing unpacked"
            );
            assert!(child.try_wait().unwrap().is_none(), "seatsim ended early");
            std::thread::sleep(Duration::from_millis(10));
        }
        std::thread::sleep(Duration::from_millis(300));
        let killed = Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let out = child.wait_with_output().unwrap();
        assert_eq!(out.status.code(), Some(130), "{out:?}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("interrupted"));
        assert_eq!(
            std::fs::read_dir(s.tmp()).unwrap().count(),
            0,
            "signal {signal}"
        );
    }
}

/// Signal numbers (Linux), without a dependency for two constants.
mod libc_signal {
    pub const SIGINT: i32 = 2;
    pub const SIGTERM: i32 = 15;
}
