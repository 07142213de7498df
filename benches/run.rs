//! One 200-s run of each shipped preset with each integrator at rtol 1e-8 (the target:
//! ≤ 100 µs per Ariane 5 run with the default integrator on one core).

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

criterion_group!(benches, runs);
criterion_main!(benches);
