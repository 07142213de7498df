//! `--plot` writes valid, non-empty SVG and PNG files for `run`, `sweep` and `map`.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tumble-plot-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

fn tumble(args: &[&str], plot: &Path) {
    let out = Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(args)
        .arg("--plot")
        .arg(plot)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Decodes the PNG whole and checks it has its size and is not one flat colour.
fn assert_png(path: &Path, size: (u32, u32)) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut pixels = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut pixels)
        .expect("PNG data that decodes");
    assert_eq!((info.width, info.height), size);
    let first = &pixels[..3];
    let distinct = pixels.chunks(3).filter(|p| *p != first).count();
    assert!(
        distinct > 1000,
        "{}: the image is nearly blank",
        path.display()
    );
}

/// A whole SVG document with drawn lines and the given text.
fn assert_svg(path: &Path, texts: &[&str]) {
    let svg = std::fs::read_to_string(path).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
        "{svg:.200}"
    );
    assert_eq!(svg.matches("<svg").count(), 1);
    assert!(svg.contains("<polyline") || svg.contains("<path") || svg.contains("<line"));
    for t in texts {
        assert!(svg.contains(t), "{} lacks `{t}`", path.display());
    }
}

#[test]
fn run_plots_as_svg_and_png() {
    let svg = scratch("run.svg");
    tumble(&["run", "ariane5-om", "--format", "json"], &svg);
    assert_svg(&svg, &["trajectory", "angle of attack", "ariane5-om: OM"]);
    let png = scratch("run.png");
    tumble(&["run", "ariane5-frm"], &png);
    assert_png(&png, (1200, 900));
}

#[test]
fn sweep_plots_one_curve_per_value_with_a_legend() {
    let svg = scratch("sweep.svg");
    let args = [
        "sweep",
        "--param",
        "initial.alpha_deg",
        "--values",
        "5,45,85",
    ];
    tumble(&args, &svg);
    assert_svg(&svg, &["α₀ = 5 deg", "α₀ = 45 deg", "α₀ = 85 deg", "speed"]);
    let png = scratch("sweep.PNG");
    tumble(&args, &png);
    assert_png(&png, (1200, 900));
}

#[test]
fn map_plots_cells_and_the_predicted_boundary() {
    let args = [
        "map",
        "--x",
        "initial.alpha_deg",
        "--xs",
        "0:180:30",
        "--y",
        "initial.alpha_rate_deg_s",
        "--ys",
        "-8:8:4",
    ];
    let svg = scratch("map.svg");
    tumble(&args, &svg);
    assert_svg(&svg, &["OM", "FRM", "pendulum prediction", "<rect"]);
    let png = scratch("map.png");
    tumble(&args, &png);
    assert_png(&png, (1000, 760));
}

#[test]
fn a_plot_into_a_missing_folder_is_refused_with_exit_2_before_the_run() {
    let dir = scratch("missing-dir");
    let out = Command::new(env!("CARGO_BIN_EXE_tumble"))
        .args(["run", "--plot"])
        .arg(dir.join("run.png"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("tumble: cannot write")
            && err.contains("does not exist")
            && err.lines().count() == 1,
        "{err}"
    );
}
