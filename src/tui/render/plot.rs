//! A chart from plain series: bounds, labelled axes and legend, shared by the three charts.

use super::look::Look;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType};
use tumble_core::model::formulation::Sample;

pub struct Series {
    pub points: Vec<(f64, f64)>,
    pub style: Style,
    pub marker: Marker,
    pub graph: GraphType,
}

impl Series {
    pub fn line(points: Vec<(f64, f64)>, style: Style, marker: Marker) -> Self {
        Self {
            points,
            style,
            marker,
            graph: GraphType::Line,
        }
    }

    pub fn scatter(points: Vec<(f64, f64)>, style: Style, marker: Marker) -> Self {
        Self {
            graph: GraphType::Scatter,
            ..Self::line(points, style, marker)
        }
    }
}

pub struct Axes<'a> {
    pub title: &'a str,
    pub x_title: &'a str,
    pub y_title: &'a str,
    pub x: [f64; 2],
    pub y: [f64; 2],
    /// Names and colours shown in the title: a legend inside the plot would hide curves.
    pub legend: Vec<(String, Style)>,
}

pub fn draw(frame: &mut Frame, area: Rect, look: Look, axes: &Axes, series: &[Series]) {
    let datasets: Vec<Dataset> = series
        .iter()
        .map(|s| {
            Dataset::default()
                .data(&s.points)
                .style(s.style)
                .marker(s.marker)
                .graph_type(s.graph)
        })
        .collect();
    // The name and unit take the middle label: an axis title would sit inside the plot
    // and hide what is drawn there (the impact, at the trajectory's bottom right). Where the
    // chart is too small for the middle label beside the ticks, it moves to the title, so
    // that no label is ever drawn over a tick.
    let x_ticks = [
        tick(axes.x[0], axes.x[1] - axes.x[0]),
        tick(axes.x[1], axes.x[1] - axes.x[0]),
    ];
    let y_ticks = [
        tick(axes.y[0], axes.y[1] - axes.y[0]),
        tick(axes.y[1], axes.y[1] - axes.y[0]),
    ];
    let x_title = look.t(axes.x_title).into_owned();
    let y_title = look.t(axes.y_title).into_owned();
    let width = |s: &str| s.chars().count() as u16;
    let inner_width = area.width.saturating_sub(2);
    // As ratatui lays labels out: the y labels take at most a third of the width, the x
    // labels a third of the plot each, less a space.
    let fit_y = |t: &str| area.height >= 7 && width(t) <= inner_width / 3;
    let y_title = shortest_fitting(&y_title, fit_y);
    let y_label_width = y_ticks
        .iter()
        .map(|t| width(t))
        .chain(y_title.iter().map(|t| width(t)))
        .max()
        .unwrap_or(0);
    let third = inner_width.saturating_sub(y_label_width + 1) / 3;
    let fit_x = |t: &str| width(t) < third;
    let x_title = shortest_fitting(&x_title, fit_x);
    let (x_fits, y_fits) = (x_title.is_some(), y_title.is_some());
    let x_title = x_title.unwrap_or_default();
    let y_title = y_title.unwrap_or_default();
    let axis = |ticks: &[String; 2], title: &str, fits: bool, [lo, hi]: [f64; 2]| {
        let mut labels = vec![Span::raw(ticks[0].clone())];
        if fits {
            labels.push(Span::styled(title.to_string(), look.dim()));
        }
        labels.push(Span::raw(ticks[1].clone()));
        Axis::default().bounds([lo, hi]).labels(labels)
    };
    let mut moved = Vec::new();
    for (name, fits) in [(axes.y_title, y_fits), (axes.x_title, x_fits)] {
        if !fits {
            moved.push(Span::styled(format!("{} ", look.t(name)), look.dim()));
        }
    }
    // The title whole, or what comes before its comma (`V(t)` of `V(t), free-fall frame`)
    // rather than cut at the border.
    let room = usize::from(area.width.saturating_sub(2));
    let moved_width: usize = moved.iter().map(|s| s.content.chars().count()).sum();
    let whole = format!(" {} ", look.t(axes.title));
    let name = match axes.title.split_once(", ") {
        Some((short, _)) if whole.chars().count() + moved_width > room => {
            format!(" {} ", look.t(short))
        }
        _ => whole,
    };
    let mut title = vec![Span::styled(name, look.title())];
    title.extend(moved);
    // Legend entries as they fit the top border: whole, else their first word (`pinned`
    // for `pinned ariane5-frm`), else none; the curves' names come first.
    let mut used: usize = title.iter().map(|s| s.content.chars().count()).sum();
    for (name, style) in &axes.legend {
        let name = look.t(name);
        let first = name.split(' ').next().unwrap_or_default();
        let entry = [name.as_ref(), first]
            .into_iter()
            .map(|n| format!("{n} "))
            .find(|e| used + e.chars().count() <= room);
        if let Some(entry) = entry {
            used += entry.chars().count();
            title.push(Span::styled(entry, *style));
        }
    }
    let chart = Chart::new(datasets)
        .block(Block::bordered().title(Line::from(title)))
        .x_axis(axis(&x_ticks, &x_title, x_fits, axes.x))
        .y_axis(axis(&y_ticks, &y_title, y_fits, axes.y))
        .legend_position(None);
    frame.render_widget(chart, area);
}

/// An axis name as it fits: whole (`α (deg)`), its unit alone (`(deg)`), or not at all.
fn shortest_fitting(title: &str, fits: impl Fn(&str) -> bool) -> Option<String> {
    let unit = title.find(" (").map(|i| &title[i + 1..]);
    std::iter::once(title)
        .chain(unit)
        .find(|t| fits(t))
        .map(str::to_string)
}

/// The smallest and largest of `values`, widened when they coincide.
/// Most points one curve draws: far more than a Braille canvas has columns, and few enough
/// that a run with a million samples still redraws at animation speed.
pub const MAX_POINTS: usize = 2000;

/// Evenly spaced samples of a curve, at most `MAX_POINTS`, always ending with the last.
pub fn thin(samples: &[Sample]) -> impl Iterator<Item = &Sample> {
    let step = samples.len().div_ceil(MAX_POINTS).max(1);
    let last = samples.len().checked_sub(1).filter(|&l| l % step != 0);
    samples
        .iter()
        .step_by(step)
        .chain(last.map(|l| &samples[l]))
}

pub fn bounds(values: impl Iterator<Item = f64>, pad: f64) -> [f64; 2] {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return [0.0, 1.0];
    }
    let span = hi - lo;
    if span <= 1e-9 * lo.abs().max(1.0) {
        return [lo - 1.0, hi + 1.0];
    }
    [lo - pad * span, hi + pad * span]
}

/// An axis label with as many decimals as the axis span needs.
pub fn tick(v: f64, span: f64) -> String {
    let v = if v.abs() < 1e-9 * span.abs() { 0.0 } else { v };
    if v.abs() >= 1e4 {
        crate::tui::values::compact(v)
    } else if span >= 20.0 {
        format!("{v:.0}")
    } else if span >= 2.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.3}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_short_curves_whole_and_long_ones_short_with_their_end() {
        let samples: Vec<Sample> = (0..10)
            .map(|k| Sample {
                t: k as f64,
                ..Sample::default()
            })
            .collect();
        assert_eq!(thin(&samples).count(), 10);
        let long: Vec<Sample> = (0..1_000_001)
            .map(|k| Sample {
                t: k as f64,
                ..Sample::default()
            })
            .collect();
        let kept: Vec<f64> = thin(&long).map(|s| s.t).collect();
        assert!(kept.len() <= MAX_POINTS + 1, "{}", kept.len());
        assert_eq!((kept[0], *kept.last().unwrap()), (0.0, 1_000_000.0));
        assert!(kept.windows(2).all(|w| w[0] < w[1]));
        assert!(thin(&[]).next().is_none());
    }
}
