//! Never a narrow interval around a wrong ζ: each way a record can break
//! the model (clipping, a second release, a frozen or dead logger,
//! aliasing, coloured noise, a huge offset on a tiny decay) is a seeded
//! record made here, and identify must warn about it (or, for coloured
//! noise, widen its intervals until they cover the truth); a sound record
//! gets no warning.

mod identify_records;

use zeta::identify::checks::Warning;
use zeta::identify::{Identification, Options, Record, identify};

use identify_records::{Decay, Fault};

fn identified(decay: &Decay) -> Identification {
    let (time, signal) = decay.record();
    let record = Record {
        time,
        signal,
        signal_name: None,
    };
    identify(&record, &Options::default()).unwrap_or_else(|e| panic!("{decay:?}: {e}"))
}

fn warns(found: &Identification, what: fn(&Warning) -> bool) -> bool {
    found.checks.warnings.iter().any(what)
}

#[test]
fn sound_records_pass_every_check() {
    for decay in [
        Decay::PLAIN,
        Decay {
            zeta: 0.01,
            after: 10.0,
            quantum: 1e-4,
            jitter: 0.3,
            seed: 2,
            ..Decay::PLAIN
        },
        Decay {
            tap: true,
            snr_db: 25.0,
            samples_per_period: 12.0,
            seed: 3,
            ..Decay::PLAIN
        },
    ] {
        let found = identified(&decay);
        assert!(found.checks.sound(), "{decay:?}: {:?}", found.checks);
        assert_eq!(found.checks.widening, 1.0, "{:?}", found.checks);
    }
}

#[test]
fn a_clipped_record_is_called_clipped() {
    // ζ = 0.03, the sensor saturating at 60 % of the release, noise 0.001.
    let decay = Decay {
        zeta: 0.03,
        amplitude: 1.0,
        snr_db: 57.0,
        after: 6.0,
        fault: Fault::Clipped(0.6),
        ..Decay::PLAIN
    };
    let found = identified(&decay);
    let clipped = found
        .checks
        .warnings
        .iter()
        .find_map(|w| match w {
            Warning::Clipped { clear_from, .. } => Some(*clear_from),
            _ => None,
        })
        .unwrap_or_else(|| panic!("{:?}", found.checks));
    assert!(!found.checks.sound());
    // The advice: start after the last clipped sample.
    assert!(clipped > decay.held, "{clipped}");
    let text = found.checks.warnings[0].to_string();
    assert!(text.contains("--from"), "{text}");
}

#[test]
fn a_second_release_is_found() {
    // Struck again 2.5 s after the release (when the first swing is down
    // to 2 %), back to 80 % of it.
    let decay = Decay {
        zeta: 0.05,
        after: 7.0,
        fault: Fault::Struck {
            after: 2.5,
            amplitude: 0.8,
        },
        ..Decay::PLAIN
    };
    let found = identified(&decay);
    let after = found
        .checks
        .warnings
        .iter()
        .find_map(|w| match w {
            Warning::SecondRelease { after, .. } => Some(*after),
            _ => None,
        })
        .unwrap_or_else(|| panic!("{:?}", found.checks));
    let strike = decay.held + 2.5;
    assert!((strike - 0.3..=strike).contains(&after), "{after}");
}

#[test]
fn a_frozen_or_dead_logger_is_found() {
    for fault in [Fault::Frozen(1.5), Fault::Dead(1.5)] {
        let decay = Decay {
            fault,
            ..Decay::PLAIN
        };
        let found = identified(&decay);
        let (from, until) = found
            .checks
            .warnings
            .iter()
            .find_map(|w| match w {
                Warning::FrozenTail { from, until, .. } => Some((*from, *until)),
                _ => None,
            })
            .unwrap_or_else(|| panic!("{fault:?}: {:?}", found.checks));
        let stop = decay.held + 1.5;
        assert!((from - stop).abs() < 0.01, "{fault:?}: {from}");
        assert!(until < from);
    }
}

#[test]
fn aliased_records_are_near_nyquist() {
    // 1.5 to 1.9 samples a period: what is seen is an alias.
    for (samples_per_period, seed) in [(1.5, 1), (1.7, 2), (1.9, 3), (4.0, 4)] {
        let decay = Decay {
            samples_per_period,
            zeta: 0.01,
            after: 60.0,
            seed,
            ..Decay::PLAIN
        };
        let found = identified(&decay);
        assert!(
            warns(&found, |w| matches!(w, Warning::NearNyquist { .. })),
            "{samples_per_period}: {:?}",
            found.checks
        );
    }
}

#[test]
fn coloured_noise_widens_the_intervals_until_they_cover() {
    // AR(1) noise, ρ = 0.9: white-noise intervals covered the truth in 13
    // of 40 records. Widened, at least 90 of 100 must cover it. (The
    // records start at the release: a held start in noise this coloured
    // can pass for a release, docs/numerics.md.)
    let trials = 100;
    let mut covered = 0;
    for seed in 0..trials {
        let decay = Decay {
            noise_correlation: 0.9,
            snr_db: 30.0,
            held: 0.0,
            seed: 5000 + seed,
            ..Decay::PLAIN
        };
        let found = identified(&decay);
        assert!(found.checks.widening > 1.5, "{:?}", found.checks);
        assert!(
            warns(&found, |w| matches!(w, Warning::Correlated { .. })),
            "{:?}",
            found.checks
        );
        let [low, high] = found.modal.zeta.interval();
        if (low..=high).contains(&decay.zeta) {
            covered += 1;
        }
    }
    assert!(covered >= 90, "covered {covered} of {trials}");
}

#[test]
fn a_huge_offset_on_a_tiny_decay_keeps_its_quantisation_as_noise() {
    // 1e9 + 1e-6·decay: f64 holds the signal to 1.2e-7, a few steps of the
    // swing. The residual is that rounding, never exactly 0, and the
    // interval has a width and lies near the truth.
    let decay = Decay {
        offset: 1e9,
        amplitude: 1e-6,
        snr_db: 300.0,
        zeta: 0.02,
        ..Decay::PLAIN
    };
    let found = identified(&decay);
    assert!(found.fit.residual_rms > 1e-8, "{}", found.fit.residual_rms);
    let zeta = found.modal.zeta;
    assert!(zeta.half_width > 0.0, "{zeta:?}");
    assert!(
        (zeta.value - decay.zeta).abs() < 3.0 * zeta.half_width,
        "{zeta:?}"
    );
}
