//! `--plot` writes valid, non-empty SVG and PNG files for `run`, `sweep` and `map`.

mod common;

use common::binary::{Tumble, assert_success, one_line_error};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tumble-plot-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

/// Runs `args` with `--plot` to `plot`, which must succeed.
fn plot_to(args: &[&str], plot: &Path) {
    let out = Tumble::new(args).arg("--plot").arg(plot).output();
    assert_success(&out, &format!("{args:?}"));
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
    plot_to(&["run", "ariane5-om", "--format", "json"], &svg);
    assert_svg(&svg, &["trajectory", "angle of attack", "ariane5-om: OM"]);
    let png = scratch("run.png");
    plot_to(&["run", "ariane5-frm"], &png);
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
    plot_to(&args, &svg);
    assert_svg(&svg, &["α₀ = 5 deg", "α₀ = 45 deg", "α₀ = 85 deg", "speed"]);
    let png = scratch("sweep.PNG");
    plot_to(&args, &png);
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
    plot_to(&args, &svg);
    assert_svg(&svg, &["OM", "FRM", "pendulum prediction", "<rect"]);
    let png = scratch("map.png");
    plot_to(&args, &png);
    assert_png(&png, (1000, 760));
}

#[test]
fn a_plot_into_a_missing_folder_is_refused_with_exit_2_before_the_run() {
    let dir = scratch("missing-dir");
    let out = Tumble::new(&["run", "--plot"])
        .arg(dir.join("run.png"))
        .output();
    let err = one_line_error(&out, 2, "a plot into a missing folder");
    assert!(
        err.starts_with("tumble: cannot write") && err.contains("does not exist"),
        "{err}"
    );
}
