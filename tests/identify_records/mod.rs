//! Synthetic free-decay records for the identification tests and benches:
//! a damped oscillator released from a held displacement (or tapped from
//! rest), sampled on a jittered clock, with an offset, Gaussian noise at a
//! given SNR and ADC quantisation, from a seeded random generator.

#![allow(dead_code)]

use std::f64::consts::PI;

use proptest::prelude::RngExt;
use proptest::test_runner::{RngAlgorithm, TestRng};

/// How a record is made. Times in s; the release is at `held` s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decay {
    pub zeta: f64,
    pub hz: f64,
    pub samples_per_period: f64,
    /// Time held still (or at rest) before the release, in s.
    pub held: f64,
    /// Length of the record after the release, in s.
    pub after: f64,
    pub amplitude: f64,
    pub offset: f64,
    /// Initial amplitude² / 2 over the noise variance, in dB.
    pub snr_db: f64,
    /// ADC step, 0 for none.
    pub quantum: f64,
    /// Clock jitter as a fraction of the sample interval (below 1).
    pub jitter: f64,
    /// Tapped from rest (x0 = 0, v0 > 0) instead of released from x0.
    pub tap: bool,
    pub seed: u64,
}

impl Decay {
    /// ζ = 0.05 at 5 Hz, 50 samples a period, 1 s held, 40 dB, over ~6 time constants.
    pub const PLAIN: Decay = Decay {
        zeta: 0.05,
        hz: 5.0,
        samples_per_period: 50.0,
        held: 1.0,
        after: 4.0,
        amplitude: 0.02,
        offset: 0.3,
        snr_db: 40.0,
        quantum: 0.0,
        jitter: 0.0,
        tap: false,
        seed: 1,
    };

    pub fn omega_n(&self) -> f64 {
        2.0 * PI * self.hz
    }

    pub fn noise_rms(&self) -> f64 {
        self.amplitude / 2f64.sqrt() / 10f64.powf(self.snr_db / 20.0)
    }

    /// The noiseless motion about the offset, t after the release.
    pub fn motion(&self, t: f64) -> f64 {
        let wn = self.omega_n();
        let (sigma, wd) = (self.zeta * wn, wn * (1.0 - self.zeta * self.zeta).sqrt());
        if t < 0.0 {
            return if self.tap { 0.0 } else { self.amplitude };
        }
        let decay = (-sigma * t).exp();
        if self.tap {
            self.amplitude * decay * (wd * t).sin()
        } else {
            self.amplitude * decay * ((wd * t).cos() + sigma / wd * (wd * t).sin())
        }
    }

    /// Time stamps and signal.
    pub fn record(&self) -> (Vec<f64>, Vec<f64>) {
        let mut seed = [0u8; 32];
        seed[..8].copy_from_slice(&self.seed.to_le_bytes());
        let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed);
        let dt = 1.0 / (self.hz * self.samples_per_period);
        let count = ((self.held + self.after) / dt) as usize;
        let noise = self.noise_rms();
        let mut time = Vec::with_capacity(count);
        let mut signal = Vec::with_capacity(count);
        for i in 0..count {
            let t = (i as f64 + self.jitter * (rng.random::<f64>() - 0.5)) * dt;
            let x = self.offset + self.motion(t - self.held) + noise * gaussian(&mut rng);
            let x = if self.quantum > 0.0 {
                (x / self.quantum).round() * self.quantum
            } else {
                x
            };
            time.push(t);
            signal.push(x);
        }
        (time, signal)
    }

    /// The record as CSV with a header, in shortest round-trip form.
    pub fn csv(&self) -> String {
        let (time, signal) = self.record();
        let mut text = String::from("time_s,x\n");
        for (t, x) in time.iter().zip(&signal) {
            text.push_str(&format!("{t},{x}\n"));
        }
        text
    }
}

/// A standard normal number (Box–Muller).
pub fn gaussian(rng: &mut TestRng) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random::<f64>();
    (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
}
