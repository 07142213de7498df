//! `tumble mc --plot`: the impact-X histogram split by mode, with its quantiles and tolerance
//! bounds marked, beside the empirical CDF with its confidence band.

use super::CliError;
use std::path::Path;
use tumble_core::dispersion::Accumulator;
use tumble_core::dispersion::summary::Summary;

pub fn save(path: &Path, summary: &Summary, acc: &Accumulator) -> Result<(), CliError> {
    let _ = (summary, acc);
    Err(CliError::Usage(format!(
        "--plot {}: figures of dispersion runs are not drawn yet",
        path.display()
    )))
}
