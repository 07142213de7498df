//! Fall-mode analysis (docs/model.md, "Fall modes"): does the body oscillate, tumble, or change between them?

use crate::model::formulation::Sample;
use serde::Serialize;
use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum ModeKind {
    #[serde(rename = "OM")]
    Oscillatory,
    #[serde(rename = "FRM")]
    FullRevolution,
    #[serde(rename = "FRM->OM")]
    FrmToOm,
    #[serde(rename = "OM->FRM")]
    OmToFrm,
    #[serde(rename = "undetermined")]
    Undetermined,
}

impl ModeKind {
    pub fn label(self) -> &'static str {
        match self {
            ModeKind::Oscillatory => "OM",
            ModeKind::FullRevolution => "FRM",
            ModeKind::FrmToOm => "FRM->OM",
            ModeKind::OmToFrm => "OM->FRM",
            ModeKind::Undetermined => "undetermined",
        }
    }

    /// Whether the run ends oscillating (so period, centre and amplitude apply).
    pub fn ends_oscillating(self) -> bool {
        matches!(self, ModeKind::Oscillatory | ModeKind::FrmToOm)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FallMode {
    pub kind: ModeKind,
    pub period_s: Option<f64>,
    pub centre_deg: Option<f64>,
    pub amplitude_deg: Option<f64>,
    pub alpha_rate_min_rad_s: Option<f64>,
    pub alpha_rate_max_rad_s: Option<f64>,
    pub transition_time_s: Option<f64>,
}

/// Wraps an angle in degrees to [−180°, 180°).
pub fn wrap_deg(a: f64) -> f64 {
    (a + 180.0).rem_euclid(360.0) - 180.0
}

fn range(samples: &[Sample], value: impl Fn(&Sample) -> f64) -> Option<(f64, f64)> {
    samples.iter().map(value).fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

/// Classifies the run from its time series (sorted by t) and the indices in it of the turning
/// points, the zeros of α̇ after t = 0.
pub fn analyse(samples: &[Sample], turning: &[usize]) -> FallMode {
    let mut mode = FallMode {
        kind: ModeKind::Undetermined,
        period_s: None,
        centre_deg: None,
        amplitude_deg: None,
        alpha_rate_min_rad_s: None,
        alpha_rate_max_rad_s: None,
        transition_time_s: None,
    };
    let (Some(first), Some(last)) = (samples.first(), samples.last()) else {
        return mode;
    };
    let rate_range = |part: &[Sample], mode: &mut FallMode| {
        if let Some((lo, hi)) = range(part, |s| s.alpha_rate) {
            mode.alpha_rate_min_rad_s = Some(lo);
            mode.alpha_rate_max_rad_s = Some(hi);
        }
    };
    let (Some(&i1), Some(&i_n)) = (turning.first(), turning.last()) else {
        if (last.alpha - first.alpha).abs() >= PI {
            mode.kind = ModeKind::FullRevolution;
            rate_range(samples, &mut mode);
        }
        return mode;
    };
    let n = turning.len();
    let head = (samples[i1].alpha - first.alpha).abs();
    let tail = (last.alpha - samples[i_n].alpha).abs();

    if tail >= PI {
        mode.kind = ModeKind::OmToFrm;
        mode.transition_time_s = Some(samples[i_n].t);
        rate_range(&samples[i_n..], &mut mode);
        return mode;
    }
    if n < 2 {
        return mode;
    }
    mode.kind = if head >= PI {
        mode.transition_time_s = Some(samples[i1].t);
        ModeKind::FrmToOm
    } else {
        ModeKind::Oscillatory
    };
    let oscillating = &samples[i1..=i_n];
    mode.period_s = Some(2.0 * (samples[i_n].t - samples[i1].t) / (n - 1) as f64);
    if let Some((lo, hi)) = range(oscillating, |s| s.alpha) {
        mode.centre_deg = Some(wrap_deg((0.5 * (lo + hi)).to_degrees()));
        mode.amplitude_deg = Some((0.5 * (hi - lo)).to_degrees());
    }
    rate_range(oscillating, &mut mode);
    mode
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(alpha: impl Fn(f64) -> f64, rate: impl Fn(f64) -> f64, t_end: f64) -> Vec<Sample> {
        (0..=(t_end as usize * 10))
            .map(|k| {
                let t = k as f64 / 10.0;
                Sample {
                    t,
                    alpha: alpha(t),
                    alpha_rate: rate(t),
                    ..Sample::default()
                }
            })
            .collect()
    }

    fn turning_points(s: &[Sample]) -> Vec<usize> {
        (1..s.len())
            .filter(|&i| s[i - 1].alpha_rate * s[i].alpha_rate < 0.0)
            .collect()
    }

    #[test]
    fn harmonic_oscillation_is_om_with_its_period_and_amplitude() {
        let w = 2.0 * PI / 50.0;
        let s = series(|t| 0.3 * (w * t).sin(), |t| 0.3 * w * (w * t).cos(), 200.0);
        let m = analyse(&s, &turning_points(&s));
        assert_eq!(m.kind, ModeKind::Oscillatory);
        assert!((m.period_s.unwrap() - 50.0).abs() < 0.2, "{m:?}");
        assert!((m.amplitude_deg.unwrap() - 0.3f64.to_degrees()).abs() < 0.01);
        assert!(m.centre_deg.unwrap().abs() < 0.01);
    }

    #[test]
    fn steady_rotation_is_frm_and_short_sweep_is_undetermined() {
        let s = series(|t| 0.05 * t, |_| 0.05, 200.0);
        let m = analyse(&s, &[]);
        assert_eq!(m.kind, ModeKind::FullRevolution);
        assert_eq!(m.alpha_rate_min_rad_s, Some(0.05));
        let s = series(|t| 0.001 * t, |_| 0.001, 200.0);
        assert_eq!(analyse(&s, &[]).kind, ModeKind::Undetermined);
    }

    #[test]
    fn tumbling_then_captured_is_frm_to_om() {
        // Rotates 2π in 50 s, then oscillates with period 40 s about 2π.
        let w = 2.0 * PI / 40.0;
        let alpha = |t: f64| {
            if t < 50.0 {
                0.04 * PI * t + 0.0
            } else {
                2.0 * PI + 0.2 * (w * (t - 50.0)).sin()
            }
        };
        let rate = |t: f64| {
            if t < 50.0 {
                0.04 * PI
            } else {
                0.2 * w * (w * (t - 50.0)).cos()
            }
        };
        let s = series(alpha, rate, 200.0);
        let m = analyse(&s, &turning_points(&s));
        assert_eq!(m.kind, ModeKind::FrmToOm);
        assert!((m.transition_time_s.unwrap() - 60.0).abs() < 0.2, "{m:?}");
        assert!((m.period_s.unwrap() - 40.0).abs() < 0.3);
        assert!(m.centre_deg.unwrap().abs() < 0.1, "centre wraps 360° to 0°");
    }

    #[test]
    fn oscillation_that_breaks_into_tumbling_is_om_to_frm() {
        let w = 2.0 * PI / 40.0;
        let alpha = |t: f64| {
            if t < 100.0 {
                0.2 * (w * t).sin()
            } else {
                0.05 * (t - 100.0)
            }
        };
        let rate = |t: f64| {
            if t < 100.0 {
                0.2 * w * (w * t).cos()
            } else {
                0.05
            }
        };
        let s = series(alpha, rate, 200.0);
        let m = analyse(&s, &turning_points(&s));
        assert_eq!(m.kind, ModeKind::OmToFrm);
        assert_eq!(m.alpha_rate_max_rad_s, Some(0.05));
    }

    #[test]
    fn centre_is_wrapped_to_half_open_interval() {
        assert_eq!(wrap_deg(180.0), -180.0);
        assert_eq!(wrap_deg(-180.0), -180.0);
        assert!((wrap_deg(359.0) + 1.0).abs() < 1e-12);
    }
}
