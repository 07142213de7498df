//! The mode map as a figure: one coloured cell per grid point and, over it, the boundary that
//! the pendulum picture of docs/model.md, "Reference cases" predicts.

use super::{DrawResult, Figure, draw_legend, font, on_axis};
use plotters::coord::Shift;
use plotters::prelude::*;
use tumble_core::sim::mode::ModeKind;
use tumble_core::sweep::map::Grid;

pub struct ModeMap<'a> {
    pub title: String,
    pub x_desc: String,
    pub y_desc: String,
    pub grid: &'a Grid,
}

/// What a cell shows: a mode, or a failed run.
const LEGEND: [(Option<ModeKind>, &str, RGBColor); 6] = [
    (Some(ModeKind::Oscillatory), "OM", RGBColor(70, 130, 180)),
    (Some(ModeKind::FullRevolution), "FRM", RGBColor(205, 80, 60)),
    (Some(ModeKind::FrmToOm), "FRM->OM", RGBColor(240, 170, 60)),
    (Some(ModeKind::OmToFrm), "OM->FRM", RGBColor(150, 90, 170)),
    (
        Some(ModeKind::Undetermined),
        "undetermined",
        RGBColor(190, 190, 190),
    ),
    (None, "run failed", RGBColor(40, 40, 40)),
];

/// Cell edges for sorted grid values: midpoints between neighbours, and half a spacing
/// beyond each end; halves are taken first so that ±1e308 do not overflow, and the edges are
/// kept on the axis.
fn edges(values: &[f64]) -> Vec<f64> {
    let n = values.len();
    let half_gap = |a: f64, b: f64| 0.5 * b - 0.5 * a;
    let mut e = Vec::with_capacity(n + 1);
    if n == 1 {
        let pad = 0.5f64.max(values[0].abs() * 0.05);
        e.extend([values[0] - pad, values[0] + pad]);
    } else {
        e.push(values[0] - half_gap(values[0], values[1]));
        e.extend(values.windows(2).map(|w| 0.5 * w[0] + 0.5 * w[1]));
        e.push(values[n - 1] + half_gap(values[n - 2], values[n - 1]));
    }
    e.into_iter().map(on_axis).collect()
}

impl Figure for ModeMap<'_> {
    fn size(&self) -> (u32, u32) {
        (1000, 760)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let g = self.grid;
        let (xe, ye) = (edges(&g.xs), edges(&g.ys));
        let (nx, ny) = (g.xs.len(), g.ys.len());
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, font(22))
            .margin(16)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(xe[0]..xe[nx], ye[0]..ye[ny])?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(self.x_desc.as_str())
            .y_desc(self.y_desc.as_str())
            .label_style(font(13))
            .axis_desc_style(font(15))
            .draw()?;
        let rect = |i: usize, j: usize| [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])];
        for (shown, name, colour) in LEGEND {
            let cells: Vec<_> = (0..nx * ny)
                .map(|k| (k % nx, k / nx))
                .filter(|&(i, j)| g.cell(i, j).mode.as_ref().ok().map(|m| m.kind) == shown)
                .collect();
            if cells.is_empty() {
                continue;
            }
            chart
                .draw_series(
                    cells
                        .into_iter()
                        .map(|(i, j)| Rectangle::new(rect(i, j), colour.filled())),
                )?
                .label(name)
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 6), (x + 14, y + 6)], colour.filled())
                });
        }
        let mut boundary = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                let here = g.cell(i, j).predicted_tumbling;
                if i + 1 < nx && g.cell(i + 1, j).predicted_tumbling != here {
                    boundary.push(vec![(xe[i + 1], ye[j]), (xe[i + 1], ye[j + 1])]);
                }
                if j + 1 < ny && g.cell(i, j + 1).predicted_tumbling != here {
                    boundary.push(vec![(xe[i], ye[j + 1]), (xe[i + 1], ye[j + 1])]);
                }
            }
        }
        let line = BLACK.stroke_width(3);
        chart
            .draw_series(boundary.into_iter().map(|p| PathElement::new(p, line)))?
            .label("pendulum prediction")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], line));
        draw_legend(&mut chart)
    }
}

#[cfg(test)]
mod tests {
    use super::edges;

    #[test]
    fn edges_sit_between_values_and_half_a_step_outside() {
        assert_eq!(edges(&[0.0, 10.0, 30.0]), [-5.0, 5.0, 20.0, 40.0]);
        assert_eq!(edges(&[2.0]), [1.5, 2.5]);
    }
}
