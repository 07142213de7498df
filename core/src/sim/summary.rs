//! The summary of one run, in the shape of `tumble run --format json` (`docs/cli.md`).

use super::analytic::Analytic;
use super::digest::Digest;
use super::mode::FallMode;
use crate::model::formulation::Sample;
use crate::model::{ModelKind, Root, SolverKind};
use crate::solver::Stats;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Impact {
    pub time_s: f64,
    pub x_m: f64,
    pub speed_m_s: f64,
    pub flight_path_deg: f64,
}

impl Impact {
    pub fn from_sample(s: &Sample) -> Self {
        Self {
            time_s: s.t,
            x_m: s.x,
            speed_m_s: s.world_speed(),
            flight_path_deg: s.world_flight_path().to_degrees(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct End {
    pub time_s: f64,
    pub x_m: f64,
    pub altitude_m: f64,
    pub alpha_deg: f64,
    pub speed_m_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub model: ModelKind,
    /// `None` (JSON `null`) for a formulation that has no root.
    pub root: Option<Root>,
    pub solver: SolverKind,
    pub mode: FallMode,
    pub alpha_acc_max_rad_s2: f64,
    pub analytic: Analytic,
    pub gamma_min_deg: f64,
    pub gamma_max_deg: f64,
    /// Range of the attitude θ = α + γ.
    pub pitch_min_deg: f64,
    pub pitch_max_deg: f64,
    pub impact: Option<Impact>,
    pub end: End,
    pub stats: Stats,
}

impl Summary {
    /// Everything but the mode and analytic parts, which come from their own modules.
    pub fn new(
        settings: (ModelKind, Root, SolverKind),
        mode: FallMode,
        analytic: Analytic,
        digest: &Digest,
        stats: Stats,
    ) -> Self {
        let last = digest.last.unwrap_or_default();
        let nothing = (f64::INFINITY, f64::NEG_INFINITY);
        let (gamma_min, gamma_max) = digest.gamma.get().unwrap_or(nothing);
        let (pitch_min, pitch_max) = digest.pitch.get().unwrap_or(nothing);
        Self {
            model: settings.0,
            root: settings.0.has_root().then_some(settings.1),
            solver: settings.2,
            mode,
            alpha_acc_max_rad_s2: digest.alpha_acc_max,
            analytic,
            gamma_min_deg: gamma_min.to_degrees(),
            gamma_max_deg: gamma_max.to_degrees(),
            pitch_min_deg: pitch_min.to_degrees(),
            pitch_max_deg: pitch_max.to_degrees(),
            impact: digest.impact.as_ref().map(Impact::from_sample),
            end: End {
                time_s: last.t,
                x_m: last.x,
                altitude_m: last.altitude,
                alpha_deg: last.alpha.to_degrees(),
                speed_m_s: last.frame_speed,
            },
            stats,
        }
    }
}
