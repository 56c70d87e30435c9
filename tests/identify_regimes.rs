//! Every regime, and refusals that tell the truth (issue 15): records that
//! oscillate at ζ from 0.58 to 0.99 or at 4 to 8 samples a period, one
//! outlier spike, amplitudes of 1e300 and 1e-300, mains hum, and a rest →
//! pull → hold → release record are identified; a record too short, buried
//! in noise or overflowing is refused with that reason. (Critically and
//! overdamped records: tests/identify_accuracy.rs and tests/cli_identify.rs.)
//! Each record is made by tests/identify_records/ from a seed.

mod identify_records;

use zeta::identify::checks::Warning;
use zeta::identify::estimate::Estimate;
use zeta::identify::{Identification, IdentifyError, Options, Record, identify};
use zeta::physics::Regime;

use identify_records::{Decay, Fault};

fn record(decay: &Decay) -> Record {
    let (time, signal) = decay.record();
    Record {
        time,
        signal,
        signal_name: None,
    }
}

fn identified(decay: &Decay, options: &Options) -> Identification {
    identify(&record(decay), options).unwrap_or_else(|e| panic!("{decay:?}: {e}"))
}

fn refused(decay: &Decay) -> IdentifyError {
    match identify(&record(decay), &Options::default()) {
        Ok(found) => panic!("{decay:?} identified: ζ = {:?}", found.modal.zeta),
        Err(e) => e,
    }
}

/// The 95 % interval holds `truth`.
fn covers(estimate: &Estimate, truth: f64) -> bool {
    let [low, high] = estimate.interval();
    low <= truth && truth <= high
}

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Noiseless (300 dB) records are fitted to rounding.
const CLEAN: f64 = 300.0;

#[test]
fn damping_ratios_near_one_that_oscillate_are_identified() {
    for zeta in [0.58, 0.7, 0.8, 0.9, 0.95, 0.99] {
        let clean = Decay {
            zeta,
            snr_db: CLEAN,
            ..Decay::PLAIN
        };
        let found = identified(&clean, &Options::default());
        let (z, wn) = (found.modal.zeta, found.modal.omega_n);
        assert!(relative(z.value, zeta) < 1e-9, "ζ = {zeta}: {z:?}");
        assert!(
            relative(wn.value, clean.omega_n()) < 1e-9,
            "ζ = {zeta}: {wn:?}"
        );
        assert_eq!(found.modal.regime(), Regime::Underdamped, "ζ = {zeta}");
        assert!(found.checks.warnings.is_empty(), "ζ = {zeta}");
        // At 40 dB the intervals hold the truth (ζ = 0.99 may be called
        // critical: its interval then holds 1).
        let noisy = Decay {
            zeta,
            ..Decay::PLAIN
        };
        let found = identified(&noisy, &Options::default());
        assert!(
            covers(&found.modal.zeta, zeta),
            "ζ = {zeta}: {:?}",
            found.modal.zeta
        );
        assert!(
            covers(&found.modal.omega_n, noisy.omega_n()),
            "ζ = {zeta}: {:?}",
            found.modal.omega_n
        );
    }
}

#[test]
fn four_to_eight_samples_a_period_are_identified() {
    for samples_per_period in [4.0, 5.0, 6.0, 8.0] {
        let decay = Decay {
            samples_per_period,
            snr_db: CLEAN,
            ..Decay::PLAIN
        };
        let found = identified(&decay, &Options::default());
        assert!(
            relative(found.modal.zeta.value, decay.zeta) < 1e-9,
            "{samples_per_period}: {:?}",
            found.modal.zeta
        );
        assert!(relative(found.modal.omega_n.value, decay.omega_n()) < 1e-9);
        // Within a factor 3 of Nyquist the alias warning stands.
        let warned = found
            .checks
            .warnings
            .iter()
            .any(|w| matches!(w, Warning::NearNyquist { .. }));
        assert_eq!(warned, samples_per_period < 6.0, "{samples_per_period}");
    }
}

#[test]
fn a_single_spike_is_replaced_and_reported() {
    let plain = identified(&Decay::PLAIN, &Options::default());
    for height in [10.0, 100.0, -1000.0] {
        let decay = Decay {
            fault: Fault::Spike { after: 0.5, height },
            ..Decay::PLAIN
        };
        let found = identified(&decay, &Options::default());
        assert_eq!(found.outliers.len(), 1, "{height}");
        let outlier = found.outliers[0];
        assert!((outlier.time - 1.5).abs() < 0.005, "{outlier:?}");
        // The spike's sample is the mean of its neighbours now: the answer
        // moves by a small fraction of its interval.
        let (z, clean) = (found.modal.zeta, plain.modal.zeta);
        assert!(
            (z.value - clean.value).abs() < 0.05 * clean.half_width,
            "{height}: {z:?} vs {clean:?}"
        );
        assert!(found.checks.warnings.is_empty(), "{height}");
    }
    assert!(plain.outliers.is_empty());
}

#[test]
fn huge_and_tiny_amplitudes_give_the_answer_of_a_unit_one() {
    let unit = Decay {
        amplitude: 1.0,
        offset: 0.0,
        ..Decay::PLAIN
    };
    let one = identified(&unit, &Options::default());
    for amplitude in [1e300, 1e-300] {
        let scaled = Decay { amplitude, ..unit };
        let found = identified(&scaled, &Options::default());
        assert!(
            relative(found.modal.zeta.value, one.modal.zeta.value) < 1e-9,
            "{amplitude}: {:?} vs {:?}",
            found.modal.zeta,
            one.modal.zeta
        );
        assert!(relative(found.modal.zeta.half_width, one.modal.zeta.half_width) < 1e-6);
        assert_eq!(found.span, one.span, "{amplitude}");
        assert!(
            found.checks.warnings.is_empty(),
            "{amplitude}: {:?}",
            found.checks.warnings
        );
    }
}

#[test]
fn refusals_name_their_reason() {
    // A range beyond the largest f64.
    let overflowing = Decay {
        amplitude: 1.5e308,
        offset: 0.0,
        snr_db: CLEAN,
        ..Decay::PLAIN
    };
    let error = refused(&overflowing);
    assert!(matches!(error, IdentifyError::Overflow { .. }), "{error:?}");
    assert!(error.to_string().contains("rescale"), "{error}");
    // Too few samples.
    let short = Decay {
        held: 0.0,
        after: 0.05,
        ..Decay::PLAIN
    };
    let error = refused(&short);
    assert!(
        matches!(error, IdentifyError::TooFewSamples { found: 12 }),
        "{error:?}"
    );
    // Noise as large as the swing.
    for snr_db in [0.0, 10.0] {
        let noisy = Decay {
            snr_db,
            ..Decay::PLAIN
        };
        let error = refused(&noisy);
        assert!(
            matches!(error, IdentifyError::BuriedInNoise { .. }),
            "{snr_db}: {error:?}"
        );
        assert!(
            error
                .to_string()
                .contains("does not stand out of the noise")
        );
    }
}

#[test]
fn mains_hum_is_fitted_with_its_warnings_or_refused_suggesting_to() {
    // 50 Hz hum under a 5 Hz decay: a different frequency, fitted through.
    for (amplitude, warns) in [(0.01, false), (0.02, true), (0.1, true)] {
        let decay = Decay {
            zeta: 0.03,
            fault: Fault::Hum {
                hz: 50.0,
                amplitude,
            },
            ..Decay::PLAIN
        };
        let found = identified(&decay, &Options::default());
        assert!(
            covers(&found.modal.zeta, 0.03),
            "{amplitude}: {:?}",
            found.modal.zeta
        );
        assert_eq!(!found.checks.warnings.is_empty(), warns, "{amplitude}");
    }
    // 6 Hz hum takes over as the 5 Hz decay sinks: the fit of the whole
    // record does not decay, and the refusal says to end the span earlier;
    // the decay between the release and there is found. (The hum swings
    // the held start beyond the release threshold too, so --from is given:
    // with --to alone the span starts in the hold and is refused as noise.)
    let decay = Decay {
        zeta: 0.03,
        fault: Fault::Hum {
            hz: 6.0,
            amplitude: 0.05,
        },
        ..Decay::PLAIN
    };
    let error = refused(&decay);
    assert!(
        matches!(error, IdentifyError::NotDecaying { .. }),
        "{error:?}"
    );
    assert!(error.to_string().contains("--to"), "{error}");
    for to in [1.5, 3.0] {
        let early = Options {
            from: Some(decay.held),
            to: Some(decay.held + to),
        };
        let found = identified(&decay, &early);
        assert!(
            covers(&found.modal.zeta, 0.03),
            "{to}: {:?}",
            found.modal.zeta
        );
    }
}

#[test]
fn rest_pull_hold_release_is_fitted_from_the_release() {
    // At rest for 1 s, pulled over 0.5 s (or 0.05 s), held, released at 3 s.
    for ramp in [0.5, 0.05] {
        let decay = Decay {
            held: 3.0,
            fault: Fault::Pulled { pull: 1.0, ramp },
            ..Decay::PLAIN
        };
        let found = identified(&decay, &Options::default());
        let t_start = found.span.t_start;
        assert!((3.0..3.03).contains(&t_start), "{ramp}: {t_start}");
        assert!(
            covers(&found.modal.zeta, decay.zeta),
            "{ramp}: {:?}",
            found.modal.zeta
        );
        assert!(covers(&found.modal.omega_n, decay.omega_n()));
    }
}
