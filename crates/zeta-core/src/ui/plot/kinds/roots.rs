//! The roots λ1,2 in the complex plane with their locus as c runs from 0 to
//! 3·c_cr: the half circle |λ| = ωn while c < c_cr, the meeting point
//! λ = −ωn at c = c_cr, then the two real roots parting along the real axis.

use crate::physics::{Derived, Params};
use crate::ui::plot::figure::{Axis, Bounds, Curve, Figure, Guide, Marker, Stroke};
use crate::ui::theme::Series;

/// The locus runs from c = 0 to this multiple of c_cr.
pub const LOCUS_END: f64 = 3.0;

/// The legend's name of the locus.
pub const LOCUS_LABEL: &str = "locus c = 0 → 3·c_cr";

pub fn figure(params: &Params, samples: usize) -> Figure {
    let locus = locus(params, samples);
    let [(re1, im1), (re2, im2)] = drawn_roots(&Derived::new(params));
    let markers = vec![Marker::new(re1, im1, "λ1"), Marker::new(re2, im2, "λ2")];
    let all = locus
        .iter()
        .copied()
        .chain(markers.iter().map(|m| (m.x, m.y)));
    let (re, im): (Vec<f64>, Vec<f64>) = all.unzip();
    Figure {
        x_axis: Axis::new(
            "Re λ",
            "1/s",
            Bounds::default().with(0.0).with_all(re).range(),
        ),
        y_axis: Axis::new(
            "Im λ",
            "1/s",
            Bounds::default().with(0.0).with_all(im).range(),
        ),
        curves: vec![Curve::new(
            LOCUS_LABEL,
            Series::Guide,
            Stroke::Dotted,
            locus,
        )],
        guides: vec![Guide::horizontal(0.0), Guide::vertical(0.0)],
        markers,
        equal_aspect: true,
        caption: String::new(),
    }
}

/// The two branches λ2(c) (from +jωn) and λ1(c) (from −jωn) for
/// c = ζ·c_cr, ζ = 0 … 3, sampled so that ζ = 1 is hit exactly; the
/// branches are separated by [`Curve::BREAK`].
fn locus(params: &Params, samples: usize) -> Vec<(f64, f64)> {
    let c_cr = Derived::new(params).c_cr;
    // n intervals with n a multiple of 3: ζ = 1 is the sample i = n/3.
    let intervals = (samples.saturating_sub(2) / 2 / 3).max(1) * 3;
    let branch = |which: usize| {
        (0..=intervals).map(move |i| {
            let zeta = LOCUS_END * i as f64 / intervals as f64;
            drawn_roots(&Derived::new(&Params {
                c: zeta * c_cr,
                ..*params
            }))[which]
        })
    };
    branch(1).chain([Curve::BREAK]).chain(branch(0)).collect()
}

/// The roots as points of the plane: the double root −σ on the real axis
/// within the critical tolerance (where the exact roots are at most
/// 4.5e-5·σ from it, and a raster would part them across the axis), else
/// the exact roots.
fn drawn_roots(d: &Derived) -> [(f64, f64); 2] {
    match d.double_root() {
        Some(double) => [(double, 0.0); 2],
        None => d.roots.map(|root| (root.re, root.im)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> Figure {
        figure(&Params::REFERENCE, 601)
    }

    #[test]
    fn axes_are_the_complex_plane_in_one_over_seconds() {
        let figure = reference();
        assert_eq!(figure.x_axis.title(), "Re λ [1/s]");
        assert_eq!(figure.y_axis.title(), "Im λ [1/s]");
        assert!(figure.equal_aspect);
        assert_eq!(figure.curves[0].label, LOCUS_LABEL);
    }

    #[test]
    fn locus_is_the_circle_then_the_real_axis() {
        let omega_n = 20.0;
        let points = &reference().curves[0].points;
        let pieces: Vec<&[(f64, f64)]> = points.split(|p| p.0.is_nan()).collect();
        assert_eq!(pieces.len(), 2);
        for piece in pieces {
            let n = piece.len() - 1;
            // c = 0: ±jωn.
            assert!((piece[0].0).abs() < 1e-12 && (piece[0].1.abs() - omega_n).abs() < 1e-12);
            for (i, &(re, im)) in piece.iter().enumerate() {
                if 3 * i < n {
                    assert!(
                        ((re * re + im * im).sqrt() - omega_n).abs() < 1e-9,
                        "i = {i}"
                    );
                } else {
                    assert!(im.abs() < 1e-6 * omega_n, "i = {i}: im = {im}");
                }
            }
            // c = c_cr: both branches meet at −ωn on the real axis.
            let (re, im) = piece[n / 3];
            assert!((re + omega_n).abs() < 1e-6, "{re}");
            assert!(im.abs() < 1e-6);
        }
        // At c = 3·c_cr the roots are −ωn(3 ∓ √8).
        let ends: Vec<f64> = points
            .split(|p| p.0.is_nan())
            .map(|piece| piece.last().unwrap().0)
            .collect();
        let root8 = 8.0_f64.sqrt();
        assert!((ends[0] + omega_n * (3.0 - root8)).abs() < 1e-9);
        assert!((ends[1] + omega_n * (3.0 + root8)).abs() < 1e-9);
    }

    #[test]
    fn within_the_critical_tolerance_both_markers_are_the_double_root() {
        // c = 4 is 2^-50 short of critical: the exact roots are −20 ∓ 1.5e-7j.
        let params = Params {
            c: 4.0,
            ..Params::REFERENCE
        };
        assert!(Derived::new(&params).roots[1].im > 0.0);
        let figure = figure(&params, 601);
        for marker in &figure.markers {
            assert_eq!((marker.x, marker.y), (-20.0, 0.0), "{}", marker.label);
        }
    }

    #[test]
    fn the_current_pair_lies_on_the_locus() {
        for c in [0.5, 2.0, 4.0, 8.0, 11.0] {
            let params = Params {
                c,
                ..Params::REFERENCE
            };
            let figure = figure(&params, 601);
            let [l1, l2] = [&figure.markers[0], &figure.markers[1]];
            assert_eq!((l1.label.as_str(), l2.label.as_str()), ("λ1", "λ2"));
            let locus = &figure.curves[0].points;
            let (re_low, re_high) = locus
                .iter()
                .filter(|p| p.1 == 0.0)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p.0), hi.max(p.0))
                });
            for m in [l1, l2] {
                if m.y != 0.0 {
                    assert!((m.x.hypot(m.y) - 20.0).abs() < 1e-9, "c = {c}");
                } else {
                    assert!(re_low <= m.x && m.x <= re_high, "c = {c}: {}", m.x);
                }
                assert!(figure.x_axis.range.contains(m.x));
                assert!(figure.y_axis.range.contains(m.y));
            }
        }
    }

    #[test]
    fn roots_off_the_locus_still_fit_in_the_plane() {
        for c in [-0.5, 40.0] {
            let params = Params {
                c,
                ..Params::REFERENCE
            };
            let figure = figure(&params, 100);
            for m in &figure.markers {
                assert!(figure.x_axis.range.contains(m.x), "c = {c}");
                assert!(figure.y_axis.range.contains(m.y), "c = {c}");
            }
        }
    }
}
