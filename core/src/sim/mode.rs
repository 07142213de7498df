//! Fall-mode analysis (docs/model.md, "Fall modes"): does the body oscillate, tumble, or change between them?

use super::digest::{Digest, Stretch};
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

/// Classifies the run from the digest of its points.
pub fn analyse(digest: &Digest) -> FallMode {
    let mut mode = FallMode {
        kind: ModeKind::Undetermined,
        period_s: None,
        centre_deg: None,
        amplitude_deg: None,
        alpha_rate_min_rad_s: None,
        alpha_rate_max_rad_s: None,
        transition_time_s: None,
    };
    let (Some(first), Some(last)) = (digest.first, digest.last) else {
        return mode;
    };
    let rate_range = |part: Stretch, mode: &mut FallMode| {
        if let Some((lo, hi)) = part.alpha_rate.get() {
            mode.alpha_rate_min_rad_s = Some(lo);
            mode.alpha_rate_max_rad_s = Some(hi);
        }
    };
    let turning = &digest.turning;
    let n = turning.len();
    let Some(tp_n) = turning.last() else {
        if (last.alpha - first.alpha).abs() >= PI {
            mode.kind = ModeKind::FullRevolution;
            rate_range(digest.between(0, 1), &mut mode);
        }
        return mode;
    };
    let tail = (last.alpha - tp_n.alpha).abs();

    if tail >= PI {
        mode.kind = ModeKind::OmToFrm;
        mode.transition_time_s = Some(tp_n.t);
        rate_range(digest.between(n, n + 1), &mut mode);
        return mode;
    }
    // Rule 3: the last stretch between turning points (t₀ = 0 included) that swept half a
    // turn or more ends the tumble; the body oscillates only after it.
    let at = |k: usize| {
        if k == 0 {
            first.alpha
        } else {
            turning[k - 1].alpha
        }
    };
    let tumbled_until = (1..=n).rev().find(|&k| (at(k) - at(k - 1)).abs() >= PI);
    let j = tumbled_until.unwrap_or(1);
    if n < j + 1 {
        return mode;
    }
    let tp_j = turning[j - 1];
    mode.kind = if tumbled_until.is_some() {
        mode.transition_time_s = Some(tp_j.t);
        ModeKind::FrmToOm
    } else {
        ModeKind::Oscillatory
    };
    // From turning point j to turning point n: marks j to n.
    let oscillating = digest.between(j, n);
    mode.period_s = Some(2.0 * (tp_n.t - tp_j.t) / (n - j) as f64);
    if let Some((lo, hi)) = oscillating.alpha.get() {
        mode.centre_deg = Some(wrap_deg((0.5 * (lo + hi)).to_degrees()));
        mode.amplitude_deg = Some((0.5 * (hi - lo)).to_degrees());
    }
    rate_range(oscillating, &mut mode);
    mode
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::formulation::Sample;

    fn analyse(samples: &[Sample], turning: &[usize]) -> FallMode {
        super::analyse(&Digest::of_series(samples, turning))
    }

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

    /// A tumble between two turning points (light debris from high altitude) ends the
    /// tumbling part there: FRM→OM from that turning point, not an OM of hundreds of degrees.
    #[test]
    fn a_tumble_between_two_turning_points_is_frm_to_om() {
        let w = 2.0 * PI / 20.0;
        // Oscillates 0.2 rad for 30 s, turns 2π over 40 s, oscillates again.
        // A phase keeps the turning points off the sampling grid.
        let phase = 0.3;
        let a1 = move |t: f64| 0.2 * (w * t + phase).sin();
        let alpha = move |t: f64| {
            if t < 30.0 {
                a1(t)
            } else if t < 70.0 {
                let u = (t - 30.0) / 40.0;
                a1(30.0) + 2.0 * PI * (u * u * (3.0 - 2.0 * u))
            } else {
                a1(30.0) + 2.0 * PI + a1(t - 70.0) - a1(0.0)
            }
        };
        let rate = |t: f64| {
            let h = 1e-4;
            (alpha(t + h) - alpha(t - h)) / (2.0 * h)
        };
        let s = series(alpha, rate, 200.0);
        let turning = turning_points(&s);
        let m = analyse(&s, &turning);
        assert_eq!(m.kind, ModeKind::FrmToOm, "{m:?}");
        let t_j = m.transition_time_s.unwrap();
        assert!(
            t_j > 70.0 && t_j < 80.0,
            "changes at the first turning point after the tumble: {t_j}"
        );
        assert!(m.amplitude_deg.unwrap() < 12.0, "{m:?}");
        assert!((m.period_s.unwrap() - 20.0).abs() < 0.5, "{m:?}");
    }

    /// Rule 3 with fewer than two turning points after the tumble: undetermined.
    #[test]
    fn a_tumble_with_one_turning_point_after_it_is_undetermined() {
        let w = 2.0 * PI / 20.0;
        let a1 = move |t: f64| 0.2 * (w * t + 0.3).sin();
        // Oscillates, tumbles from 30 s to 70 s, then turns back once by 0.1 rad and rests.
        let alpha = move |t: f64| {
            if t < 30.0 {
                a1(t)
            } else if t < 70.0 {
                let u = (t - 30.0) / 40.0;
                a1(30.0) + 2.0 * PI * (u * u * (3.0 - 2.0 * u))
            } else {
                let u = ((t - 70.0) / 20.33).min(1.0);
                a1(30.0) + 2.0 * PI + 0.1 * (u * PI).sin()
            }
        };
        let rate = |t: f64| {
            let h = 1e-4;
            (alpha(t + h) - alpha(t - h)) / (2.0 * h)
        };
        let s = series(alpha, rate, 120.3);
        let m = analyse(&s, &turning_points(&s));
        assert_eq!(m.kind, ModeKind::Undetermined, "{m:?}");
    }

    #[test]
    fn centre_is_wrapped_to_half_open_interval() {
        assert_eq!(wrap_deg(180.0), -180.0);
        assert_eq!(wrap_deg(-180.0), -180.0);
        assert!((wrap_deg(359.0) + 1.0).abs() < 1e-12);
    }
}
