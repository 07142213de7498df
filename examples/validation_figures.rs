//! Draws the figures of docs/validation.md into docs/figures/ as SVG. Run from the repository
//! root with
//!
//! ```text
//! cargo run --release --example validation_figures
//! ```

mod validation_data;

use plotters::coord::Shift;
use plotters::prelude::*;
use std::error::Error;
use tumble_core::model::atmosphere::ussa76_density;
use tumble_core::sim::mode::ModeKind;
use tumble_core::solver::{Dopri5, Rosenbrock23};
use validation_data::*;

type DrawResult = Result<(), Box<dyn Error>>;

const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const OUT: &str = "docs/figures";

fn font(size: u32) -> TextStyle<'static> {
    (FAMILY, size).into_font().into()
}

fn main() -> DrawResult {
    plotters::style::register_font(FAMILY, FontStyle::Normal, FONT)
        .map_err(|_| "the bundled font does not parse")?;
    std::fs::create_dir_all(OUT)?;
    small_angle(&format!("{OUT}/small_angle.svg"))?;
    convergence(&format!("{OUT}/convergence.svg"))?;
    atmosphere(&format!("{OUT}/ussa76_density.svg"))?;
    mode_map(&format!("{OUT}/mode_map.svg"))?;
    println!("wrote {OUT}/small_angle.svg, convergence.svg, ussa76_density.svg, mode_map.svg");
    Ok(())
}

fn legend<'a, DB, CT>(chart: &mut ChartContext<'a, DB, CT>, at: SeriesLabelPosition) -> DrawResult
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: plotters::coord::CoordTranslate,
{
    chart
        .configure_series_labels()
        .label_font(font(14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(at)
        .draw()?;
    Ok(())
}

/// (a) α(t) of the small-angle oscillation, numeric and closed form, and their difference.
fn small_angle(path: &str) -> DrawResult {
    let inputs = small_angle_direct("5000", "-1.5", "200", "0.5");
    let points = against_euler(&inputs);
    let exact = euler_solution(&inputs);
    let root = SVGBackend::new(path, (1100, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "Small-angle closed form against DOPRI5 (direct, constant air, m = 5000 kg, C_D0 = 1, rtol 1e-10)",
        font(18),
    )?;
    let (top, bottom) = root.split_vertically(470);
    let top_max = points
        .iter()
        .map(|p| p.2.abs())
        .fold(0.0, f64::max)
        .to_degrees()
        * 1.1;
    let mut chart = ChartBuilder::on(&top)
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..200.0, -top_max..top_max)?;
    chart
        .configure_mesh()
        .x_desc("time t (s)")
        .y_desc("α (deg)")
        .label_style(font(13))
        .axis_desc_style(font(15))
        .draw()?;
    let fine = (0..=4000).map(|k| {
        let t = k as f64 * 0.05;
        (t, exact.alpha(t).to_degrees())
    });
    chart
        .draw_series(LineSeries::new(fine, BLACK.stroke_width(2)))?
        .label("closed form α = √τ [C cos(β ln τ / 2) + D sin(β ln τ / 2)]")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    let red = RGBColor(205, 60, 50);
    chart
        .draw_series(
            points
                .iter()
                .step_by(2)
                .map(|p| Circle::new((p.0, p.1.to_degrees()), 3, red.filled())),
        )?
        .label("DOPRI5, every 1 s")
        .legend(move |(x, y)| Circle::new((x + 10, y), 3, red.filled()));
    legend(&mut chart, SeriesLabelPosition::UpperLeft)?;

    let errors: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (p.0, (p.1 - p.2).to_degrees()))
        .collect();
    let e_max = errors.iter().map(|e| e.1.abs()).fold(0.0, f64::max) * 1.15;
    let rel = relative_max_error(&points);
    let mut chart = ChartBuilder::on(&bottom)
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .caption(
            format!("difference (max |α − α_exact| / max |α_exact| = {rel:.1e}, allowed 1e-8)"),
            font(15),
        )
        .build_cartesian_2d(0.0..200.0, -e_max..e_max)?;
    chart
        .configure_mesh()
        .x_desc("time t (s)")
        .y_desc("α − α_exact (deg)")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style(font(13))
        .axis_desc_style(font(15))
        .draw()?;
    chart.draw_series(LineSeries::new(errors, red.stroke_width(2)))?;
    root.present()?;
    Ok(())
}

/// (b) Fixed-step error against the step on the convergence test's problem, log-log.
fn convergence(path: &str) -> DrawResult {
    let steps = [10u32, 20, 40, 80, 160, 320, 640];
    let dopri: Vec<(f64, (f64, f64))> = steps
        .iter()
        .map(|&n| (2.0 / n as f64, fixed_step_errors(Dopri5::new(), n)))
        .collect();
    let ros: Vec<(f64, (f64, f64))> = steps
        .iter()
        .map(|&n| (2.0 / n as f64, fixed_step_errors(Rosenbrock23::new(), n)))
        .collect();
    // The observed orders the test checks: DOPRI5 80 → 160 steps, Rosenbrock 40 → 80.
    let slope = |s: &[(f64, (f64, f64))], i: usize, dense: bool| {
        let pick = |k: usize| if dense { s[k].1.1 } else { s[k].1.0 };
        (pick(i) / pick(i + 1)).log2()
    };
    let root = SVGBackend::new(path, (1000, 720)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Observed convergence at fixed steps: y₁' = −2t y₁², y₂' = y₁ on [0, 2]",
            font(20),
        )
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d((2e-3..0.3).log_scale(), (1e-17..1e-1).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("step h")
        .y_desc("max error")
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style(font(13))
        .axis_desc_style(font(15))
        .draw()?;
    let series = [
        (
            &dopri,
            false,
            RGBColor(40, 90, 170),
            format!("DOPRI5 end point, slope {:.2}", slope(&dopri, 3, false)),
        ),
        (
            &dopri,
            true,
            RGBColor(110, 170, 230),
            format!("DOPRI5 dense output, slope {:.2}", slope(&dopri, 3, true)),
        ),
        (
            &ros,
            false,
            RGBColor(190, 60, 40),
            format!(
                "Rosenbrock 2(3) end point, slope {:.2}",
                slope(&ros, 2, false)
            ),
        ),
        (
            &ros,
            true,
            RGBColor(240, 150, 110),
            format!(
                "Rosenbrock 2(3) dense output, slope {:.2}",
                slope(&ros, 2, true)
            ),
        ),
    ];
    for (data, dense, colour, label) in series {
        let pts: Vec<(f64, f64)> = data
            .iter()
            .map(|(h, (e, d))| (*h, if dense { *d } else { *e }))
            .filter(|p| p.1 > 0.0)
            .collect();
        // Dense output dashed with hollow markers: Rosenbrock's two curves coincide.
        let style = colour.stroke_width(2);
        if dense {
            chart.draw_series(DashedLineSeries::new(pts.clone(), 8, 6, style))?;
            chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 7, style)))?;
        } else {
            chart.draw_series(LineSeries::new(pts.clone(), style))?;
            chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, colour.filled())))?;
        }
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
            .label(label)
            .legend(move |(x, y)| {
                let e = EmptyElement::at((x, y));
                if dense {
                    e + Circle::new((10, 0), 6, style)
                } else {
                    e + Circle::new((10, 0), 4, colour.filled())
                }
            });
    }
    legend(&mut chart, SeriesLabelPosition::LowerRight)?;
    root.present()?;
    Ok(())
}

/// (c) The USSA76 density profile with the standard's reference values marked.
fn atmosphere(path: &str) -> DrawResult {
    let root = SVGBackend::new(path, (1100, 650)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "USSA76 density: tumble's model (line) and the standard's values (points)",
        font(20),
    )?;
    let (left, right) = root.split_horizontally(550);
    panel(&left, 100.0, 1e-7..2.0)?;
    panel(&right, 1000.0, 1e-15..2.0)?;
    root.present()?;
    Ok(())
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    top_km: f64,
    rho: std::ops::Range<f64>,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(area)
        .caption(format!("0 to {top_km} km"), font(16))
        .margin(14)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(rho.log_scale(), 0.0..top_km)?;
    chart
        .configure_mesh()
        .x_desc("density ρ (kg/m³)")
        .y_desc("geometric altitude Z (km)")
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .label_style(font(13))
        .axis_desc_style(font(15))
        .draw()?;
    let line = (0..=2000).map(|k| {
        let z_km = top_km * k as f64 / 2000.0;
        (ussa76_density(z_km * 1000.0), z_km)
    });
    let blue = RGBColor(40, 90, 170);
    chart
        .draw_series(LineSeries::new(line, blue.stroke_width(2)))?
        .label("tumble")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], blue.stroke_width(2)));
    let red = RGBColor(205, 60, 50);
    chart
        .draw_series(
            USSA76_REFERENCE
                .iter()
                .filter(|(z, _)| *z <= top_km * 1000.0)
                .map(|&(z, r)| Circle::new((r, z / 1000.0), 5, red.stroke_width(2))),
        )?
        .label("the 1976 standard")
        .legend(move |(x, y)| Circle::new((x + 10, y), 5, red.stroke_width(2)));
    legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    Ok(())
}

/// (d) Simulated fall mode over (α₀, α̇₀) with the pendulum separatrix |α̇₀| = ω₀|cos α₀|.
fn mode_map(path: &str) -> DrawResult {
    let g = ariane_map("-180:180:5", "-10:10:0.5");
    let base = preset_with("ariane5-frm", &[]);
    let w0 = pendulum_rate(&base).to_degrees();
    let (dx, dy) = (2.5, 0.25);
    let root = SVGBackend::new(path, (1100, 760)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "ariane5-frm: simulated fall mode and the pendulum separatrix (reduced, root plus, 200 s)",
            font(19),
        )
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(-180.0 - dx..180.0 + dx, -10.0 - dy..10.0 + dy)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("initial angle of attack α₀ (deg)")
        .y_desc("initial pitch rate α̇₀ (deg/s)")
        .label_style(font(13))
        .axis_desc_style(font(15))
        .draw()?;
    let colours = [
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
    for (shown, name, colour) in colours {
        let cells: Vec<_> = g
            .cells
            .iter()
            .filter(|c| c.mode.as_ref().ok().map(|m| m.kind) == shown)
            .collect();
        if cells.is_empty() {
            continue;
        }
        chart
            .draw_series(cells.into_iter().map(|c| {
                Rectangle::new(
                    [(c.x - dx, c.y - dy), (c.x + dx, c.y + dy)],
                    colour.filled(),
                )
            }))?
            .label(name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], colour.filled()));
    }
    let curve = |sign: f64| {
        (0..=720).map(move |k| {
            let a = -180.0 + k as f64 * 0.5;
            (a, sign * w0 * a.to_radians().cos().abs())
        })
    };
    let line = BLACK.stroke_width(3);
    chart
        .draw_series(LineSeries::new(curve(1.0), line))?
        .label(format!("separatrix |α̇₀| = ω₀ |cos α₀|, ω₀ = {w0:.2} deg/s"))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], line));
    chart.draw_series(LineSeries::new(curve(-1.0), line))?;
    let cases = [
        (85.0, 1.0),
        (82.0, 1.0),
        (80.0, 1.0),
        (65.0, 1.0),
        (45.0, 1.0),
        (5.0, 1.0),
        (-115.0, 1.0),
        (85.0, 0.0),
        (85.0, -1.0),
        (5.0, 4.0),
        (5.0, 8.0),
    ];
    chart
        .draw_series(
            cases
                .iter()
                .map(|&p| Cross::new(p, 6, WHITE.stroke_width(2))),
        )?
        .label("reference cases")
        .legend(|(x, y)| Cross::new((x + 10, y), 6, BLACK.stroke_width(2)));
    legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    root.present()?;
    Ok(())
}
