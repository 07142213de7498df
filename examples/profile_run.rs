//! Runs a shipped preset many times, for profilers: `cargo run --release --example profile_run -- ariane5-om 2000`.

use std::sync::atomic::AtomicBool;

fn main() {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "ariane5-frm".into());
    let count: usize = args.next().and_then(|n| n.parse().ok()).unwrap_or(1000);
    let inputs = tumble_core::preset::load(&name).expect("a preset");
    let cancel = AtomicBool::new(false);
    let mut evals = 0;
    for _ in 0..count {
        evals += tumble_core::run(&inputs, &cancel)
            .expect("runs")
            .summary
            .stats
            .rhs_evals;
    }
    println!("{count} runs of {name}, {evals} RHS evaluations");
}
