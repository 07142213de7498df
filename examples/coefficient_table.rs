//! Prints an `aero.model = "table"` CSV every 1° over a whole turn. Without an argument: the
//! built-in full-circle coefficients (docs/model.md, "Aerodynamic coefficients") of the Ariane 5
//! defaults, the shipped `presets/tables/full-circle-1deg.csv`:
//!
//!     cargo run --example coefficient_table > presets/tables/full-circle-1deg.csv
//!
//! With `slender-cylinder`: a slender circular cylinder of Ariane 5's proportions whose
//! broadside drag follows viscous crossflow theory (Allen–Perkins), the shipped
//! `presets/tables/slender-cylinder-ariane5.csv`; the formulas and the source of every number
//! are at the top of `examples/tables/slender_cylinder.rs`:
//!
//!     cargo run --example coefficient_table -- slender-cylinder > presets/tables/slender-cylinder-ariane5.csv

#[path = "tables/slender_cylinder.rs"]
mod slender_cylinder;

use tumble_core::model::Inputs;
use tumble_core::model::body::Body;

fn main() {
    match std::env::args().nth(1).as_deref() {
        None => full_circle(),
        Some("slender-cylinder") => cylinder(),
        Some(other) => {
            eprintln!(
                "coefficient_table: unknown table `{other}` (expected none or `slender-cylinder`)"
            );
            std::process::exit(2);
        }
    }
}

fn full_circle() {
    let aero = Body::new(&Inputs::default()).aero;
    println!("alpha_deg,cl,cd,cm");
    for deg in -180..=180 {
        let c = aero.at(f64::from(deg).to_radians());
        // sin 2α is exactly 0 at multiples of 90°, whatever rounding says.
        let zero_if_right_angle = |v: f64| if deg % 90 == 0 { 0.0 } else { v };
        println!(
            "{deg},{:e},{:e},{:e}",
            zero_if_right_angle(c.lift),
            c.drag,
            zero_if_right_angle(c.moment)
        );
    }
}

fn cylinder() {
    println!("alpha_deg,cn,ca,cm");
    for deg in -180..=180 {
        let (cn, ca, cm) = slender_cylinder::coefficients(deg);
        println!("{deg},{cn:e},{ca:e},{cm:e}");
    }
}
