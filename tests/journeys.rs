//! A student's journeys through the workbook: key scripts played through the
//! real keymap into the real update and view at 80×24, as the terminal
//! would show them (snapshots), with plain assertions on the Model.

mod common;

use zeta::app::model::Mode;
use zeta::app::{Focus, Model};
use zeta::lesson::{Grade, PlotKind};

use common::{model, model_at, play, snapshot};

const W: u16 = 80;
const H: u16 = 24;

fn frame(model: &Model) -> String {
    snapshot(model, &common::colour(), W, H)
}

#[test]
fn typing_critical_damping_as_an_expression() {
    let mut m = model_at("damping-ratio", 1);
    let text = play(&mut m, "<tab><enter><c-u>2*sqrt(k*m)<enter>", W, H);
    assert_eq!(m.params().c, 4.0);
    assert_eq!(m.selected_name(), "c");
    assert_eq!(m.texts()[m.selected], "2*sqrt(k*m)");
    assert!(text.contains("ζ = 1.000  critically damped"), "{text}");
    assert!(!text.contains("ζ = 0.125"), "{text}");
    insta::assert_snapshot!("critical-by-expression", frame(&m));
}

#[test]
fn a_bad_entry_keeps_the_last_good_value_and_says_why() {
    let mut m = model_at("damping-ratio", 1);
    let text = play(&mut m, "<tab><enter><c-u>2*kk<enter>", W, H);
    assert_eq!(m.params().c, 0.5, "the last good value stays");
    assert!(
        matches!(m.mode, Mode::Editing(_)),
        "the text stays for fixing"
    );
    assert!(
        text.contains("✗ c: unknown name 'kk' at column 2"),
        "{text}"
    );
    assert!(text.contains("ζ = 0.125"), "{text}");
    insta::assert_snapshot!("bad-entry", frame(&m));
    // Esc gives up: back to browsing with the old value.
    let text = play(&mut m, "<esc>", W, H);
    assert_eq!(m.mode, Mode::Browse);
    assert!(text.contains("▸ c   0.5") && !text.contains("kk"), "{text}");
    // A physically impossible value is refused the same way.
    play(&mut m, "<up><enter><c-u>-1<enter>", W, H);
    assert_eq!(m.params().m, 0.1);
    assert!(play(&mut m, "", W, H).contains("m must be greater than 0"));
}

#[test]
fn an_exercise_answered_wrong_then_right() {
    let mut m = model_at("underdamped", 2);
    let text = play(&mut m, "a0.2<enter>", W, H);
    assert!(!m.is_solved());
    assert!(text.contains("✗ not yet: 0.2"), "{text}");
    assert!(
        !text.contains("expected:"),
        "no answer before it is earned:\n{text}"
    );
    let text = play(&mut m, "tt", W, H);
    assert_eq!(
        m.attempt().hints(m.step().exercise.as_ref().unwrap()).len(),
        2
    );
    assert!(text.contains("hint 1:"), "{text}");
    play(&mut m, "a<c-u>0.5/4<enter>", W, H);
    assert!(m.is_solved());
    let text = play(&mut m, "", W, H);
    assert!(text.contains("✓ right: 0.5/4"), "{text}");
    insta::assert_snapshot!("exercise-right", frame(&m));
    // Solved is remembered after moving away and back, and counted in the list.
    play(&mut m, "np", W, H);
    assert!(m.is_solved());
    let list = play(&mut m, "L", W, H);
    assert!(
        list.contains("Underdamped motion (0 < ζ < 1) (7 steps, 1/3 solved)"),
        "{list}"
    );
}

#[test]
fn revealing_shows_the_expected_value_with_its_unit() {
    let mut m = model_at("critical-damping", 3);
    play(&mut m, "R", W, H);
    assert!(m.attempt().answer_shown() && !m.is_solved());
    let mut text = String::new();
    for _ in 0..m.scroll_limit + 1 {
        text.push_str(&play(&mut m, "j", W, H));
    }
    assert!(text.contains("expected: "), "{text}");
}

#[test]
fn the_help_overlay_lists_the_keys() {
    let mut m = model();
    let text = play(&mut m, "?", W, H);
    assert_eq!(m.mode, Mode::Help);
    assert!(
        text.contains("n/p") && text.contains("next or previous step"),
        "{text}"
    );
    insta::assert_snapshot!("help", frame(&m));
    // The help scrolls to show the rest.
    let text = play(&mut m, &"j".repeat(60), W, H);
    assert!(m.help_scroll > 0 && m.help_scroll == m.help_scroll_limit);
    assert!(
        text.contains("Ctrl-C") && text.contains("quit at once"),
        "{text}"
    );
    play(&mut m, "?", W, H);
    assert_eq!(m.mode, Mode::Browse);
}

#[test]
fn the_lesson_list_jumps_to_a_lesson() {
    let mut m = model();
    let text = play(&mut m, "L<down><down>", W, H);
    assert!(text.contains("Lessons (* current)"), "{text}");
    insta::assert_snapshot!("lesson-list", frame(&m));
    play(&mut m, "<enter>", W, H);
    assert_eq!((m.lesson_index(), m.step_index()), (2, 0));
    assert_eq!(m.mode, Mode::Browse);
}

#[test]
fn nudging_changes_the_value_by_one_and_ten_percent() {
    let mut m = model_at("explorer", 1);
    play(&mut m, "<tab><right>", W, H);
    assert_eq!(m.params().c, 0.505);
    play(&mut m, "<left>", W, H);
    assert_eq!(m.params().c, 0.49995);
    play(&mut m, "r<s-right>", W, H);
    assert_eq!(m.params().c, 0.55);
    play(&mut m, "<down><s-left>", W, H);
    assert_eq!(m.params().k, 36.0);
    // A zero value moves by a natural scale (1 % of c_cr for c).
    play(&mut m, "r<up><enter><c-u>0<enter><right>", W, H);
    assert_eq!(m.params().c, 0.04);
}

#[test]
fn presets_switch_the_parameters() {
    let mut m = model_at("three-regimes", 1);
    let presets = m.step().presets.clone();
    let reference = zeta::lesson::Setting::theory(&zeta::physics::Params::REFERENCE).unwrap();
    assert!(
        presets.len() >= 3,
        "the overlay step offers the tutorial's three c"
    );
    let text = play(&mut m, "2", W, H);
    assert_eq!(
        *m.params(),
        *presets[1]
            .apply(&m.lesson().inputs, &reference)
            .unwrap()
            .params()
    );
    assert!(text.contains("preset: "), "{text}");
    play(&mut m, "9", W, H); // no ninth preset: nothing happens
    assert_eq!(
        *m.params(),
        *presets[1]
            .apply(&m.lesson().inputs, &reference)
            .unwrap()
            .params()
    );
}

#[test]
fn steps_lessons_focus_and_plots() {
    let mut m = model();
    play(&mut m, "nn", W, H);
    assert_eq!(m.step_index(), 2);
    play(&mut m, "p<left>", W, H);
    assert_eq!(m.step_index(), 0);
    // Past the last step: the next lesson's first.
    let steps = m.lesson().steps.len();
    play(&mut m, &"l".repeat(steps), W, H);
    assert_eq!((m.lesson_index(), m.step_index()), (1, 0));
    play(&mut m, "]][", W, H);
    assert_eq!(m.lesson_index(), 2);
    // Tab cycles focus; ←→ then act on the focused panel.
    play(&mut m, "<tab><tab>", W, H);
    assert_eq!(m.focus, Focus::Plot);
    let before = m.plot;
    play(&mut m, "<right>", W, H);
    assert_ne!(m.plot, before);
    play(&mut m, "<left>", W, H);
    assert_eq!(m.plot, before);
    play(&mut m, "<backtab><esc>", W, H);
    assert_eq!(m.focus, Focus::Lesson);
    // g cycles through all five plots and back.
    let start = m.plot;
    let mut seen = vec![start];
    for _ in 0..5 {
        play(&mut m, "g", W, H);
        seen.push(m.plot);
    }
    assert_eq!(m.plot, start);
    for kind in PlotKind::ALL {
        assert!(seen.contains(&kind));
    }
}

#[test]
fn scrolling_stops_at_the_end_of_the_step() {
    let mut m = model_at("underdamped", 3);
    play(&mut m, &"j".repeat(200), W, H);
    assert!(m.scroll_limit > 0);
    assert_eq!(m.scroll, m.scroll_limit);
    play(&mut m, "k", W, H);
    assert_eq!(m.scroll, m.scroll_limit - 1);
}

#[test]
fn q_quits_but_types_a_q_in_a_text_field() {
    let mut m = model();
    play(&mut m, "<tab><enter>q", W, H);
    assert!(!m.quit);
    let Mode::Editing(editing) = &m.mode else {
        panic!("editing")
    };
    assert!(editing.editor.text().ends_with('q'));
    play(&mut m, "<c-c>", W, H);
    assert!(m.quit, "Ctrl-C always quits");
    let mut m = model();
    play(&mut m, "q", W, H);
    assert!(m.quit);
}

#[test]
fn the_footer_shows_the_keys_that_work_now() {
    let mut m = model_at("three-regimes", 1);
    let browse = play(&mut m, "", W, H);
    let footer = browse.lines().last().unwrap().to_string();
    assert!(
        footer.contains("preset") && footer.contains("q quit"),
        "{footer}"
    );
    let editing = play(&mut m, "<tab><enter>", W, H);
    let footer = editing.lines().last().unwrap();
    assert!(
        footer.contains("Enter commit") && footer.contains("Esc cancel"),
        "{footer}"
    );
    assert!(!footer.contains("quit"), "{footer}");
}

#[test]
fn the_animation_plays_pauses_steps_and_changes_speed() {
    use zeta::app::{Action, update};
    let mut m = model_at("bicycle-suspension", 6);
    assert!(m.is_animating(), "the step shows the animation");
    let text = play(&mut m, "", W, H);
    assert!(
        text.contains("play/pause"),
        "the footer offers the animation keys:\n{text}"
    );
    // Paused at first: time does not move.
    update(&mut m, Action::Tick(0.5));
    assert_eq!(m.animation_time(), 0.0);
    play(&mut m, "<space>", W, H);
    assert!(m.animation.playing);
    update(&mut m, Action::Tick(0.5));
    assert_eq!(m.animation_time(), 0.5);
    // f doubles the speed; a frame step pauses and moves one frame.
    play(&mut m, "f", W, H);
    update(&mut m, Action::Tick(0.25));
    assert_eq!(m.animation_time(), 1.0);
    play(&mut m, ".", W, H);
    assert!(!m.animation.playing);
    assert!((m.animation_time() - (1.0 + 2.0 / 25.0)).abs() < 1e-12);
    play(&mut m, ",s", W, H);
    assert!((m.animation_time() - 1.0).abs() < 1e-12);
    assert_eq!(m.animation.speed, 1.0);
    // Another plot: the keys are not offered and Space scrolls the lesson again.
    play(&mut m, "g", W, H);
    assert!(!m.is_animating());
    let before = m.animation;
    play(&mut m, "<space>.f", W, H);
    assert_eq!(m.animation, before);
}

/// The lesson pane and readouts as the student scrolls through them to the end.
fn whole_pane(m: &mut Model) -> String {
    let mut text = play(m, "", W, H);
    for _ in 0..m.scroll_limit + 1 {
        text.push_str(&play(m, "j", W, H));
    }
    text
}

/// Why the answer being typed was refused, or the feedback on the last one.
fn verdict(m: &Model) -> String {
    match &m.mode {
        Mode::Editing(editing) => editing.error.clone().unwrap_or_default(),
        _ => match m.feedback().map(|f| &f.grade) {
            Some(Grade::Wrong(why) | Grade::Invalid(why)) => why.clone(),
            Some(Grade::Right) => "right".to_string(),
            None => String::new(),
        },
    }
}

#[test]
fn typing_a_derived_name_is_refused_with_the_reason() {
    let mut m = model_at("underdamped", 2);
    let text = play(&mut m, "azeta<enter>", W, H);
    assert!(!m.is_solved());
    assert_eq!(
        verdict(&m),
        "ζ is what the question asks for: work it out from m, c and k"
    );
    assert!(
        text.contains("✗ ζ is what the question asks for:"),
        "{text}"
    );
    play(&mut m, "<c-u>c/c_cr<enter>", W, H);
    assert!(!m.is_solved());
    assert_eq!(
        verdict(&m),
        "c_cr is not given by the question: work it out from m, c and k"
    );
}

#[test]
fn the_caption_number_is_named_and_the_answer_is_hidden_until_solved() {
    let mut m = model_at("underdamped", 2);
    let open = whole_pane(&mut m);
    assert!(open.contains("ζ = ?"), "{open}");
    assert!(!open.contains("0.125"), "{open}");
    play(&mut m, "a0.2<enter>", W, H);
    assert_eq!(
        verdict(&m),
        "60 % too high (right within 0.5 %) · 0.2 is the caption's number, not the curve's: compute ζ = c/(2·√(k·m)) from c, k and m"
    );
    play(&mut m, "a<c-u>0.5/(2*sqrt(40*0.1))<enter>", W, H);
    assert!(m.is_solved());
    let solved = play(&mut m, "", W, H);
    assert!(solved.contains("ζ = 0.125"), "{solved}");
}

#[test]
fn revealing_unmasks_the_readouts() {
    let mut m = model_at("three-regimes", 3);
    let open = play(&mut m, "", W, H);
    assert!(open.contains("c_cr ?"), "{open}");
    let revealed = play(&mut m, "R", W, H);
    assert!(revealed.contains("c_cr 4.000 N·s/m"), "{revealed}");
}

#[test]
fn a_formula_answer_is_graded_at_random_points() {
    let mut m = model_at("three-regimes", 3);
    play(&mut m, "a40*m<enter>", W, H);
    assert!(!m.is_solved());
    assert!(verdict(&m).starts_with("right for these values only"));
    play(&mut m, "a<c-u>2*sqrt(k)*m<enter>", W, H);
    assert!(!m.is_solved());
    assert_eq!(
        verdict(&m),
        "= 1.265 N·s/m here · 0.32 times the answer (right within 1 %)"
    );
    play(&mut m, "a<c-u>2*m*sqrt(k/m)<enter>", W, H);
    assert!(m.is_solved());
}

#[test]
fn a_slip_and_a_lesson_named_mistake_are_recognised() {
    let mut m = model_at("three-regimes", 3);
    play(&mut m, "asqrt(k*m)<enter>", W, H);
    assert!(verdict(&m).ends_with("half the answer: a factor 2 missing (c_cr = 2·√(k·m) has a 2)"));
    play(&mut m, "a<c-u>sqrt(k/m)<enter>", W, H);
    assert!(
        verdict(&m)
            .ends_with("that is ωn, a rate in rad/s: the question asks for a coefficient in N·s/m")
    );
    // Each built-in slip, on a value question: ζ = 0.125 at the tutorial's values.
    let mut m = model_at("underdamped", 2);
    let slips = [
        ("-0.125", "the right size with the wrong sign"),
        ("0.25", "twice the answer"),
        ("0.0625", "half the answer"),
        ("8", "the reciprocal of the answer"),
        ("0.125*2*pi", "2π times the answer"),
        ("0.125/(2*pi)", "the answer divided by 2π"),
        ("7.162", "the answer in degrees"),
        ("125", "1000 times the answer"),
        ("0.000125", "a thousandth of the answer"),
    ];
    for (typed, slip) in slips {
        play(&mut m, &format!("a<c-u>{typed}<enter>"), W, H);
        assert!(verdict(&m).contains(slip), "{typed}: {}", verdict(&m));
    }
}

#[test]
fn a_goal_is_left_out_of_the_readouts_until_its_exercise_is_answered() {
    let mut m = model_at("bicycle-suspension", 1);
    let before = play(&mut m, "", W, H);
    assert!(!before.contains("c1_min"), "{before}");
    play(&mut m, "nn", W, H);
    let open = play(&mut m, "", W, H);
    assert!(!open.contains("547.72"), "{open}");
    play(&mut m, "R", W, H);
    let revealed = whole_pane(&mut m);
    assert!(revealed.contains("547.72"), "{revealed}");
}

#[test]
fn the_assumption_banner_appears_when_the_parameters_break_it_and_goes_with_the_preset() {
    let mut m = model_at("critically-damped", 1);
    let text = play(&mut m, "", W, H);
    assert!(!text.contains("This step assumes"), "{text}");
    let text = play(&mut m, "<tab><enter><c-u>4.4<enter><tab><tab>", W, H);
    assert_eq!(m.params().c, 4.4);
    assert_eq!(
        m.step().broken_assumption(m.setting()),
        Some((
            "ζ = 1 (critically damped)".to_string(),
            "ζ = 1.100".to_string()
        ))
    );
    assert!(
        text.contains("This step assumes ζ = 1 (critically"),
        "{text}"
    );
    assert!(
        text.contains("damped); yours is ζ = 1.100 · press"),
        "{text}"
    );
    let pane = whole_pane(&mut m);
    assert!(pane.contains("if ζ = 1 (critically damped): the"), "{pane}");
    insta::assert_snapshot!("assumption-broken", frame(&m));
    let text = play(&mut m, "1", W, H);
    assert_eq!(m.params().c, 4.0);
    assert!(!text.contains("This step assumes"), "{text}");
}

#[test]
fn the_pendulums_readouts_show_the_dampers_critical_coefficient() {
    let mut m = model_at("spring-pendulum", 5);
    let text = play(&mut m, "", W, H);
    assert!(text.contains("c_cr 4.703 N·m·s/rad (equivalent)"), "{text}");
    assert!(text.contains("75.251 N·s/m (damper)"), "{text}");
}
