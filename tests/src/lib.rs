//! Shared helpers of the integration tests: the packaged FMUs (built once per test process from
//! the current source), floor signals and statistics.

pub mod claims;
pub mod hostile;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use fmi_master::{Coupling, Experiment, Fmu, Instance, Recording, SspSystem, Value};

/// Builds and packages every FMU once per process; returns `target/fmu/<id>.fmu`.
pub fn fmu_path(model_identifier: &str) -> PathBuf {
    static PACKAGED: OnceLock<Result<(), String>> = OnceLock::new();
    let result = PACKAGED.get_or_init(|| {
        xtask::package(&xtask::default_build_dir(), &xtask::default_out_dir()).map(|_| ())
    });
    if let Err(e) = result {
        panic!("packaging the FMUs failed: {e}");
    }
    xtask::default_out_dir().join(format!("{model_identifier}.fmu"))
}

/// The FMI 3.0 FMU of a model, `target/fmu3/<id>.fmu` (packaging them first).
pub fn fmu3_path(model_identifier: &str) -> PathBuf {
    let two = fmu_path(model_identifier);
    xtask::fmi3_dir(two.parent().expect("the FMUs sit in a directory"))
        .join(format!("{model_identifier}.fmu"))
}

/// The directory of the packaged FMUs and seat systems (packaging them first).
/// The model identifiers of the packaged FMUs (`cargo xtask fmu`'s list).
pub fn models() -> impl Iterator<Item = &'static str> {
    xtask::FMUS.iter().map(|f| f.model_identifier)
}

pub fn fmu_dir() -> PathBuf {
    fmu_path("SeatPlant")
        .parent()
        .expect("the FMUs sit in a directory")
        .to_owned()
}

/// `examples/fmpy_seat.py` on the packaged FMUs, ready for its other arguments.
pub fn fmpy_seat_example() -> Command {
    let mut cmd = Command::new(python());
    cmd.arg(
        xtask::workspace_root()
            .join("examples")
            .join("fmpy_seat.py"),
    )
    .arg("--fmu-dir")
    .arg(fmu_dir());
    cmd
}

/// The release `seatsim` binary, built once per process from the current source.
pub fn seatsim() -> PathBuf {
    static BUILT: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    match BUILT.get_or_init(|| xtask::build_tool(&xtask::default_build_dir())) {
        Ok(p) => p.clone(),
        Err(e) => panic!("building seatsim failed: {e}"),
    }
}

pub fn open(model_identifier: &str) -> std::sync::Arc<Fmu> {
    Fmu::open(fmu_path(model_identifier)).unwrap_or_else(|e| panic!("{e}"))
}

pub fn instance(fmu: &std::sync::Arc<Fmu>, name: &str) -> Instance {
    Instance::new(fmu, name, false).unwrap_or_else(|e| panic!("{e}"))
}

/// A sinusoidal floor displacement of amplitude `amp` [m] at `f` [Hz], with its derivatives.
#[derive(Debug, Clone, Copy)]
pub struct SineFloor {
    pub amp: f64,
    pub f: f64,
}

impl SineFloor {
    pub fn w(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.f
    }
    pub fn q(&self, t: f64) -> f64 {
        self.amp * (self.w() * t).sin()
    }
    pub fn v(&self, t: f64) -> f64 {
        self.amp * self.w() * (self.w() * t).cos()
    }
    pub fn a(&self, t: f64) -> f64 {
        -self.amp * self.w() * self.w() * (self.w() * t).sin()
    }
    /// Input function for [`Experiment::run`] with inputs `q_s, v_s`.
    pub fn input(self) -> impl FnMut(f64, &mut [f64], &mut [f64]) {
        move |t, u, du| {
            u[0] = self.q(t);
            u[1] = self.v(t);
            du[0] = self.v(t);
            du[1] = self.a(t);
        }
    }
}

/// Runs SeatPlant on a sine floor and records the named outputs.
pub fn run_plant_sine(fmu: &std::sync::Arc<Fmu>, exp: Experiment, floor: SineFloor) -> Recording {
    let mut inst = instance(fmu, "sine");
    let mut exp = exp;
    // The specification's seat first, so that the test's own values win.
    let given = std::mem::take(&mut exp.parameters);
    exp.parameters = specification_seat()
        .into_iter()
        .map(|(n, v)| (n.to_owned(), fmi_master::Value::Real(v)))
        .chain(given)
        .collect();
    exp.inputs(&["q_s", "v_s"])
        .run(&mut inst, floor.input())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The SeatPlant parameters that make its defaults (the calibrated passive seat) the
/// specification's seat, on which the physics tests' analytic references are written.
pub fn specification_seat() -> Vec<(&'static str, f64)> {
    use seat_physics::plant::Suspension;
    let (spec, default) = (Suspension::SPECIFICATION, Suspension::CALIBRATED_PASSIVE);
    Suspension::PARAMETERS
        .into_iter()
        .filter(|n| spec.parameter(n) != default.parameter(n))
        .map(|n| (n, spec.parameter(n).unwrap()))
        .collect()
}

/// The messages an instance logged with fmi2Warning.
pub fn warnings(inst: &Instance) -> Vec<String> {
    inst.messages()
        .into_iter()
        .filter(|m| m.status == 1)
        .map(|m| m.message)
        .collect()
}

pub fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// The Python interpreter that has the pinned masters of `tests/requirements.txt`: `PYTHON`
/// if set; else `python3` if it has them at those versions; else `target/venv`, made and
/// filled with pip once (so `cargo test --workspace` needs no setup beyond Python itself).
pub fn python() -> String {
    static CHOSEN: OnceLock<Result<String, String>> = OnceLock::new();
    if let Ok(p) = std::env::var("PYTHON") {
        return p;
    }
    match CHOSEN.get_or_init(choose_python) {
        Ok(p) => p.clone(),
        Err(e) => panic!("{e}"),
    }
}

fn choose_python() -> Result<String, String> {
    let root = xtask::workspace_root();
    let requirements = root.join("tests").join("requirements.txt");
    let text = std::fs::read_to_string(&requirements)
        .map_err(|e| format!("{}: {e}", requirements.display()))?;
    let pins: Vec<(String, String)> = text
        .lines()
        .filter_map(|l| l.split_once("=="))
        .map(|(n, v)| (n.trim().to_owned(), v.trim().to_owned()))
        .collect();
    // Every pin at its version, asked of the interpreter's own package metadata.
    let check = pins
        .iter()
        .map(|(n, v)| format!("m.version({n:?}) == {v:?}"))
        .collect::<Vec<_>>()
        .join(" and ");
    let has_pins = |py: &str| {
        Command::new(py)
            .args([
                "-c",
                &format!("import importlib.metadata as m, sys; sys.exit(0 if {check} else 1)"),
            ])
            .status()
            .is_ok_and(|s| s.success())
    };
    if has_pins("python3") {
        return Ok("python3".into());
    }
    let venv = root.join("target").join("venv");
    let py = venv.join("bin").join("python");
    let py_text = py.display().to_string();
    if has_pins(&py_text) {
        return Ok(py_text);
    }
    let run = |cmd: &mut Command| -> Result<(), String> {
        match cmd.status() {
            Ok(s) if s.success() => Ok(()),
            r => Err(format!(
                "{cmd:?} failed ({r:?}): the interop tests need Python 3 with venv and pip \
                 (apt-get install -y python3-venv), or PYTHON=<a python with {}>",
                requirements.display()
            )),
        }
    };
    run(Command::new("python3").args(["-m", "venv"]).arg(&venv))?;
    run(Command::new(&py)
        .args(PIP_INSTALL)
        .arg("-r")
        .arg(&requirements))?;
    Ok(py_text)
}

/// `python -m pip install`, quietly, as the tests install packages.
pub const PIP_INSTALL: [&str; 5] = [
    "-m",
    "pip",
    "install",
    "--quiet",
    "--disable-pip-version-check",
];

pub fn python_script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("python")
        .join(name)
}

/// Runs a command, failing the test with its output if it fails (never skipping).
pub fn run_command(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| {
        panic!(
            "cannot run {cmd:?}: {e} (a C compiler: apt-get install -y gcc libc6-dev; Python 3 for the interop tests)"
        )
    });
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{stdout}\n{stderr}",
        out.status
    );
    stdout
}

/// A scratch directory under target/ for test outputs.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = xtask::workspace_root()
        .join("target")
        .join("test-output")
        .join(name);
    std::fs::create_dir_all(&dir).expect("create scratch dir");
    dir
}

/// A seat system wired like the SSP files: floor -> seat, and for the controllable kinds
/// seat -> controller -> seat. `kind` is "passive", "semi-active" or "active". The seat is
/// the specification's (the FMUs' defaults apart from SeatPlant's calibrated passive values),
/// not a calibrated one: these systems test the stepping, not the calibration.
pub fn seat_system(kind: &str, body_mass: f64, class: i32, seed: i32) -> fmi_master::System {
    seat_system_of(kind, body_mass, class, seed, open)
}

/// The packaged FMI 3.0 FMU `target/fmu3/<id>.fmu`, opened.
pub fn open3(model_identifier: &str) -> std::sync::Arc<Fmu> {
    Fmu::open(fmu3_path(model_identifier)).unwrap_or_else(|e| panic!("{e}"))
}

/// [`seat_system`] of the FMUs `open` gives (by model identifier): FMI 2.0, 3.0, or mixed.
pub fn seat_system_of(
    kind: &str,
    body_mass: f64,
    class: i32,
    seed: i32,
    open: impl Fn(&str) -> std::sync::Arc<Fmu>,
) -> fmi_master::System {
    use fmi_master::{System, Value};
    let mut sys = System::new();
    sys.add("floor", instance(&open("SeatExcitation"), "floor"))
        .unwrap();
    sys.add("seat", instance(&open("SeatPlant"), "seat"))
        .unwrap();
    sys.parameter("floor", "spectralClass", Value::Integer(class))
        .unwrap();
    sys.parameter("floor", "seed", Value::Integer(seed))
        .unwrap();
    sys.parameter("seat", "bodyMass", Value::Real(body_mass))
        .unwrap();
    for (name, value) in specification_seat() {
        sys.parameter("seat", name, Value::Real(value)).unwrap();
    }
    sys.connect("floor.q_s", "seat.q_s").unwrap();
    sys.connect("floor.v_s", "seat.v_s").unwrap();
    let (code, controller, signals): (i32, &str, &[&str]) = match kind {
        "passive" => (1, "", &[]),
        "semi-active" => (2, "SemiActiveController", &["u_mr"]),
        "active" => (3, "ActiveController", &["u_I", "u_E"]),
        other => panic!("unknown seat kind {other}"),
    };
    sys.parameter("seat", "suspension", Value::Integer(code))
        .unwrap();
    if !controller.is_empty() {
        sys.add("control", instance(&open(controller), "control"))
            .unwrap();
        let mut measured = vec!["r", "r_dot", "v_1", "a_1", "seatKind"];
        if kind == "active" {
            measured.push("p_as");
        }
        for m in measured {
            sys.connect(&format!("seat.{m}"), &format!("control.{m}"))
                .unwrap();
        }
        for s in signals {
            sys.connect(&format!("control.{s}"), &format!("seat.{s}"))
                .unwrap();
        }
    }
    sys
}

/// TFE_z (eq. 24) and s_tz [m] (eq. 25) of a recording with `floor.a_s`, `seat.a_1`, `seat.r`.
pub fn criteria(rec: &Recording) -> (f64, f64) {
    let a_s = rec.column("floor.a_s").unwrap();
    let a_1 = rec.column("seat.a_1").unwrap();
    let r = rec.column("seat.r").unwrap();
    let s_tz =
        r.iter().cloned().fold(f64::MIN, f64::max) - r.iter().cloned().fold(f64::MAX, f64::min);
    (rms(a_1) / rms(a_s), s_tz)
}

/// The first seconds of a seat run (the floor's fade-in and the start from rest) are not
/// evaluated.
pub const SETTLE: f64 = 2.0;

/// The packaged system `target/fmu/<kind>.ssp` ("passive", "semi-active" or "active").
pub fn open_ssp(kind: &str) -> SspSystem {
    fmu_path("SeatPlant");
    let path = xtask::default_out_dir().join(format!("{kind}.ssp"));
    SspSystem::open(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// TFE_z and s_tz [m] from [`SETTLE`] on, of the floor's and seat's accelerations and the
/// deflection sampled at `time`.
pub fn settled_criteria(time: &[f64], a_s: &[f64], a_1: &[f64], r: &[f64]) -> (f64, f64) {
    let i0 = time.iter().position(|&t| t >= SETTLE - 1e-9).unwrap();
    (
        seat_criteria::tfe(&a_1[i0..], &a_s[i0..]),
        seat_criteria::s_tz(&r[i0..]),
    )
}

/// [`settled_criteria`] of a recording with `floor.a_s`, `seat.a_1` and `seat.r`.
pub fn settled_record_criteria(rec: &Recording) -> (f64, f64) {
    let col = |n: &str| rec.column(n).unwrap();
    settled_criteria(&rec.time, col("floor.a_s"), col("seat.a_1"), col("seat.r"))
}

/// `HarnessProbe.fmu`, the C test FMU of `tests/fmus/probe` (not built with this project's
/// layer): compiled with the system's C compiler and zipped once per test process, into
/// `target/test-output/probe/`.
pub fn probe_fmu() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let src = xtask::workspace_root()
                .join("tests")
                .join("fmus")
                .join("probe");
            let dir = scratch_dir("probe").join(format!("build-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            let lib = dir.join("HarnessProbe.so");
            run_command(
                Command::new("cc")
                    .args(["-shared", "-fPIC", "-O2", "-Wall", "-Wextra", "-Werror"])
                    .args(["-fvisibility=hidden", "-o"])
                    .arg(&lib)
                    .arg(src.join("probe.c")),
            );
            let fmu = dir.join("HarnessProbe.fmu");
            let read = |p: PathBuf| std::fs::read(p).unwrap();
            write_zip(
                &fmu,
                [
                    (
                        "modelDescription.xml",
                        read(src.join("modelDescription.xml")),
                    ),
                    ("resources/probe.txt", read(src.join("probe.txt"))),
                    ("binaries/linux64/HarnessProbe.so", read(lib)),
                ],
            );
            fmu
        })
        .clone()
}

/// `FuzzProbe.fmu`, the C test FMU of `tests/fmus/fuzzprobe` that keeps every rule of the
/// fuzzer's oracle, or with `fault` (`"FAULT_NAN"`, ...: see `fuzzprobe.c`) breaking one: built
/// once per fault and test process, into `target/test-output/fuzzprobe/`.
pub fn fuzz_probe_fmu(fault: Option<&str>) -> PathBuf {
    static BUILT: std::sync::Mutex<Vec<(Option<String>, PathBuf)>> =
        std::sync::Mutex::new(Vec::new());
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    let key = fault.map(str::to_owned);
    if let Some((_, p)) = built.iter().find(|(k, _)| *k == key) {
        return p.clone();
    }
    let src = xtask::workspace_root()
        .join("tests")
        .join("fmus")
        .join("fuzzprobe");
    let dir = scratch_dir("fuzzprobe").join(format!(
        "build-{}-{}",
        std::process::id(),
        fault.unwrap_or("none")
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let lib = dir.join("FuzzProbe.so");
    let mut cc = Command::new("cc");
    cc.args(["-shared", "-fPIC", "-O2", "-Wall", "-Wextra", "-Werror"])
        .args(["-fvisibility=hidden", "-o"])
        .arg(&lib)
        .arg(src.join("fuzzprobe.c"))
        .arg("-lm");
    if let Some(f) = fault {
        cc.arg(format!("-D{f}"));
    }
    run_command(&mut cc);
    let fmu = dir.join("FuzzProbe.fmu");
    let read = |p: PathBuf| std::fs::read(p).unwrap();
    write_zip(
        &fmu,
        [
            (
                "modelDescription.xml",
                read(src.join("modelDescription.xml")),
            ),
            ("binaries/linux64/FuzzProbe.so", read(lib)),
        ],
    );
    built.push((key, fmu.clone()));
    fmu
}

/// Writes a zip archive (an FMU or an SSP) of `entries`, name and contents.
pub fn write_zip<N: AsRef<str>>(path: &Path, entries: impl IntoIterator<Item = (N, Vec<u8>)>) {
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, bytes) in entries {
        zip.start_file(name.as_ref(), zip::write::SimpleFileOptions::default())
            .unwrap();
        std::io::Write::write_all(&mut zip, &bytes).unwrap();
    }
    zip.finish().unwrap();
}

/// The cells of the Markdown table that starts with the line `header` in `text`.
pub fn markdown_table(text: &str, header: &str) -> Vec<Vec<String>> {
    let start = text
        .find(&format!("\n{header}\n"))
        .unwrap_or_else(|| panic!("no table {header:?}"));
    text[start + 1..]
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_owned())
                .collect()
        })
        .collect()
}

/// The seat kinds of the packaged systems, in the order of their `suspension` codes 1-3.
pub const KINDS: [&str; 3] = ["passive", "semi-active", "active"];

/// TFE_z and s_tz [m] of the packaged system of `kind` on EM`class` with a `body_mass`
/// operator, run to `stop` at `step` in `coupling`; checked on the way: every output finite,
/// the plant running as `kind`, the MR damper energized on the semi-active seat.
pub fn run_ssp(
    kind: &str,
    class: i32,
    body_mass: f64,
    stop: f64,
    step: f64,
    coupling: Coupling,
) -> (f64, f64) {
    let mut ssp = open_ssp(kind);
    ssp.system.coupling = coupling;
    ssp.system
        .parameter("floor", "spectralClass", Value::Integer(class))
        .unwrap();
    ssp.system
        .parameter("seat", "bodyMass", Value::Real(body_mass))
        .unwrap();
    let rec = ssp
        .system
        .run(
            0.0,
            stop,
            step,
            &[
                "floor.a_s",
                "seat.a_1",
                "seat.r",
                "seat.p_as",
                "seat.i_mr",
                "seat.seatKind",
            ],
        )
        .unwrap_or_else(|e| panic!("{kind}, {body_mass} kg, {}: {e}", coupling.name()));
    assert!(
        rec.columns.iter().all(|c| c.iter().all(|x| x.is_finite())),
        "{kind}: non-finite output"
    );
    let code = KINDS.iter().position(|k| *k == kind).unwrap() + 1;
    assert!(
        rec.column("seat.seatKind")
            .unwrap()
            .iter()
            .all(|&k| k == code as f64),
        "{kind}: the plant does not run as suspension {code}"
    );
    if kind == "semi-active" {
        assert!(
            rec.column("seat.i_mr").unwrap().iter().any(|&i| i > 0.1),
            "the MR damper was never energized"
        );
    }
    settled_record_criteria(&rec)
}

/// The text of `p`, naming it if it cannot be read.
pub fn read(p: impl AsRef<std::path::Path>) -> String {
    let p = p.as_ref();
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The JSON array in the file `p` (seatsim's results).
pub fn json(p: impl AsRef<std::path::Path>) -> Vec<serde_json::Value> {
    serde_json::from_str::<serde_json::Value>(&read(p))
        .unwrap()
        .as_array()
        .unwrap()
        .clone()
}

/// The number `key` of a JSON row.
pub fn get(r: &serde_json::Value, key: &str) -> f64 {
    r[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is no number: {r}"))
}

/// A `seatsim <command>` run on the packaged systems at full length, into a scratch directory.
pub struct Run {
    pub printed: String,
    pub dir: PathBuf,
}

pub fn full_run(command: &str, name: &str, extra: &[&str]) -> Run {
    fmu_path("SeatPlant");
    let dir = scratch_dir(name);
    let printed = run_command(
        Command::new(seatsim())
            .arg(command)
            .arg("--fmu-dir")
            .arg(xtask::default_out_dir())
            .arg("--out")
            .arg(&dir)
            .args(extra),
    );
    Run { printed, dir }
}

/// `dir/em5.csv`: 20 s of the EM5 floor, seed 1, at 1 ms, from `seatsim excitation`.
pub fn em5_floor(dir: &Path) -> PathBuf {
    let floor = dir.join("em5.csv");
    run_command(
        Command::new(seatsim())
            .args([
                "excitation",
                "--class",
                "5",
                "--seed",
                "1",
                "--duration",
                "20",
            ])
            .args(["--step", "0.001", "--out"])
            .arg(&floor),
    );
    floor
}
