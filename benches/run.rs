//! One 200-s run of each Ariane preset with each integrator at rtol 1e-8 (the target:
//! ≤ 100 µs per Ariane 5 run with the default integrator on one core); the Ariane 5 FRM case
//! to the ground in `planar` against `reduced` (the target: planar at most twice reduced);
//! and light debris, whose pitch dynamics are fast low down, with each integrator. Each
//! case prints its cost (steps, RHS evaluations) once before it is timed.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::sync::atomic::AtomicBool;
use tumble_core::model::SolverKind;
use tumble_core::preset;

fn runs(c: &mut Criterion) {
    let cancel = AtomicBool::new(false);
    for name in ["ariane5-frm", "ariane5-om"] {
        for solver in [SolverKind::Dopri5, SolverKind::Rosenbrock23] {
            let mut inputs = preset::load(name).expect("shipped preset");
            inputs.run.solver = solver;
            inputs.run.rtol = 1e-8;
            let id = format!(
                "{name}/{}",
                preset::fields::display(&inputs, "run.solver").unwrap_or_default()
            );
            c.bench_function(&id, |b| {
                b.iter(|| tumble_core::run(black_box(&inputs), &cancel).expect("preset runs"))
            });
        }
    }
}

/// Inputs from a shipped preset with `--set`-style overrides.
fn case(name: &str, sets: &[(&str, &str)]) -> tumble_core::model::Inputs {
    let mut inputs = preset::load(name).expect("shipped preset");
    for (key, value) in sets {
        preset::fields::set(&mut inputs, key, value).expect("valid override");
    }
    inputs
}

fn to_the_ground(c: &mut Criterion) {
    let cancel = AtomicBool::new(false);
    let ground = [("run.stop_at_ground", "true"), ("run.rtol", "1e-8")];
    let debris_low = [("rocket.mass_kg", "2000"), ("run.duration_s", "600")];
    let mut cases = vec![
        ("ground/ariane5-frm/reduced", case("ariane5-frm", &ground)),
        (
            "ground/ariane5-frm/planar",
            case("ariane5-frm-planar", &ground),
        ),
    ];
    for solver in ["dopri5", "rosenbrock23"] {
        let s = [("run.solver", solver)];
        cases.push((
            if solver == "dopri5" {
                "debris-65km/dopri5"
            } else {
                "debris-65km/rosenbrock23"
            },
            case("light-debris-65km", &s),
        ));
        let mut low = debris_low.to_vec();
        low.push(("run.solver", solver));
        cases.push((
            if solver == "dopri5" {
                "debris-2km/dopri5"
            } else {
                "debris-2km/rosenbrock23"
            },
            case("ariane5-frm-planar", &low),
        ));
    }
    for (id, inputs) in &cases {
        let run = tumble_core::run(inputs, &cancel).expect("case runs");
        let s = run.summary.stats;
        eprintln!(
            "{id}: {} steps ({} rejected), {} RHS evaluations, t_end {:.1} s",
            s.steps_accepted, s.steps_rejected, s.rhs_evals, run.summary.end.time_s
        );
        c.bench_function(id, |b| {
            b.iter(|| tumble_core::run(black_box(inputs), &cancel).expect("case runs"))
        });
    }
}

criterion_group!(benches, runs, to_the_ground);
criterion_main!(benches);
