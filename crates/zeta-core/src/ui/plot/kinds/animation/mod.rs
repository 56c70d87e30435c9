//! The worked example's mechanism at one instant of its simulation: the
//! pendulum with its spring, or the wheel on its spring-dampers. The clock
//! loops over the span; axes are fixed over the whole span (from the
//! simulated trajectory), so the picture does not jump from frame to frame.

mod pendulum;
mod shapes;
mod wheel;

use crate::ui::plot::figure::{Bounds, Figure, Range};

use super::mechanism::{Mechanism, Trajectory};
use super::{PlotInput, nothing, over_time};

/// What the caption says without a model to animate.
pub const NO_MODEL: &str = "no model to animate";

/// Samples of the trajectory that fix the axes and draw the recent path.
const PATH_SAMPLES: usize = 400;

pub fn figure(input: &PlotInput) -> Figure {
    let Some(model) = input.model else {
        return nothing(NO_MODEL.to_string());
    };
    let span = over_time::span(&input.options, model.default_t_end());
    let mechanism = match Mechanism::new(model, input) {
        Ok(mechanism) => mechanism,
        Err(why) => return nothing(format!("cannot animate: {why}")),
    };
    let trajectory = mechanism.trajectory(span, PATH_SAMPLES);
    // A simulation that stopped early (a model too stiff for the view's
    // budget of steps) loops over the part it reached.
    let reached = match (&trajectory.stopped, trajectory.points.last()) {
        (None, _) => span,
        (Some(_), Some(&(t, _))) if t > 0.0 => t,
        (Some(error), _) => return nothing(format!("cannot animate: {error}")),
    };
    let t = clock(input.time, reached);
    let state = match mechanism.state_at(t) {
        Ok(state) => state,
        Err(error) => return nothing(format!("cannot animate: {error}")),
    };
    let frame = Frame {
        t,
        q: state[0],
        trajectory: &trajectory,
        decimals: if span < 1.0 { 3 } else { 2 },
    };
    match mechanism {
        Mechanism::Pendulum(pendulum) => pendulum::figure(&pendulum, &frame),
        Mechanism::Wheel(bicycle) => wheel::figure(&bicycle, &frame),
    }
}

/// One frame: the instant, the coordinate there and the whole trajectory.
struct Frame<'a> {
    t: f64,
    q: f64,
    trajectory: &'a Trajectory,
    /// Decimals of t in the caption.
    decimals: usize,
}

impl Frame<'_> {
    /// `t = 1.25 s  θ = 0.012 rad`: the clock, then `state` (the coordinate),
    /// then why the loop is short if the simulation stopped early.
    fn caption(&self, state: &str) -> String {
        let mut caption = format!("t = {:.*} s  {state}", self.decimals, self.t);
        if let (Some(error), Some(&(reached, _))) =
            (&self.trajectory.stopped, self.trajectory.points.last())
        {
            caption.push_str(&format!(
                "  (simulated to t = {reached:.*} s only: {error})",
                self.decimals
            ));
        }
        caption
    }
}

/// The range of `bounds` with `margin` more on either side.
fn widened(bounds: Bounds, margin: f64) -> Range {
    let range = bounds.range();
    Range::new(range.low - margin, range.high + margin)
}

/// The animation's clock `time` looped into [0, span); 0 for a clock or a
/// span that is not finite and positive.
fn clock(time: f64, span: f64) -> f64 {
    if !(time.is_finite() && span.is_finite() && span > 0.0) {
        return 0.0;
    }
    let t = time.rem_euclid(span);
    if t < span { t } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Params;
    use crate::physics::examples::Example;
    use crate::ui::plot::kinds::lesson_values;

    #[test]
    fn the_clock_loops_over_the_span() {
        assert_eq!(clock(1.25, 4.0), 1.25);
        assert_eq!(clock(5.25, 4.0), 1.25);
        assert_eq!(clock(4.0, 4.0), 0.0);
        assert_eq!(clock(-1e-30, 4.0), 0.0);
        assert_eq!(clock(f64::NAN, 4.0), 0.0);
        assert_eq!(clock(1.0, 0.0), 0.0);
    }

    #[test]
    fn a_model_too_stiff_for_the_budget_loops_over_what_was_simulated() {
        use crate::physics::examples::Bicycle;
        let stiff = Bicycle {
            k1: 1e9,
            ..Bicycle::TUTORIAL
        };
        let values = lesson_values(&stiff.named());
        let input = PlotInput {
            values: &values,
            model: Some(Example::BicycleSuspension),
            time: 0.15,
            ..PlotInput::theory(&Params::REFERENCE)
        };
        let figure = figure(&input);
        assert!(
            figure.caption.contains("simulated to t = "),
            "{}",
            figure.caption
        );
        assert!(!figure.curves.is_empty());
    }

    #[test]
    fn without_a_model_the_caption_says_so() {
        let input = PlotInput::theory(&Params::REFERENCE);
        assert_eq!(figure(&input).caption, NO_MODEL);
        let input = PlotInput {
            model: Some(Example::BicycleSuspension),
            ..input
        };
        assert_eq!(figure(&input).caption, "cannot animate: no value for m");
    }
}
