//! What one sample gives: its drawn values, fall mode, whether it tumbled before impact, the
//! impact itself, and the error of a run that failed (kept, never dropped).

use super::spec::Spec;
use super::stream;
use crate::model::Inputs;
use crate::sim::Keep;
use crate::sim::mode::ModeKind;
use std::sync::atomic::AtomicBool;

#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub sample: u64,
    /// One value per dispersed key, in key order; `None` where the draw failed.
    pub drawn: Vec<Option<f64>>,
    pub mode: Option<ModeKind>,
    pub transition_time_s: Option<f64>,
    pub impact_time_s: Option<f64>,
    pub impact_x_m: Option<f64>,
    pub impact_speed_m_s: Option<f64>,
    pub impact_flight_path_deg: Option<f64>,
    pub impact_energy_j: Option<f64>,
    pub tumbled_before_impact: Option<bool>,
    pub alpha_acc_max_rad_s2: Option<f64>,
    pub error: Option<String>,
    /// Right-hand-side evaluations of the run (not part of the records).
    pub rhs_evals: u64,
}

impl Outcome {
    /// Sample `sample` with its drawn values and every result empty.
    pub fn empty(sample: u64, drawn: Vec<Option<f64>>) -> Self {
        Self {
            sample,
            drawn,
            mode: None,
            transition_time_s: None,
            impact_time_s: None,
            impact_x_m: None,
            impact_speed_m_s: None,
            impact_flight_path_deg: None,
            impact_energy_j: None,
            tumbled_before_impact: None,
            alpha_acc_max_rad_s2: None,
            error: None,
            rhs_evals: 0,
        }
    }

    fn failed(sample: u64, drawn: Vec<Option<f64>>, error: String) -> Self {
        Self {
            error: Some(error),
            ..Self::empty(sample, drawn)
        }
    }

    pub fn landed(&self) -> bool {
        self.error.is_none() && self.impact_time_s.is_some()
    }
}

/// Draws sample `index` and runs it with whatever model its inputs name.
pub fn run_sample(
    spec: &Spec,
    base: &Inputs,
    seed: u64,
    index: u64,
    cancel: &AtomicBool,
) -> Outcome {
    let (drawn, ok) = stream::draw(spec, seed, index);
    if let Err(e) = ok {
        return Outcome::failed(index, drawn, e);
    }
    let inputs = match stream::apply(spec, base, &drawn) {
        Ok(i) => i,
        Err(e) => return Outcome::failed(index, drawn, e),
    };
    let run = match crate::run_keeping(&inputs, cancel, Keep::Events) {
        Ok(r) => r,
        Err(e) => return Outcome::failed(index, drawn, e.to_string()),
    };
    let s = &run.summary;
    let impact = s.impact;
    Outcome {
        sample: index,
        drawn,
        mode: Some(s.mode.kind),
        transition_time_s: s.mode.transition_time_s,
        impact_time_s: impact.map(|i| i.time_s),
        impact_x_m: impact.map(|i| i.x_m),
        impact_speed_m_s: impact.map(|i| i.speed_m_s),
        impact_flight_path_deg: impact.map(|i| i.flight_path_deg),
        impact_energy_j: impact.map(|i| 0.5 * inputs.rocket.mass_kg * i.speed_m_s * i.speed_m_s),
        tumbled_before_impact: run.tumbled_before_impact,
        alpha_acc_max_rad_s2: Some(s.alpha_acc_max_rad_s2),
        error: None,
        rhs_evals: s.stats.rhs_evals,
    }
}
