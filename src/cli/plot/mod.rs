//! `--plot FILE.svg|FILE.png` (or `--plot-format`) for `run`, `sweep`, `map` and `mc`: the
//! figures a report would show.
//! Text is drawn with the DejaVu Sans font kept in `assets/` (pure Rust through ab_glyph), so a
//! PNG needs no fontconfig or freetype on the machine.

mod curves;
mod map;
mod target;

pub use curves::{Curve, Curves};
pub use map::ModeMap;
pub use target::{PlotFormat, Target};

use super::CliError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::error::Error;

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

/// Draws the figure in the target's format and writes it there whole.
pub fn save(target: &Target, figure: &impl Figure, force: bool) -> Result<(), CliError> {
    let drawn = match target.format {
        PlotFormat::Svg => svg(figure),
        PlotFormat::Png => png(figure),
    };
    let bytes = drawn.map_err(|e| {
        CliError::Failed(format!(
            "--plot {}: cannot draw the figure: {e}",
            tumble_core::report::quote(&target.path.display().to_string())
        ))
    })?;
    super::emit_bytes(&bytes, &target.path, force)
}

fn register_font() {
    static FONT_ONCE: std::sync::Once = std::sync::Once::new();
    FONT_ONCE.call_once(|| {
        // The font is compiled in and parses; were it not to, the first text drawn would
        // report the missing font as a drawing error rather than panic.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

fn svg(figure: &impl Figure) -> Result<Vec<u8>, Box<dyn Error>> {
    register_font();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, figure.size()).into_drawing_area();
        figure.draw(&root)?;
        root.present()?;
    }
    Ok(text.into_bytes())
}

/// Drawn into memory and encoded here, so that a PNG goes through the same file writer as
/// everything else and its errors read as ours.
fn png(figure: &impl Figure) -> Result<Vec<u8>, Box<dyn Error>> {
    register_font();
    let (w, h) = figure.size();
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        figure.draw(&root)?;
        root.present()?;
    }
    let mut bytes = Vec::new();
    let mut encoder = ::png::Encoder::new(&mut bytes, w, h);
    encoder.set_color(::png::ColorType::Rgb);
    encoder.set_depth(::png::BitDepth::Eight);
    encoder.write_header()?.write_image_data(&rgb)?;
    Ok(bytes)
}

/// Largest magnitude an axis reaches: plotters' tick computation never returns on a span
/// that overflows (±1e308), so values beyond are drawn at this edge.
const AXIS_LIMIT: f64 = 1e300;

/// `v` within ±[`AXIS_LIMIT`] (NaN as 0): a coordinate every axis can take.
fn on_axis(v: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(-AXIS_LIMIT, AXIS_LIMIT)
    }
}

/// The span of some values, widened a little so that curves do not touch the frame, and
/// opened up when every value is the same (to within rounding); always finite.
fn span(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .map(on_axis)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let pad = if hi - lo > 1e-12 * lo.abs().max(hi.abs()) {
        0.04 * (hi - lo)
    } else {
        0.5f64.max(lo.abs() * 0.05)
    };
    on_axis(lo - pad)..on_axis(hi + pad)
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

#[cfg(test)]
mod tests;

fn font(size: u32) -> TextStyle<'static> {
    (FAMILY, size).into_font().into()
}
