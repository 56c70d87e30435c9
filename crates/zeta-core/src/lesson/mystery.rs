//! The mystery system of the lab lesson (`zeta --seed N`): a free decay
//! like the shipped record, whose hidden parameters are drawn from the
//! seed, so that every student of a class measures a different system.
//! The decay is the physics layer's exact response of m = 1 kg,
//! k = ωn², c = 2ζωn released from x0 at rest, about a rest value, sampled
//! at 40 Hz for 10 s with seeded sensor noise and a 0.01 resolution.

use crate::identify::Record;
use crate::physics::{Params, Response};

/// Samples a second and the record's length, s.
const RATE_HZ: f64 = 40.0;
const LENGTH_S: f64 = 10.0;
/// The sensor's noise RMS and resolution, in the record's unit (mm).
const NOISE: f64 = 0.02;
const RESOLUTION: f64 = 0.01;

/// The hidden parameters drawn from a seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hidden {
    pub zeta: f64,
    /// Natural frequency, Hz.
    pub f_n: f64,
    /// The release's displacement from rest, mm.
    pub amplitude: f64,
    /// The sensor's reading at rest, mm.
    pub rest: f64,
}

impl Hidden {
    /// ζ from 0.03 to 0.1, f_n from 0.8 to 2 Hz, amplitude from 10 to
    /// 30 mm, rest from 5 to 20 mm: records with five or more peaks clear
    /// of the noise, 20 to 50 samples a period.
    pub fn draw(seed: u64) -> Hidden {
        let mut rng = fastrand::Rng::with_seed(seed);
        Hidden::from_units(&mut || rng.f64())
    }

    /// The same ranges, from the uniform numbers in [0, 1) of `unit`.
    pub fn from_units(unit: &mut impl FnMut() -> f64) -> Hidden {
        let mut between = |low: f64, high: f64| low + (high - low) * unit();
        Hidden {
            zeta: between(0.03, 0.1),
            f_n: between(0.8, 2.0),
            amplitude: between(10.0, 30.0),
            rest: between(5.0, 20.0),
        }
    }

    /// The record of a decay with these parameters, its noise from `seed`.
    pub fn record(&self, seed: u64) -> Record {
        let mut rng = fastrand::Rng::with_seed(seed ^ 0x9E37_79B9_7F4A_7C15);
        self.sampled(&mut || rng.f64())
    }

    /// The record of a decay with these parameters, its noise from the
    /// uniform numbers in [0, 1) of `unit`.
    pub fn sampled(&self, unit: &mut impl FnMut() -> f64) -> Record {
        let omega_n = std::f64::consts::TAU * self.f_n;
        let params = Params {
            m: 1.0,
            c: 2.0 * self.zeta * omega_n,
            k: omega_n * omega_n,
            x0: self.amplitude,
            v0: 0.0,
        };
        let response = Response::new(&params);
        let samples = (LENGTH_S * RATE_HZ) as usize + 1;
        let time: Vec<f64> = (0..samples).map(|i| i as f64 / RATE_HZ).collect();
        let signal = time
            .iter()
            .map(|&t| {
                let x = self.rest + response.state(t).x + NOISE * super::measured::gaussian(unit);
                (x / RESOLUTION).round() * RESOLUTION
            })
            .collect();
        Record {
            time,
            signal,
            signal_name: Some("x_mm".to_string()),
        }
    }
}

/// The mystery record of `seed`.
pub fn record(seed: u64) -> Record {
    Hidden::draw(seed).record(seed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::MeasuredRecord;

    #[test]
    fn each_seed_draws_its_own_system_and_the_fit_finds_it() {
        assert_eq!(record(7), record(7));
        assert_ne!(Hidden::draw(7), Hidden::draw(8));
        for seed in 0..40 {
            let hidden = Hidden::draw(seed);
            let measured = MeasuredRecord::identified(record(seed)).unwrap();
            let zeta = measured.value("zeta_fit").unwrap().unwrap();
            let omega_n = measured.value("omega_n_fit").unwrap().unwrap();
            assert!(
                (zeta / hidden.zeta - 1.0).abs() < 0.02,
                "{seed}: {zeta} vs {hidden:?}"
            );
            let expected = std::f64::consts::TAU * hidden.f_n;
            assert!((omega_n / expected - 1.0).abs() < 1e-3, "{seed}: {omega_n}");
            assert!((measured.rest() - hidden.rest).abs() < 0.01, "{seed}");
            // The lesson's exercise needs the sixth maximum.
            assert!(measured.value("peak6").unwrap().is_ok(), "{seed}");
        }
    }
}
