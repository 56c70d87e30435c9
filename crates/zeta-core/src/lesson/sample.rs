//! The points a formula answer is compared at: the current values of the
//! quantities the question gives, then [`EXTRA`] more drawn from a fixed
//! seed, so a grade never changes between runs.

/// How many points besides the current values.
pub const EXTRA: usize = 5;

/// The seed of the draws.
const SEED: u64 = 0x7a65_7461;

/// `current` (name, value) first, then [`EXTRA`] points where each value is
/// scaled by a factor drawn from [½, 2] (log-uniform, sign kept; a value of
/// 0 is replaced by a draw from [½, 2], so no point loses a term).
pub fn points(current: &[(String, f64)]) -> Vec<Vec<(String, f64)>> {
    let mut rng = fastrand::Rng::with_seed(SEED);
    let mut points = vec![current.to_vec()];
    for _ in 0..EXTRA {
        let point = current
            .iter()
            .map(|(name, value)| {
                let factor = 2f64.powf(2.0 * rng.f64() - 1.0);
                let scaled = if *value == 0.0 {
                    factor
                } else {
                    value * factor
                };
                (name.clone(), scaled)
            })
            .collect();
        points.push(point);
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_current_point_first_then_fixed_draws_within_a_factor_two() {
        let current = vec![("k".to_string(), 40.0), ("x0".to_string(), 0.0)];
        let points = points(&current);
        assert_eq!(points.len(), EXTRA + 1);
        assert_eq!(points[0], current);
        assert_eq!(points, super::points(&current), "the same draws every time");
        for point in &points[1..] {
            let k = point[0].1;
            assert!((20.0..=80.0).contains(&k) && k != 40.0, "{k}");
            assert!((0.5..=2.0).contains(&point[1].1));
        }
    }
}
