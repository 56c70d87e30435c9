//! A lesson's measured record and what `zeta identify` finds in it, bound
//! as names the lesson's expressions (answers, mistakes, formulas) can use:
//! the fit's `zeta_fit`, `zeta_fit_ci` (the half-width of its 95 %
//! interval), `omega_n_fit` (and `omega_n_fit_ci`), `omega_d_fit`, `delta_fit`, `offset_fit`, and
//! `peak1`, `peak2`, … the heights of the record's maxima above the rest
//! value, in time order.

use std::sync::Arc;

use crate::identify::{self, Identification, Options, Record, noise};
use crate::physics::Params;

/// The name of the lesson parameter that adds noise to the record: its
/// RMS, in the record's unit.
pub const NOISE: &str = "noise";

/// The seed of the noise added to the record: the same noise every time.
const NOISE_SEED: u64 = 20_261_217;

/// The record and its identification (or why it has none).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredRecord {
    pub record: Record,
    pub identification: Result<Identification, String>,
}

/// The names of the fit, in the order the documentation lists them.
pub const FIT_NAMES: [&str; 7] = [
    "zeta_fit",
    "zeta_fit_ci",
    "omega_n_fit",
    "omega_n_fit_ci",
    "omega_d_fit",
    "delta_fit",
    "offset_fit",
];

impl MeasuredRecord {
    /// The record identified over the free decay it holds, whether or not it can be.
    pub fn new(record: Record) -> MeasuredRecord {
        let identification = identify::identify(&record, &Options::default())
            .map_err(|e| format!("the record cannot be identified: {e}"))
            .and_then(|found| {
                if found.modal.oscillates() {
                    Ok(found)
                } else {
                    Err(format!(
                        "the record does not oscillate (ζ = {:.3}, {}): the lab measures peaks \
                         and their decrement, which need a decay that swings",
                        found.modal.zeta.value,
                        found.modal.regime().name()
                    ))
                }
            });
        MeasuredRecord {
            record,
            identification,
        }
    }

    /// The record identified, or why it cannot be (what a lesson's record must be).
    pub fn identified(record: Record) -> Result<MeasuredRecord, String> {
        let measured = MeasuredRecord::new(record);
        match &measured.identification {
            Ok(_) => Ok(measured),
            Err(why) => Err(why.clone()),
        }
    }

    /// The record with seeded Gaussian noise of RMS `rms` added to every
    /// sample, identified again; the record itself when `rms` is 0.
    pub fn with_noise(self: &Arc<Self>, rms: f64) -> Arc<MeasuredRecord> {
        if rms == 0.0 {
            return Arc::clone(self);
        }
        let mut rng = fastrand::Rng::with_seed(NOISE_SEED);
        let mut record = self.record.clone();
        for x in &mut record.signal {
            *x += rms * gaussian(&mut || rng.f64());
        }
        Arc::new(MeasuredRecord::new(record))
    }

    /// The system the record was identified as, per unit mass: m = 1, so
    /// k = ωn² and c = 2·ζ·ωn, released at the span's start from the fit's
    /// height x0 = a above the rest value with its velocity v0 = b − σ·a
    /// (the fit's b is ẋ(t0) + σ·a), in the record's unit and that per second.
    /// A record lesson's physics names (`omega_d`, `zeta`, `delta`, …) are
    /// this system's; `None` if the record was not identified.
    pub fn system(&self) -> Option<Params> {
        let identification = self.identification.as_ref().ok()?;
        let (modal, fit) = (&identification.modal, &identification.fit.model);
        let omega_n = modal.omega_n.value;
        Some(Params {
            m: 1.0,
            c: 2.0 * modal.zeta.value * omega_n,
            k: omega_n * omega_n,
            x0: fit.a,
            v0: fit.b - fit.decay_rate * fit.a,
        })
    }

    /// The damped period 2π/ωd of the fit, s, if the record was identified.
    pub fn period(&self) -> Option<f64> {
        let identification = self.identification.as_ref().ok()?;
        Some(std::f64::consts::TAU / identification.modal.omega_d?.value)
    }

    /// The rest value of the signal: x̄ of the fit, else the median sample.
    pub fn rest(&self) -> f64 {
        match &self.identification {
            Ok(identification) => identification.fit.model.offset,
            Err(_) => noise::median(&mut self.record.signal.clone()),
        }
    }

    /// The value of `name` (a fit name or `peakN`), or why it has none
    /// here; `None` when it is not one of the record's names.
    pub fn value(&self, name: &str) -> Option<Result<f64, String>> {
        let number = name
            .strip_prefix("peak")
            .and_then(|n| n.parse::<usize>().ok());
        let index = FIT_NAMES.iter().position(|&n| n == name);
        if number.is_none() && index.is_none() {
            return None;
        }
        let identification = match &self.identification {
            Ok(identification) => identification,
            Err(why) => return Some(Err(why.clone())),
        };
        let modal = &identification.modal;
        // `new` keeps only identifications that oscillate.
        let (omega_d, delta) = (modal.omega_d?, modal.log_decrement?);
        let fit = [
            modal.zeta.value,
            modal.zeta.half_width,
            modal.omega_n.value,
            modal.omega_n.half_width,
            omega_d.value,
            delta.value,
            self.rest(),
        ];
        if let Some(index) = index {
            return Some(Ok(fit[index]));
        }
        let maxima = identification
            .from_peaks
            .peaks
            .iter()
            .filter(|p| p.value > 0.0);
        let height = number.and_then(|n| maxima.map(|p| p.value).nth(n.checked_sub(1)?));
        Some(height.ok_or_else(|| {
            format!("{name} is undefined: the record has no such maximum above the noise")
        }))
    }
}

/// A standard normal variate by the Box–Muller transform, from two
/// uniform numbers in [0, 1) of `unit`.
pub(super) fn gaussian(unit: &mut impl FnMut() -> f64) -> f64 {
    let u = 1.0 - unit();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * unit()).cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// 12 + 3·e^(−σt)·cos(ωd t), ζ = 0.05, ωn = 2π, 40 samples a period.
    fn measured() -> MeasuredRecord {
        let (zeta, omega_n) = (0.05_f64, 2.0 * PI);
        let omega_d = omega_n * (1.0 - zeta * zeta).sqrt();
        let time: Vec<f64> = (0..400).map(|i| i as f64 / 40.0).collect();
        let signal = time
            .iter()
            .map(|&t| 12.0 + 3.0 * (-zeta * omega_n * t).exp() * (omega_d * t).cos())
            .collect();
        MeasuredRecord::identified(Record {
            time,
            signal,
            signal_name: None,
        })
        .unwrap()
    }

    #[test]
    fn the_fit_and_the_peaks_are_names() {
        let measured = measured();
        let close = |name: &str, expected: f64| {
            let value = measured.value(name).unwrap().unwrap();
            assert!(
                (value - expected).abs() < 1e-6 * expected.abs().max(1.0),
                "{name} = {value}"
            );
        };
        close("zeta_fit", 0.05);
        close("omega_n_fit", 2.0 * PI);
        close("offset_fit", 12.0);
        assert!(measured.value("zeta_fit_ci").unwrap().unwrap() < 1e-6);
        assert!(measured.value("omega_n_fit_ci").unwrap().unwrap() < 1e-6);
        // The first maximum after t = 0 is one period later: 3·e^(−δ), to
        // the parabola's small bias at the vertex.
        let delta = measured.value("delta_fit").unwrap().unwrap();
        let peak1 = measured.value("peak1").unwrap().unwrap();
        assert!(
            (peak1 / (3.0 * (-delta).exp()) - 1.0).abs() < 2e-3,
            "{peak1}"
        );
        assert!(measured.value("peak2").unwrap().unwrap() < peak1);
        assert!(measured.value("peak0").unwrap().is_err());
        let none = measured.value("peak999").unwrap().unwrap_err();
        assert_eq!(
            none,
            "peak999 is undefined: the record has no such maximum above the noise"
        );
        assert_eq!(measured.value("zeta"), None);
    }

    #[test]
    fn the_identified_system_has_the_records_zeta_and_frequencies() {
        let measured = measured();
        let system = measured.system().unwrap();
        let derived = crate::physics::derived::Derived::new(&system);
        let fit = |name: &str| measured.value(name).unwrap().unwrap();
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-9;
        assert!(close(derived.zeta, fit("zeta_fit")), "{}", derived.zeta);
        assert!(close(derived.omega_n, fit("omega_n_fit")));
        assert!(close(derived.omega_d.unwrap(), fit("omega_d_fit")));
        // x0 and v0 are 3·e^(−σt)·cos(ωd t) and its rate at the span's start.
        let t0 = measured.identification.as_ref().unwrap().fit.model.t0;
        let (zeta, omega_n) = (0.05_f64, 2.0 * PI);
        let (sigma, omega_d) = (zeta * omega_n, omega_n * (1.0 - zeta * zeta).sqrt());
        let envelope = 3.0 * (-sigma * t0).exp();
        let x0 = envelope * (omega_d * t0).cos();
        let v0 = -envelope * (sigma * (omega_d * t0).cos() + omega_d * (omega_d * t0).sin());
        assert!((system.x0 - x0).abs() < 1e-6, "{} against {x0}", system.x0);
        assert!((system.v0 - v0).abs() < 1e-5, "{} against {v0}", system.v0);
    }

    #[test]
    fn a_record_that_does_not_decay_is_refused_with_the_reason() {
        let record = Record {
            time: (0..40).map(f64::from).collect(),
            signal: vec![1.0; 40],
            signal_name: None,
        };
        let error = MeasuredRecord::identified(record).unwrap_err();
        assert!(
            error.starts_with("the record cannot be identified: the signal is constant"),
            "{error}"
        );
    }

    #[test]
    fn noise_is_seeded_and_the_noisy_record_is_identified_again() {
        let measured = Arc::new(measured());
        assert!(Arc::ptr_eq(&measured.with_noise(0.0), &measured));
        let noisy = measured.with_noise(0.05);
        assert_eq!(
            noisy,
            measured.with_noise(0.05),
            "the same noise every time"
        );
        let added: Vec<f64> = noisy
            .record
            .signal
            .iter()
            .zip(&measured.record.signal)
            .map(|(a, b)| a - b)
            .collect();
        let rms = (added.iter().map(|d| d * d).sum::<f64>() / added.len() as f64).sqrt();
        assert!((rms / 0.05 - 1.0).abs() < 0.15, "{rms}");
        let zeta = noisy.value("zeta_fit").unwrap().unwrap();
        assert!(
            zeta != measured.value("zeta_fit").unwrap().unwrap()
                && (zeta / 0.05 - 1.0).abs() < 0.05
        );
        let period = measured.period().unwrap();
        assert!((period * (2.0 * PI * (1.0 - 0.0025_f64).sqrt()) / (2.0 * PI) - 1.0).abs() < 1e-9);
        // So much noise that no decay stands out: the names say why.
        let drowned = measured.with_noise(1e3);
        let why = drowned.value("zeta_fit").unwrap().unwrap_err();
        assert!(why.starts_with("the record cannot be identified"), "{why}");
        assert!(drowned.rest().is_finite());
    }
}
