//! Any argument vector: the binary exits 0, 1 or 2, with at most one line on stderr and no
//! panic. Arguments are drawn from the words the commands know and hostile values, so that
//! many vectors get past the parser; each case runs in a scratch folder with a time limit.

use proptest::prelude::*;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const WORDS: &[&str] = &[
    "run",
    "sweep",
    "map",
    "presets",
    "atmosphere",
    "ariane5-om",
    "ariane5-frm",
    "--set",
    "--format",
    "json",
    "csv",
    "table",
    "--out",
    "--plot",
    "--force",
    "--yes",
    "--param",
    "--values",
    "--range",
    "--roots",
    "--models",
    "--x",
    "--xs",
    "--y",
    "--ys",
    "--altitudes-m",
    "--model",
    "--density-kg-m3",
    "constant",
    "initial.alpha_deg",
    "initial.alpha_rate_deg_s",
    "rocket.mass_kg",
    "run.model",
    "run.duration_s=1",
    "initial.alpha_deg=1e308",
    "initial.x_m=nan",
    "run.model=direct",
    "rocket.mass_kg=-1",
    "0:90:45",
    "0:1e308:1",
    "1,2",
    "-1e308,1e308",
    "0,1",
    "plus,minus",
    "reduced,direct",
    "out.csv",
    "p.svg",
    "p.png",
    "/dev/null",
    "/dev/full",
    "no/such/dir/x.csv",
    ".",
    "",
    "-",
    "--",
    "=",
    "a\nb",
    "\u{1b}[2J",
    "ü",
    "1e308",
    "-0",
    "inf",
    "--help",
    "-V",
];

fn word() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => proptest::sample::select(WORDS).prop_map(str::to_string),
        1 => "[^\u{0}]{0,12}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn any_argument_vector_exits_0_1_or_2_with_at_most_one_line(
        args in proptest::collection::vec(word(), 0..7)
    ) {
        // The explorer needs a terminal; with none it says so in one line, exit 2.
        let dir = tempfile::tempdir().unwrap();
        let mut child = Command::new(env!("CARGO_BIN_EXE_tumble"))
            .args(&args)
            .current_dir(dir.path())
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let start = Instant::now();
        let status = loop {
            if let Some(status) = child.try_wait().unwrap() {
                break status;
            }
            if start.elapsed() > Duration::from_secs(60) {
                let _ = child.kill();
                prop_assert!(false, "{args:?} ran for more than a minute");
            }
            std::thread::sleep(Duration::from_millis(10));
        };
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        let help = args.iter().any(|a| a == "--help" || a == "-V" || a == "help");
        prop_assert!(matches!(status.code(), Some(0..=2)), "{args:?}: {status:?} {stderr}");
        prop_assert!(help || stderr.lines().count() <= 1, "{args:?}: {stderr}");
        prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}
