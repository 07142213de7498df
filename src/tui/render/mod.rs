//! Drawing: a pure function of the app state, one function per pane.

mod bars;
mod charts;
mod dispersion;
mod help;
mod layout;
pub mod look;
mod params;
mod plot;
pub use plot::MAX_POINTS as CURVE_POINTS;
mod popup;
mod summary;
mod sweep;

use crate::tui::app::{App, Mode};
use layout::{MIN_HEIGHT, MIN_WIDTH};
use look::Look;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::widgets::{Paragraph, Wrap};

pub fn draw(frame: &mut Frame, app: &App) {
    let look = Look {
        ascii: app.ascii,
        mono: app.mono,
    };
    let area = frame.area();
    if !layout::fits(area) {
        too_small(frame, area, look);
    } else {
        let legend_rows = |width| charts::legend_rows(app, look, width);
        let wanted = layout::Wanted {
            summary_lines: summary::wanted_lines(app),
            summary_columns: summary::wanted_columns(app),
            legend_rows: &legend_rows,
            dial: charts::animated(app).is_some(),
        };
        let areas = layout::areas(area, app, &wanted);
        bars::title(frame, areas.title, app, look);
        if let Some(view) = &app.sweep.view {
            sweep::render(frame, areas.body, app, view, look);
        } else {
            let pane = app
                .dispersion
                .view
                .as_ref()
                .and_then(|view| Some((view, dispersion::cover(&areas, app)?)));
            // What the dispersion pane covers whole is not drawn only to be cleared.
            let shown = |r: Rect| !pane.is_some_and(|(_, c)| c.union(r) == c);
            for (i, rect) in areas.params.iter().enumerate() {
                if shown(*rect) {
                    params::render(frame, *rect, app, look, i);
                }
            }
            if shown(areas.summary) {
                summary::render(frame, areas.summary, app, look);
            }
            if shown(areas.legend) {
                charts::legend(frame, areas.legend, app, look);
            }
            if shown(areas.trajectory) {
                charts::trajectory(frame, areas.trajectory, app, look);
            }
            if let Some(dial) = areas.dial.filter(|d| shown(*d)) {
                charts::attitude_dial(frame, dial, app, look);
            }
            if shown(areas.alpha) {
                charts::alpha(frame, areas.alpha, app, look);
            }
            if shown(areas.speed) {
                charts::speed(frame, areas.speed, app, look);
            }
            if let Some((view, area)) = pane {
                dispersion::render(frame, area, view, look);
            }
        }
        bars::status(frame, areas.status, app, look);
        match &app.mode {
            Mode::Help => help::render(frame, area, app, look),
            Mode::Normal | Mode::Edit { .. } => {}
            _ => popup::render(frame, area, app, look),
        }
    }
    look.finish(frame.buffer_mut());
}

fn too_small(frame: &mut Frame, area: Rect, look: Look) {
    let text = format!(
        "Window too small ({}×{}): tumble needs at least {MIN_WIDTH}×{MIN_HEIGHT}. Enlarge it, or press q to quit.",
        area.width, area.height
    );
    frame.render_widget(
        Paragraph::new(look.t(&text).into_owned())
            .style(Style::default().fg(Color::Yellow))
            .wrap(Wrap { trim: true }),
        area,
    );
}
