//! Impact X in equal bins, each bin's count split by fall mode: what the terminal histograms
//! of `tumble mc` and of the explorer draw.

use super::summary::{Accumulator, KINDS, kind_index};

/// The character each mode is drawn with where colours cannot tell them apart, in the order
/// of [`KINDS`].
pub const MARKS: [char; KINDS.len()] = ['o', '#', '+', 'x', '?'];

#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// The lower edge of the first bin: the least value.
    pub lo: f64,
    /// The width of every bin; 0 when all the values are equal (then there is one bin).
    pub width: f64,
    /// Per bin, the count of each mode in the order of [`KINDS`].
    pub counts: Vec<[u64; KINDS.len()]>,
}

impl Histogram {
    /// The landed samples' impact X in `bins` bins from the least value to the greatest (the
    /// greatest falls in the last bin); `None` when no sample landed at a finite X.
    pub fn impact_x(acc: &Accumulator, bins: usize) -> Option<Self> {
        let values = || acc.impact_x().filter(|(_, x)| x.is_finite());
        let lo = values().map(|(_, x)| x).min_by(f64::total_cmp)?;
        let hi = values().map(|(_, x)| x).max_by(f64::total_cmp)?;
        let bins = bins.max(1);
        let width = (hi - lo) / bins as f64;
        let mut counts = vec![[0u64; KINDS.len()]; if width > 0.0 { bins } else { 1 }];
        for (mode, x) in values() {
            let bin = if width > 0.0 {
                (((x - lo) / width) as usize).min(bins - 1)
            } else {
                0
            };
            counts[bin][kind_index(mode)] += 1;
        }
        Some(Self { lo, width, counts })
    }

    /// The lower edge of bin `b`.
    pub fn start(&self, b: usize) -> f64 {
        self.lo + b as f64 * self.width
    }

    /// How many characters of a bar of at most `room` each mode of bin `b` takes, the fullest
    /// bin filling `room`; rounded where the shares add up, so no bar outgrows its room.
    pub fn bar(&self, b: usize, room: usize) -> [usize; KINDS.len()] {
        let most = self.most() as f64;
        let end = |upto: u64| (upto as f64 / most * room as f64).round() as usize;
        let mut upto = 0;
        self.counts[b].map(|n| {
            let len = end(upto + n) - end(upto);
            upto += n;
            len
        })
    }

    /// The count of the fullest bin (at least 1, to divide by).
    pub fn most(&self) -> u64 {
        self.counts
            .iter()
            .map(|c| c.iter().sum::<u64>())
            .max()
            .unwrap_or(1)
            .max(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dispersion::Outcome;
    use crate::sim::mode::ModeKind;

    fn landed(sample: u64, mode: ModeKind, x: f64) -> Outcome {
        Outcome {
            mode: Some(mode),
            impact_time_s: Some(1.0),
            impact_x_m: Some(x),
            impact_speed_m_s: Some(1.0),
            impact_flight_path_deg: Some(-90.0),
            impact_energy_j: Some(1.0),
            tumbled_before_impact: Some(false),
            alpha_acc_max_rad_s2: Some(0.0),
            ..Outcome::empty(sample, vec![])
        }
    }

    #[test]
    fn the_greatest_value_closes_the_last_bin_and_modes_are_counted_apart() {
        let mut acc = Accumulator::default();
        for (i, (mode, x)) in [
            (ModeKind::Oscillatory, 0.0),
            (ModeKind::FullRevolution, 2.5),
            (ModeKind::Oscillatory, 2.5),
            (ModeKind::Undetermined, 10.0),
        ]
        .into_iter()
        .enumerate()
        {
            acc.add(&landed(i as u64, mode, x));
        }
        let h = Histogram::impact_x(&acc, 4).unwrap();
        assert_eq!((h.lo, h.width), (0.0, 2.5));
        assert_eq!(
            h.counts,
            vec![[1, 0, 0, 0, 0], [1, 1, 0, 0, 0], [0; 5], [0, 0, 0, 0, 1]]
        );
        assert_eq!((h.start(3), h.most()), (7.5, 2));
    }

    #[test]
    fn equal_values_make_one_bin_and_no_landing_makes_none() {
        let mut acc = Accumulator::default();
        assert!(Histogram::impact_x(&acc, 8).is_none());
        acc.add(&landed(0, ModeKind::FullRevolution, 3.0));
        acc.add(&landed(1, ModeKind::FullRevolution, 3.0));
        let h = Histogram::impact_x(&acc, 8).unwrap();
        assert_eq!((h.width, h.counts), (0.0, vec![[0, 2, 0, 0, 0]]));
    }

    /// Three modes of one each in a bin of three, on a room of 10: rounding each share alone
    /// gives 3 + 3 + 3, or 4 + 4 + 4 on a room of 11 (one too many); the cumulative rounding
    /// keeps the bar at its room.
    #[test]
    fn a_bar_split_by_mode_never_outgrows_its_room() {
        let h = Histogram {
            lo: 0.0,
            width: 1.0,
            counts: vec![[1, 1, 1, 0, 0], [0, 1, 0, 0, 0]],
        };
        for room in 0..40 {
            let full: usize = h.bar(0, room).iter().sum();
            assert_eq!(full, room, "room {room}: {:?}", h.bar(0, room));
            let third = (room as f64 / 3.0).round() as usize;
            assert_eq!(h.bar(1, room), [0, third, 0, 0, 0], "room {room}");
        }
        assert_eq!(h.bar(0, 11), [4, 3, 4, 0, 0]);
    }
}
