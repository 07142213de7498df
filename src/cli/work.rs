//! The bound on a sweep's or map's work: estimated before any run, refused above the bound
//! unless `--yes`.

use super::CliError;
use tumble_core::model::Inputs;
use tumble_core::sweep::work::{
    MAX_STEPS, STEPS_PER_CORE_SECOND, Work, duration_words, may_be_large,
};

/// Refuses `jobs` when their expected work is above the bound and `yes` was not given. The
/// estimate probes a few runs, so it is only made where the bound could be passed at all.
pub fn check(what: &str, jobs: &[Inputs], yes: bool) -> Result<(), CliError> {
    if yes || !may_be_large(jobs.len()) {
        return Ok(());
    }
    let work = Work::of(jobs);
    if !work.is_large() {
        return Ok(());
    }
    let cores = rayon::current_num_threads();
    Err(CliError::Usage(format!(
        "{what}: {} runs of about {:.1e} solver steps in all would take about {} on {cores} \
         cores; at most {:.1e} steps (about {} on one core) start without --yes",
        work.runs,
        work.steps,
        duration_words(work.seconds(cores)),
        MAX_STEPS,
        duration_words(MAX_STEPS / STEPS_PER_CORE_SECOND),
    )))
}
