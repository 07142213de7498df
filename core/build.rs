//! Writes the table of sin and cos of kπ/512 that `model::sin_cos` reads, so that it is a
//! plain static: a lazily built one cost a check on every call in the right-hand sides.

use std::f64::consts::PI;
use std::fmt::Write as _;

/// The split of π/512 of `model::sin_cos` (its tests check the table against it).
const STEP_HI: f64 = f64::from_bits((PI / 512.0).to_bits() & !0x3f_ffff);
const PI_TAIL: f64 = 1.224_646_799_147_353_2e-16;
const STEP_LO: f64 = (PI / 512.0 - STEP_HI) + PI_TAIL / 512.0;

fn main() {
    let mut table = String::from("[\n");
    for k in 0..1024 {
        let (hi, lo) = (k as f64 * STEP_HI, k as f64 * STEP_LO);
        let (s, c) = libm::sincos(hi);
        writeln!(table, "    ({:?}, {:?}),", s + c * lo, c - s * lo).expect("a String takes it");
    }
    table.push(']');
    let out = std::path::Path::new(&std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"))
        .join("sin_cos_table.rs");
    std::fs::write(out, table).expect("OUT_DIR is writable");
    println!("cargo::rerun-if-changed=build.rs");
}
