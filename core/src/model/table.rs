//! User coefficient tables (docs/model.md, "Coefficient tables"): a CSV of `alpha_deg` and
//! either `cl, cd, cm` (wind axes) or `cn, ca, cm` (body axes), over a whole turn or half of
//! one, interpolated by a periodic monotone cubic (PCHIP, Fritsch–Carlson slopes as SciPy's
//! `PchipInterpolator` takes them) so that the data's shape is kept. Every rule is checked
//! when the file loads, and a refusal names the file, the line and the rule.

use super::aero::Coefficients;
use std::f64::consts::TAU;

/// A refusal: which file, which line (1-based) and which rule.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {rule}")]
pub struct TableError {
    pub file: String,
    pub line: usize,
    pub rule: String,
}

/// One coefficient over a whole turn: knots in radians from `x[0]` to `x[0] + 2π`, the last
/// value equal to the first, and the PCHIP slope at each knot.
#[derive(Debug, Clone, PartialEq)]
struct Periodic {
    x: Vec<f64>,
    y: Vec<f64>,
    d: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    lift: Periodic,
    drag: Periodic,
    moment: Periodic,
}

const WIND_AXES: [&str; 3] = ["cl", "cd", "cm"];
const BODY_AXES: [&str; 3] = ["cn", "ca", "cm"];
/// Angles closer than this (degrees) count as equal: the span and the end rows.
const ANGLE_TOLERANCE_DEG: f64 = 1e-9;

impl Table {
    /// Parses and checks a table; `file` names it in refusals.
    pub fn parse(text: &str, file: &str) -> Result<Self, TableError> {
        let refuse = |line: usize, rule: String| TableError {
            file: file.to_string(),
            line,
            rule,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let Some((header_line, header)) = lines.next() else {
            return Err(refuse(
                1,
                "empty: expected a header `alpha_deg,cl,cd,cm` or `alpha_deg,cn,ca,cm`".into(),
            ));
        };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let column = |name: &str| names.iter().position(|n| *n == name);
        let body_axes = column("cn").is_some() || column("ca").is_some();
        let wanted = if body_axes { BODY_AXES } else { WIND_AXES };
        let mut columns = [0usize; 4];
        for (k, name) in std::iter::once("alpha_deg").chain(wanted).enumerate() {
            columns[k] = column(name).ok_or_else(|| {
                refuse(
                    header_line,
                    format!(
                        "no column `{name}`: the header must name alpha_deg and either cl, cd, cm \
                         or cn, ca, cm (it has {})",
                        names.join(", ")
                    ),
                )
            })?;
        }
        // Rows of (line, α in degrees, C_L, C_D, C_M).
        let mut rows: Vec<(usize, [f64; 4])> = Vec::new();
        for (line, text) in lines {
            let cells: Vec<&str> = text.split(',').map(str::trim).collect();
            if cells.len() != names.len() {
                return Err(refuse(
                    line,
                    format!("{} cells where the header has {}", cells.len(), names.len()),
                ));
            }
            let mut v = [0.0; 4];
            for (k, &c) in columns.iter().enumerate() {
                let cell = cells[c];
                v[k] = match cell.parse::<f64>() {
                    Ok(x) if x.is_finite() => x,
                    _ => {
                        return Err(refuse(
                            line,
                            format!("`{}` = `{cell}` is not a finite number", names[c]),
                        ));
                    }
                };
            }
            if let Some((_, last)) = rows.last()
                && v[0] <= last[0]
            {
                return Err(refuse(
                    line,
                    format!(
                        "alpha_deg = {} does not rise above the row before ({}): angles must rise strictly",
                        v[0], last[0]
                    ),
                ));
            }
            if body_axes {
                // C_L = C_N cos α − C_A sin α, C_D = C_N sin α + C_A cos α.
                let (s, c) = v[0].to_radians().sin_cos();
                let (cn, ca) = (v[1], v[2]);
                (v[1], v[2]) = (cn * c - ca * s, cn * s + ca * c);
            }
            rows.push((line, v));
        }
        let (Some(&(first_line, first)), Some(&(last_line, last))) = (rows.first(), rows.last())
        else {
            return Err(refuse(header_line, "no rows after the header".into()));
        };
        if rows.len() < 3 {
            return Err(refuse(last_line, "at least three rows are needed".into()));
        }
        let span = last[0] - first[0];
        let full = (span - 360.0).abs() <= ANGLE_TOLERANCE_DEG;
        let half =
            first[0].abs() <= ANGLE_TOLERANCE_DEG && (last[0] - 180.0).abs() <= ANGLE_TOLERANCE_DEG;
        let turn: Vec<[f64; 4]> = if full {
            for k in 1..4 {
                if (first[k] - last[k]).abs() > 1e-12 * (1.0 + first[k].abs()) {
                    return Err(refuse(
                        last_line,
                        format!(
                            "a whole turn must end as it starts: {} is {} here and {} on line {first_line}",
                            ["", "cl", "cd", "cm"][k],
                            last[k],
                            first[k]
                        ),
                    ));
                }
            }
            rows.iter().map(|r| r.1).collect()
        } else if half {
            for (line, row) in [(first_line, first), (last_line, last)] {
                if row[1].abs() > 1e-12 || row[3].abs() > 1e-12 {
                    return Err(refuse(
                        line,
                        "a half turn is mirrored (C_L and C_M odd in α), so C_L and C_M must be 0 at 0° and 180°"
                            .into(),
                    ));
                }
            }
            // −180° … 0° from the mirror image, then 0° … 180°.
            let mut turn: Vec<[f64; 4]> = rows
                .iter()
                .rev()
                .map(|(_, r)| [-r[0], -r[1], r[2], -r[3]])
                .collect();
            turn.extend(rows.iter().skip(1).map(|r| r.1));
            turn
        } else {
            return Err(refuse(
                last_line,
                format!(
                    "alpha_deg spans {} to {}: a table spans a whole turn (last − first = 360°) or \
                     half of one from 0° to 180°",
                    first[0], last[0]
                ),
            ));
        };
        let x: Vec<f64> = turn.iter().map(|r| r[0].to_radians()).collect();
        let column = |k: usize| Periodic::new(x.clone(), turn.iter().map(|r| r[k]).collect());
        Ok(Table {
            lift: column(1),
            drag: column(2),
            moment: column(3),
        })
    }

    #[inline]
    pub fn at(&self, alpha: f64) -> Coefficients {
        Coefficients {
            lift: self.lift.eval(alpha).0,
            moment: self.moment.eval(alpha).0,
            drag: self.drag.eval(alpha).0,
        }
    }

    pub fn moment(&self, alpha: f64) -> f64 {
        self.moment.eval(alpha).0
    }

    /// dC_M/dα of the interpolant.
    pub fn moment_derivative(&self, alpha: f64) -> f64 {
        self.moment.eval(alpha).1
    }

    /// dC_L/dα and dC_M/dα at α = 0 (the small-angle analysis uses them).
    pub fn slopes_at_zero(&self) -> (f64, f64) {
        (self.lift.eval(0.0).1, self.moment.eval(0.0).1)
    }
}

impl Periodic {
    fn new(x: Vec<f64>, y: Vec<f64>) -> Self {
        let n = x.len() - 1;
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let delta: Vec<f64> = (0..n).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        // Fritsch–Carlson: zero at a local extremum, else a weighted harmonic mean of the
        // neighbouring secants; knot 0 and knot n are one point, with segment n−1 before it.
        let slope = |before: usize, after: usize| {
            let (d0, d1) = (delta[before], delta[after]);
            if d0 * d1 <= 0.0 {
                0.0
            } else {
                let (h0, h1) = (h[before], h[after]);
                let (w1, w2) = (2.0 * h1 + h0, h1 + 2.0 * h0);
                (w1 + w2) / (w1 / d0 + w2 / d1)
            }
        };
        let mut d: Vec<f64> = (0..=n)
            .map(|k| match k {
                0 => slope(n - 1, 0),
                k if k == n => 0.0,
                k => slope(k - 1, k),
            })
            .collect();
        d[n] = d[0];
        Self { x, y, d }
    }

    /// Value and slope at `alpha`, any angle.
    #[inline]
    fn eval(&self, alpha: f64) -> (f64, f64) {
        let x0 = self.x[0];
        let a = x0 + (alpha - x0).rem_euclid(TAU);
        let n = self.x.len() - 1;
        let k = self.x.partition_point(|&xk| xk <= a).clamp(1, n) - 1;
        let h = self.x[k + 1] - self.x[k];
        let s = (a - self.x[k]) / h;
        let (y0, y1, d0, d1) = (self.y[k], self.y[k + 1], self.d[k] * h, self.d[k + 1] * h);
        // Cubic Hermite basis.
        let s2 = s * s;
        let s3 = s2 * s;
        let value = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
            + (s3 - 2.0 * s2 + s) * d0
            + (-2.0 * s3 + 3.0 * s2) * y1
            + (s3 - s2) * d1;
        let slope = ((6.0 * s2 - 6.0 * s) * y0
            + (3.0 * s2 - 4.0 * s + 1.0) * d0
            + (-6.0 * s2 + 6.0 * s) * y1
            + (3.0 * s2 - 2.0 * s) * d1)
            / h;
        (value, slope)
    }
}
