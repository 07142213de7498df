//! USSA76 against the standard's reference densities (docs/model.md, "Atmosphere").

use tumble_core::model::atmosphere::{Atmosphere, ussa76_density, ussa76_temperature_pressure};

const REFERENCE: [(f64, f64); 16] = [
    (0.0, 1.2250),
    (1_000.0, 1.11166),
    (2_000.0, 1.00655),
    (3_000.0, 0.909254),
    (5_000.0, 0.736429),
    (11_000.0, 0.364801),
    (20_000.0, 0.0889097),
    (32_000.0, 0.0135551),
    (51_000.0, 9.0690e-4),
    (71_000.0, 7.1965e-5),
    (86_000.0, 6.958e-6),
    (100_000.0, 5.604e-7),
    (150_000.0, 2.076e-9),
    (200_000.0, 2.541e-10),
    (500_000.0, 5.215e-13),
    (1_000_000.0, 3.561e-15),
];

#[test]
fn matches_the_standard_at_its_reference_altitudes() {
    for (z, rho) in REFERENCE {
        let err = (ussa76_density(z) - rho).abs() / rho;
        let allowed = if z < 86_000.0 { 1e-4 } else { 1e-3 };
        assert!(
            err <= allowed,
            "{z} m: {} vs {rho} ({err:e})",
            ussa76_density(z)
        );
    }
}

/// Between the standard's 10-km knots too: log-linear interpolation from 110 and 120 km
/// alone gives 4.64e-8 at 115 km, 8 % above the standard's 4.29e-8.
#[test]
fn matches_the_standard_between_its_knots() {
    let (z, rho) = (115_000.0, 4.29e-8);
    let err = (ussa76_density(z) - rho).abs() / rho;
    assert!(
        err <= 0.01,
        "{z} m: {} vs {rho} ({err:e})",
        ussa76_density(z)
    );
}

#[test]
fn is_continuous_and_decreasing_through_every_layer_and_table_node() {
    let mut previous = ussa76_density(0.0);
    for k in 1..=100_000 {
        let z = k as f64 * 10.0;
        let rho = ussa76_density(z);
        assert!(rho < previous && rho > 0.0, "{z} m");
        // No jump bigger than the local scale height allows over 10 m (H > 5 km).
        assert!(rho / previous > 0.997, "{z} m: {} then {rho}", previous);
        previous = rho;
    }
}

#[test]
fn below_ground_is_sea_level_and_above_the_table_stays_positive() {
    assert_eq!(ussa76_density(-5_000.0), ussa76_density(0.0));
    let far = ussa76_density(3_000_000.0);
    assert!(far > 0.0 && far < ussa76_density(1_000_000.0));
    assert_eq!(Atmosphere::Constant { density: 0.5 }.density(40_000.0), 0.5);
}

#[test]
fn sea_level_temperature_and_pressure_are_the_standard_ones() {
    let (t, p) = ussa76_temperature_pressure(0.0).expect("defined at 0 m");
    assert_eq!((t, p), (288.15, 101_325.0));
    let (t, _) = ussa76_temperature_pressure(11_000.0).expect("defined at 11 km");
    assert!((t - 216.774).abs() < 0.01, "{t}");
    assert!(ussa76_temperature_pressure(90_000.0).is_none());
}
