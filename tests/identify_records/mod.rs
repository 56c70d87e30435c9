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
    /// The noise's lag-1 correlation: AR(1) noise e_i = ρ·e_(i−1) + √(1 − ρ²)·w_i
    /// of the same RMS (0: white).
    pub noise_correlation: f64,
    /// What else happens to the record.
    pub fault: Fault,
}

/// A way a record breaks the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    None,
    /// The sensor saturates at offset ± this fraction of the amplitude.
    Clipped(f64),
    /// The mass is struck again this long after the release, to this
    /// fraction of the first amplitude.
    Struck {
        after: f64,
        amplitude: f64,
    },
    /// The logger holds its last reading from this long after the release.
    Frozen(f64),
    /// The logger writes 0 from this long after the release.
    Dead(f64),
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
        noise_correlation: 0.0,
        fault: Fault::None,
    };

    pub fn omega_n(&self) -> f64 {
        2.0 * PI * self.hz
    }

    pub fn noise_rms(&self) -> f64 {
        self.amplitude / 2f64.sqrt() / 10f64.powf(self.snr_db / 20.0)
    }

    /// The noiseless motion about the offset, t after the release (and a
    /// second strike's, if the record has one).
    pub fn motion(&self, t: f64) -> f64 {
        let first = self.free(t, self.amplitude);
        match self.fault {
            Fault::Struck { after, amplitude } if t >= after => {
                first + self.free_tapped(t - after, amplitude * self.amplitude)
            }
            _ => first,
        }
    }

    /// The free decay from the release (or the tap) at amplitude `amplitude`.
    fn free(&self, t: f64, amplitude: f64) -> f64 {
        if self.tap {
            return self.free_tapped(t, amplitude);
        }
        let wn = self.omega_n();
        let (sigma, wd) = (self.zeta * wn, wn * (1.0 - self.zeta * self.zeta).sqrt());
        if t < 0.0 {
            return amplitude;
        }
        amplitude * (-sigma * t).exp() * ((wd * t).cos() + sigma / wd * (wd * t).sin())
    }

    fn free_tapped(&self, t: f64, amplitude: f64) -> f64 {
        let wn = self.omega_n();
        let (sigma, wd) = (self.zeta * wn, wn * (1.0 - self.zeta * self.zeta).sqrt());
        if t < 0.0 {
            return 0.0;
        }
        amplitude * (-sigma * t).exp() * (wd * t).sin()
    }

    /// Time stamps and signal.
    pub fn record(&self) -> (Vec<f64>, Vec<f64>) {
        let mut seed = [0u8; 32];
        seed[..8].copy_from_slice(&self.seed.to_le_bytes());
        let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed);
        let dt = 1.0 / (self.hz * self.samples_per_period);
        let count = ((self.held + self.after) / dt) as usize;
        let noise = self.noise_rms();
        let rho = self.noise_correlation;
        let mut time = Vec::with_capacity(count);
        let mut signal = Vec::with_capacity(count);
        let mut colour = 0.0;
        for i in 0..count {
            let t = (i as f64 + self.jitter * (rng.random::<f64>() - 0.5)) * dt;
            let white = noise * gaussian(&mut rng);
            // Stationary from the first sample on (and exactly white for ρ = 0).
            colour = if i == 0 {
                white
            } else {
                rho * colour + (1.0 - rho * rho).sqrt() * white
            };
            let mut x = self.offset + self.motion(t - self.held) + colour;
            if self.quantum > 0.0 {
                x = (x / self.quantum).round() * self.quantum;
            }
            let since = t - self.held;
            match self.fault {
                Fault::Clipped(level) => {
                    let limit = level * self.amplitude;
                    x = x.clamp(self.offset - limit, self.offset + limit);
                }
                Fault::Frozen(after) if since >= after => x = *signal.last().unwrap_or(&x),
                Fault::Dead(after) if since >= after => x = 0.0,
                _ => {}
            }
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

/// Samples a random record may have, to keep the suite quick in debug builds.
pub const MAX_SAMPLES: f64 = 5_000.0;

/// A random record (tests/identify_accuracy.rs): ζ 0.002–0.5, 0.5–200 Hz,
/// 16–400 samples a period, 20–60 dB, held starts and taps, offsets, ADC
/// steps and clock jitter. The SNR is raised where needed so that the
/// second peak stands 10 noise RMS out of the noise.
pub fn random_decay(rng: &mut TestRng, seed: u64) -> Decay {
    let log_uniform = |rng: &mut TestRng, low: f64, high: f64| {
        (low.ln() + rng.random::<f64>() * (high / low).ln()).exp()
    };
    let zeta = log_uniform(rng, 0.002, 0.5);
    let hz = log_uniform(rng, 0.5, 200.0);
    let samples_per_period = log_uniform(rng, 16.0, 400.0);
    let period_ratio = (-2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    let needed_db = 20.0 * (10.0 / 2f64.sqrt() / period_ratio).log10();
    let snr_db = (20.0 + 40.0 * rng.random::<f64>()).max(needed_db);
    let time_constant = 1.0 / (zeta * 2.0 * PI * hz);
    let dt = 1.0 / (hz * samples_per_period);
    let held = if rng.random::<f64>() < 0.7 {
        rng.random::<f64>() * 3.0 / hz
    } else {
        0.0
    };
    // Up to 8 time constants, within MAX_SAMPLES, and at least 3 periods.
    let after = (8.0 * time_constant)
        .min(MAX_SAMPLES * dt - held)
        .max(3.0 / hz);
    let amplitude = log_uniform(rng, 1e-3, 10.0);
    let noise = amplitude / 2f64.sqrt() / 10f64.powf(snr_db / 20.0);
    Decay {
        zeta,
        hz,
        samples_per_period,
        held,
        after,
        amplitude,
        offset: amplitude * (4.0 * rng.random::<f64>() - 2.0),
        snr_db,
        // An ADC step of about the noise, half of the time.
        quantum: if rng.random::<f64>() < 0.5 {
            noise
        } else {
            0.0
        },
        jitter: 0.3 * rng.random::<f64>(),
        tap: rng.random::<f64>() < 0.3,
        seed,
        noise_correlation: 0.0,
        fault: Fault::None,
    }
}

/// The generator of the random records.
pub fn rng() -> TestRng {
    TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32])
}
