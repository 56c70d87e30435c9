//! ζ and ωn of the records the identify tests use stay what they were when
//! the fit covered oscillating decays only (commit 6f67d55): the fit that
//! covers every regime, the faster reader and passes must not move them by
//! more than 1e-6 relative. tests/fixtures/identify_baseline.tsv holds the
//! figures; `ZETA_UPDATE_IDENTIFY_BASELINE=1 cargo test --test
//! identify_baseline` rewrites it (only for a change meant to move them,
//! said in its commit).

mod identify_records;

use std::fmt::Write as _;

use zeta::identify::table::{Layout, read};
use zeta::identify::{Options, Record, identify};

use identify_records::{Decay, Fault, random_decay, rng};

const BASELINE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/identify_baseline.tsv"
);

/// How far a figure may move.
const RELATIVE: f64 = 1e-6;

fn record(decay: &Decay) -> Record {
    let (time, signal) = decay.record();
    Record {
        time,
        signal,
        signal_name: None,
    }
}

fn file(path: &str) -> Record {
    let path = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("the record is read");
    read(&text, &path, &Layout::default()).expect("a table")
}

/// Every record: the shipped files and the synthetic ones of the tests.
fn records() -> Vec<(String, Record)> {
    let mut all = vec![
        (
            "fixtures/decay.csv".to_string(),
            file("tests/fixtures/decay.csv"),
        ),
        (
            "lessons/data/lab-decay.csv".to_string(),
            file("lessons/data/lab-decay.csv"),
        ),
    ];
    let plain = Decay::PLAIN;
    let named = [
        ("plain", plain),
        (
            "quantised jittered",
            Decay {
                zeta: 0.01,
                after: 10.0,
                quantum: 1e-4,
                jitter: 0.3,
                seed: 2,
                ..plain
            },
        ),
        (
            "tap 12 a period",
            Decay {
                tap: true,
                snr_db: 25.0,
                samples_per_period: 12.0,
                seed: 3,
                ..plain
            },
        ),
        (
            "heavy",
            Decay {
                zeta: 0.5,
                hz: 2.0,
                samples_per_period: 100.0,
                snr_db: 60.0,
                after: 3.0,
                ..plain
            },
        ),
        (
            "light",
            Decay {
                zeta: 0.002,
                hz: 50.0,
                samples_per_period: 20.0,
                after: 6.0,
                snr_db: 30.0,
                ..plain
            },
        ),
        (
            "noise tail",
            Decay {
                after: 20.0,
                ..plain
            },
        ),
        (
            "release in the middle",
            Decay {
                held: 4.0,
                after: 4.0,
                snr_db: 30.0,
                ..plain
            },
        ),
        (
            "tap jittered quantised",
            Decay {
                tap: true,
                held: 2.0,
                jitter: 0.5,
                quantum: 2e-4,
                snr_db: 35.0,
                ..plain
            },
        ),
        (
            "clipped",
            Decay {
                zeta: 0.03,
                amplitude: 1.0,
                snr_db: 57.0,
                after: 6.0,
                fault: Fault::Clipped(0.6),
                ..plain
            },
        ),
        (
            "struck",
            Decay {
                after: 7.0,
                fault: Fault::Struck {
                    after: 2.5,
                    amplitude: 0.8,
                },
                ..plain
            },
        ),
        (
            "frozen",
            Decay {
                fault: Fault::Frozen(1.5),
                ..plain
            },
        ),
        (
            "dead",
            Decay {
                fault: Fault::Dead(1.5),
                ..plain
            },
        ),
        (
            "coloured",
            Decay {
                noise_correlation: 0.9,
                snr_db: 30.0,
                held: 0.0,
                seed: 5000,
                ..plain
            },
        ),
        (
            "huge offset",
            Decay {
                offset: 1e9,
                amplitude: 1e-6,
                snr_db: 300.0,
                zeta: 0.02,
                ..plain
            },
        ),
        (
            "long, 5e4 samples",
            Decay {
                zeta: 0.01,
                held: 1.0,
                after: 18.0,
                samples_per_period: 5e4 / (19.0 * plain.hz),
                ..plain
            },
        ),
    ];
    all.extend(named.map(|(name, decay)| (name.to_string(), record(&decay))));
    let mut rng = rng();
    for seed in 0..40 {
        all.push((
            format!("random {seed}"),
            record(&random_decay(&mut rng, seed)),
        ));
    }
    all
}

/// "name, ζ, ωn" of every record, one a line, tab separated.
fn figures() -> String {
    let mut text = String::new();
    for (name, record) in records() {
        let found =
            identify(&record, &Options::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let modal = &found.modal;
        let _ = writeln!(
            text,
            "{name}\t{:e}\t{:e}",
            modal.zeta.value, modal.omega_n.value
        );
    }
    text
}

#[test]
fn zeta_and_omega_n_of_the_test_records_stay_within_1e_6() {
    let now = figures();
    if std::env::var_os("ZETA_UPDATE_IDENTIFY_BASELINE").is_some() {
        std::fs::write(BASELINE, &now).expect("the baseline is written");
        return;
    }
    let then = std::fs::read_to_string(BASELINE).expect("the baseline is read");
    assert_eq!(now.lines().count(), then.lines().count(), "{now}");
    for (now, then) in now.lines().zip(then.lines()) {
        let now: Vec<&str> = now.split('\t').collect();
        let then: Vec<&str> = then.split('\t').collect();
        assert_eq!(now[0], then[0]);
        for (column, what) in [(1, "ζ"), (2, "ωn")] {
            let (a, b): (f64, f64) = (now[column].parse().unwrap(), then[column].parse().unwrap());
            assert!(
                (a / b - 1.0).abs() <= RELATIVE,
                "{}: {what} = {a}, was {b}",
                now[0]
            );
        }
    }
}
