//! `SeatExcitation`: ISO 7096 cabin-floor motion of input spectral class EM1-EM9 (docs/model.md 4,
//! 7), from the `floor-excitation` generator. Its outputs are a function of time, class, seed
//! and gain only, whatever communication steps the master takes.

use floor_excitation::{FloorSample, Generator, GeneratorState, CLASSES};
use fmu_src::{DefaultExperiment, Model, ModelError, ModelInfo, Store, Variable, Vr};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::{Variable, Vr};

    const KNOWN: &[Vr] = &[spectralClass, seed, gain, fadeIn];
    const NONE: &[Vr] = &[];

    fmu_src::variables! {
        q_s = Variable::real_output("Floor displacement").unit("m").range(-1.0, 1.0).depends_on(NONE).initially_depends_on(KNOWN);
        v_s = Variable::real_output("Floor velocity").unit("m/s").range(-10.0, 10.0).depends_on(NONE).initially_depends_on(KNOWN);
        a_s = Variable::real_output("Floor acceleration").unit("m/s2").range(-1000.0, 1000.0).depends_on(NONE).initially_depends_on(KNOWN);
        spectralClass = Variable::integer_parameter(5, "ISO 7096 input spectral class: 1..9 for EM1..EM9").range(1.0, 9.0);
        seed = Variable::integer_parameter(1, "Seed of the random source; the same seed gives the same signal everywhere");
        gain = Variable::real_parameter(1.0, "Amplitude factor on the class's signal (PSD scales with its square)").range(0.0, 100.0);
        fadeIn = Variable::real_parameter(1.0, "The signal fades in from rest over this time after the start time (a smooth quintic ramp; 0: none)").unit("s").range(0.0, 100.0);
        a_P = Variable::real_calculated_parameter("The class's unweighted rms acceleration a_P* in its band, times gain").unit("m/s2").initially_depends_on(&[spectralClass, gain]);
    }
}

use vars as v;

/// The paragraphs of documentation/index.html above its generated variable table (trimmed:
/// the file ends with a newline, the page has none there).
const DOCUMENTATION: &str = include_str!("../doc/index-intro.html").trim_ascii_end();

/// The latest start time and the longest step [s]: the generator replays its source sample by
/// sample (500 per second, about 70 ns each), so both bound the work of one call (about 40 ms,
/// well below a second even on a loaded machine).
pub const MAX_TIME: f64 = 1e3;

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Saved", into = "Saved")]
pub struct SeatExcitation {
    generator: Option<Generator>,
    /// The time of the current outputs.
    t: f64,
    /// The start time and the fade-in duration.
    start: f64,
    fade_in: f64,
}

/// What the FMU state stores: the generator's position, from which it is rebuilt exactly.
#[derive(Serialize, Deserialize)]
struct Saved(Option<GeneratorState>, f64, f64, f64);

impl From<SeatExcitation> for Saved {
    fn from(m: SeatExcitation) -> Saved {
        Saved(m.generator.map(|g| g.state()), m.t, m.start, m.fade_in)
    }
}

impl TryFrom<Saved> for SeatExcitation {
    type Error = String;
    fn try_from(s: Saved) -> Result<Self, String> {
        let Saved(g, t, start, fade_in) = &s;
        let times = [*t, *start, *fade_in];
        if !(times.iter().all(|x| x.is_finite())
            && (0.0..=MAX_TIME).contains(start)
            && *t >= *start
            && *t - *start <= 1e9
            && (0.0..=100.0).contains(fade_in))
        {
            return Err(format!("times {times:?} out of range"));
        }
        if let Some(g) = g {
            // The source sample of time t, within one sample.
            let k_t = t * floor_excitation::SAMPLE_RATE;
            let finite = g.x.iter().chain([&g.u_k, &g.u_next]).all(|x| x.is_finite());
            if !finite || (g.k as f64 - k_t).abs() > 2.0 || !(g.gain.is_finite() && g.gain >= 0.0) {
                return Err("the generator's position does not fit the time".into());
            }
        }
        Ok(SeatExcitation {
            generator: s.0.as_ref().map(Generator::from_state).transpose()?,
            t: s.1,
            start: s.2,
            fade_in: s.3,
        })
    }
}

impl SeatExcitation {
    /// The floor at `t`, with the jerk only if asked for (a step does not need it).
    fn sample(&mut self, t: f64, jerk: bool) -> Result<FloorSample, ModelError> {
        let g = self
            .generator
            .as_mut()
            .ok_or("the excitation was not initialized")?;
        let s = if jerk { g.sample(t)? } else { g.motion(t)? };
        Ok(s.faded_in(t - self.start, self.fade_in))
    }

    fn write(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        let s = self.sample(t, false)?;
        store.set_real(v::q_s, s.q);
        store.set_real(v::v_s, s.v);
        store.set_real(v::a_s, s.a);
        self.t = t;
        Ok(())
    }
}

impl Model for SeatExcitation {
    const LIMIT_HINT: &'static str = "a gain too large for a cabin floor";

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "SeatExcitation",
        model_name: "SeatExcitation",
        description: "ISO 7096 cabin-floor vibration, input spectral classes EM1-EM9",
        author: "seat-vibration-fmu contributors",
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: DOCUMENTATION,
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 1e-3,
        },
    };

    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    // The signal starts at t = 0, and the generator replays its source sample by sample.
    const START_TIMES: (f64, f64) = (0.0, MAX_TIME);
    const MAX_STEP: f64 = MAX_TIME;

    fn variables() -> &'static [Variable] {
        v::VARIABLES
    }

    fn new(_: &Store) -> Self {
        SeatExcitation {
            generator: None,
            t: 0.0,
            start: 0.0,
            fade_in: 0.0,
        }
    }

    fn validate_state(&self, store: &Store) -> Result<(), String> {
        match self.generator.as_ref().map(|g| g.state()) {
            Some(g)
                if g.class != store.integer(v::spectralClass)
                    || g.seed != store.integer(v::seed) as u32 as u64
                    || g.gain != store.real(v::gain) =>
            {
                Err("the generator does not match spectralClass, seed and gain".into())
            }
            _ if self.fade_in != store.real(v::fadeIn) && self.generator.is_some() => {
                Err("the fade-in does not match fadeIn".into())
            }
            _ => Ok(()),
        }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        let class = store.integer(v::spectralClass);
        let gain = store.real(v::gain);
        // The Integer seed's 32 bits, so negative seeds are distinct seeds too.
        let seed = store.integer(v::seed) as u32 as u64;
        let g = Generator::new(class, seed, gain).map_err(|e| format!("spectralClass: {e}"))?;
        store.set_real(v::a_P, gain * CLASSES[(class - 1) as usize].a_p);
        self.generator = Some(g);
        self.start = start_time;
        self.fade_in = store.real(v::fadeIn);
        self.write(store, start_time)
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        self.write(store, t + h)
    }

    /// dq_s/dt = v_s, dv_s/dt = a_s, da_s/dt = the jerk: exact, from the same state.
    fn output_derivative(&mut self, store: &Store, vr: Vr, _order: u32) -> Result<f64, ModelError> {
        match vr {
            v::q_s => Ok(store.real(v::v_s)),
            v::v_s => Ok(store.real(v::a_s)),
            _ => Ok(self.sample(self.t, true)?.j),
        }
    }
}

// The FMI functions, in the FMU's binary only: a composite FMU that links this model (the
// seat FMUs) exports its own, and two definitions of one symbol do not link.
#[cfg(feature = "export")]
fmu_src::export_fmi!(crate::SeatExcitation);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmu_src::check_table(SeatExcitation::variables()).unwrap();
    }
}
