//! identify's cost is linear in the record: the fit passes over every sample
//! of the span a bounded number of times, whatever the length (the thinned
//! fits before it do the iterating). Counted, not timed.

mod identify_records;

use zeta::identify::{Options, Record, identify};

use identify_records::Decay;

/// The most passes of the fit over the whole span: a step or two of
/// polish after the thinned fit, and the pass that confirms it.
const MAX_FULL_PASSES: usize = 5;

#[test]
fn the_full_record_passes_do_not_grow_with_its_length() {
    let mut counted = Vec::new();
    for samples in [1e4, 1e5, 5e5] {
        let (held, after) = (1.0, 18.0);
        let decay = Decay {
            zeta: 0.01,
            held,
            after,
            samples_per_period: samples / ((held + after) * Decay::PLAIN.hz),
            ..Decay::PLAIN
        };
        let (time, signal) = decay.record();
        let record = Record {
            time,
            signal,
            signal_name: None,
        };
        let found = identify(&record, &Options::default()).expect("identified");
        assert!(
            found.fit.passes <= MAX_FULL_PASSES,
            "{samples} samples: {} full passes",
            found.fit.passes
        );
        assert!((found.modal.zeta.value / 0.01 - 1.0).abs() < 0.01);
        counted.push(found.fit.passes);
    }
    eprintln!("full passes at 1e4, 1e5, 5e5 samples: {counted:?}");
}
