//! The lab: a cursor on the lesson's record and the peaks the student
//! picks with it, from which the textbook estimate follows
//! ([`crate::identify::picks`]).

use std::sync::Arc;

use crate::identify::Record;
use crate::identify::picks::{self, Picked};
use crate::lesson::MeasuredRecord;
use crate::ui::plot::kinds::record_trace;

/// How a key moves the cursor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CursorMove {
    /// By this many samples (negative: back), stopping at the ends.
    Samples(isize),
    /// To the next (1) or previous (−1) turning point of the record.
    Turning(isize),
}

/// The cursor and the picks on one record.
#[derive(Debug, Clone, PartialEq)]
pub struct Lab {
    measured: Arc<MeasuredRecord>,
    /// The samples nearest the record's turning points, in order.
    turning: Vec<usize>,
    /// The record's damped period, s: 2π/ωd of the fit, else from its
    /// turning points.
    period: Option<f64>,
    cursor: usize,
    /// Picked samples, increasing.
    picks: Vec<usize>,
    /// The points the record plot draws ([`record_trace`]), made once.
    trace: Vec<(f64, f64)>,
}

impl Lab {
    /// The cursor on the first sample, nothing picked.
    pub fn new(measured: Arc<MeasuredRecord>) -> Lab {
        let record = &measured.record;
        Lab {
            turning: picks::turning_points(record, measured.rest()),
            trace: record_trace(record),
            period: measured
                .period()
                .or_else(|| picks::period(record, measured.rest())),
            measured,
            cursor: 0,
            picks: Vec::new(),
        }
    }

    /// The same cursor and picks on `measured`, the record with other noise
    /// (the same time stamps, so the same samples stay picked).
    pub(super) fn follow(&mut self, measured: &Arc<MeasuredRecord>) {
        if !Arc::ptr_eq(&self.measured, measured) {
            let (cursor, picks) = (self.cursor, std::mem::take(&mut self.picks));
            *self = Lab {
                cursor,
                picks,
                ..Lab::new(Arc::clone(measured))
            };
        }
    }

    pub fn record(&self) -> &Record {
        &self.measured.record
    }

    /// The points that draw the record on any screen.
    pub fn trace(&self) -> &[(f64, f64)] {
        &self.trace
    }

    /// The rest value heights are measured from: the fit's x̄.
    pub fn rest(&self) -> f64 {
        self.measured.rest()
    }

    /// The sample under the cursor.
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    /// The picked samples, in time order.
    pub fn picks(&self) -> &[usize] {
        &self.picks
    }

    /// δ, ζ, ωd and ωn from the picks, once two of them are far enough apart.
    pub fn picked(&self) -> Option<Picked> {
        picks::from_picks(self.record(), self.rest(), &self.picks, self.period?)
    }

    pub(super) fn move_cursor(&mut self, by: CursorMove) {
        let last = self.record().time.len().saturating_sub(1);
        self.cursor = match by {
            CursorMove::Samples(n) => Some(self.cursor.saturating_add_signed(n).min(last)),
            CursorMove::Turning(1) => self.turning.iter().copied().find(|&i| i > self.cursor),
            CursorMove::Turning(_) => self
                .turning
                .iter()
                .copied()
                .rev()
                .find(|&i| i < self.cursor),
        }
        .unwrap_or(self.cursor);
    }

    /// Picks the sample under the cursor, or unpicks it if it was picked.
    pub(super) fn toggle_pick(&mut self) {
        match self.picks.binary_search(&self.cursor) {
            Ok(at) => {
                self.picks.remove(at);
            }
            Err(at) => self.picks.insert(at, self.cursor),
        }
    }
}
