//! `--plot FILE.svg|FILE.png` for `run`, `sweep` and `map`: the figures a report would show.
//! Text is drawn with the DejaVu Sans font kept in `assets/` (pure Rust through ab_glyph), so a
//! PNG needs no fontconfig or freetype on the machine.

mod curves;
mod map;

pub use curves::{Curve, Curves};
pub use map::ModeMap;

use super::CliError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

/// Most curves one figure overlays: past that a sweep's plot is a smear, not a figure.
pub const MAX_CURVES: usize = 100;

const FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";

pub type DrawResult = Result<(), Box<dyn Error>>;

/// A figure that can draw itself on any plotters backend.
pub trait Figure {
    fn size(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static;
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Svg,
    Png,
}

/// Checks that the path names a figure kind; done before any run, so a typo costs nothing.
pub fn check_path(path: &Path) -> Result<(), CliError> {
    kind(path).map(|_| ())
}

fn kind(path: &Path) -> Result<Kind, CliError> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("svg") => Ok(Kind::Svg),
        Some("png") => Ok(Kind::Png),
        _ => Err(CliError::Usage(format!(
            "--plot {}: the file name must end in .svg or .png",
            path.display()
        ))),
    }
}

/// Draws the figure into `path`, as SVG or PNG by its extension.
pub fn save(path: &Path, figure: &impl Figure) -> Result<(), CliError> {
    let kind = kind(path)?;
    static FONT_ONCE: std::sync::Once = std::sync::Once::new();
    FONT_ONCE.call_once(|| {
        // The font is compiled in and parses; were it not to, the first text drawn would
        // report the missing font as a write error rather than panic.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
    // Drawn into a temporary file and renamed, so an existing figure is replaced whole.
    let result = tumble_core::report::replace_file(path, |tmp| -> DrawResult {
        match kind {
            Kind::Svg => {
                let root = SVGBackend::new(tmp, figure.size()).into_drawing_area();
                figure.draw(&root).and_then(|()| Ok(root.present()?))
            }
            Kind::Png => {
                let root = BitMapBackend::new(tmp, figure.size()).into_drawing_area();
                figure.draw(&root).and_then(|()| Ok(root.present()?))
            }
        }
    });
    result.map_err(|e| CliError::Write {
        path: path.display().to_string(),
        reason: e.to_string(),
    })
}

/// The span of some values, widened a little so that curves do not touch the frame, and
/// opened up when every value is the same.
fn span(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let pad = if hi > lo {
        0.04 * (hi - lo)
    } else {
        0.5f64.max(lo.abs() * 0.05)
    };
    (lo - pad)..(hi + pad)
}

/// The legend of every figure: upper right, on a light box.
fn draw_legend<'a, DB, CT>(chart: &mut ChartContext<'a, DB, CT>) -> DrawResult
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: plotters::coord::CoordTranslate,
{
    chart
        .configure_series_labels()
        .label_font(font(13))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    Ok(())
}

fn font(size: u32) -> TextStyle<'static> {
    (FAMILY, size).into_font().into()
}
