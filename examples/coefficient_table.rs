//! Prints the built-in full-circle coefficients (docs/model.md, "Aerodynamic coefficients")
//! of the Ariane 5 defaults every 1° over a whole turn, as an `aero.model = "table"` CSV. The
//! shipped `presets/tables/full-circle-1deg.csv` is its output:
//!
//!     cargo run --example coefficient_table > presets/tables/full-circle-1deg.csv

use tumble_core::model::Inputs;
use tumble_core::model::body::Body;

fn main() {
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
