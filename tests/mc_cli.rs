//! `tumble mc` and `tumble mc merge` through the binary: outputs, records, merges, and every
//! kind of bad input refused with exit status 2 and one line that names it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_tumble");
const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/mc/dispersed.toml"
);

fn tumble(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A fresh scratch folder for one test, removed when the test ends.
struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn scratch(name: &str) -> Scratch {
    let dir = std::env::temp_dir().join(format!("tumble-mc-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch folder");
    Scratch(dir)
}

fn path(dir: &Path, name: &str) -> String {
    dir.join(name).display().to_string()
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_str(&stdout(o)).expect("JSON summary")
}

/// The summary without the part that may differ between a run and a merge.
fn without_stats(mut v: serde_json::Value) -> serde_json::Value {
    v.as_object_mut().expect("object").remove("stats");
    v
}

/// Exits 2 with one line on stderr that contains every word.
fn refused(args: &[&str], words: &[&str]) {
    let o = tumble(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{args:?}: `{w}` not in {err}");
    }
}

#[test]
fn the_json_summary_has_the_contracts_shape() {
    let v = json(&tumble(&["mc", FIXTURE, "--format", "json"]));
    assert_eq!(v["preset"], FIXTURE);
    assert_eq!(
        (v["samples"].as_u64(), v["seed"].as_u64()),
        (Some(40), Some(9))
    );
    assert_eq!(v["dispersed"]["initial.speed_m_s"]["sigma"], 10.0);
    assert_eq!(
        v["dispersed"]["rocket.friction_drag"]["sigma"].as_f64(),
        Some(0.2 * 0.05)
    );
    for kind in ["OM", "FRM", "FRM->OM", "OM->FRM", "undetermined"] {
        assert!(v["modes"][kind]["count"].is_u64(), "{kind}");
        assert!(v["by_mode"][kind]["x_m"]["n"].is_u64(), "{kind}");
    }
    let x = &v["impact"]["x_m"];
    assert_eq!(x["n"], 40);
    assert!(x["quantiles"]["0.5"].is_f64());
    assert!(x["quantile_ci95"]["0.5"].is_array());
    assert_eq!(x["quantile_ci95"]["0.999"]["needs_samples"], 3688);
    assert_eq!(x["tolerance_95conf"]["0.95"]["needs_samples"], 59);
    assert!(v["stats"]["runs_per_s"].is_f64());
    // --samples and --seed override the table.
    let v = json(&tumble(&[
        "mc",
        FIXTURE,
        "--format",
        "json",
        "--samples",
        "7",
        "--seed",
        "3",
    ]));
    assert_eq!(
        (v["samples"].as_u64(), v["seed"].as_u64()),
        (Some(7), Some(3))
    );
}

#[test]
fn a_preset_with_a_dispersion_table_still_runs_once() {
    let o = tumble(&["run", FIXTURE, "--format", "json"]);
    assert!(stdout(&o).contains("\"impact\""));
}

#[test]
fn the_table_shows_modes_quantiles_and_a_histogram() {
    let text = stdout(&tumble(&["mc", FIXTURE]));
    for part in ["fall mode", "OM", "q0.5", "histogram", "needs 59 samples"] {
        assert!(text.contains(part), "{part} missing from\n{text}");
    }
}

#[test]
fn records_stream_to_each_format_in_sample_order() {
    let dir = scratch("formats");
    let (csv, jsonl) = (path(&dir, "r.csv"), path(&dir, "r.jsonl"));
    stdout(&tumble(&["mc", FIXTURE, "--out", &csv]));
    stdout(&tumble(&["mc", FIXTURE, "--out", &jsonl]));
    let csv = std::fs::read_to_string(&csv).expect("csv");
    let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
    assert_eq!(
        header,
        [
            "sample",
            "initial.alpha_deg",
            "initial.speed_m_s",
            "rocket.friction_drag",
            "mode",
            "transition_time_s",
            "impact_time_s",
            "impact_x_m",
            "impact_speed_m_s",
            "impact_flight_path_deg",
            "impact_energy_j",
            "tumbled_before_impact",
            "alpha_acc_max_rad_s2",
            "error"
        ]
    );
    assert_eq!(csv.lines().count(), 41);
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&jsonl)
        .expect("jsonl")
        .lines()
        .map(|l| serde_json::from_str(l).expect("one object per line"))
        .collect();
    assert_eq!(lines.len(), 40);
    for (i, (l, c)) in lines.iter().zip(csv.lines().skip(1)).enumerate() {
        assert_eq!(l["sample"], i);
        assert!(l["error"].is_null());
        let cells: Vec<&str> = c.split(',').collect();
        assert_eq!(cells[7].parse::<f64>().ok(), l["impact_x_m"].as_f64());
        assert_eq!(cells[13], "", "no error");
    }
}

/// (sample, impact_x_m) of each record.
type Rows = Vec<(i64, f64)>;

/// Reads a Parquet file with the `parquet` crate's own row reader: sample, x and metadata.
fn parquet_rows(file: &str) -> (Rows, Vec<(String, String)>) {
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::RowAccessor;
    let reader =
        SerializedFileReader::new(std::fs::File::open(file).expect("file")).expect("parquet");
    let meta = reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .expect("key-value metadata")
        .iter()
        .map(|kv| (kv.key.clone(), kv.value.clone().unwrap_or_default()))
        .collect();
    let rows = reader
        .get_row_iter(None)
        .expect("rows")
        .map(|r| {
            let r = r.expect("row");
            (
                r.get_long(0).expect("sample"),
                r.get_double(7).expect("impact_x_m"),
            )
        })
        .collect();
    (rows, meta)
}

#[test]
fn parquet_records_read_back_with_independent_readers() {
    let dir = scratch("parquet");
    let (pq, jsonl) = (path(&dir, "r.parquet"), path(&dir, "r.jsonl"));
    stdout(&tumble(&["mc", FIXTURE, "--out", &pq, "--shard", "1/2"]));
    stdout(&tumble(&["mc", FIXTURE, "--out", &jsonl, "--shard", "1/2"]));
    let expected: Vec<(i64, f64)> = std::fs::read_to_string(&jsonl)
        .expect("jsonl")
        .lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).expect("json");
            (
                v["sample"].as_i64().expect("i"),
                v["impact_x_m"].as_f64().expect("x"),
            )
        })
        .collect();
    assert_eq!(
        expected.first().map(|r| r.0),
        Some(20),
        "block 1/2 starts at 20"
    );
    let (rows, meta) = parquet_rows(&pq);
    assert_eq!(rows, expected);
    let get = |k: &str| {
        meta.iter()
            .find(|(key, _)| key == k)
            .map(|(_, v)| v.as_str())
    };
    assert_eq!(get("tumble.preset"), Some(FIXTURE));
    assert_eq!(get("tumble.seed"), Some("9"));
    assert_eq!(get("tumble.samples"), Some("40"));
    assert_eq!(get("tumble.shard"), Some("1/2"));
    assert_eq!(get("tumble.version"), Some(env!("CARGO_PKG_VERSION")));
    // pyarrow, where it is installed, reads the same values.
    let script = format!(
        "import pyarrow.parquet as pq, json; t = pq.read_table('{pq}'); \
         m = t.schema.metadata; \
         print(json.dumps([t.column('sample').to_pylist(), t.column('impact_x_m').to_pylist(), \
         m[b'tumble.seed'].decode()]))"
    );
    match Command::new("python3").args(["-c", &script]).output() {
        Ok(o) if o.status.success() => {
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
            let samples: Vec<i64> = expected.iter().map(|r| r.0).collect();
            let xs: Vec<f64> = expected.iter().map(|r| r.1).collect();
            assert_eq!(v, serde_json::json!([samples, xs, "9"]));
        }
        _ => println!("pyarrow is not installed: read back with the parquet crate only"),
    }
}

#[test]
fn merged_shards_equal_the_single_run() {
    let dir = scratch("merge");
    let single = path(&dir, "single.jsonl");
    let whole = without_stats(json(&tumble(&[
        "mc", FIXTURE, "--format", "json", "--out", &single,
    ])));
    for count in [1, 3, 7] {
        let files: Vec<String> = (0..count)
            .map(|k| path(&dir, &format!("b{k}of{count}.parquet")))
            .collect();
        for (k, f) in files.iter().enumerate().rev() {
            stdout(&tumble(&[
                "mc",
                FIXTURE,
                "--shard",
                &format!("{k}/{count}"),
                "--out",
                f,
            ]));
        }
        let merged_records = path(&dir, &format!("merged{count}.jsonl"));
        let mut args = vec!["mc", "merge", "--format", "json", "--out", &merged_records];
        args.extend(files.iter().map(String::as_str));
        let merged = without_stats(json(&tumble(&args)));
        assert_eq!(merged, whole, "{count} blocks");
        assert_eq!(
            std::fs::read(&merged_records).expect("merged"),
            std::fs::read(&single).expect("single"),
            "{count} blocks: records"
        );
    }
}

#[test]
fn merge_refuses_missing_duplicated_and_foreign_blocks() {
    let dir = scratch("refuse");
    let b = |k: u32, n: u32| path(&dir, &format!("b{k}of{n}.parquet"));
    for k in 0..3 {
        stdout(&tumble(&[
            "mc",
            FIXTURE,
            "--shard",
            &format!("{k}/3"),
            "--out",
            &b(k, 3),
        ]));
    }
    let other_seed = path(&dir, "seed4.parquet");
    stdout(&tumble(&[
        "mc",
        FIXTURE,
        "--shard",
        "2/3",
        "--seed",
        "4",
        "--out",
        &other_seed,
    ]));
    let halves = path(&dir, "half.parquet");
    stdout(&tumble(&[
        "mc", FIXTURE, "--shard", "1/2", "--out", &halves,
    ]));
    refused(&["mc", "merge", &b(0, 3), &b(2, 3)], &["block 1/3 missing"]);
    refused(
        &["mc", "merge", &b(0, 3), &b(1, 3), &b(1, 3), &b(2, 3)],
        &["block 1/3 is given twice"],
    );
    refused(
        &["mc", "merge", &b(0, 3), &b(1, 3), &other_seed],
        &["seed", "seed4.parquet"],
    );
    refused(
        &["mc", "merge", &b(0, 3), &halves],
        &["half.parquet", "1/2"],
    );
    // A file cut short (a task killed while copying it) is named.
    let bytes = std::fs::read(b(1, 3)).expect("block");
    let cut = path(&dir, "cut.parquet");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).expect("write");
    refused(&["mc", "merge", &b(0, 3), &cut, &b(2, 3)], &["cut.parquet"]);
    let csv = path(&dir, "r.csv");
    stdout(&tumble(&["mc", FIXTURE, "--out", &csv]));
    refused(&["mc", "merge", &csv], &["r.csv", ".parquet"]);
    refused(
        &["mc", "merge", &path(&dir, "absent.parquet")],
        &["absent.parquet"],
    );
}

#[test]
fn bad_input_exits_2_with_one_line_naming_it() {
    let normal = "{ dist = \"normal\", sigma = 1 }";
    let d = |key: &str| format!("{key}={normal}");
    refused(
        &["mc", "ariane5-om", "--disperse", &d("rocket.colour")],
        &["rocket.colour"],
    );
    refused(
        &["mc", "ariane5-om", "--disperse", &d("run.model")],
        &["run.model"],
    );
    refused(
        &[
            "mc",
            "ariane5-om",
            "--disperse",
            "initial.speed_m_s={ dist = \"gauss\", sigma = 1 }",
        ],
        &["initial.speed_m_s", "gauss"],
    );
    refused(
        &[
            "mc",
            "ariane5-om",
            "--disperse",
            "initial.speed_m_s={ dist = \"normal\", sigma = 0 }",
        ],
        &["initial.speed_m_s", "sigma"],
    );
    refused(
        &[
            "mc",
            "ariane5-om",
            "--disperse",
            "initial.speed_m_s={ dist = \"normal\", sigma = 1, min = 200 }",
        ],
        &["initial.speed_m_s", "probability"],
    );
    refused(
        &[
            "mc",
            "ariane5-om",
            "--disperse",
            "initial.speed_m_s={ dist = ",
        ],
        &["initial.speed_m_s"],
    );
    refused(
        &["mc", "ariane5-om", "--disperse", "initial.speed_m_s"],
        &["--disperse"],
    );
    let dir = scratch("plain");
    let plain = path(&dir, "plain.toml");
    std::fs::write(&plain, "name = \"plain\"\n").expect("preset");
    refused(&["mc", &plain], &["[dispersion", "--disperse"]);
    refused(&["mc", FIXTURE, "--shard", "4/4"], &["--shard 4/4"]);
    refused(&["mc", FIXTURE, "--shard", "0/0"], &["--shard 0/0"]);
    refused(&["mc", FIXTURE, "--shard", "a/b"], &["--shard a/b"]);
    refused(&["mc", FIXTURE, "--samples", "0"], &["--samples"]);
    refused(&["mc", FIXTURE, "--out", "r.txt"], &["r.txt"]);
    refused(
        &["mc", FIXTURE, "--set", "rocket.mass_kg=-1"],
        &["rocket.mass_kg"],
    );
    refused(&["mc", "no-such-preset"], &["no-such-preset"]);
}

#[test]
fn ctrl_c_stops_cleanly_and_leaves_no_file() {
    let dir = scratch("interrupt");
    let out = path(&dir, "r.parquet");
    let child = Command::new(BIN)
        .args(["mc", FIXTURE, "--samples", "1000000", "--out", &out])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let pid = child.id().to_string();
    Command::new("kill")
        .args(["-INT", &pid])
        .status()
        .expect("kill");
    let o = child.wait_with_output().expect("exit");
    let err = String::from_utf8_lossy(&o.stderr);
    // Every command stops on a signal the same way: 128 + SIGINT, one line, no file left.
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(
        err.contains("stopped by SIGINT") && err.lines().count() == 1,
        "{err}"
    );
    let left: Vec<_> = std::fs::read_dir(&*dir).expect("dir").collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn the_plot_is_drawn_as_png_or_svg() {
    let dir = scratch("plot");
    let (png, svg) = (path(&dir, "fp.png"), path(&dir, "fp.svg"));
    stdout(&tumble(&["mc", FIXTURE, "--plot", &png]));
    let file = std::fs::File::open(&png).expect("png written");
    let decoder = png::Decoder::new(std::io::BufReader::new(file));
    let info = decoder.read_info().expect("a PNG").info().clone();
    assert_eq!((info.width, info.height), (1400, 560));
    // The merge draws the same figure from the records.
    let pq = path(&dir, "r.parquet");
    stdout(&tumble(&["mc", FIXTURE, "--out", &pq]));
    stdout(&tumble(&["mc", "merge", &pq, "--plot", &svg]));
    let text = std::fs::read_to_string(&svg).expect("svg written");
    assert!(
        text.contains("<svg") && text.contains("empirical CDF"),
        "{}",
        &text[..200]
    );
    refused(
        &["mc", FIXTURE, "--plot", &path(&dir, "fp.gif")],
        &["fp.gif"],
    );
}
