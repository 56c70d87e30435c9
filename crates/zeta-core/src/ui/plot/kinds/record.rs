//! A measured record: its samples about the rest value (a guide line), the
//! cursor the student moves along it, and the peaks picked, each marked on
//! the trace.

use crate::format;
use crate::identify::Record;
use crate::ui::plot::figure::{Axis, Bounds, Curve, Figure, Guide, Marker, Stroke};
use crate::ui::theme::Series;

use super::{PlotInput, nothing};

/// What the record plot draws: the record, the cursor's sample and the
/// picked samples (indices into the record).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordPlot<'a> {
    pub record: &'a Record,
    /// The signal's rest value, drawn as a guide.
    pub rest: f64,
    pub cursor: usize,
    pub picks: &'a [usize],
}

pub fn figure(input: &PlotInput) -> Figure {
    let Some(plot) = input.record else {
        return nothing("this lesson has no record".to_string());
    };
    let record = plot.record;
    let points: Vec<(f64, f64)> = record
        .time
        .iter()
        .copied()
        .zip(record.signal.iter().copied())
        .collect();
    let sample = |i: usize| points.get(i).copied();
    let t = Bounds::default().with_all(record.time.iter().copied());
    let x = Bounds::default().with_all(record.signal.iter().copied());
    let markers = plot
        .picks
        .iter()
        .filter_map(|&i| sample(i))
        .enumerate()
        .map(|(k, (t, x))| Marker::new(t, x, &format!("#{}", k + 1)))
        .collect();
    let (caption, cursor) = match sample(plot.cursor) {
        Some((t, x)) => (
            format!(
                "cursor t = {} s, x = {}",
                format::compact(t),
                format::compact(x)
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
        let input = PlotInput {
            record: Some(RecordPlot {
                record,
                rest: 0.25,
                cursor,
                picks,
            }),
            ..PlotInput::theory(&Params::REFERENCE)
        };
        figure(&input)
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
        assert_eq!(figure.caption, "cursor t = 0.5 s, x = -1");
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
