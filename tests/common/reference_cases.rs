//! The reference cases of docs/model.md, "Reference cases", as its "this model" column gives
//! them: Ariane 5 (the `ariane5-frm` preset with α₀ and α̇₀ set), root `plus`, `reduced`,
//! 200 s past the ground. Each test that checks them brings its own tolerances.

use tumble_core::model::Inputs;
use tumble_core::sim::mode::ModeKind;

/// What the table says of one case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Expect {
    /// A final oscillation: period (s), centre (deg) and amplitude (deg).
    Om {
        period_s: f64,
        centre_deg: f64,
        amplitude_deg: f64,
    },
    /// A final tumble, with its α̇ range (rad/s) where the table gives one.
    Frm { rates_rad_s: Option<(f64, f64)> },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    pub alpha_deg: f64,
    pub rate_deg_s: f64,
    pub expect: Expect,
}

impl Case {
    pub fn kind(&self) -> ModeKind {
        match self.expect {
            Expect::Om { .. } => ModeKind::Oscillatory,
            Expect::Frm { .. } => ModeKind::FullRevolution,
        }
    }

    /// The `ariane5-frm` preset at this case's α₀ and α̇₀, then the `more` overrides.
    pub fn inputs(&self, more: &[(&str, &str)]) -> Inputs {
        let (alpha, rate) = (self.alpha_deg.to_string(), self.rate_deg_s.to_string());
        let mut sets = vec![
            ("initial.alpha_deg", alpha.as_str()),
            ("initial.alpha_rate_deg_s", rate.as_str()),
        ];
        sets.extend_from_slice(more);
        super::preset_with("ariane5-frm", &sets)
    }

    pub fn label(&self) -> String {
        format!("α₀ = {}°, α̇₀ = {}°/s", self.alpha_deg, self.rate_deg_s)
    }
}

const fn om(
    alpha_deg: f64,
    rate_deg_s: f64,
    period_s: f64,
    centre_deg: f64,
    amplitude_deg: f64,
) -> Case {
    Case {
        alpha_deg,
        rate_deg_s,
        expect: Expect::Om {
            period_s,
            centre_deg,
            amplitude_deg,
        },
    }
}

const fn frm(alpha_deg: f64, rate_deg_s: f64, rates_rad_s: Option<(f64, f64)>) -> Case {
    Case {
        alpha_deg,
        rate_deg_s,
        expect: Expect::Frm { rates_rad_s },
    }
}

pub const CASES: [Case; 11] = [
    frm(85.0, 1.0, Some((0.014, 0.119))),
    frm(82.0, 1.0, None),
    om(80.0, 1.0, 138.0, 0.0, 85.0),
    om(65.0, 1.0, 83.0, 0.0, 67.0),
    om(45.0, 1.0, 66.0, 0.0, 46.0),
    om(5.0, 1.0, 56.0, 0.0, 10.1),
    om(-115.0, 1.0, 83.0, -180.0, 67.0),
    om(85.0, 0.0, 129.0, 0.0, 85.0),
    frm(85.0, -1.0, Some((-0.112, -0.014))),
    om(5.0, 4.0, 63.0, 0.0, 38.0),
    frm(5.0, 8.0, None),
];
