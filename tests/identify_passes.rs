//! identify's cost is linear in the record: the fit passes over every sample
//! of the span a bounded number of times, whatever the length (the thinned
//! fits before it do the iterating). Counted, not timed.
//!
//! The sizes double twice from just above the length where the thinned fit
//! takes over (a span of 2 × `THINNED_SAMPLES`), so each one goes through
//! the polish on the full record, and one constant bounds all three: what
//! grows with N is the samples of a pass, not the passes. (It counted at
//! 10⁴, 10⁵ and 5·10⁵ samples, three records drawn apart, a third of the
//! time of today's; below 4·10⁴ samples the fit is not thinned at all, so
//! 10⁴ proved nothing about the polish.)

mod identify_records;

use zeta::identify::{Options, Record, THINNED_SAMPLES, identify};

use identify_records::Decay;

/// The most passes of the fit over the whole span: a step or two of
/// polish after the thinned fit, and the pass that confirms it.
const MAX_FULL_PASSES: usize = 5;

#[test]
fn the_full_record_passes_do_not_grow_with_its_length() {
    // One record at the largest size, seen at a quarter, a half and all of
    // its sample rate (every 4th, 2nd, 1st sample: the same decay and the
    // same white noise a sample, at N, 2N and 4N samples).
    let largest = 10.0 * THINNED_SAMPLES as f64;
    let (held, after) = (1.0, 18.0);
    let decay = Decay {
        zeta: 0.01,
        held,
        after,
        samples_per_period: largest / ((held + after) * Decay::PLAIN.hz),
        ..Decay::PLAIN
    };
    let (time, signal) = decay.record();
    let mut counted = Vec::new();
    for every in [4, 2, 1] {
        let record = Record {
            time: time.iter().step_by(every).copied().collect(),
            signal: signal.iter().step_by(every).copied().collect(),
            signal_name: None,
        };
        let samples = record.time.len();
        let found = identify(&record, &Options::default()).expect("identified");
        assert!(
            found.fit.samples > 2 * THINNED_SAMPLES,
            "{samples} samples: the span is long enough for the polish"
        );
        assert!(
            found.fit.passes <= MAX_FULL_PASSES,
            "{samples} samples: {} full passes",
            found.fit.passes
        );
        assert!((found.modal.zeta.value / 0.01 - 1.0).abs() < 0.01);
        counted.push((samples, found.fit.passes));
    }
    eprintln!("(samples, full passes): {counted:?}");
}
