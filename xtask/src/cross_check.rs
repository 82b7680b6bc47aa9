//! `cargo xtask cross-check`: the eight FMUs in the layout of the FMI Cross-Check rules,
//! `fmus/2.0/cs/linux64/<tool>/<version>/<Model>/` with `<Model>.fmu`, `<Model>_ref.opt`,
//! `<Model>_in.csv` (where the FMU has inputs), `<Model>_ref.csv`, `ReadMe.md`, `LICENSE.txt`.
//!
//! Each FMU runs alone on inputs recorded from its place in a shipped system (the floor for
//! SeatPlant, Cabin and the seat FMUs, the plant's outputs for the controllers), so that a tool importing one
//! FMU sees it do its work; the references are the Rust master's run of that FMU on those
//! inputs.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use fmi_master::{Experiment, Fmu, InputTable, Instance, Recording, SspArchive};

/// The exporting tool's name and version in the tree.
pub const TOOL: &str = "seat-vibration-fmu";
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Start, stop and step of every reference: 2 s at the controllers' 1 ms sample time keeps
/// each `_ref.csv` well under the rules' 1 MB.
pub const START: f64 = 0.0;
pub const STOP: f64 = 2.0;
pub const STEP: f64 = 1e-3;

/// One FMU of the tree: the system its inputs are recorded from (component, and the system's
/// signal for each input), and the outputs its reference holds.
pub struct Case {
    pub model: &'static str,
    pub system: Option<&'static str>,
    /// `(input, component.variable in the system)`.
    pub inputs: &'static [(&'static str, &'static str)],
    pub outputs: &'static [&'static str],
    pub about: &'static str,
}

pub const CASES: &[Case] = &[
    Case {
        model: "SeatPlant",
        system: Some("passive"),
        inputs: &[("q_s", "floor.q_s"), ("v_s", "floor.v_s")],
        outputs: &["a_1", "v_1", "r", "r_dot", "p_as", "F_base"],
        about: "the passive seat (its defaults: the calibrated passive set) with the 75 kg operator on the EM5 floor of `passive.ssp`",
    },
    Case {
        model: "SeatExcitation",
        system: None,
        inputs: &[],
        outputs: &["q_s", "v_s", "a_s"],
        about: "the ISO 7096 EM5 floor, seed 1, from rest (its defaults)",
    },
    Case {
        model: "SemiActiveController",
        system: Some("semi-active"),
        inputs: &[
            ("r", "seat.r"),
            ("r_dot", "seat.r_dot"),
            ("v_1", "seat.v_1"),
            ("a_1", "seat.a_1"),
            ("seatKind", "seat.seatKind"),
        ],
        outputs: &["u_mr", "F_az"],
        about: "the MR controller (its defaults) on the plant outputs recorded from `semi-active.ssp`",
    },
    Case {
        model: "ActiveController",
        system: Some("active"),
        inputs: &[
            ("r", "seat.r"),
            ("r_dot", "seat.r_dot"),
            ("v_1", "seat.v_1"),
            ("a_1", "seat.a_1"),
            ("p_as", "seat.p_as"),
            ("seatKind", "seat.seatKind"),
        ],
        outputs: &["u_I", "u_E", "F_az", "p_ref"],
        about: "the valve controller (its defaults) on the plant outputs recorded from `active.ssp`",
    },
    Case {
        model: "Cabin",
        system: Some("cabin-passive"),
        inputs: &[
            ("q_f", "floor.q_s"),
            ("v_f", "floor.v_s"),
            ("F_seat", "seat.F_base"),
        ],
        outputs: &["q_s", "v_s", "a_s"],
        about: "the cab (its defaults) on the frame motion and seat force recorded from `cabin-passive.ssp`",
    },
    Case {
        model: "PassiveSeat",
        system: Some("passive"),
        inputs: &[("q_s", "floor.q_s"), ("v_s", "floor.v_s")],
        outputs: &["a_1", "v_1", "r", "r_dot", "p_as", "F_base"],
        about: "the calibrated passive seat (its defaults) with the 75 kg operator on the EM5 floor of `passive.ssp`",
    },
    Case {
        model: "SemiActiveSeat",
        system: Some("semi-active"),
        inputs: &[("q_s", "floor.q_s"), ("v_s", "floor.v_s")],
        outputs: &["a_1", "v_1", "r", "r_dot", "F_base", "u_mr", "F_az"],
        about: "the calibrated semi-active seat and its controller (its defaults) with the 75 kg operator on the EM5 floor of `semi-active.ssp`",
    },
    Case {
        model: "ActiveSeat",
        system: Some("active"),
        inputs: &[("q_s", "floor.q_s"), ("v_s", "floor.v_s")],
        outputs: &["a_1", "v_1", "r", "r_dot", "p_as", "F_base", "u_I", "u_E", "F_az"],
        about: "the calibrated active seat and its controller (its defaults) with the 75 kg operator on the EM5 floor of `active.ssp`",
    },
];

fn csv_text(names: &[&str], time: &[f64], columns: &[&[f64]]) -> String {
    let mut out = format!("time,{}\n", names.join(","));
    for (i, t) in time.iter().enumerate() {
        let _ = write!(out, "{t}");
        for c in columns {
            let _ = write!(out, ",{}", c[i]);
        }
        out.push('\n');
    }
    out
}

fn column<'a>(rec: &'a Recording, name: &str) -> Result<&'a [f64], String> {
    rec.column(name)
        .ok_or_else(|| format!("the recording has no {name}"))
}

/// The inputs of `case` recorded from its system (time, then one column per input).
fn recorded_inputs(fmu_dir: &Path, case: &Case, system: &str) -> Result<String, String> {
    let path = fmu_dir.join(format!("{system}.ssp"));
    let mut ssp = SspArchive::open(&path)
        .and_then(|a| a.instantiate())
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let signals: Vec<&str> = case.inputs.iter().map(|(_, s)| *s).collect();
    let (rec, result) = ssp.system.run_keep(START, STOP, STEP, &signals);
    result.map_err(|e| format!("{system}: {e}"))?;
    let rec = rec.ok_or_else(|| format!("{system}: no recording"))?;
    let columns = signals
        .iter()
        .map(|s| column(&rec, s))
        .collect::<Result<Vec<_>, _>>()?;
    let names: Vec<&str> = case.inputs.iter().map(|(n, _)| *n).collect();
    Ok(csv_text(&names, &rec.time, &columns))
}

/// The FMU run alone by the Rust master on `inputs` (none: its start values).
fn reference(fmu_path: &Path, case: &Case, inputs: Option<&str>) -> Result<String, String> {
    let fmu = Fmu::open(fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))?;
    let mut inst = Instance::new(&fmu, "reference", false).map_err(|e| e.to_string())?;
    let mut exp = Experiment::new(STOP, STEP);
    exp.start = START;
    exp.outputs = case.outputs.iter().map(|s| s.to_string()).collect();
    // As fmpy drives it: the inputs at the start time set in initialization mode, then
    // before each step; no derivatives.
    exp.plain = false;
    exp.input_derivatives = false;
    let table = match inputs {
        Some(text) => InputTable::from_csv(text, &fmu.description).map_err(|e| e.to_string())?,
        None => InputTable::empty(START),
    };
    let (rec, result) = exp.run_table_keep(&mut inst, &table);
    result.map_err(|e| format!("{}: {e}", case.model))?;
    let rec = rec.ok_or_else(|| format!("{}: no recording", case.model))?;
    let columns = case
        .outputs
        .iter()
        .map(|s| column(&rec, s))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(csv_text(case.outputs, &rec.time, &columns))
}

fn read_me(case: &Case) -> String {
    format!(
        "# {model}\n\n{model}.fmu of {TOOL} {VERSION} (FMI 2.0 Co-Simulation, linux64): {about}.\n\n\
         - `{model}_ref.opt`: StartTime {START}, StopTime {STOP}, StepSize {STEP} (the \
         communication step; the controllers sample at 1 ms), RelTol 1e-4.\n\
         {inputs}\
         - `{model}_ref.csv`: {outputs}, from the Rust master (`fmi-master`) running this FMU alone, \
         inputs set in initialization mode and before each step, no input derivatives.\n\n\
         Made by `cargo xtask cross-check`; the model is documented in the FMU \
         (`documentation/index.html`) and in the project's docs/fmus.md.\n",
        model = case.model,
        about = case.about,
        inputs = if case.inputs.is_empty() {
            String::new()
        } else {
            format!(
                "- `{}_in.csv`: {}, recorded from `{}.ssp` at the step.\n",
                case.model,
                case.inputs
                    .iter()
                    .map(|(n, s)| format!("{n} (= {s})"))
                    .collect::<Vec<_>>()
                    .join(", "),
                case.system.unwrap_or("")
            )
        },
        outputs = case.outputs.join(", "),
    )
}

const LICENSE: &str = "These files are licensed under the MIT license or the Apache License, \
Version 2.0, at your option (SPDX: MIT OR Apache-2.0).\n\n\
MIT License\n\n\
Permission is hereby granted, free of charge, to any person obtaining a copy of this software \
and associated documentation files (the \"Software\"), to deal in the Software without \
restriction, including without limitation the rights to use, copy, modify, merge, publish, \
distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the \
Software is furnished to do so, subject to the following conditions:\n\n\
The above copyright notice and this permission notice shall be included in all copies or \
substantial portions of the Software.\n\n\
THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING \
BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND \
NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, \
DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, \
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.\n";

/// The directory of `model` in the tree under `out`.
pub fn model_dir(out: &Path, model: &str) -> PathBuf {
    out.join("fmus/2.0/cs/linux64")
        .join(TOOL)
        .join(VERSION)
        .join(model)
}

/// Writes the tree under `out` from the packaged FMUs and systems in `fmu_dir`; returns the
/// model directories.
pub fn write_tree(fmu_dir: &Path, out: &Path) -> Result<Vec<PathBuf>, String> {
    let mut dirs = Vec::new();
    for case in CASES {
        let dir = model_dir(out, case.model);
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let write = |name: String, text: &str| {
            let p = dir.join(name);
            std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))
        };
        let fmu = fmu_dir.join(format!("{}.fmu", case.model));
        let copy = dir.join(format!("{}.fmu", case.model));
        std::fs::copy(&fmu, &copy).map_err(|e| format!("{}: {e}", fmu.display()))?;
        let inputs = match case.system {
            Some(system) => {
                let text = recorded_inputs(fmu_dir, case, system)?;
                write(format!("{}_in.csv", case.model), &text)?;
                Some(text)
            }
            None => None,
        };
        write(
            format!("{}_ref.csv", case.model),
            &reference(&copy, case, inputs.as_deref())?,
        )?;
        write(
            format!("{}_ref.opt", case.model),
            &format!("StartTime,{START}\nStopTime,{STOP}\nStepSize,{STEP}\nRelTol,1e-4\n"),
        )?;
        write("ReadMe.md".into(), &read_me(case))?;
        write("LICENSE.txt".into(), LICENSE)?;
        dirs.push(dir);
    }
    Ok(dirs)
}
