use super::*;
use std::sync::mpsc;
use std::time::Duration;
use tumble_core::RunError;
use tumble_core::model::formulation::Sample;
use tumble_core::solver::SolveError;
use tumble_core::sweep::map::{Cell, Grid};

/// Draws `figure` as SVG on another thread; `None` if it has not finished within a minute.
fn drawn<F: Figure + Send + 'static>(figure: F) -> Option<Result<usize, String>> {
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(svg(&figure).map(|b| b.len()).map_err(|e| e.to_string()));
    });
    receive.recv_timeout(Duration::from_secs(60)).ok()
}

struct Owned(Vec<Sample>);

impl Figure for Owned {
    fn size(&self) -> (u32, u32) {
        (600, 450)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let curves = Curves {
            title: "extreme".into(),
            curves: vec![Curve {
                label: "a".into(),
                samples: &self.0,
            }],
        };
        curves.draw(root)
    }
}

#[test]
fn spans_that_overflow_are_kept_on_the_axis() {
    for values in [
        [-1.72e308, 1.72e308],
        [1.72e308, 1.72e308],
        [f64::MAX, -f64::MAX],
    ] {
        let r = span(values.into_iter());
        assert!(r.start.is_finite() && r.end.is_finite() && (r.end - r.start).is_finite());
        assert!(r.end > r.start, "{r:?}");
    }
    let r = span([1e15, 1e15 + 0.125].into_iter());
    assert!(r.end - r.start >= 0.125, "{r:?}");
}

#[test]
fn curves_at_the_limits_of_f64_draw_and_return() {
    let samples = [-1.72e308, 0.0, 1.72e308]
        .into_iter()
        .map(|v: f64| Sample {
            t: v.abs(),
            x: v,
            altitude: -v,
            frame_speed: v,
            alpha: v,
            ..Sample::default()
        })
        .collect();
    let result = drawn(Owned(samples)).expect("drawing returns");
    assert!(result.is_ok(), "{result:?}");
}

#[test]
fn a_map_over_plus_and_minus_1e308_draws_and_returns() {
    let failed = || Err(RunError::Solve(SolveError::NonFinite { t: 0.0 }));
    let (xs, ys) = (vec![-1e308, 1e308], vec![-f64::MAX, 0.0, f64::MAX]);
    let cells = ys
        .iter()
        .flat_map(|&y| {
            xs.iter().map(move |&x| Cell {
                x,
                y,
                mode: failed(),
                predicted_tumbling: x > 0.0,
            })
        })
        .collect();
    let grid: &'static Grid = Box::leak(Box::new(Grid {
        x_key: "initial.alpha_rate_deg_s".into(),
        y_key: "rocket.mass_kg".into(),
        xs,
        ys,
        cells,
    }));
    let map = ModeMap {
        title: "extreme".into(),
        x_desc: "x".into(),
        y_desc: "y".into(),
        grid,
    };
    let result = drawn(map).expect("drawing returns");
    assert!(result.is_ok(), "{result:?}");
}
