//! A lesson's measured record and what `zeta identify` finds in it, bound
//! as names the lesson's expressions (answers, mistakes, formulas) can use:
//! the fit's `zeta_fit`, `zeta_fit_ci` (the half-width of its 95 %
//! interval), `omega_n_fit`, `omega_d_fit`, `delta_fit`, `offset_fit`, and
//! `peak1`, `peak2`, … the heights of the record's maxima above the rest
//! value, in time order.

use crate::identify::{self, Identification, Options, Record};

/// The record and its identification.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredRecord {
    pub record: Record,
    pub identification: Identification,
}

/// The names of the fit, in the order the documentation lists them.
pub const FIT_NAMES: [&str; 6] = [
    "zeta_fit",
    "zeta_fit_ci",
    "omega_n_fit",
    "omega_d_fit",
    "delta_fit",
    "offset_fit",
];

impl MeasuredRecord {
    /// The record identified over the free decay it holds, or why it cannot be.
    pub fn new(record: Record) -> Result<MeasuredRecord, String> {
        let identification = identify::identify(&record, &Options::default())
            .map_err(|e| format!("the record cannot be identified: {e}"))?;
        Ok(MeasuredRecord {
            record,
            identification,
        })
    }

    /// The rest value of the signal, x̄ of the fit.
    pub fn rest(&self) -> f64 {
        self.identification.fit.model.offset
    }

    /// The value of `name` (a fit name or `peakN`), if it is one.
    pub fn value(&self, name: &str) -> Option<f64> {
        let modal = &self.identification.modal;
        let fit = [
            modal.zeta.value,
            modal.zeta.half_width,
            modal.omega_n.value,
            modal.omega_d.value,
            modal.log_decrement.value,
            self.rest(),
        ];
        if let Some(index) = FIT_NAMES.iter().position(|&n| n == name) {
            return Some(fit[index]);
        }
        let number: usize = name.strip_prefix("peak")?.parse().ok()?;
        let maxima = self.identification.from_peaks.peaks.iter().filter(|p| p.value > 0.0);
        maxima.map(|p| p.value).nth(number.checked_sub(1)?)
    }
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
        MeasuredRecord::new(Record {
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
            let value = measured.value(name).unwrap();
            assert!((value - expected).abs() < 1e-6 * expected.abs().max(1.0), "{name} = {value}");
        };
        close("zeta_fit", 0.05);
        close("omega_n_fit", 2.0 * PI);
        close("offset_fit", 12.0);
        assert!(measured.value("zeta_fit_ci").unwrap() < 1e-6);
        // The first maximum after t = 0 is one period later: 3·e^(−δ), to
        // the parabola's small bias at the vertex.
        let delta = measured.value("delta_fit").unwrap();
        let peak1 = measured.value("peak1").unwrap();
        assert!((peak1 / (3.0 * (-delta).exp()) - 1.0).abs() < 2e-3, "{peak1}");
        assert!(measured.value("peak2").unwrap() < peak1);
        assert_eq!(measured.value("peak0"), None);
        assert_eq!(measured.value("peak999"), None);
        assert_eq!(measured.value("zeta"), None);
    }

    #[test]
    fn a_record_that_does_not_decay_is_refused_with_the_reason() {
        let record = Record {
            time: (0..40).map(f64::from).collect(),
            signal: vec![1.0; 40],
            signal_name: None,
        };
        let error = MeasuredRecord::new(record).unwrap_err();
        assert!(error.starts_with("the record cannot be identified: the signal is constant"), "{error}");
    }
}
