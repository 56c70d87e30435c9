//! The lab lesson "Measuring damping: the logarithmic decrement": a
//! student's journeys along the shipped record, played through the real
//! keymap, update and view at 80×24, with snapshots of its steps.

mod common;

use zeta::app::{Action, Focus, Model, update};
use zeta::lesson::PlotKind;

use common::{model_at, play, snapshot};

const W: u16 = 80;
const H: u16 = 24;
/// A terminal tall enough for the readouts to list the picks.
const TALL: (u16, u16) = (100, 40);

fn frame(model: &Model) -> String {
    snapshot(model, &common::colour(), W, H)
}

fn tall_frame(model: &Model) -> String {
    snapshot(model, &common::colour(), TALL.0, TALL.1)
}

/// The lab lesson at step `step` (from 1), the plot pane focused.
fn lab(step: usize) -> Model {
    let mut m = model_at("lab-decrement", step);
    play(&mut m, "<tab><tab>", W, H);
    assert_eq!(m.focus, Focus::Plot);
    assert_eq!(m.plot, PlotKind::Record);
    m
}

fn cursor(m: &Model) -> usize {
    m.lab().unwrap().cursor()
}

fn picks(m: &Model) -> Vec<usize> {
    m.lab().unwrap().picks().to_vec()
}

/// The heights above the rest value of the record's samples `i`.
fn height(m: &Model, i: usize) -> f64 {
    let lab = m.lab().unwrap();
    lab.record().signal[i] - lab.rest()
}

#[test]
fn the_cursor_moves_by_samples_by_ten_and_to_the_turning_points() {
    let mut m = lab(1);
    play(&mut m, "<right><right>l", W, H);
    assert_eq!(cursor(&m), 3);
    play(&mut m, "<left>h<left><left>", W, H);
    assert_eq!(cursor(&m), 0, "stops at the first sample");
    play(&mut m, "<s-right>", W, H);
    assert_eq!(cursor(&m), 10);
    play(&mut m, "<s-left><s-left>", W, H);
    assert_eq!(cursor(&m), 0);
    // The next turning point is the first trough, half a period (16 samples) on.
    let text = play(&mut m, "<pgdn>", W, H);
    let trough = cursor(&m);
    assert!((14..=18).contains(&trough), "{trough}");
    assert!(height(&m, trough) < 0.0);
    assert!(height(&m, trough) < height(&m, trough - 1));
    assert!(height(&m, trough) < height(&m, trough + 1));
    assert!(text.contains("cursor t = "), "{text}");
    play(&mut m, "]", W, H);
    let peak = cursor(&m);
    assert!(
        height(&m, peak) > 0.0 && (28..=36).contains(&(peak - trough + 16)),
        "{peak}"
    );
    play(&mut m, "[", W, H);
    assert_eq!(cursor(&m), trough);
    play(&mut m, "<pgup><pgup>", W, H);
    assert_eq!(
        cursor(&m),
        trough,
        "no turning point before the first: it stays"
    );
    let last = m.lab().unwrap().record().time.len() - 1;
    play(&mut m, &"<s-right>".repeat(50), W, H);
    assert_eq!(cursor(&m), last, "stops at the last sample");
}

#[test]
fn picking_and_unpicking_lists_the_picks_and_gives_delta_zeta_and_omega_n() {
    let mut m = lab(4);
    let text = play(&mut m, "", TALL.0, TALL.1);
    assert!(text.contains("pick two peaks with Space"), "{text}");
    // The first maximum after the release, and the one two periods later.
    let text = play(&mut m, "]]<space>]]]]m", TALL.0, TALL.1);
    let [first, second] = picks(&m)[..] else {
        panic!("{:?}", picks(&m))
    };
    let (t, x) = {
        let record = m.lab().unwrap().record();
        (record.time.clone(), [height(&m, first), height(&m, second)])
    };
    let listed = |k: usize, i: usize, x: f64| {
        let (t, x) = (zeta::format::compact(t[i]), zeta::format::compact(x));
        format!("#{k}   t {t} s  x {x}")
    };
    assert!(text.contains(&listed(1, first, x[0])), "{text}");
    assert!(text.contains(&listed(2, second, x[1])), "{text}");
    let picked = m.lab().unwrap().picked().unwrap();
    assert_eq!(picked.periods, 2.0);
    let delta = (x[0] / x[1]).ln() / 2.0;
    assert!((picked.decrement - delta).abs() < 1e-12);
    let zeta = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
    assert!((picked.zeta - zeta).abs() < 1e-12);
    let omega_d = 2.0 * std::f64::consts::PI * 2.0 / (t[second] - t[first]);
    assert!((picked.omega_n - omega_d / (1.0 - zeta * zeta).sqrt()).abs() < 1e-9);
    assert!(text.contains("over n = 2"), "{text}");
    // The fit's ζ is within a few per cent of the picks'.
    assert!((picked.zeta / 0.08 - 1.0).abs() < 0.05, "{}", picked.zeta);
    insta::assert_snapshot!("lab-two-picks", tall_frame(&m));
    // Space on a picked sample unpicks it.
    play(&mut m, "<space>", TALL.0, TALL.1);
    assert_eq!(picks(&m), [first]);
    let text = play(&mut m, "", TALL.0, TALL.1);
    assert!(text.contains("pick two peaks with Space"), "{text}");
}

#[test]
fn the_delta_readout_is_masked_while_the_decrement_exercise_is_open() {
    let mut m = lab(1);
    // The first maximum after the release and the sixth.
    play(&mut m, &format!("]]<space>{}<space>", "]".repeat(10)), W, H);
    let text = play(&mut m, "", TALL.0, TALL.1);
    let picked = m.lab().unwrap().picked().unwrap();
    assert_eq!(picked.periods, 5.0);
    let shown = zeta::format::compact(picked.decrement);
    assert!(text.contains("δ    ? over n = 5"), "{text}");
    assert!(!text.contains(&shown), "{shown} in\n{text}");
    insta::assert_snapshot!("lab-decrement-open", frame(&m));
    // Answered right, the readout shows it.
    play(&mut m, "<tab>a", W, H);
    play(&mut m, &format!("{}<enter>", picked.decrement), W, H);
    let text = play(&mut m, "", TALL.0, TALL.1);
    assert!(m.is_solved(), "{text}");
    assert!(text.contains(&format!("δ    {shown} over")), "{text}");
}

/// The verdict on `answer` at step `step`.
fn graded(step: usize, answer: &str) -> (Model, String) {
    let mut m = model_at("lab-decrement", step);
    let text = play(&mut m, &format!("a{answer}<enter>"), W, H);
    (m, text)
}

/// δ over five periods from the record's own peaks, as the lesson names them.
fn five_period_decrement(m: &Model) -> (f64, f64, f64) {
    let record = m.lesson().record.as_ref().unwrap();
    let peak = |name: &str| record.value(name).unwrap().unwrap();
    (peak("peak1"), peak("peak6"), record.rest())
}

#[test]
fn each_named_mistake_of_the_decrement_is_told_what_went_wrong() {
    let (m, _) = graded(1, "1");
    let (x1, x6, rest) = five_period_decrement(&m);
    let cases = [
        (format!("ln({x1}/{x6})/6"), "six peaks span five periods"),
        (
            format!("ln({}/{})/5", x1 + rest, x6 + rest),
            "those are the sensor's",
        ),
        (format!("log10({x1}/{x6})/5"), "that is the logarithm"),
    ];
    for (answer, say) in cases {
        let (m, text) = graded(1, &answer);
        assert!(!m.is_solved(), "{answer}");
        assert!(text.contains(say), "{answer}:\n{text}");
    }
    let (m, _) = graded(1, &format!("ln({x1}/{x6})/5"));
    assert!(m.is_solved());
}

#[test]
fn zeta_from_a_base_10_decrement_and_omega_d_for_omega_n_are_named() {
    let (m, _) = graded(1, "1");
    let (x1, x6, _) = five_period_decrement(&m);
    let ten = (x1 / x6).log10() / 5.0;
    let (m, text) = graded(2, &format!("{ten}/sqrt(4*pi^2 + {ten}^2)"));
    assert!(!m.is_solved());
    assert!(text.contains("that δ was taken with"), "{text}");
    let right = (x1 / x6).ln() / 5.0;
    let (m, _) = graded(2, &format!("{right}/sqrt(4*pi^2 + {right}^2)"));
    assert!(m.is_solved());
    let (m, text) = graded(3, "omega_d");
    assert!(!m.is_solved());
    assert!(text.contains("that is ωd, the"), "{text}");
    let (m, _) = graded(3, "omega_d/sqrt(1 - zeta^2)");
    assert!(m.is_solved());
}

#[test]
fn the_fit_step_shows_the_fits_zeta_and_its_interval() {
    let mut m = model_at("lab-decrement", 4);
    let record = m.lesson().record.clone().unwrap();
    let fit = |name: &str| record.value(name).unwrap().unwrap();
    // To the precision of its interval, as zeta identify reports it.
    let zeta = zeta::format::plus_minus(fit("zeta_fit"), fit("zeta_fit_ci"));
    let omega_n = zeta::format::plus_minus(fit("omega_n_fit"), fit("omega_n_fit_ci"));
    // Step 2 asks for ζ: the fit's ζ waits for it, and says where.
    let text = play(&mut m, "", TALL.0, TALL.1);
    assert!(!text.contains(&zeta), "{zeta}:\n{text}");
    assert!(
        text.contains("┃step 2's exercise gives ζfit: solve it or reveal┃"),
        "{text}"
    );
    update(
        &mut m,
        Action::RestoreRevealed(vec!["lab-decrement/zeta-from-decrement".to_string()]),
    );
    let text = play(&mut m, "", TALL.0, TALL.1);
    assert!(text.contains(&zeta), "{zeta}:\n{text}");
    assert!(
        text.contains(&format!("{omega_n} rad/s")),
        "{omega_n}:\n{text}"
    );
    insta::assert_snapshot!("lab-fit-step", tall_frame(&m));
}

#[test]
fn at_80x24_the_picks_their_heights_and_the_records_names_stay_on_screen() {
    let mut m = lab(1);
    // The first maximum after the release and the sixth.
    let text = play(&mut m, &format!("]]<space>{}<space>", "]".repeat(10)), W, H);
    for (k, &i) in picks(&m).iter().enumerate() {
        let height = zeta::format::compact(height(&m, i));
        assert!(
            text.contains(&format!("#{}", k + 1)) && text.contains(&format!("x {height}")),
            "#{} at {height}:\n{text}",
            k + 1
        );
    }
    // The cursor's height is given from the rest value, as the picks' are.
    let cursor_height = zeta::format::compact(height(&m, cursor(&m)));
    assert!(
        text.contains(&format!("x − x̄ = {cursor_height}")),
        "{cursor_height}:\n{text}"
    );
    insta::assert_snapshot!("lab-picks-80x24", frame(&m));
    // The lesson's names are the record's: ωd typed in step 3 is the fit's.
    let mut m = model_at("lab-decrement", 3);
    let record = m.lesson().record.clone().unwrap();
    let omega_d = record.value("omega_d_fit").unwrap().unwrap();
    play(&mut m, "aomega_d<enter>", W, H);
    let said = match m.feedback() {
        Some(feedback) => format!("{:?}", feedback.grade),
        None => String::new(),
    };
    assert!(
        said.contains(&format!("= {} here", zeta::format::typeset_number(omega_d))),
        "{omega_d}: {said}"
    );
    // Only the record is drawn: no theory plot of a system not measured.
    assert_eq!(m.plots(), [PlotKind::Record]);
}

#[test]
fn the_lab_on_another_record_takes_its_names_from_it_and_claims_none_of_the_shipped_ones() {
    // A mystery system: its ζ and f_n are known here, not to the lesson.
    let seed = 11;
    let hidden = zeta::lesson::mystery::Hidden::draw(seed);
    let mut lessons = zeta::lesson::loader::load_embedded().unwrap();
    let record = zeta::lesson::mystery::record(seed);
    let index = zeta::lesson::record::measure(&mut lessons, record).unwrap();
    let lesson = &lessons[index];
    let scope = lesson.steps[2].scope(&lesson.start);
    let value = |name: &str| scope.evaluate_str(name).unwrap();
    let omega_n = std::f64::consts::TAU * hidden.f_n;
    let omega_d = omega_n * (1.0 - hidden.zeta * hidden.zeta).sqrt();
    assert!(
        (value("omega_d") / omega_d - 1.0).abs() < 0.01,
        "{}",
        value("omega_d")
    );
    assert!(
        (value("omega_n") / omega_n - 1.0).abs() < 0.01,
        "{}",
        value("omega_n")
    );
    assert!(
        (value("zeta") / hidden.zeta - 1.0).abs() < 0.05,
        "{}",
        value("zeta")
    );
    // The shipped record's rate, release time and unit are not the text's.
    for step in &lesson.steps {
        let exercise = step.exercise.iter();
        let texts = [step.text.as_str()]
            .into_iter()
            .chain(exercise.clone().map(|e| e.question.as_str()))
            .chain(exercise.map(|e| e.explanation.as_str()));
        for text in texts {
            for claim in ["40 times", "at t = 0", "after t = 0", "mm"] {
                assert!(!text.contains(claim), "{claim}: {text}");
            }
        }
        for preset in &step.presets {
            assert!(!preset.name.contains("mm"), "{}", preset.name);
        }
    }
}

/// The fit's ζ and the picks' δ at the current noise.
fn fit_and_picks(m: &Model) -> (f64, f64) {
    let measured = m.setting().measured().unwrap();
    let zeta = measured.value("zeta_fit").unwrap().unwrap();
    (zeta, m.lab().unwrap().picked().unwrap().decrement)
}

#[test]
fn noise_moves_the_picks_delta_more_than_the_fits_zeta() {
    let mut m = lab(4);
    // The first maximum after the release and the one six periods on.
    play(&mut m, &format!("]]<space>{}<space>", "]".repeat(12)), W, H);
    let (clean_fit, clean_picks) = fit_and_picks(&m);
    assert_eq!(m.lab().unwrap().picked().unwrap().periods, 6.0);
    let frame_clean = play(&mut m, "", W, H);
    // The preset adds 0.5 mm RMS of seeded noise; the picks stay.
    let text = play(&mut m, "1", W, H);
    assert_eq!(m.setting().value("noise"), Some(0.5));
    assert_eq!(m.lab().unwrap().picks().len(), 2);
    let (noisy_fit, noisy_picks) = fit_and_picks(&m);
    assert_eq!(m.lab().unwrap().picked().unwrap().periods, 6.0);
    let fit_moved = (noisy_fit / clean_fit - 1.0).abs();
    let picks_moved = (noisy_picks / clean_picks - 1.0).abs();
    assert!(fit_moved < 0.05, "{fit_moved}");
    assert!(
        picks_moved > 3.0 * fit_moved,
        "{picks_moved} vs {fit_moved}"
    );
    assert_ne!(text, frame_clean, "the trace and the readouts change");
    // The same noise every time: back to clean and noisy again.
    play(&mut m, "21", W, H);
    assert_eq!(fit_and_picks(&m), (noisy_fit, noisy_picks));
    insta::assert_snapshot!("lab-noisy", frame(&m));
}

#[test]
fn a_negative_noise_is_refused_and_the_last_good_value_stays() {
    let mut m = model_at("lab-decrement", 4);
    let text = play(&mut m, "<tab><enter><c-u>-1<enter>", W, H);
    assert_eq!(m.setting().value("noise"), Some(0.0));
    assert!(text.contains("must be at least 0, got -1"), "{text}");
}
