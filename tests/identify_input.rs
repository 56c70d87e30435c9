//! No text makes the reader or the identification panic: arbitrary tables
//! of numbers, separators, quotes, comments and junk are either read and
//! identified or refused with an error.

use proptest::prelude::*;
use zeta::identify::table::{Column, Layout, read};
use zeta::identify::{Options, identify};

/// A cell: a number of any size, something that is almost one, or junk.
fn cell() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => any::<f64>().prop_map(|v| v.to_string()),
        4 => (-1e3f64..1e3).prop_map(|v| format!("{v:.3}")),
        1 => prop::sample::select(vec!["", "nan", "inf", "-", "1e999", "\"2\"", "3,5", "x", "é", "\"a,b\"", "#"])
            .prop_map(str::to_string),
    ]
}

/// A row of up to four cells joined by one separator, or a comment.
fn row() -> impl Strategy<Value = String> {
    let separator = prop::sample::select(vec![",", ";", "\t", " ", "  "]);
    prop_oneof![
        9 => (prop::collection::vec(cell(), 1..4), separator).prop_map(|(cells, s)| cells.join(s)),
        1 => Just("# a comment".to_string()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn any_table_is_read_or_refused(rows in prop::collection::vec(row(), 0..60), rate in prop::option::of(-1.0f64..1e3)) {
        let text = rows.join("\n");
        for layout in [
            Layout::default(),
            Layout { rate, ..Layout::default() },
            Layout { signal: Some(Column::parse("3")), ..Layout::default() },
        ] {
            if let Ok(record) = read(&text, "r", &layout) {
                prop_assert_eq!(record.time.len(), record.signal.len());
                prop_assert!(record.time.windows(2).all(|w| w[0] < w[1]));
                let _ = identify(&record, &Options::default());
            }
        }
    }

    #[test]
    fn any_increasing_record_is_identified_or_refused(
        steps in prop::collection::vec(1e-6f64..1e3, 16..200),
        signal in prop::collection::vec(-1e200f64..1e200, 200),
        from in prop::option::of(0.0f64..1e4),
    ) {
        let time: Vec<f64> = steps.iter().scan(0.0, |t, dt| { *t += dt; Some(*t) }).collect();
        let record = zeta::identify::Record {
            signal: signal[..time.len()].to_vec(),
            time,
            signal_name: None,
        };
        if let Ok(found) = identify(&record, &Options { from, to: None }) {
            prop_assert!(found.modal.zeta.value.is_finite());
            prop_assert!(found.span.start < found.span.end);
        }
    }
}
