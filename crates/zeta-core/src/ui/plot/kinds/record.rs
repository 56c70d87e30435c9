//! A measured record: its samples about the rest value (a guide line), the
//! cursor the student moves along it, and the peaks picked, each marked on
//! the trace.

use crate::format;
use crate::identify::Record;
use crate::ui::plot::figure::{Axis, Bounds, Curve, Figure, Guide, Marker, Stroke};
use crate::ui::theme::Series;

use super::{PlotInput, nothing};

/// What the record plot draws: the record (as its [`record_trace`]), the cursor's
/// sample and the picked samples (indices into the record).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordPlot<'a> {
    pub record: &'a Record,
    /// The record's [`record_trace`], made once per record.
    pub trace: &'a [(f64, f64)],
    /// The signal's rest value, drawn as a guide.
    pub rest: f64,
    pub cursor: usize,
    pub picks: &'a [usize],
}

/// How many stretches a long record is drawn in ([`record_trace`]): more than
/// the columns of any frame or picture (twice 1000 Braille dots).
pub const TRACE_STRETCHES: usize = 4096;

/// The points that draw `record` as it looks on any screen: every sample
/// of a record of up to 2·[`TRACE_STRETCHES`] samples; of a longer one,
/// the lowest and the highest sample of each of [`TRACE_STRETCHES`] equal
/// stretches, in time order. Every extreme is kept, so the trace fills the
/// same band and has the same bounds as the record, but a frame of a
/// record of 10⁷ samples draws 8192 points, not 10⁷.
pub fn record_trace(record: &Record) -> Vec<(f64, f64)> {
    let samples = record.time.len().min(record.signal.len());
    let point = |i: usize| (record.time[i], record.signal[i]);
    if samples <= 2 * TRACE_STRETCHES {
        return (0..samples).map(point).collect();
    }
    let mut points = Vec::with_capacity(2 * TRACE_STRETCHES);
    for stretch in 0..TRACE_STRETCHES {
        let (start, end) = (
            stretch * samples / TRACE_STRETCHES,
            (stretch + 1) * samples / TRACE_STRETCHES,
        );
        let by_value = |a: &usize, b: &usize| record.signal[*a].total_cmp(&record.signal[*b]);
        let (Some(low), Some(high)) =
            ((start..end).min_by(by_value), (start..end).max_by(by_value))
        else {
            continue;
        };
        points.push(point(low.min(high)));
        if low != high {
            points.push(point(low.max(high)));
        }
    }
    points
}

pub fn figure(input: &PlotInput) -> Figure {
    let Some(plot) = input.record else {
        return nothing("this lesson has no record".to_string());
    };
    let record = plot.record;
    let points = plot.trace.to_vec();
    let sample = |i: usize| Some((*record.time.get(i)?, *record.signal.get(i)?));
    let ends = [record.time.first(), record.time.last()];
    let t = Bounds::default()
        .with_all(points.iter().map(|p| p.0))
        .with_all(ends.into_iter().flatten().copied());
    let x = Bounds::default().with_all(points.iter().map(|p| p.1));
    let markers = plot
        .picks
        .iter()
        .filter_map(|&i| sample(i))
        .enumerate()
        .map(|(k, (t, x))| Marker::new(t, x, &format!("#{}", k + 1)))
        .collect();
    // The cursor's height from the rest value, as the picks' heights are
    // measured: the sensor's own reading invites taking heights from its zero.
    let (caption, cursor) = match sample(plot.cursor) {
        Some((t, x)) => (
            format!(
                "cursor t = {} s, x − x̄ = {}",
                format::compact(t),
                format::compact(x - plot.rest)
            ),
            vec![Guide::vertical(t)],
        ),
        None => (String::new(), Vec::new()),
    };
    let name = record.signal_name.as_deref().unwrap_or("x");
    Figure {
        x_axis: Axis::new("t", "s", t.range()),
        y_axis: Axis::new(name, "as recorded", x.range()),
        curves: vec![Curve::new("record", Series::Primary, Stroke::Solid, points)],
        guides: [Guide::horizontal(plot.rest)]
            .into_iter()
            .chain(cursor)
            .collect(),
        markers,
        equal_aspect: false,
        caption,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Params;

    fn record() -> Record {
        Record {
            time: vec![0.0, 0.5, 1.0, 1.5],
            signal: vec![2.0, -1.0, 0.5, -0.25],
            signal_name: Some("x_mm".to_string()),
        }
    }

    fn figure_of(record: &Record, cursor: usize, picks: &[usize]) -> Figure {
        let trace = record_trace(record);
        let input = PlotInput {
            record: Some(RecordPlot {
                record,
                trace: &trace,
                rest: 0.25,
                cursor,
                picks,
            }),
            ..PlotInput::theory(&Params::REFERENCE)
        };
        figure(&input)
    }

    #[test]
    fn a_long_record_is_traced_by_the_extremes_of_its_stretches() {
        let samples = 1_000_003;
        let record = Record {
            time: (0..samples).map(|i| i as f64 * 1e-3).collect(),
            signal: (0..samples)
                .map(|i| (i as f64 * 0.37).sin() * (i % 7) as f64)
                .collect(),
            signal_name: None,
        };
        let trace = record_trace(&record);
        assert!(trace.len() <= 2 * TRACE_STRETCHES, "{}", trace.len());
        assert!(trace.windows(2).all(|w| w[0].0 < w[1].0), "in time order");
        let extreme = |pick: fn(f64, f64) -> f64, values: &mut dyn Iterator<Item = f64>| {
            values.fold(f64::NAN, pick)
        };
        let signal = || record.signal.iter().copied();
        let traced = || trace.iter().map(|p| p.1);
        assert_eq!(
            extreme(f64::max, &mut signal()),
            extreme(f64::max, &mut traced())
        );
        assert_eq!(
            extreme(f64::min, &mut signal()),
            extreme(f64::min, &mut traced())
        );
        // A short record is drawn whole.
        let short = super::tests::record();
        assert_eq!(record_trace(&short).len(), short.time.len());
    }

    #[test]
    fn the_samples_the_cursor_and_the_picks_are_drawn() {
        let record = record();
        let figure = figure_of(&record, 1, &[0, 2]);
        assert_eq!(super::super::curve(&figure, "record")[3], (1.5, -0.25));
        assert_eq!(
            figure.markers,
            [Marker::new(0.0, 2.0, "#1"), Marker::new(1.0, 0.5, "#2")]
        );
        assert!(figure.guides.contains(&Guide::vertical(0.5)));
        assert!(figure.guides.contains(&Guide::horizontal(0.25)));
        assert_eq!(figure.caption, "cursor t = 0.5 s, x − x̄ = -1.25");
        assert_eq!(figure.y_axis.label, "x_mm");
        assert!(figure_of(&record, 1, &[]).markers.is_empty());
    }

    #[test]
    fn without_a_record_or_with_a_cursor_past_it_nothing_breaks() {
        let figure = super::figure(&PlotInput::theory(&Params::REFERENCE));
        assert!(figure.curves.is_empty());
        let record = record();
        let past = figure_of(&record, 99, &[99]);
        assert!(past.markers.is_empty() && past.caption.is_empty());
    }
}
