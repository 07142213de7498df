//! Trajectory, α(t) and V(t), one curve per run, overlaid with a legend: the figure of a run or
//! of a sweep.

use super::{DrawResult, Figure, draw_legend, font, on_axis, span};
use plotters::coord::Shift;
use plotters::prelude::*;
use tumble_core::model::formulation::Sample;

/// Legend entries past which only every k-th curve is named.
const MAX_LEGEND: usize = 12;

pub struct Curve<'a> {
    pub label: String,
    pub samples: &'a [Sample],
}

pub struct Curves<'a> {
    pub title: String,
    pub curves: Vec<Curve<'a>>,
}

impl<'a> Curves<'a> {
    /// The figure of one run, titled by its preset and settings.
    pub fn single(inputs: &tumble_core::model::Inputs, run: &'a tumble_core::sim::Run) -> Self {
        let s = &run.summary;
        Curves {
            title: format!(
                "{}: {}, {}",
                inputs.name,
                s.mode.kind.label(),
                tumble_core::report::model_label(s)
            ),
            curves: vec![Curve {
                label: String::new(),
                samples: &run.samples,
            }],
        }
    }
}

/// The samples up to and including the first one at or below the ground: the flight a
/// range-safety zone cares about (runs may go on past ground contact).
fn to_ground(samples: &[Sample]) -> &[Sample] {
    let end = samples
        .iter()
        .position(|s| s.altitude <= 0.0)
        .map_or(samples.len(), |i| i + 1);
    &samples[..end]
}

impl Curves<'_> {
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        (caption, x_desc, y_desc): (&str, &str, &str),
        point: impl Fn(&Sample) -> (f64, f64),
        part: impl Fn(&[Sample]) -> &[Sample],
        legend: bool,
    ) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        // Kept on the axis, like the span: plotters overflows on a point far outside it.
        let point = |s: &Sample| {
            let (x, y) = point(s);
            (on_axis(x), on_axis(y))
        };
        let points = || {
            self.curves
                .iter()
                .flat_map(|c| part(c.samples).iter().map(&point))
        };
        let mut chart = ChartBuilder::on(area)
            .caption(caption, font(20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(span(points().map(|p| p.0)), span(points().map(|p| p.1)))?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .label_style(font(13))
            .axis_desc_style(font(15))
            .draw()?;
        let every = self.curves.len().div_ceil(MAX_LEGEND);
        for (i, c) in self.curves.iter().enumerate() {
            let colour = Palette99::pick(i).to_rgba();
            let series = chart.draw_series(LineSeries::new(
                part(c.samples).iter().map(&point),
                colour.stroke_width(2),
            ))?;
            if legend && !c.label.is_empty() && i % every == 0 {
                series.label(c.label.as_str()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            }
        }
        if legend && self.curves.iter().any(|c| !c.label.is_empty()) {
            draw_legend(&mut chart)?;
        }
        Ok(())
    }
}

impl Figure for Curves<'_> {
    fn size(&self) -> (u32, u32) {
        (1200, 900)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let root = root.titled(&self.title, font(22))?;
        let (top, bottom) = root.split_vertically(440);
        let (left, right) = bottom.split_horizontally(600);
        self.panel(
            &top,
            (
                "trajectory (to the ground)",
                "downrange X (m)",
                "altitude Z (m)",
            ),
            |s| (s.x, s.altitude),
            to_ground,
            true,
        )?;
        self.panel(
            &left,
            ("angle of attack", "time t (s)", "α (deg)"),
            |s| (s.t, s.alpha.to_degrees()),
            whole,
            false,
        )?;
        self.panel(
            &right,
            ("speed", "time t (s)", "V (m/s, free-fall frame)"),
            |s| (s.t, s.frame_speed),
            whole,
            false,
        )
    }
}

fn whole(samples: &[Sample]) -> &[Sample] {
    samples
}
