//! The readouts of a lesson with a record: the picks themselves (#k, time,
//! height above the rest value) first, so that a short panel (80×24 keeps
//! two lines) shows the heights the student works with, then the textbook
//! estimate from them (δ over n periods, ζ, ωn and ωd) and the rest value,
//! each number masked like every readout while an exercise is open.

use ratatui::text::Line;

use crate::app::lab::Lab;
use crate::format::{compact, damping_ratio, quantity};

/// The lines, each built by `row(symbol, value)`.
pub fn lines(lab: &Lab, row: &dyn Fn(&str, String) -> Line<'static>) -> Vec<Line<'static>> {
    let estimate = match lab.picked() {
        Some(p) => vec![
            row(
                "δ",
                format!("{} over n = {}", compact(p.decrement), compact(p.periods)),
            ),
            row("ζ", damping_ratio(p.zeta)),
            row(
                "ωn",
                format!(
                    "{} (ωd {})",
                    quantity(p.omega_n, "rad/s"),
                    compact(p.omega_d)
                ),
            ),
        ],
        None => vec![row("δ", "pick two peaks with Space".to_string())],
    };
    let record = lab.record();
    let picks = lab.picks().iter().enumerate().map(|(k, &i)| {
        let (t, x) = (record.time[i], record.signal[i] - lab.rest());
        row(
            &format!("#{}", k + 1),
            format!("t {} s  x {}", compact(t), compact(x)),
        )
    });
    let rest = row(
        "x̄",
        format!("{} (rest: x is measured from it)", compact(lab.rest())),
    );
    picks.chain(estimate).chain([rest]).collect()
}
