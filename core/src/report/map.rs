//! A mode map as `tumble map --format json` prints it, and as the Python package returns it.

use crate::sim::mode::FallMode;
use crate::sweep::map::{Cell, Grid};
use serde::Serialize;

#[derive(Serialize)]
pub struct Axis<'a> {
    pub param: &'a str,
    pub values: &'a [f64],
}

#[derive(Serialize)]
pub struct JsonCell<'a> {
    pub x: f64,
    pub y: f64,
    pub mode: Option<&'a FallMode>,
    pub predicted: &'static str,
    pub agrees: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

#[derive(Serialize)]
pub struct JsonGrid<'a> {
    pub x: Axis<'a>,
    pub y: Axis<'a>,
    pub cells: Vec<JsonCell<'a>>,
}

/// What the pendulum picture predicts for the cell: `"FRM"` or `"OM"`.
pub fn predicted(cell: &Cell) -> &'static str {
    if cell.predicted_tumbling { "FRM" } else { "OM" }
}

impl<'a> JsonGrid<'a> {
    pub fn new(g: &'a Grid) -> Self {
        Self {
            x: Axis {
                param: &g.x_key,
                values: &g.xs,
            },
            y: Axis {
                param: &g.y_key,
                values: &g.ys,
            },
            cells: g
                .cells
                .iter()
                .map(|c| JsonCell {
                    x: c.x,
                    y: c.y,
                    mode: c.mode.as_ref().ok(),
                    predicted: predicted(c),
                    agrees: c.agrees(),
                    error: c.mode.as_ref().err().map(ToString::to_string),
                })
                .collect(),
        }
    }
}
