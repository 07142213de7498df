//! Properties of the formulations that the reference cases alone would not catch.

mod common;

use common::{preset_with, relative_error, run};

/// In `reduced`, q grows where s·C_M > 0 and falls where s·C_M < 0 (docs/model.md, "reduced"), so at
/// constant density V ∝ √q must follow the sign of C_M across each of its zeros.
#[test]
fn reduced_speed_follows_the_root_and_the_sign_of_the_moment() {
    for root in ["plus", "minus"] {
        let inputs = preset_with(
            "ariane5-frm",
            &[
                ("atmosphere.model", "constant"),
                ("run.root", root),
                ("run.output_step_s", "0.1"),
            ],
        );
        let s = run(&inputs).samples;
        let sign = if root == "plus" { 1.0 } else { -1.0 };
        let moment = |alpha: f64| -(2.0 * alpha).sin(); // sign of C_M for a < 0
        let mut checked = 0;
        for w in s.windows(2) {
            let (m0, m1) = (moment(w[0].alpha), moment(w[1].alpha));
            if m0 * m1 > 0.0
                && (w[1].frame_speed - w[0].frame_speed).abs() > 1e-9 * w[0].frame_speed
            {
                assert_eq!(
                    (w[1].frame_speed - w[0].frame_speed).signum(),
                    sign * m0.signum(),
                    "{root} at t = {}",
                    w[0].t
                );
                checked += 1;
            }
        }
        assert!(checked > 1000, "{root}: {checked}");
    }
}

/// Where C_M < 0 throughout and the density is constant, root `plus` is the physical drag,
/// so `reduced` and `direct` solve the same equations.
#[test]
fn reduced_plus_equals_direct_while_the_moment_stays_negative() {
    // From 40° at rest, α reaches 0° only after a quarter period (about 16 s).
    let sets = [
        ("atmosphere.model", "constant"),
        ("initial.alpha_deg", "40"),
        ("initial.alpha_rate_deg_s", "0"),
        ("run.duration_s", "10"),
        ("run.rtol", "1e-11"),
    ];
    let reduced = run(&preset_with("ariane5-frm", &sets));
    let mut direct_sets = sets.to_vec();
    direct_sets.push(("run.model", "direct"));
    let direct = run(&preset_with("ariane5-frm", &direct_sets));
    assert!(
        reduced
            .samples
            .iter()
            .all(|s| s.alpha > 0.0 && s.alpha < std::f64::consts::FRAC_PI_2)
    );
    let (r, d) = (
        reduced.samples.last().expect("samples"),
        direct.samples.last().expect("samples"),
    );
    for (a, b) in [
        (r.alpha, d.alpha),
        (r.alpha_rate, d.alpha_rate),
        (r.frame_speed, d.frame_speed),
        (r.x, d.x),
        (r.altitude, d.altitude),
    ] {
        assert!(relative_error(a, b) < 1e-8, "{a} vs {b}");
    }
}
