//! `seatsim cabin`: when does the seat's force on the cab matter? Each seat kind on a light and
//! a heavy cab (the `cabin-<kind>` systems), the ISO 7096 excitation moving the frame, two-way
//! coupled (the seat's F_base fed back to the cab) against one-way (the cab moves as if the
//! seat were not on it: F_seat not connected, no seat load).

use std::path::Path;

use fmi_master::Value;
use seat_physics::plant::default_carried_mass;
use seat_physics::Cab;

use crate::experiments::{parallel_map, settled_from, Settings};
use crate::{Error, Kind, Result};

/// The cabs of the study [kg], mounts tuned to [`MOUNT`] with SeatPlant's default load.
pub const CABS: [f64; 2] = [300.0, 1500.0];
/// Mount natural frequency [Hz] and damping ratio (the Cabin FMU's defaults).
pub const MOUNT: (f64, f64) = (10.0, 0.15);
pub const MASSES: [f64; 2] = [55.0, 98.0];

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Coupled {
    /// TFE_z from the frame and from the cab floor to the seat.
    pub tfe_frame: f64,
    pub tfe_floor: f64,
    pub s_tz_mm: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Row {
    pub kind: Kind,
    pub cab_mass: f64,
    pub body_mass: f64,
    pub two_way: Coupled,
    pub one_way: Coupled,
}

/// One run of `kind` on a cab of `cab_mass`, two-way or one-way.
pub fn run(
    kind: Kind,
    cab_mass: f64,
    body_mass: f64,
    class: i32,
    two_way: bool,
    s: &Settings,
) -> Result<Coupled> {
    let path = s.fmu_dir.join(format!("cabin-{kind}.ssp"));
    let mut ssp = s.instantiate(&path)?;
    let sys = &mut ssp.system;
    let cab = Cab::tuned(cab_mass, default_carried_mass(75.0), MOUNT.0, MOUNT.1);
    let load = if two_way {
        default_carried_mass(body_mass)
    } else {
        0.0
    };
    for (c, n, v) in [
        ("floor", "spectralClass", Value::Integer(class)),
        ("floor", "seed", Value::Integer(s.seed)),
        ("seat", "bodyMass", Value::Real(body_mass)),
        ("cab", "m_c", Value::Real(cab.m_c)),
        ("cab", "k_m", Value::Real(cab.k_m)),
        ("cab", "d_m", Value::Real(cab.d_m)),
        ("cab", "m_seat", Value::Real(load)),
    ] {
        sys.parameter(c, n, v)?;
    }
    for (c, n, v) in s.overrides_for(kind) {
        crate::experiments::apply_override(sys, c, n, v)?;
    }
    if !two_way {
        sys.disconnect("cab.F_seat")?;
    }
    let rec = sys
        .run(
            0.0,
            s.duration,
            s.step,
            &["floor.a_s", "cab.a_s", "seat.a_1", "seat.r"],
        )
        .map_err(|error| Error::Run {
            what: format!("cabin-{kind}, {cab_mass} kg cab, {body_mass} kg"),
            error,
        })?;
    let i0 = settled_from(&rec, s.settle);
    let col = |n: &str| &rec.column(n).expect("recorded")[i0..];
    Ok(Coupled {
        tfe_frame: seat_criteria::tfe(col("seat.a_1"), col("floor.a_s")),
        tfe_floor: seat_criteria::tfe(col("seat.a_1"), col("cab.a_s")),
        s_tz_mm: 1e3 * seat_criteria::s_tz(col("seat.r")),
    })
}

/// Every kind x cab x operator, both couplings, EM `class`.
pub fn study(s: &Settings, class: i32, threads: usize) -> Result<Vec<Row>> {
    let mut cases = vec![];
    for kind in Kind::ALL {
        for cab in CABS {
            for mass in MASSES {
                for two_way in [true, false] {
                    cases.push((kind, cab, mass, two_way));
                }
            }
        }
    }
    let results = parallel_map(
        &cases,
        threads,
        &|&(kind, cab, mass, two_way)| run(kind, cab, mass, class, two_way, s),
        &|_| {},
    )?;
    Ok(results
        .chunks(2)
        .zip(cases.chunks(2))
        .map(|(r, c)| Row {
            kind: c[0].0,
            cab_mass: c[0].1,
            body_mass: c[0].2,
            two_way: r[0],
            one_way: r[1],
        })
        .collect())
}

fn pct(a: f64, b: f64) -> String {
    format!("{:+.1} %", 100.0 * (a / b - 1.0))
}

pub fn markdown(rows: &[Row], class: i32) -> String {
    let mut md = String::from(
        "| seat | cab [kg] | operator [kg] | TFE_z frame, two-way | one-way | effect | TFE_z \
         floor, two-way | one-way | effect | s_tz two-way [mm] | one-way |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        md.push_str(&format!(
            "| {} | {:.0} | {:.0} | {:.3} | {:.3} | {} | {:.3} | {:.3} | {} | {:.1} | {:.1} |\n",
            r.kind,
            r.cab_mass,
            r.body_mass,
            r.two_way.tfe_frame,
            r.one_way.tfe_frame,
            pct(r.two_way.tfe_frame, r.one_way.tfe_frame),
            r.two_way.tfe_floor,
            r.one_way.tfe_floor,
            pct(r.two_way.tfe_floor, r.one_way.tfe_floor),
            r.two_way.s_tz_mm,
            r.one_way.s_tz_mm
        ));
    }
    md.push_str(&format!(
        "\nEM{class} moving the frame; cab mounts {} Hz, damping ratio {} with a 75 kg seat load. \
         effect: two-way over one-way (one-way: the seat's force not fed back to the cab).\n",
        MOUNT.0, MOUNT.1
    ));
    md
}

pub fn write(dir: &Path, rows: &[Row], class: i32) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let md = dir.join("cabin.md");
    std::fs::write(&md, markdown(rows, class)).map_err(|e| Error::io(&md, e))?;
    let path = dir.join("cabin.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| Error::csv(&path, e))?;
    w.write_record([
        "seat",
        "cab_kg",
        "operator_kg",
        "tfe_frame_two_way",
        "tfe_frame_one_way",
        "tfe_floor_two_way",
        "tfe_floor_one_way",
        "s_tz_two_way_mm",
        "s_tz_one_way_mm",
    ])
    .map_err(|e| Error::csv(&path, e))?;
    for r in rows {
        w.write_record([
            r.kind.to_string(),
            format!("{}", r.cab_mass),
            format!("{}", r.body_mass),
            format!("{:.5}", r.two_way.tfe_frame),
            format!("{:.5}", r.one_way.tfe_frame),
            format!("{:.5}", r.two_way.tfe_floor),
            format!("{:.5}", r.one_way.tfe_floor),
            format!("{:.2}", r.two_way.s_tz_mm),
            format!("{:.2}", r.one_way.s_tz_mm),
        ])
        .map_err(|e| Error::csv(&path, e))?;
    }
    w.flush().map_err(|e| Error::io(&path, e))
}
