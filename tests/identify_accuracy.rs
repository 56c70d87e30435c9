//! How well `identify` recovers ζ and ωn from realistic synthetic records
//! (seeded, so every run sees the same records): ζ from 0.002 to 0.5, 0.5 to
//! 200 Hz, 16 to 400 samples a period, SNR 20–60 dB, held-still starts,
//! offsets, quantisation, jittered clocks. The yardstick is the oracle: the
//! same least-squares fit started at the true parameters on exactly the
//! samples after the true release. zeta must land within 3 of the oracle's
//! standard errors of it, and its 95 % intervals must cover the true ζ about
//! 95 % of the time.

mod identify_records;

use proptest::test_runner::{RngAlgorithm, TestRng};
use zeta::identify::estimate::{Modal, Z95};
use zeta::identify::fit::{self, FreeDecay};
use zeta::identify::{Identification, Options, Record, identify};

use identify_records::{Decay, random_decay, rng};

fn record_of(decay: &Decay) -> Record {
    let (time, signal) = decay.record();
    Record {
        time,
        signal,
        signal_name: None,
    }
}

/// The optimal fit that knew the release: started at the truth, on the
/// samples after the release only.
fn oracle(decay: &Decay, record: &Record) -> Modal {
    let wn = decay.omega_n();
    let sigma = decay.zeta * wn;
    let wd = wn * (1.0 - decay.zeta * decay.zeta).sqrt();
    // b = ẋ(t0) + σ·a: a tap from rest starts as A·sin ωd·τ, a release as
    // A·(cos ωd·τ + σ/ωd·sin ωd·τ).
    let (a, b) = if decay.tap {
        (0.0, decay.amplitude * wd)
    } else {
        (decay.amplitude, decay.amplitude * sigma)
    };
    let truth = FreeDecay::oscillating(decay.held, sigma, wd, a, b, decay.offset);
    let first = record.time.partition_point(|&t| t < decay.held);
    let fit =
        fit::fit(&record.time[first..], &record.signal[first..], truth).expect("the oracle fits");
    Modal::new(&fit)
}

/// zeta's answer, which must agree with the oracle's within 3 standard errors.
fn assert_near_oracle(decay: &Decay) -> Identification {
    let record = record_of(decay);
    let found = identify(&record, &Options::default()).unwrap_or_else(|e| panic!("{decay:?}: {e}"));
    let best = oracle(decay, &record);
    for (name, ours, theirs) in [
        ("ζ", found.modal.zeta, best.zeta),
        ("ωn", found.modal.omega_n, best.omega_n),
    ] {
        let standard_error = theirs.half_width / Z95;
        assert!(
            (ours.value - theirs.value).abs() <= 3.0 * standard_error,
            "{name}: {} vs the oracle's {} ± {standard_error} (1 SE), {decay:?}",
            ours.value,
            theirs.value
        );
    }
    found
}

#[test]
fn random_records_agree_with_the_oracle() {
    let mut rng = rng();
    for seed in 0..40 {
        let decay = random_decay(&mut rng, seed);
        assert_near_oracle(&decay);
    }
}

#[test]
fn the_intervals_cover_the_true_zeta_about_95_percent_of_the_time() {
    let mut rng = rng();
    let trials = 200;
    let mut covered = 0;
    for seed in 0..trials {
        let mut decay = random_decay(&mut rng, 1000 + seed);
        // Short records keep the batch quick: at most 1500 samples.
        let dt = 1.0 / (decay.hz * decay.samples_per_period);
        decay.after = decay
            .after
            .min(3000.0 * dt - decay.held)
            .max(3.0 / decay.hz);
        let found = identify(&record_of(&decay), &Options::default())
            .unwrap_or_else(|e| panic!("{decay:?}: {e}"));
        let [low, high] = found.modal.zeta.interval();
        if (low..=high).contains(&decay.zeta) {
            covered += 1;
        }
    }
    let coverage = f64::from(covered) / f64::from(trials as u32);
    // Binomial spread over 200 trials at p = 0.95: ±1.5 % a standard deviation.
    assert!((0.91..=0.99).contains(&coverage), "coverage {coverage}");
}

#[test]
fn heavy_damping_with_few_useful_periods() {
    let decay = Decay {
        zeta: 0.5,
        hz: 2.0,
        samples_per_period: 100.0,
        snr_db: 60.0,
        after: 3.0,
        ..Decay::PLAIN
    };
    let found = assert_near_oracle(&decay);
    assert!(
        (found.modal.zeta.value - 0.5).abs() < 0.01,
        "{:?}",
        found.modal.zeta
    );
    assert!(found.from_peaks.peaks.len() >= 2);
}

#[test]
fn very_light_damping_over_many_periods() {
    let decay = Decay {
        zeta: 0.002,
        hz: 50.0,
        samples_per_period: 20.0,
        after: 6.0,
        snr_db: 30.0,
        ..Decay::PLAIN
    };
    let found = assert_near_oracle(&decay);
    // The peaks stand 5 noise RMS (0.11 of the release) out until στ = ln 9: 175 periods.
    let periods = found.from_peaks.periods();
    assert!(periods > 150.0, "{periods}");
    let zeta = found.from_peaks.decrement.expect("a decrement").zeta;
    assert!((zeta / 0.002 - 1.0).abs() < 0.1, "{zeta}");
}

#[test]
fn a_long_noise_tail_is_cut_where_the_decay_sinks_into_it() {
    let decay = Decay {
        zeta: 0.05,
        after: 20.0,
        snr_db: 40.0,
        ..Decay::PLAIN
    };
    let found = assert_near_oracle(&decay);
    assert!(found.span.noise_floor_reached);
    // The envelope A·e^(−σt) meets a quarter of the noise RMS at t = ln(A/(noise/4))/σ.
    let sigma = decay.zeta * decay.omega_n();
    let expected = decay.held + (decay.amplitude / (0.25 * decay.noise_rms())).ln() / sigma;
    assert!(
        (found.span.t_end - expected).abs() < 0.1 * (expected - decay.held),
        "{} vs {expected}",
        found.span.t_end
    );
    // The peaks stop before the noise.
    let last = found.from_peaks.peaks.last().unwrap();
    assert!(last.value.abs() > 5.0 * found.fit.residual_rms);
}

#[test]
fn a_release_in_the_middle_of_the_record() {
    let decay = Decay {
        held: 4.0,
        after: 4.0,
        snr_db: 30.0,
        ..Decay::PLAIN
    };
    let found = assert_near_oracle(&decay);
    assert!(found.span.release_found);
    // Found a little after the release (within a tenth of a period), never before it.
    assert!(
        (4.0..4.02).contains(&found.span.t_start),
        "{}",
        found.span.t_start
    );
}

#[test]
fn a_tap_from_rest_on_a_jittered_quantised_clock() {
    let decay = Decay {
        tap: true,
        held: 2.0,
        jitter: 0.5,
        quantum: 2e-4,
        snr_db: 35.0,
        ..Decay::PLAIN
    };
    let found = assert_near_oracle(&decay);
    assert!(
        (found.span.t_start - 2.0).abs() < 0.01,
        "{}",
        found.span.t_start
    );
}

/// x(t) of m = 1, k = 400 (ωn = 20 rad/s) with damping ratio `zeta`, from
/// (x0, v0) at t = 0.5 s (held before), with noise of RMS `noise` and an
/// offset of 1.
fn non_oscillating(zeta: f64, x0: f64, v0: f64, noise: f64, seed: u8) -> Record {
    use zeta::physics::{Params, Response};
    let params = Params {
        m: 1.0,
        c: zeta * 40.0,
        k: 400.0,
        x0,
        v0,
    };
    let response = Response::new(&params);
    let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]);
    let time: Vec<f64> = (0..2000).map(|i| f64::from(i) * 2e-3).collect();
    let signal = time
        .iter()
        .map(|&t| {
            1.0 + response.x((t - 0.5).max(0.0)) + noise * identify_records::gaussian(&mut rng)
        })
        .collect();
    Record {
        time,
        signal,
        signal_name: None,
    }
}

/// Critically damped and overdamped releases and kicks (ζ = 1 to 3) are
/// identified by the same fit: the 95 % intervals of ζ and ωn hold the
/// truth, and the regime is the true one (critical: ζ = 1 lies in the
/// interval). Up to noise of 1 % of the swing every one is identified; at
/// 5 % a record may be refused, but only as undetermined, never with a
/// wrong narrow answer.
#[test]
fn critically_and_overdamped_records_are_identified_in_their_regime() {
    use zeta::identify::IdentifyError;
    use zeta::physics::Regime;
    for (zeta, x0, v0) in [
        (1.0, 0.1, 0.0),
        (2.0, 0.1, 0.0),
        (1.0, 0.0, 5.0),
        (3.0, 0.0, 5.0),
        (1.5, 0.1, -4.0),
    ] {
        for (seed, noise) in [(1, 0.0), (2, 1e-4), (3, 1e-3), (4, 5e-3)] {
            let case = format!("ζ = {zeta}, x0 = {x0}, v0 = {v0}, noise {noise}");
            let record = non_oscillating(zeta, x0, v0, noise, seed);
            let found = match identify(&record, &Options::default()) {
                Ok(found) => found,
                Err(
                    IdentifyError::Undetermined { .. }
                    | IdentifyError::Fit(fit::FitError::Degenerate),
                ) if noise > 1e-3 => continue,
                Err(e) => panic!("{case}: {e}"),
            };
            let modal = &found.modal;
            for (name, estimate, truth) in [("ζ", modal.zeta, zeta), ("ωn", modal.omega_n, 20.0)]
            {
                let [low, high] = estimate.interval();
                // A noiseless record's interval is rounding wide: 1e-12 of slack.
                let slack = 1e-12 * truth;
                assert!(
                    low - slack <= truth && truth <= high + slack,
                    "{case}: {name} = {estimate:?}"
                );
            }
            let regime = if zeta == 1.0 {
                Regime::CriticallyDamped
            } else {
                Regime::Overdamped
            };
            assert_eq!(modal.regime(), regime, "{case}: {:?}", modal.zeta);
            assert!(
                !modal.oscillates() || regime == Regime::CriticallyDamped,
                "{case}"
            );
        }
    }
}
