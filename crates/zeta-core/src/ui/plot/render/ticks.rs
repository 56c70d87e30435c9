//! Round tick values: steps of 1, 2 or 5 × 10^k.

use crate::ui::plot::figure::Range;

/// No axis carries more ticks than this.
const MAX_TICKS: f64 = 64.0;

/// A round step (1, 2 or 5 × 10^k) dividing `span` into about `count` parts;
/// `None` for a span that is not finite and positive.
pub fn step(span: f64, count: usize) -> Option<f64> {
    let raw = span / count.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return None;
    }
    let magnitude = 10f64.powf(raw.log10().floor());
    let mantissa = raw / magnitude;
    let round = if mantissa < 1.5 {
        1.0
    } else if mantissa < 3.5 {
        2.0
    } else if mantissa < 7.5 {
        5.0
    } else {
        10.0
    };
    let step = round * magnitude;
    (step.is_finite() && step > 0.0).then_some(step)
}

/// `range` widened outwards to whole multiples of the step that divides it
/// into about `count` parts: [−0.47, 0.48] in about 2 parts becomes [−0.5, 0.5].
pub fn rounded_out(range: Range, count: usize) -> Range {
    let Some(step) = step(range.span(), count) else {
        return range;
    };
    let low = (range.low / step).floor() * step;
    let high = (range.high / step).ceil() * step;
    if low.is_finite() && high.is_finite() && low < high {
        Range::new(low.min(range.low), high.max(range.high))
    } else {
        range
    }
}

/// The multiples of the step that lie in `range` (to within a billionth of
/// a step), in increasing order.
pub fn ticks(range: Range, count: usize) -> Vec<f64> {
    let Some(step) = step(range.span(), count) else {
        return Vec::new();
    };
    let first = (range.low / step - 1e-9).ceil();
    let last = (range.high / step + 1e-9).floor();
    if !(first.is_finite() && last.is_finite()) || last - first > MAX_TICKS {
        return Vec::new();
    }
    let mut ticks = Vec::new();
    let mut multiple = first;
    while multiple <= last {
        ticks.push(multiple * step);
        multiple += 1.0;
    }
    ticks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_round() {
        assert_eq!(step(1.0, 2), Some(0.5));
        assert_eq!(step(1.85, 6), Some(0.2));
        assert_eq!(step(40.0, 4), Some(10.0));
        assert_eq!(step(f64::INFINITY, 4), None);
        assert_eq!(step(0.0, 4), None);
    }

    #[test]
    fn ranges_round_out_to_ticks() {
        assert_eq!(
            rounded_out(Range::new(-0.47, 0.48), 2),
            Range::new(-0.5, 0.5)
        );
        assert_eq!(rounded_out(Range::new(0.0, 5.2), 3), Range::new(0.0, 6.0));
    }

    #[test]
    fn ticks_lie_in_the_range() {
        assert_eq!(ticks(Range::new(-0.5, 0.5), 2), [-0.5, 0.0, 0.5]);
        let t = ticks(Range::new(0.0, 1.85), 6);
        assert_eq!(t.len(), 10);
        assert_eq!(t[0], 0.0);
        assert!((t[9] - 1.8).abs() < 1e-12);
        assert!(ticks(Range::new(0.0, f64::INFINITY), 3).is_empty());
        assert!(ticks(Range::new(1.0, 1.0), 3).is_empty());
    }
}
