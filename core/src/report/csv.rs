//! The time series as CSV, with the units in the column names.

use crate::model::formulation::Sample;
use std::fmt::Write;

pub const CSV_HEADER: &str =
    "t_s,alpha_deg,alpha_rate_deg_s,alpha_acc_rad_s2,speed_m_s,gamma_deg,x_m,altitude_m";

pub fn time_series_csv(samples: &[Sample]) -> String {
    let mut out = String::with_capacity(80 * (samples.len() + 1));
    out.push_str(CSV_HEADER);
    out.push('\n');
    for s in samples {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{}",
            s.t,
            s.alpha.to_degrees(),
            s.alpha_rate.to_degrees(),
            s.alpha_acc,
            s.frame_speed,
            s.gamma.to_degrees(),
            s.x,
            s.altitude
        );
    }
    out
}
