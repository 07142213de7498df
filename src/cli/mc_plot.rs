//! `tumble mc --plot`: the impact-X histogram stacked by fall mode, with the 5 %, 50 % and
//! 95 % quantiles and the Wilks tolerance bounds marked, beside the empirical CDF with its
//! 95 % Dvoretzky–Kiefer–Wolfowitz band (every point of the true CDF lies inside it at once
//! with 95 % confidence).

use super::CliError;
use super::plot::{DrawResult, Figure};
use plotters::coord::Shift;
use plotters::prelude::*;
use tumble_core::dispersion::Accumulator;
use tumble_core::dispersion::stats::Tolerance;
use tumble_core::dispersion::summary::{KINDS, Summary};

/// Histogram bins.
const BINS: usize = 40;
/// One colour per mode, in the order of [`KINDS`], as in the fall-mode map.
const COLOURS: [RGBColor; 5] = [
    RGBColor(70, 130, 180),
    RGBColor(205, 80, 60),
    RGBColor(240, 170, 60),
    RGBColor(150, 90, 170),
    RGBColor(190, 190, 190),
];

fn font(size: u32) -> TextStyle<'static> {
    ("sans-serif", size).into_font().into()
}

struct Footprint {
    title: String,
    /// Impact X with the mode's index, sorted by X.
    points: Vec<(usize, f64)>,
    /// (label, x, colour) of each vertical marker.
    marks: Vec<(String, f64, RGBColor)>,
}

impl Footprint {
    fn new(s: &Summary, acc: &Accumulator) -> Self {
        let mut points: Vec<(usize, f64)> = acc
            .impact_x()
            .filter(|(_, x)| x.is_finite())
            .map(|(m, x)| (KINDS.iter().position(|&k| k == m).unwrap_or(4), x))
            .collect();
        points.sort_by(|a, b| a.1.total_cmp(&b.1));
        let x = &s.impact.x_m;
        let mut marks = Vec::new();
        for p in ["0.05", "0.5", "0.95"] {
            if let Some(Some(v)) = x.quantiles.get(p) {
                marks.push((format!("q{p}"), *v, RGBColor(60, 60, 60)));
            }
        }
        if let Some((p, Tolerance::Bounds { lower, upper, k })) = x
            .tolerance_95conf
            .0
            .iter()
            .rev()
            .find(|(_, t)| matches!(t, Tolerance::Bounds { .. }))
        {
            let red = RGBColor(200, 30, 30);
            marks.push((format!("{p} lower (k={k})"), *lower, red));
            marks.push((format!("{p} upper"), *upper, red));
        }
        Footprint {
            title: format!(
                "{}: {} samples, {} landed, seed {}",
                s.preset, s.samples, x.n, s.seed
            ),
            points,
            marks,
        }
    }

    fn x_range(&self) -> std::ops::Range<f64> {
        let (lo, hi) = match (self.points.first(), self.points.last()) {
            (Some(a), Some(b)) => (a.1, b.1),
            _ => (0.0, 1.0),
        };
        let pad = if hi > lo {
            0.03 * (hi - lo)
        } else {
            0.5f64.max(lo.abs() * 0.01)
        };
        (lo - pad)..(hi + pad)
    }

    fn histogram<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let range = self.x_range();
        let width = (range.end - range.start) / BINS as f64;
        let mut counts = [[0u32; 5]; BINS];
        for &(m, x) in &self.points {
            let b = (((x - range.start) / width) as usize).min(BINS - 1);
            counts[b][m] += 1;
        }
        let top = counts
            .iter()
            .map(|c| c.iter().sum::<u32>())
            .max()
            .unwrap_or(1)
            .max(1);
        let mut chart = ChartBuilder::on(area)
            .caption("impact X by fall mode", font(20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(range.clone(), 0.0..f64::from(top) * 1.1)?;
        chart
            .configure_mesh()
            .x_desc("impact X (m)")
            .y_desc("samples")
            .label_style(font(13))
            .axis_desc_style(font(15))
            .draw()?;
        for (m, colour) in COLOURS.iter().enumerate() {
            let bars = counts
                .iter()
                .enumerate()
                .filter(|(_, c)| c[m] > 0)
                .map(|(b, c)| {
                    let below: u32 = c[..m].iter().sum();
                    let x0 = range.start + b as f64 * width;
                    Rectangle::new(
                        [
                            (x0, f64::from(below)),
                            (x0 + width, f64::from(below + c[m])),
                        ],
                        colour.filled(),
                    )
                });
            let series = chart.draw_series(bars)?;
            if self.points.iter().any(|p| p.0 == m) {
                let c = *colour;
                series.label(KINDS[m].label()).legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 12, y + 5)], c.filled())
                });
            }
        }
        for (label, x, colour) in &self.marks {
            let c = *colour;
            chart
                .draw_series(LineSeries::new(
                    [(*x, 0.0), (*x, f64::from(top) * 1.05)],
                    c.stroke_width(2),
                ))?
                .label(label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .label_font(font(13))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
        Ok(())
    }

    fn cdf<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let n = self.points.len().max(1) as f64;
        // Dvoretzky–Kiefer–Wolfowitz with Massart's constant: ε = √(ln(2/0.05) / 2n).
        let eps = ((2.0f64 / 0.05).ln() / (2.0 * n)).sqrt();
        let mut chart = ChartBuilder::on(area)
            .caption("empirical CDF with its 95 % band", font(20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(self.x_range(), 0.0..1.0)?;
        chart
            .configure_mesh()
            .x_desc("impact X (m)")
            .y_desc("P(X ≤ x)")
            .label_style(font(13))
            .axis_desc_style(font(15))
            .draw()?;
        let steps = |shift: f64| {
            let mut line = Vec::with_capacity(2 * self.points.len());
            for (i, &(_, x)) in self.points.iter().enumerate() {
                let before = (i as f64 / n + shift).clamp(0.0, 1.0);
                let after = ((i + 1) as f64 / n + shift).clamp(0.0, 1.0);
                line.push((x, before));
                line.push((x, after));
            }
            line
        };
        let band = RGBColor(70, 130, 180).mix(0.5);
        chart
            .draw_series(LineSeries::new(steps(eps), band.stroke_width(1)))?
            .label(format!("95 % band (±{eps:.3})"))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], band.stroke_width(1))
            });
        chart.draw_series(LineSeries::new(steps(-eps), band.stroke_width(1)))?;
        chart
            .draw_series(LineSeries::new(steps(0.0), BLACK.stroke_width(2)))?
            .label("empirical CDF")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK.stroke_width(2)));
        chart
            .configure_series_labels()
            .label_font(font(13))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()?;
        Ok(())
    }
}

impl Figure for Footprint {
    fn size(&self) -> (u32, u32) {
        (1400, 560)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let root = root.titled(&self.title, font(22))?;
        let (left, right) = root.split_horizontally(760);
        self.histogram(&left)?;
        self.cdf(&right)
    }
}

pub fn save(
    target: &super::plot::Target,
    summary: &Summary,
    acc: &Accumulator,
    force: bool,
) -> Result<(), CliError> {
    super::plot::save(target, &Footprint::new(summary, acc), force)
}
