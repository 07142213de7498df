//! Coefficient tables (docs/model.md, "Coefficient tables"): a 1° table of the built-in
//! full-circle formulas reproduces them, the body-axis and half-turn forms of the same data
//! are the same table, and each malformed file is refused with its file and line.

use tumble_core::model::aero::Aero;
use tumble_core::model::table::Table;

fn ariane() -> Aero {
    tumble_core::model::body::Body::new(&tumble_core::model::Inputs::default()).aero
}

/// The built-in coefficients every `step` degrees from `from` to `to`, as CSV.
fn sampled(from: i32, to: i32, step: usize, body_axes: bool) -> String {
    let aero = ariane();
    let mut out = if body_axes {
        "alpha_deg,cn,ca,cm\n".to_string()
    } else {
        "alpha_deg,cl,cd,cm\n".to_string()
    };
    for deg in (from..=to).step_by(step) {
        let a = (deg as f64).to_radians();
        let c = aero.at(a);
        let (first, second) = if body_axes {
            // C_N = C_L cos α + C_D sin α, C_A = C_D cos α − C_L sin α.
            let (s, k) = a.sin_cos();
            (c.lift * k + c.drag * s, c.drag * k - c.lift * s)
        } else {
            (c.lift, c.drag)
        };
        // Exact zeros where sin 2α vanishes, so the mirror rules see them.
        let clean = |v: f64| {
            if deg % 90 == 0 && v.abs() < 1e-15 {
                0.0
            } else {
                v
            }
        };
        out.push_str(&format!(
            "{deg},{:e},{:e},{:e}\n",
            clean(first),
            second,
            clean(c.moment)
        ));
    }
    out
}

/// Largest |table − formula| over a 0.01° grid, for C_L, C_D and C_M.
fn worst_errors(table: &Table) -> [f64; 3] {
    let aero = ariane();
    let mut worst = [0.0f64; 3];
    for k in 0..36_000 {
        let a = (k as f64 * 0.01).to_radians();
        let (t, f) = (table.at(a), aero.at(a));
        worst[0] = worst[0].max((t.lift - f.lift).abs());
        worst[1] = worst[1].max((t.drag - f.drag).abs());
        worst[2] = worst[2].max((t.moment - f.moment).abs());
    }
    worst
}

#[test]
fn a_one_degree_table_of_the_formulas_reproduces_them_to_half_a_percent_of_each_peak() {
    let table = Table::parse(&sampled(-180, 180, 1, false), "formulas.csv").unwrap();
    let aero = ariane();
    let peak = |f: &dyn Fn(f64) -> f64| {
        (0..3600)
            .map(|k| f((k as f64 * 0.1).to_radians()).abs())
            .fold(0.0, f64::max)
    };
    let peaks = [
        peak(&|a| aero.at(a).lift),
        peak(&|a| aero.at(a).drag),
        peak(&|a| aero.at(a).moment),
    ];
    let worst = worst_errors(&table);
    eprintln!(
        "1° table: worst |ΔC_L| {:e}, |ΔC_D| {:e}, |ΔC_M| {:e}",
        worst[0], worst[1], worst[2]
    );
    for k in 0..3 {
        assert!(
            worst[k] <= 0.005 * peaks[k],
            "coefficient {k}: {} of peak {}",
            worst[k],
            peaks[k]
        );
    }
    // Away from the kinks of the wake drag at 0° and 180°, C_D is as close as C_L and C_M.
    let a = 45f64.to_radians();
    assert!((table.at(a).drag - aero.at(a).drag).abs() < 1e-4);
}

#[test]
fn body_axes_and_a_half_turn_give_the_same_table() {
    let wind = Table::parse(&sampled(-180, 180, 1, false), "wind.csv").unwrap();
    let body = Table::parse(&sampled(-180, 180, 1, true), "body.csv").unwrap();
    let half = Table::parse(&sampled(0, 180, 1, false), "half.csv").unwrap();
    for k in 0..3600 {
        let a = (k as f64 * 0.1 - 180.0).to_radians();
        let (w, b, h) = (wind.at(a), body.at(a), half.at(a));
        for (x, y) in [(w.lift, b.lift), (w.drag, b.drag), (w.moment, b.moment)] {
            assert!((x - y).abs() < 1e-12, "body axes at {a}: {x} vs {y}");
        }
        for (x, y) in [(w.lift, h.lift), (w.drag, h.drag), (w.moment, h.moment)] {
            assert!((x - y).abs() < 1e-12, "half turn at {a}: {x} vs {y}");
        }
    }
}

#[test]
fn the_interpolant_is_periodic_and_keeps_monotone_data_monotone() {
    let table = Table::parse(&sampled(0, 360, 5, false), "coarse.csv").unwrap();
    for deg in [-725.0, -5.0, 0.0, 37.5, 359.0, 1000.0] {
        let a: f64 = f64::to_radians(deg);
        let b = a + std::f64::consts::TAU;
        assert!((table.at(a).lift - table.at(b).lift).abs() < 1e-12);
    }
    // C_L rises from 0° to 45°: so does the interpolant, between and at the knots.
    let mut previous = f64::NEG_INFINITY;
    for k in 0..=450 {
        let v = table.at((k as f64 * 0.1).to_radians()).lift;
        assert!(v >= previous, "C_L falls at {}°", k as f64 * 0.1);
        previous = v;
    }
}

/// Each malformed table is refused, naming the file, the line and the rule.
#[test]
fn malformed_tables_are_refused_with_file_and_line() {
    let good = "alpha_deg,cl,cd,cm\n0,0,1,0\n90,0,2,0\n180,0,1,0\n";
    assert!(Table::parse(good, "good.csv").is_ok());
    let cases: [(&str, &str, usize, &str); 8] = [
        ("", "empty.csv", 1, "empty"),
        (
            "alpha_deg,cl,cd\n0,0,1\n90,0,2\n180,0,1\n",
            "missing.csv",
            1,
            "no column `cm`",
        ),
        (
            "alpha_deg,cl,cd,cm\n0,0,1,0\n90,0,2,0\n80,0,2,0\n180,0,1,0\n",
            "falling.csv",
            4,
            "rise strictly",
        ),
        (
            "alpha_deg,cl,cd,cm\n0,0,1,0\n90,0,2,0\n170,0,1,0\n",
            "span.csv",
            4,
            "spans 0 to 170",
        ),
        (
            "alpha_deg,cl,cd,cm\n0,0,1,0\n90,zero,2,0\n180,0,1,0\n",
            "text.csv",
            3,
            "`cl` = `zero`",
        ),
        (
            "alpha_deg,cl,cd,cm\n0,0,1,0\n90,0,NaN,0\n180,0,1,0\n",
            "nan.csv",
            3,
            "`cd` = `NaN`",
        ),
        ("alpha_deg,cl,cd,cm\n", "header-only.csv", 1, "no rows"),
        (
            "alpha_deg,cl,cd,cm\n-180,0,1,0\n0,0,1,0\n180,0,2,0\n",
            "ends.csv",
            4,
            "end as it starts",
        ),
    ];
    for (text, file, line, rule) in cases {
        let e = Table::parse(text, file).expect_err(file);
        let message = e.to_string();
        assert_eq!((e.file.as_str(), e.line), (file, line), "{message}");
        assert!(
            message.starts_with(&format!("{file}:{line}: ")),
            "{message}"
        );
        assert!(message.contains(rule), "{file}: `{message}` lacks `{rule}`");
    }
}

const SHIPPED: &str = "presets/tables/full-circle-1deg.csv";

/// The reference cases' starts (α₀, α̇₀ in degrees, degrees per second).
const REFERENCE_STARTS: [(&str, &str); 11] = [
    ("85", "1"),
    ("82", "1"),
    ("80", "1"),
    ("65", "1"),
    ("45", "1"),
    ("5", "1"),
    ("-115", "1"),
    ("85", "0"),
    ("85", "-1"),
    ("5", "4"),
    ("5", "8"),
];

/// The shipped 1° table of the formulas gives each reference case (docs/model.md,
/// "Reference cases") the built-in model's mode exactly and its period within 1 %.
#[test]
fn the_shipped_one_degree_table_reproduces_the_reference_cases() {
    use std::sync::atomic::AtomicBool;
    for (alpha, rate) in REFERENCE_STARTS {
        let mut base = tumble_core::preset::load("ariane5-frm").unwrap();
        let sets = [
            format!("initial.alpha_deg={alpha}"),
            format!("initial.alpha_rate_deg_s={rate}"),
        ];
        tumble_core::preset::apply_overrides(&mut base, &sets).unwrap();
        let mut tabled = base.clone();
        let table = [
            "aero.model=table".to_string(),
            format!("aero.table={SHIPPED}"),
        ];
        tumble_core::preset::apply_overrides(&mut tabled, &table).unwrap();
        assert!(tabled.aero.table_data.is_some());
        let cancel = AtomicBool::new(false);
        let built_in = tumble_core::run(&base, &cancel).unwrap().summary.mode;
        let from_table = tumble_core::run(&tabled, &cancel).unwrap().summary.mode;
        assert_eq!(built_in.kind, from_table.kind, "α₀ = {alpha}, α̇₀ = {rate}");
        if let (Some(a), Some(b)) = (built_in.period_s, from_table.period_s) {
            eprintln!("α₀ = {alpha}, α̇₀ = {rate}: period {a:.3} s vs {b:.3} s");
            assert!((a - b).abs() <= 0.01 * a, "α₀ = {alpha}: period {a} vs {b}");
        }
    }
}

/// A preset names its table relative to itself; a bad table is refused with its file and line.
#[test]
fn a_preset_reads_its_table_beside_it_and_refuses_a_bad_one() {
    let dir = std::env::temp_dir().join(format!("tumble-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let preset = "[aero]\nmodel = \"table\"\ntable = \"t.csv\"\n";
    std::fs::write(dir.join("p.toml"), preset).unwrap();
    std::fs::copy(SHIPPED, dir.join("t.csv")).unwrap();
    let loaded = tumble_core::preset::load(dir.join("p.toml").to_str().unwrap());
    assert!(loaded.is_ok_and(|i| i.aero.table_data.is_some()));
    std::fs::write(
        dir.join("t.csv"),
        "alpha_deg,cl,cd,cm\n0,0,1,0\n90,x,1,0\n180,0,1,0\n",
    )
    .unwrap();
    let e = tumble_core::preset::load(dir.join("p.toml").to_str().unwrap()).unwrap_err();
    let message = e.to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        message.contains("aero.table") && message.contains("t.csv:3:"),
        "{message}"
    );
}

#[path = "../examples/tables/slender_cylinder.rs"]
mod slender_cylinder;

const CYLINDER: &str = "presets/tables/slender-cylinder-ariane5.csv";

fn cylinder_table() -> Table {
    Table::parse(&std::fs::read_to_string(CYLINDER).unwrap(), CYLINDER).unwrap()
}

/// The shipped crossflow table is its generator's output, for the presets' body, and is
/// consistent over the whole circle: C_L and C_M odd, C_D even.
#[test]
fn the_slender_cylinder_table_is_its_formulas_for_the_preset_body() {
    use slender_cylinder::*;
    let r = tumble_core::preset::load("ariane5-frm").unwrap().rocket;
    assert_eq!(
        (r.radius_m, r.height_m, r.cp_cm_offset_m),
        (RADIUS_M, LENGTH_M, CP_CM_OFFSET_M)
    );
    assert_eq!(
        (r.lift_slope_per_rad, r.friction_drag),
        (NORMAL_SLOPE_PER_RAD, AXIAL_DRAG)
    );
    let mut expected = "alpha_deg,cn,ca,cm\n".to_string();
    for deg in -180..=180 {
        let (cn, ca, cm) = coefficients(deg);
        expected.push_str(&format!("{deg},{cn:e},{ca:e},{cm:e}\n"));
    }
    assert_eq!(std::fs::read_to_string(CYLINDER).unwrap(), expected);
    let table = cylinder_table();
    for k in 0..=3600 {
        let a = (k as f64 * 0.1 - 180.0).to_radians();
        let (p, m) = (table.at(a), table.at(-a));
        assert!((p.lift + m.lift).abs() < 1e-12, "C_L not odd at {a}");
        assert!((p.moment + m.moment).abs() < 1e-12, "C_M not odd at {a}");
        assert!((p.drag - m.drag).abs() < 1e-12, "C_D not even at {a}");
        assert!(p.drag > 0.0, "C_D ≤ 0 at {a}");
    }
}

/// Broadside, the crossflow drag η C_dc 2Rl/S: ten times the built-in Rayleigh wake drag.
#[test]
fn the_slender_cylinder_broadside_drag_is_the_crossflow_drag() {
    let expected = slender_cylinder::ETA
        * slender_cylinder::CROSSFLOW_DRAG
        * 2.0
        * slender_cylinder::RADIUS_M
        * slender_cylinder::LENGTH_M
        / (std::f64::consts::PI * slender_cylinder::RADIUS_M.powi(2));
    let table = cylinder_table();
    for deg in [90.0f64, -90.0] {
        let drag = table.at(deg.to_radians()).drag;
        eprintln!(
            "C_D({deg}°): table {drag:.4}, η C_dc 2Rl/S {expected:.4}, built in {:.4}",
            ariane().at(deg.to_radians()).drag
        );
        assert!(
            (drag - expected).abs() <= 0.01 * expected,
            "{drag} vs {expected}"
        );
    }
    assert!(expected > 5.0 * ariane().at(std::f64::consts::FRAC_PI_2).drag);
}

/// The crossflow body is statically stable where the preset is: dC_M/dα at 0 has the
/// preset's sign (its value, since the potential term is the preset's).
#[test]
fn the_slender_cylinder_is_statically_stable_where_the_preset_is() {
    let preset = tumble_core::preset::load("ariane5-frm").unwrap();
    let built_in = preset.rocket.moment_slope();
    let (_, table) = cylinder_table().slopes_at_zero();
    eprintln!("dC_M/dα at 0: table {table:e}, preset {built_in:e} per rad");
    assert!(built_in < 0.0);
    assert_eq!(table.signum(), built_in.signum());
    assert!((table - built_in).abs() <= 1e-3 * built_in.abs());
}

/// A planar fall of `ariane5-frm` to the ground with the crossflow table: more broadside
/// drag, so a slower impact than with the built-in coefficients.
#[test]
fn the_slender_cylinder_lands_slower_than_the_built_in_coefficients() {
    use std::sync::atomic::AtomicBool;
    let mut base = tumble_core::preset::load("ariane5-frm").unwrap();
    let planar = ["run.model=planar", "run.stop_at_ground=true"].map(String::from);
    tumble_core::preset::apply_overrides(&mut base, &planar).unwrap();
    let mut tabled = base.clone();
    let table = [
        "aero.model=table".to_string(),
        format!("aero.table={CYLINDER}"),
    ];
    tumble_core::preset::apply_overrides(&mut tabled, &table).unwrap();
    let cancel = AtomicBool::new(false);
    let built_in = tumble_core::run(&base, &cancel).unwrap().summary.impact;
    let cylinder = tumble_core::run(&tabled, &cancel).unwrap().summary.impact;
    let (b, c) = (
        built_in.expect("built in lands"),
        cylinder.expect("table lands"),
    );
    eprintln!(
        "impact: built in t = {:.2} s, {:.1} m/s at {:.1}°; cylinder t = {:.2} s, {:.1} m/s at {:.1}°",
        b.time_s, b.speed_m_s, b.flight_path_deg, c.time_s, c.speed_m_s, c.flight_path_deg
    );
    assert!(
        c.speed_m_s < b.speed_m_s,
        "{} vs {}",
        c.speed_m_s,
        b.speed_m_s
    );
}
