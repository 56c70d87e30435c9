//! A student's journeys through the workbook: key scripts played through the
//! real keymap into the real update and view at 80×24, as the terminal
//! would show them (snapshots), with plain assertions on the Model.

mod common;

use zeta::app::model::Mode;
use zeta::app::{Action, Focus, Model, update};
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
        text.contains("✗ c: unknown name 'kk' at column 3"),
        "{text}"
    );
    // ζ = 0.125 still, which the underdamped lesson asks for: masked.
    assert!(text.contains("ζ = ?  underdamped"), "{text}");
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
    first_frame_explains_the_mask(&mut m);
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
    first_frame_explains_the_mask(&mut m);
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

/// The rows of `frame` that are inside the lesson pane (focused: `┃ … ┃`).
fn lesson_rows(frame: &str) -> usize {
    frame.lines().filter(|l| l.starts_with('┃')).count()
}

#[test]
fn zoom_gives_the_focused_panel_the_whole_body_and_back() {
    let mut m = model_at("underdamped", 2);
    let shared = play(&mut m, "", W, H);
    let zoomed = play(&mut m, "z", W, H);
    assert!(m.zoomed);
    // The lesson pane spans the width and the body: 22 rows, 20 of text.
    assert_eq!(lesson_rows(&zoomed), 20, "{zoomed}");
    assert!(zoomed.lines().nth(1).unwrap().ends_with('┓'), "{zoomed}");
    assert!(lesson_rows(&zoomed) > lesson_rows(&shared));
    assert!(!zoomed.contains("Parameters") && !zoomed.contains("Readouts"));
    assert!(
        zoomed.lines().last().unwrap().contains("z zoom"),
        "{zoomed}"
    );
    insta::assert_snapshot!("zoom-lesson-80x24", frame(&m));
    // Tab moves the zoom with the focus: the parameters, with the readouts.
    let params = play(&mut m, "<tab>", W, H);
    assert!(params.contains("▸ Parameters") && params.contains("ζ = ?  underdamped"));
    assert!(
        params.contains("v0") && !params.contains("Lesson"),
        "{params}"
    );
    insta::assert_snapshot!("zoom-params-80x24", frame(&m));
    let plot = play(&mut m, "<tab>", W, H);
    assert!(
        plot.contains("▸ x(t)") && !plot.contains("Parameters"),
        "{plot}"
    );
    insta::assert_snapshot!("zoom-plot-60x18", snapshot(&m, &common::colour(), 60, 18));
    // An answer is typed in the lesson pane, so that is what the zoom shows.
    let answering = play(&mut m, "a", W, H);
    assert!(
        answering.contains("▸ Lesson") || answering.contains("▏"),
        "{answering}"
    );
    assert!(!answering.contains("x(t) ──"), "{answering}");
    play(&mut m, "<esc>", W, H);
    // z again: the panels share the body as before. Zooming the plot
    // keeps the place in the hidden lesson.
    play(&mut m, "<esc>z", W, H);
    assert!(!m.zoomed && m.focus == Focus::Lesson);
    let place = m.scroll;
    assert!(place > 0, "answering scrolled to the exercise");
    play(&mut m, "<tab><tab>z", W, H);
    assert!(m.zoomed && m.focus == Focus::Plot);
    assert_eq!(m.scroll, place, "the hidden lesson keeps its place");
    let back = play(&mut m, "z", W, H);
    assert!(!m.zoomed);
    assert_eq!(m.scroll, place);
    assert!(back.contains("Parameters") && back.contains("Readouts"));
}

/// Draws the first frame, whose footer says (once) what a `?` marks, so
/// that the next ones show the keys alone.
fn first_frame_explains_the_mask(m: &mut Model) {
    let first = play(m, "", W, H);
    let footer = first.lines().last().unwrap_or_default();
    assert!(
        footer.starts_with("? marks the answer of an open exercise · "),
        "{footer}"
    );
    assert!(m.mask_explained);
}

/// The footer of a frame, split into its hints.
fn footer_hints(frame: &str, sep: &str) -> Vec<String> {
    let footer = frame.lines().last().unwrap_or_default();
    footer.split(sep).map(str::to_string).collect()
}

/// Plays `script`; the footer at 80 columns must show each of `hints`.
fn assert_footer_shows(m: &mut Model, script: &str, hints: &[&str]) {
    let shown = footer_hints(&play(m, script, W, H), " · ");
    for hint in hints {
        assert!(shown.iter().any(|s| s == hint), "{hint}: {shown:?}");
    }
}

#[test]
fn at_80_columns_the_footer_keeps_the_focused_panels_keys() {
    let mut m = model_at("underdamped", 2);
    first_frame_explains_the_mask(&mut m);
    let lesson = ["←→ step", "↑↓ scroll", "t hint", "a answer", "Tab focus"];
    assert_footer_shows(&mut m, "", &lesson);
    assert_footer_shows(&mut m, "", &["z zoom", "? help", "q quit"]);
    let params = [
        "↑↓ select",
        "Enter edit",
        "←→/+− nudge",
        "n/p step",
        "q quit",
    ];
    assert_footer_shows(&mut m, "<tab>", &params);
    assert_footer_shows(&mut m, "<tab>", &["←→ plot", "? help", "q quit"]);
}

#[test]
fn the_footer_never_cuts_a_key_in_half() {
    use zeta::ui::theme::Theme;
    for (theme, sep) in [(common::colour(), " · "), (Theme::new(false, true), " | ")] {
        for (id, step, script) in [
            ("underdamped", 2, ""),
            ("underdamped", 2, "<tab>"),
            ("underdamped", 2, "<tab><tab>"),
            ("underdamped", 2, "<tab><enter>"),
            ("bicycle-suspension", 6, ""),
            ("explorer", 1, "?"),
            ("explorer", 1, "L"),
        ] {
            let mut m = model_at(id, step);
            play(&mut m, script, W, H);
            let hints = zeta::keymap::footer(&m);
            let written = |h: &zeta::keymap::Hint| format!("{} {}", theme.text(h.keys), h.what);
            let offered: Vec<String> = hints.iter().map(written).collect();
            let first = hints.iter().min_by_key(|h| h.priority).map(written);
            for width in (60..=80).rev() {
                let frame = snapshot(&m, &theme, width, H);
                let text = frame.split("--- styles ---").next().unwrap_or_default();
                let hints = footer_hints(text, sep);
                for hint in &hints {
                    assert!(
                        offered.contains(hint),
                        "{id} {script:?} at {width}: {hint:?} in {hints:?}"
                    );
                }
                // The most important one (quit, or commit while typing) always shows.
                assert!(
                    first.as_ref().is_some_and(|f| hints.contains(f)),
                    "{hints:?}"
                );
            }
        }
    }
}

mod mouse {
    //! The mouse, through the real pointer, hit-testing and update, at
    //! the positions where the frame shows what is clicked.

    use std::time::Duration;

    use zeta::app::model::Mode;
    use zeta::app::{Focus, Model, update};
    use zeta::keymap::event::{Event, KeyModifiers, MouseButton, MouseEvent, MouseEventKind};
    use zeta::keymap::{DOUBLE_CLICK, Pointer};
    use zeta::lesson::PlotKind;

    use super::common::{colour, model, model_at, redraw};

    const LEFT: MouseEventKind = MouseEventKind::Down(MouseButton::Left);

    /// A student with a mouse on a `width`×`height` terminal.
    struct Hand {
        pointer: Pointer,
        now: Duration,
        width: u16,
        height: u16,
    }

    impl Hand {
        fn new(width: u16, height: u16) -> Hand {
            let mut pointer = Pointer::new(colour());
            pointer.frame = ratatui::layout::Rect::new(0, 0, width, height);
            Hand {
                pointer,
                now: Duration::ZERO,
                width,
                height,
            }
        }

        /// Sends one mouse event at column `x`, row `y` `after` the last
        /// one; returns the frame drawn after it.
        fn send(
            &mut self,
            m: &mut Model,
            kind: MouseEventKind,
            x: u16,
            y: u16,
            after: Duration,
        ) -> String {
            self.now += after;
            let event = Event::Mouse(MouseEvent {
                kind,
                column: x,
                row: y,
                modifiers: KeyModifiers::NONE,
            });
            if let Some(action) = self.pointer.action(m, &event, self.now) {
                update(m, action);
            }
            redraw(m, &colour(), self.width, self.height)
        }

        fn click(&mut self, m: &mut Model, (x, y): (u16, u16)) -> String {
            self.send(m, LEFT, x, y, Duration::from_secs(1))
        }

        fn frame(&self, m: &mut Model) -> String {
            redraw(m, &colour(), self.width, self.height)
        }

        /// Clicks where `needle` is drawn (see [`find`]); returns the frame after.
        fn click_on(&mut self, m: &mut Model, needle: &str, from: usize) -> String {
            let at = find(&self.frame(m), needle, from);
            self.click(m, at)
        }
    }

    /// The column and row where `needle` is drawn in `frame`, the first
    /// time it appears on a line after row `from`.
    fn find(frame: &str, needle: &str, from: usize) -> (u16, u16) {
        for (row, line) in frame.lines().enumerate().skip(from) {
            if let Some(at) = line.find(needle) {
                return (zeta::ui::wrap::width(&line[..at]) as u16, row as u16);
            }
        }
        panic!("{needle:?} is not in the frame:\n{frame}");
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]

        /// Any press or wheel anywhere, in any mode, on any size: no panic,
        /// and the model stays one the view can draw.
        #[test]
        fn any_mouse_event_anywhere_is_safe(
            width in 0u16..=160, height in 0u16..=60, x in 0u16..=170, y in 0u16..=70,
            kind in 0usize..4, script in 0usize..5, zoom: bool,
        ) {
            let mut m = model_at("spring-pendulum", 3);
            let scripts = ["", "L", "?", "<tab><enter>", "<tab><tab>"];
            super::play(&mut m, scripts[script], width.max(60), height.max(18));
            m.zoomed = zoom;
            let mut hand = Hand::new(width, height);
            let kinds = [LEFT, LEFT, MouseEventKind::ScrollDown, MouseEventKind::ScrollUp];
            hand.send(&mut m, kinds[kind], x, y, Duration::ZERO);
            let text = hand.send(&mut m, kinds[kind], x, y, Duration::ZERO);
            proptest::prop_assert_eq!(text.lines().count(), usize::from(height));
            proptest::prop_assert!(m.selected < m.parameters().len());
            proptest::prop_assert!(m.plots().contains(&m.plot));
        }
    }

    #[test]
    fn a_step_marker_in_the_header_goes_to_that_step() {
        let mut m = model_at("underdamped", 1);
        let mut hand = Hand::new(80, 24);
        let frame = hand.frame(&mut m);
        let (x, y) = find(&frame, "■□", 0);
        let text = hand.click(&mut m, (x + 3, y));
        assert_eq!(m.step_index(), 3, "the fourth marker");
        assert!(text.contains("step 4 of 7 ■■■■□□□"), "{text}");
        // The current step's marker keeps the step as it is.
        super::play(&mut m, "jj", 80, 24);
        let scrolled = m.scroll;
        assert!(scrolled > 0, "step 4 is longer than the pane");
        hand.click(&mut m, (x + 3, y));
        assert_eq!((m.step_index(), m.scroll), (3, scrolled));
        // Left of the markers, the header does nothing.
        hand.click(&mut m, (2, 0));
        assert_eq!(m.step_index(), 3);
    }

    #[test]
    fn a_click_on_a_plot_tab_shows_that_plot() {
        let mut m = model_at("underdamped", 2);
        let mut hand = Hand::new(120, 40);
        hand.click_on(&mut m, "overlay phase", 20);
        assert_eq!(m.plot, PlotKind::Overlay);
        hand.click_on(&mut m, "roots energy", 20);
        assert_eq!(m.plot, PlotKind::Roots);
        // At 80 columns the short strip: ‹ and › step through the plots.
        let mut hand = Hand::new(80, 24);
        let frame = hand.click_on(&mut m, "›", 1);
        assert_eq!(m.plot, PlotKind::Energy);
        assert!(frame.contains("‹ energy › 5/5"), "{frame}");
        hand.click_on(&mut m, "‹", 1);
        hand.click_on(&mut m, "‹", 1);
        assert_eq!(m.plot, PlotKind::Phase);
    }

    #[test]
    fn a_click_selects_a_parameter_and_a_double_click_edits_it() {
        let mut m = model_at("explorer", 1);
        let mut hand = Hand::new(120, 40);
        let frame = hand.frame(&mut m);
        let k = find(&frame, "  k ", 20);
        hand.click(&mut m, k);
        assert_eq!((m.focus, m.selected_name()), (Focus::Params, "k"));
        assert_eq!(m.mode, Mode::Browse, "one click only selects");
        // Two slow clicks are two clicks; a quick second one edits.
        hand.send(&mut m, LEFT, k.0, k.1, DOUBLE_CLICK * 2);
        assert_eq!(m.mode, Mode::Browse);
        hand.send(&mut m, LEFT, k.0, k.1, DOUBLE_CLICK / 2);
        let Mode::Editing(editing) = &m.mode else {
            panic!("a double click edits the parameter");
        };
        assert_eq!(editing.editor.text(), "40");
        // While typing, clicks change nothing: the text stays.
        let lesson = find(&hand.frame(&mut m), "Lesson", 0);
        hand.click(&mut m, lesson);
        hand.send(
            &mut m,
            MouseEventKind::ScrollDown,
            lesson.0,
            lesson.1 + 2,
            Duration::ZERO,
        );
        assert!(matches!(&m.mode, Mode::Editing(e) if e.editor.text() == "40"));
        assert_eq!(m.focus, Focus::Params);
    }

    #[test]
    fn a_click_in_the_lesson_list_opens_that_lesson() {
        let mut m = model();
        let mut hand = Hand::new(80, 24);
        super::play(&mut m, "L", 80, 24);
        let text = hand.click_on(&mut m, " 3 ", 2);
        assert_eq!(m.mode, Mode::Browse);
        assert_eq!((m.lesson_index(), m.step_index()), (2, 0));
        assert!(text.starts_with("zeta · 3 "), "{text}");
        // The wheel moves the list's selection.
        super::play(&mut m, "L", 80, 24);
        hand.send(&mut m, MouseEventKind::ScrollDown, 40, 10, Duration::ZERO);
        assert_eq!(m.mode, Mode::LessonList { selected: 3 });
    }

    #[test]
    fn the_wheel_scrolls_the_panel_under_the_pointer_and_a_click_focuses() {
        let mut m = model_at("underdamped", 3);
        let mut hand = Hand::new(80, 24);
        let frame = hand.frame(&mut m);
        let lesson = find(&frame, "Lesson", 0);
        let (x, y) = (lesson.0, lesson.1 + 3);
        hand.send(&mut m, MouseEventKind::ScrollDown, x, y, Duration::ZERO);
        assert_eq!(m.scroll, 3.min(m.scroll_limit));
        assert!(m.scroll > 0);
        hand.send(&mut m, MouseEventKind::ScrollUp, x, y, Duration::ZERO);
        assert_eq!(m.scroll, 0);
        // Over the parameters it moves the selection; over the plot nothing.
        let params = find(&frame, "Parameters", 0);
        let before = m.selected;
        hand.send(
            &mut m,
            MouseEventKind::ScrollDown,
            params.0,
            params.1 + 1,
            Duration::ZERO,
        );
        assert_eq!(m.selected, before + 1);
        let plot = find(&frame, "x(t)", 0);
        hand.send(
            &mut m,
            MouseEventKind::ScrollDown,
            plot.0,
            plot.1 + 4,
            Duration::ZERO,
        );
        assert_eq!((m.scroll, m.selected), (0, before + 1));
        // A click in a panel focuses it.
        hand.click(&mut m, (plot.0, plot.1 + 4));
        assert_eq!(m.focus, Focus::Plot);
        hand.click(&mut m, (x, y));
        assert_eq!(m.focus, Focus::Lesson);
        // Zoomed, the plot's tab strip has room for every name, and works.
        super::play(&mut m, "<tab><tab>z", 80, 24);
        hand.click_on(&mut m, "energy", 20);
        assert_eq!(m.plot, PlotKind::Energy);
    }
}

#[test]
fn exporting_the_plot_writes_its_svg_and_csv_and_never_overwrites() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut m = model_at("spring-pendulum", 8);
    m.export_dir = dir.path().to_path_buf();
    assert_eq!(m.plot, PlotKind::Response);
    let text = play(&mut m, "e", W, H);
    let svg_path = dir.path().join("zeta-spring-pendulum-8-response.svg");
    let csv_path = dir.path().join("zeta-spring-pendulum-8-response.csv");
    let notice = m.notice.clone().unwrap_or_default();
    assert_eq!(
        notice,
        format!("exported {} and {}", svg_path.display(), csv_path.display())
    );
    assert!(text.contains("exported"), "{text}");
    // The SVG: the step's title, its band and instant, the axes with units.
    let svg = std::fs::read_to_string(&svg_path).expect("the SVG is written");
    let document = roxmltree::Document::parse(&svg).expect("well-formed XML");
    let texts: Vec<&str> = document
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .map(str::trim)
        .collect();
    let steps = m.lesson().steps.len();
    let heading = format!(
        "{} · step 8 of {steps}: {}",
        m.lesson().title,
        m.step().title
    );
    assert!(texts[0].starts_with(&heading), "{texts:?}");
    assert!(
        texts[1].starts_with("c = 10 N·s/m · m = 2 kg · l = 0.5 m")
            && texts[1].contains("θ0 = 0.175 rad · θ̇0 = 0 rad/s · ζ = 0.133 (underdamped)"),
        "{texts:?}"
    );
    for want in ["±0.0035 rad", "t = 3 s", "θ(t)", "θ [rad]", "t [s]"] {
        assert!(texts.contains(&want), "no {want:?} in {texts:?}");
    }
    // The CSV: the header names the axes with units; θ(t) starts at θ0.
    let csv = std::fs::read_to_string(&csv_path).expect("the CSV is written");
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("series,piece,t [s],θ [rad]"));
    assert_eq!(lines.next(), Some("θ(t),0,0,0.175"));
    let theta_rows = csv.lines().filter(|l| l.starts_with("θ(t),0,")).count();
    assert_eq!(theta_rows, zeta::export::SAMPLES);
    // Again: numbered names, the first files untouched.
    play(&mut m, "e", W, H);
    assert!(
        dir.path()
            .join("zeta-spring-pendulum-8-response-1.svg")
            .exists()
    );
    assert!(
        dir.path()
            .join("zeta-spring-pendulum-8-response-1.csv")
            .exists()
    );
    assert_eq!(std::fs::read_to_string(&svg_path).unwrap(), svg);
    // Every plot of the lesson, the simulation and the animation included.
    for _ in 1..m.plots().len() {
        play(&mut m, "ge", W, H);
        let name = format!("zeta-spring-pendulum-8-{}.svg", m.plot.name());
        let svg = std::fs::read_to_string(dir.path().join(&name)).expect(&name);
        roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    // A folder that cannot be written: a notice, no panic, nothing written.
    m.export_dir = dir.path().join("missing");
    play(&mut m, "e", W, H);
    let notice = m.notice.clone().unwrap_or_default();
    assert!(notice.starts_with("cannot export the plot to"), "{notice}");
    assert!(!m.export_dir.exists());
}

#[test]
fn the_plot_pane_masks_the_open_answer_on_every_plot() {
    // Step 2 asks for ζ = 0.125: the overlay's legend names the curve's ζ.
    let mut m = model_at("underdamped", 2);
    let overlay = play(&mut m, "g", 120, 40);
    assert_eq!(m.plot, PlotKind::Overlay);
    assert!(overlay.contains("ζ=? underdamped"), "{overlay}");
    assert!(!overlay.contains("0.125"), "{overlay}");
    play(&mut m, "a0.5/(2*sqrt(40*0.1))<enter><esc>", 120, 40);
    assert!(m.is_solved());
    let solved = play(&mut m, "", 120, 40);
    assert!(solved.contains("ζ=0.125 underdamped"), "{solved}");
}

#[test]
fn a_formula_exercise_masks_no_number_its_value_typed_is_not_the_answer() {
    // "Write c_cr as a formula in m and k": the readout's 4.000 stays.
    let mut m = model_at("three-regimes", 3);
    assert!(m.step().exercise.as_ref().is_some_and(|e| e.formula));
    // Nothing of this lesson is hidden (other lessons' answers may be).
    let here = m.lesson_index();
    assert!(m.mask().places.iter().all(|place| place.lesson != here));
    assert!(m.mask().formulas.is_empty());
    let text = play(&mut m, "", 120, 40);
    assert!(text.contains("c_cr 4.000 N·s/m"), "{text}");
    play(&mut m, "a4<enter>", 120, 40);
    assert!(
        verdict(&m).starts_with("right for these values only"),
        "{}",
        verdict(&m)
    );
    assert!(!m.is_solved());
    // Thrown back from x0 = 0: the threshold −c·x0/(2m) is 0, and the
    // velocity check of Eq. (17) keeps its 1.000 m/s.
    let mut m = model_at("underdamped", 5);
    play(&mut m, "3", 120, 40);
    assert_eq!((m.params().x0, m.params().v0), (0.0, -1.0));
    let pane = whole_pane(&mut m);
    assert!(pane.contains("= 1.000 m/s"), "{pane}");
}

#[test]
fn a_revealed_formula_exercise_expects_the_formula_with_its_value() {
    let mut m = model_at("three-regimes", 3);
    let pane = play(&mut m, "R", 120, 40);
    assert!(
        pane.contains("expected: 2·√(k·m) (= 4.000 N·s/m here)"),
        "{pane}"
    );
    let mut m = model_at("viscous-damping", 3);
    play(&mut m, "R", 120, 40);
    let pane = play(&mut m, "", 120, 60);
    assert!(
        pane.contains("expected: −(k·x0 + c·v0)/m (= −90.000 m/s² here)"),
        "{pane}"
    );
}

#[test]
fn an_export_while_the_exercise_is_open_masks_its_answer_as_the_frame_does() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut m = model_at("underdamped", 2);
    m.export_dir = dir.path().to_path_buf();
    let read = |m: &Model, name: &str| {
        let stem = format!("zeta-underdamped-2-{}{name}", m.plot.name());
        let svg = std::fs::read_to_string(dir.path().join(format!("{stem}.svg")));
        let csv = std::fs::read_to_string(dir.path().join(format!("{stem}.csv")));
        (svg.expect("the SVG"), csv.expect("the CSV"))
    };
    play(&mut m, "e", W, H);
    let (svg, _) = read(&m, "");
    assert!(svg.contains("ζ = ? (underdamped)"), "{svg}");
    assert!(!svg.contains("0.125"), "{svg}");
    // The overlay: its legend (SVG) and series names (CSV) too.
    play(&mut m, "ge", W, H);
    let (svg, csv) = read(&m, "");
    assert!(
        svg.contains("ζ=? underdamped") && !svg.contains("0.125"),
        "{svg}"
    );
    assert!(
        csv.contains("\nζ=? underdamped,0,") && !csv.contains("ζ=0.125"),
        "{csv}"
    );
    // Solved, the files say the value.
    play(&mut m, "a0.5/(2*sqrt(40*0.1))<enter><esc>e", W, H);
    assert!(m.is_solved());
    let (svg, csv) = read(&m, "-1");
    assert!(svg.contains("ζ=0.125 underdamped"), "{svg}");
    assert!(csv.contains("\nζ=0.125 underdamped,0,"), "{csv}");
}

#[test]
fn a_paste_too_long_is_refused_whole_and_said_so() {
    use zeta::keymap::event::Event;
    let mut m = model_at("damping-ratio", 1);
    play(&mut m, "<tab><enter><c-u>2*", W, H);
    let long = format!("sqrt(k*m){}", "+0".repeat(130));
    let paste = Event::Paste(long.clone());
    let action = zeta::keymap::action_for_event(&m, &paste).expect("the editor takes a paste");
    zeta::app::update(&mut m, action);
    let text = play(&mut m, "", W, H);
    let Mode::Editing(editing) = &m.mode else {
        panic!("still editing: {:?}", m.mode);
    };
    assert_eq!(editing.editor.text(), "2*", "nothing was pasted");
    assert!(
        text.contains("✗ too long to paste: 271 > 256 chars"),
        "{text}"
    );
    assert!(!text.contains("column"), "no column is blamed: {text}");
    // What fits goes in whole, and commits.
    let fits = Event::Paste("sqrt(k*m)".into());
    let action = zeta::keymap::action_for_event(&m, &fits).expect("the editor takes a paste");
    zeta::app::update(&mut m, action);
    let text = play(&mut m, "<enter>", W, H);
    assert_eq!(m.params().c, 4.0);
    assert!(text.contains("ζ = 1.000  critically damped"), "{text}");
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
            Some(Grade::RightRevealed) => "right, revealed".to_string(),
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
        "ζ is what the question asks for: work it out from m, c, k, x0 and v0"
    );
    assert!(
        text.contains("✗ ζ is what the question asks for:"),
        "{text}"
    );
    play(&mut m, "<c-u>c/c_cr<enter>", W, H);
    assert!(!m.is_solved());
    assert_eq!(
        verdict(&m),
        "c_cr is not given by the question: use only m, c, k, x0 and v0"
    );
}

#[test]
fn the_refusal_names_what_the_question_gives_not_what_the_answer_uses() {
    // "Write the threshold as a formula in m, c, k and x0": the answer has no k.
    let mut m = model_at("underdamped", 5);
    play(&mut m, "azeta<enter>", W, H);
    assert_eq!(
        verdict(&m),
        "ζ is not given by the question: use only m, c, k and x0"
    );
    // "…as a formula in m, c and k": the answer has no k either.
    let mut m = model_at("roots", 1);
    play(&mut m, "azeta<enter>", W, H);
    assert!(
        verdict(&m).ends_with("m, c, k, x0 and v0"),
        "{}",
        verdict(&m)
    );
}

#[test]
fn every_name_not_given_gets_the_same_reason_so_guessing_names_finds_nothing() {
    // Step 5: the heat is all of E0, a formula of the step (value masked).
    let mut m = model_at("explorer", 5);
    for (typed, shown) in [("E0", "E0"), ("c_cr", "c_cr"), ("omega_n", "ωn")] {
        play(&mut m, &format!("a<c-u>{typed}<enter>"), W, H);
        assert_eq!(
            verdict(&m),
            format!("{shown} is not given by the question: use only m, c, k, x0 and v0")
        );
        play(&mut m, "<esc>", W, H);
    }
}

#[test]
fn the_asked_parameter_dialled_in_by_eye_is_not_an_answer() {
    // Dial c in by watching ζ until it reads 0.200, then answer `c`.
    let mut m = model_at("damping-ratio", 3);
    play(&mut m, "<tab><enter><c-u>0.8<enter><esc>", W, H);
    assert_eq!(m.params().c, 0.8);
    play(&mut m, "ac<enter>", W, H);
    assert_eq!(verdict(&m), "c is the value you set; type its number");
    play(&mut m, "<c-u>2*c/2<enter>", W, H);
    assert_eq!(
        verdict(&m),
        "c is what the question asks for: work it out from m, k, x0 and v0"
    );
    play(&mut m, "<c-u>0.8<enter>", W, H);
    assert!(m.is_solved(), "the number found by nudging is still graded");
}

/// Every built-in exercise that asks for a parameter's value names it in
/// `asks`; with that parameter dialled to the answer (at the starting
/// values and each preset), typing its name, alone or in an expression,
/// is refused.
#[test]
fn no_built_in_exercise_is_answered_by_the_asked_parameter_dialled_in() {
    let lessons = model().lessons().to_vec();
    let mut asked = Vec::new();
    for (l, lesson) in lessons.iter().enumerate() {
        for (s, step) in lesson.steps.iter().enumerate() {
            let Some(exercise) = &step.exercise else {
                continue;
            };
            let Some(name) = &exercise.asks else {
                continue;
            };
            let Some(p) = lesson
                .inputs
                .parameters()
                .iter()
                .position(|parameter| parameter.name == *name)
            else {
                continue;
            };
            asked.push(format!("{}/{name}", lesson.id));
            let mut m = model();
            m.open(l, s);
            for preset in std::iter::once(None).chain((0..step.presets.len()).map(Some)) {
                m.reset_params();
                if let Some(index) = preset {
                    update(&mut m, Action::Preset(index));
                }
                let expected = exercise
                    .expected(&m.step().scope(m.setting()))
                    .expect("an expected value");
                let mut texts = m.texts().to_vec();
                texts[p] = format!("{expected:e}");
                if m.set_texts(texts).is_err() {
                    continue;
                }
                play(&mut m, &format!("a<c-u>{name}<enter>"), W, H);
                // A formula answer may be a single name: it hears of `asks`.
                let bare = if exercise.formula {
                    " is what the question asks for: "
                } else {
                    " is the value you set; type its number"
                };
                assert!(
                    !m.is_solved() && verdict(&m).contains(bare),
                    "{}/{}: {}",
                    lesson.id,
                    step.title,
                    verdict(&m)
                );
                play(&mut m, &format!("<c-u>1*{name}<enter>"), W, H);
                assert!(
                    !m.is_solved() && verdict(&m).contains(" is what the question asks for: "),
                    "{}/{}: {}",
                    lesson.id,
                    step.title,
                    verdict(&m)
                );
                play(&mut m, "<esc>", W, H);
            }
        }
    }
    asked.sort();
    asked.dedup();
    assert_eq!(
        asked,
        [
            "bicycle-suspension/c1",
            "damping-ratio/c",
            "explorer/c",
            "roots-in-zeta/c",
            "spring-pendulum/c",
            "three-regimes/c",
            "underdamped/v0"
        ]
    );
}

#[test]
fn how_far_off_a_wrong_answer_is_is_too_coarse_to_divide_out() {
    // ζ = 0.125, right within 0.5 %: no reply tells a ratio to divide by.
    let mut m = model_at("underdamped", 2);
    let replies = [
        ("1", "too high by more than a factor 2 (right within 0.5 %)"),
        ("0.1", "too low by more than 10 % (right within 0.5 %)"),
        (
            "0.13",
            "close: within 10 %, but not within the 0.5 % tolerance",
        ),
        (
            "0.12",
            "close: within 10 %, but not within the 0.5 % tolerance",
        ),
        (
            "0.5/3",
            "= 0.167 · too high by more than 10 % (right within 0.5 %)",
        ),
    ];
    for (typed, reply) in replies {
        play(&mut m, &format!("a<c-u>{typed}<enter>"), W, H);
        assert_eq!(verdict(&m), reply, "{typed}");
    }
    assert!(!m.is_solved());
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
        "0.2 is the caption's number, not the curve's: ζ compares the curve's own c with its critical coefficient"
    );
    play(&mut m, "a<c-u>0.5/(2*sqrt(40*0.1))<enter>", W, H);
    assert!(m.is_solved());
    let solved = play(&mut m, "", W, H);
    assert!(solved.contains("ζ = 0.125"), "{solved}");
}

#[test]
fn a_revealed_answer_typed_back_is_right_but_not_solved() {
    let mut m = model_at("underdamped", 2);
    play(&mut m, "R", W, H);
    play(&mut m, "a0.125<enter>", W, H);
    assert_eq!(verdict(&m), "right, revealed");
    assert!(!m.is_solved());
    let pane = whole_pane(&mut m);
    assert!(
        pane.contains("right — the answer was revealed, so it"),
        "{pane}"
    );
    assert!(
        !pane.contains("Exercise ✓") && !pane.contains("✓ right"),
        "{pane}"
    );
    let header = pane.lines().next().unwrap_or_default();
    assert!(!header.ends_with('✓'), "{header}");
    let list = play(&mut m, "L", W, H);
    assert!(
        list.contains("Underdamped motion (0 < ζ < 1) (7 steps, 0/3 solved)"),
        "{list}"
    );
}

#[test]
fn a_later_steps_answer_is_masked_until_that_step_is_solved_or_revealed() {
    // Step 1's ζ readout is step 2's answer.
    let mut m = model_at("underdamped", 1);
    let open = play(&mut m, "", W, H);
    assert!(open.contains("ζ = ?  underdamped"), "{open}");
    play(&mut m, "na0.125<enter><esc>", W, H);
    assert!(m.is_solved());
    let back = play(&mut m, "p", W, H);
    assert!(back.contains("ζ = 0.125  underdamped"), "{back}");
    // The pendulum's c_nonlinear, introduced in step 13, is within 1 % of
    // step 7's c_design: hidden there, and not shown before step 13.
    let mut m = model_at("spring-pendulum", 1);
    let first = play(&mut m, "<tab>z", 120, 40);
    assert!(!first.contains("c_nonlinear"), "{first}");
    let index = m.lesson_index();
    m.open(index, 12);
    let open = play(&mut m, "", 120, 40);
    assert!(open.contains("c_nonlinear ? N·s/m"), "{open}");
    m.open(index, 6);
    assert_eq!(m.exercise_key(), "spring-pendulum/design-by-eye");
    update(&mut m, Action::Reveal);
    m.open(index, 12);
    let revealed = play(&mut m, "", 120, 40);
    assert!(revealed.contains("c_nonlinear 21.099 N·s/m"), "{revealed}");
}

#[test]
fn an_answer_of_zero_masks_nothing() {
    // At x0 = 0 the threshold −c·x0/(2m) is 0: the formulas' zeros stay.
    let mut m = model_at("underdamped", 5);
    let names: Vec<&str> = m.parameters().iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["m", "c", "k", "x0", "v0"]);
    let mut texts = m.texts().to_vec();
    texts[3] = "0".to_string();
    texts[4] = "-1".to_string();
    m.set_texts(texts).expect("valid");
    let pane = whole_pane(&mut m);
    assert!(
        pane.contains("= 6.172e−18 m") && pane.contains("= 0.000 m"),
        "{pane}"
    );
}

#[test]
fn revealing_unmasks_the_readouts() {
    // Tall enough for the whole readout panel.
    let mut m = model_at("underdamped", 2);
    let open = play(&mut m, "", 120, 40);
    assert!(open.contains("ζ = ?  underdamped"), "{open}");
    let revealed = play(&mut m, "R", 120, 40);
    assert!(revealed.contains("ζ = 0.125  underdamped"), "{revealed}");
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
        "= 1.265 here · too low by more than a factor 2 (right within 1 %)"
    );
    play(&mut m, "a<c-u>2*m*sqrt(k/m)<enter>", W, H);
    assert!(m.is_solved());
}

#[test]
fn a_slip_and_a_lesson_named_mistake_are_recognised() {
    let mut m = model_at("three-regimes", 3);
    play(&mut m, "asqrt(k*m)<enter>", W, H);
    assert!(verdict(&m).ends_with(
        "half the answer: a factor 2 missing (is a 2 or a ½ where it does not belong?)"
    ));
    play(&mut m, "a<c-u>sqrt(k/m)<enter>", W, H);
    assert!(
        verdict(&m)
            .ends_with("that is ωn, a rate in rad/s: the question asks for a coefficient in N·s/m")
    );
    // The slips of a pure number, on a value question: ζ = 0.125 at the
    // tutorial's values; 2π, degrees and prefixes are not about a ratio.
    let mut m = model_at("underdamped", 2);
    let slips = [
        ("-0.125", Some("the right size with the wrong sign")),
        ("0.25", Some("twice the answer")),
        ("0.0625", Some("half the answer")),
        ("8", Some("the reciprocal of the answer")),
        ("0.125*2*pi", None),
        ("0.125/(2*pi)", None),
        ("0.125*180/pi", None),
        ("0.125*1000", None),
        ("0.000125", None),
    ];
    for (typed, slip) in slips {
        play(&mut m, &format!("a<c-u>{typed}<enter>"), W, H);
        let said = verdict(&m);
        match slip {
            Some(slip) => assert!(said.contains(slip), "{typed}: {said}"),
            None => assert!(
                ["2π", "degrees", "prefix"]
                    .iter()
                    .all(|u| !said.contains(u)),
                "{typed}: {said}"
            ),
        }
    }
    // A time (the critical peak, in s): 2π and the prefixes too.
    let mut m = model_at("critically-damped", 3);
    let exercise = m.step().exercise.clone().expect("an exercise");
    assert_eq!(exercise.unit, "s");
    let e = exercise
        .expected(&m.step().scope(m.graded_setting(m.step())))
        .expect("a value");
    let slips = [
        (std::f64::consts::TAU * e, "2π times the answer"),
        (e / std::f64::consts::TAU, "the answer divided by 2π"),
        (1000.0 * e, "1000 times the answer"),
        (e / 1000.0, "a thousandth of the answer"),
    ];
    for (typed, slip) in slips {
        play(&mut m, &format!("a<c-u>{typed:e}<enter>"), W, H);
        assert!(verdict(&m).contains(slip), "{typed}: {}", verdict(&m));
    }
}

#[test]
fn a_goal_is_left_out_of_the_readouts_until_its_exercise_is_answered() {
    // Step 1: c1_min is not introduced yet (step 3 does), so nothing hides it.
    let mut m = model_at("bicycle-suspension", 1);
    let before = play(&mut m, "", W, H);
    assert!(!before.contains("c1_min"), "{before}");
    play(&mut m, "nn", W, H);
    let open = play(&mut m, "", W, H);
    assert!(!open.contains("547.72"), "{open}");
    // Step 4 needs it too, and says where it is asked for.
    let later = play(&mut m, "n", W, H);
    assert!(!later.contains("547.72"), "{later}");
    assert!(
        later.contains("step 3's exercise uses c1_min: solve"),
        "{later}"
    );
    play(&mut m, "p", W, H);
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
fn values_that_make_the_answer_zero_are_not_graded() {
    // "Were k four times what it is now, what would ζ be?" at c = 0.
    let mut m = model_at("explorer", 2);
    play(&mut m, "<tab><enter><c-u>0<enter><tab><tab>", W, H);
    assert_eq!(m.params().c, 0.0);
    play(&mut m, "a0<enter>", W, H);
    assert_eq!(verdict(&m), zeta::app::update::trivial(0.0));
    assert!(
        !m.is_solved() && m.is_editing(),
        "the answer stays for later"
    );
    // The kinetic share of the energy at v0 = 0.
    let mut m = model_at("viscous-damping", 1);
    let step = m
        .lesson()
        .steps
        .iter()
        .position(|s| s.exercise.as_ref().and_then(|e| e.id.as_deref()) == Some("kinetic-share"))
        .expect("the kinetic-share exercise");
    m.open(m.lesson_index(), step);
    let mut texts = m.texts().to_vec();
    texts[4] = "0".to_string();
    m.set_texts(texts).expect("valid");
    play(&mut m, "a0<enter>", W, H);
    assert_eq!(verdict(&m), zeta::app::update::trivial(0.0));
    // Back at the lesson's values the question is graded again.
    play(&mut m, "<esc><tab>r<tab><tab>a<c-u>0<enter>", W, H);
    assert!(verdict(&m).starts_with("too low"), "{}", verdict(&m));
    // Without the damper c1 the rebound reaches the whole first
    // compression: the fraction is 1, a guess, not a computation.
    let mut m = model_at("bicycle-suspension", 1);
    let step = m
        .lesson()
        .steps
        .iter()
        .position(|s| s.exercise.as_ref().and_then(|e| e.id.as_deref()) == Some("rebound"))
        .expect("the rebound exercise");
    m.open(m.lesson_index(), step);
    let c1 = m
        .parameters()
        .iter()
        .position(|p| p.name == "c1")
        .expect("c1");
    let mut texts = m.texts().to_vec();
    texts[c1] = "0".to_string();
    m.set_texts(texts).expect("valid");
    play(&mut m, "a1<enter>", W, H);
    assert_eq!(verdict(&m), zeta::app::update::trivial(1.0));
    assert!(!m.is_solved());
}

#[test]
fn a_question_that_fixes_the_values_is_graded_at_them_not_at_the_live_ones() {
    // "ζ of the tutorial's curve": c = 0 must not make 0 the answer.
    let mut m = model_at("underdamped", 2);
    play(&mut m, "<tab><enter><c-u>0<enter><tab><tab>", W, H);
    assert_eq!(m.params().c, 0.0);
    play(&mut m, "a0<enter>", W, H);
    assert!(!m.is_solved(), "{}", verdict(&m));
    play(&mut m, "<esc><tab><enter><c-u>8<enter><tab><tab>", W, H);
    play(&mut m, "a<c-u>2<enter>", W, H);
    assert!(!m.is_solved(), "{}", verdict(&m));
    play(&mut m, "a<c-u>c/(2*sqrt(k*m))<enter>", W, H);
    assert!(m.is_solved(), "at the tutorial's values: {}", verdict(&m));
}

#[test]
fn a_student_who_makes_k_four_times_stiffer_is_not_told_to_do_it_first() {
    // Explorer step 2 asks what ζ would be were k four times what it is;
    // a student who sets k = 4·40 and reads ζ there types the ζ of the k
    // set, which the grader names without sending them to change k again.
    let mut m = model_at("explorer", 2);
    let exercise = m.step().exercise.clone().expect("an exercise");
    set_parameter(&mut m, "k", "160");
    let now = live(&m, "zeta");
    play(&mut m, &format!("a{now}<enter>"), W, H);
    let said = verdict(&m);
    assert!(
        said.contains("the damping ratio at the k you have now"),
        "{said}"
    );
    let texts = std::iter::once(exercise.question.as_str())
        .chain(exercise.hints.iter().map(String::as_str))
        .chain(exercise.mistakes.iter().map(|w| w.say.as_str()));
    for text in texts {
        assert!(!text.contains("make k"), "{text}");
    }
    // Graded at the k set, the answer is the ζ of four times that k.
    play(&mut m, &format!("a<c-u>{}<enter>", now / 2.0), W, H);
    assert!(m.is_solved(), "{}", verdict(&m));
}

/// The lesson pane's bottom border: the row below its last line.
fn lesson_pane_bottom(frame: &str) -> String {
    frame
        .lines()
        .find(|line| line.starts_with('┗') || line.starts_with('└'))
        .unwrap_or_default()
        .chars()
        .take(W as usize / 2)
        .collect()
}

#[test]
fn an_exercise_below_the_first_screen_is_announced_until_it_shows() {
    // At 80×24 the pendulum's step 5 asks its question below the fold.
    let mut m = model_at("spring-pendulum", 5);
    let first = play(&mut m, "", W, H);
    assert!(!first.contains("Exercise: "), "{first}");
    let bottom = lesson_pane_bottom(&first);
    assert!(
        bottom.contains("↓ Exercise below · a to answer"),
        "{bottom}"
    );
    // Scrolled until the question shows, the border says no more of it.
    let mut shown = first;
    while !shown.contains("Exercise: ") && m.scroll < m.scroll_limit {
        shown = play(&mut m, "j", W, H);
    }
    assert!(shown.contains("Exercise: "), "{shown}");
    assert!(
        !lesson_pane_bottom(&shown).contains("Exercise below"),
        "{shown}"
    );
    // A step without an exercise says only that there is more.
    let mut m = model_at("spring-pendulum", 1);
    let bottom = lesson_pane_bottom(&play(&mut m, "", W, H));
    assert!(
        bottom.contains("↓ more") && !bottom.contains("Exercise"),
        "{bottom}"
    );
}

#[test]
fn the_pendulums_readouts_show_the_dampers_critical_coefficient() {
    let mut m = model_at("spring-pendulum", 5);
    let text = play(&mut m, "", 120, 40);
    assert!(text.contains("c_cr 4.703 N·m·s/rad (equivalent)"), "{text}");
    assert!(text.contains("75.251 N·s/m (damper)"), "{text}");
}

/// Types `c` in the parameter panel and leaves it; the frame at 120×60 after.
fn with_c(m: &mut Model, c: &str) -> String {
    play(m, &format!("<tab><enter><c-u>{c}<enter><esc>"), W, H);
    play(m, "", 120, 60)
}

/// Sets the model parameter `name` to `text`, as the panel would.
fn set_parameter(m: &mut Model, name: &str, text: &str) {
    let at = m
        .parameters()
        .iter()
        .position(|p| p.name == name)
        .expect(name);
    let mut texts = m.texts().to_vec();
    texts[at] = text.to_string();
    m.set_texts(texts).expect("valid");
}

#[test]
fn the_caption_step_says_when_the_plot_is_not_the_tutorials_curve() {
    let mut m = model_at("underdamped", 2);
    assert!(!play(&mut m, "", 120, 60).contains("This step assumes"));
    let text = with_c(&mut m, "8");
    assert_eq!(m.setting().value("c"), Some(8.0));
    assert!(text.contains("This step assumes 0 < ζ < 1"), "{text}");
    play(&mut m, "1", W, H);
    assert!(!play(&mut m, "", 120, 60).contains("This step assumes"));
}

#[test]
fn negative_damping_breaks_the_complex_pair_steps_assumption() {
    // "The real part, negative, will make the motion decay" fails for c < 0.
    let mut m = model_at("roots", 2);
    assert!(!play(&mut m, "", 120, 60).contains("This step assumes"));
    // ζ = −0.125 is the size of the underdamped lesson's open ζ: masked.
    for (c, yours) in [("-8", "ζ = -2.000"), ("-0.5", "ζ = -?")] {
        let text = with_c(&mut m, c);
        assert!(text.contains("This step assumes 0 ≤ ζ < 1"), "{text}");
        assert!(text.contains(&format!("yours is {yours}")), "{text}");
    }
    play(&mut m, "1", W, H);
    assert_eq!(m.params().c, 0.0);
    assert!(!play(&mut m, "", 120, 60).contains("This step assumes"));
}

#[test]
fn the_banner_names_a_preset_only_if_it_restores_the_assumption() {
    // Overdamped step 3's presets set only v0: from c = 1 (ζ = 0.25) none
    // restores ζ > 1, so the banner points to the lesson's values.
    let mut m = model_at("overdamped", 3);
    let text = with_c(&mut m, "1");
    assert!(text.contains("yours is ζ = 0.250"), "{text}");
    assert!(
        text.contains("r in Parameters resets the lesson's"),
        "{text}"
    );
    assert!(!text.contains("· press"), "{text}");
    play(&mut m, "<tab>r<esc>", W, H);
    assert!(!play(&mut m, "", 120, 60).contains("This step assumes"));
    // The complex-pair step at c = 8: the first preset (c = 0) restores it.
    let mut m = model_at("roots", 2);
    let text = with_c(&mut m, "8");
    assert!(text.contains("yours is ζ = 2.000 · press 1"), "{text}");
    assert!(text.contains("for “no damping (c = 0)”"), "{text}");
}

#[test]
fn the_settling_marker_is_defined_where_it_first_appears() {
    let mut m = model_at("viscous-damping", 1);
    let text = play(&mut m, "", 120, 60);
    assert!(text.contains("ts 2%"), "{text}");
    assert!(
        m.step()
            .text
            .contains("ts 2% is the 2 % settling time: the time after which |x| stays within 2 % of its peak |x|"),
        "{}",
        m.step().text
    );
}

/// `name` evaluated at the model's live values.
fn live(m: &Model, name: &str) -> f64 {
    zeta::lesson::StepScope::new(m.setting())
        .evaluate_str(name)
        .unwrap_or_else(|e| panic!("{name}: {}", e.message()))
}

#[test]
fn the_bicycles_just_below_preset_and_its_rebound_hold_for_other_data() {
    // "At the preset's 0.99868·c1_min … about 3e−27 of the compression,
    // whatever m and k1": a heavier wheel moves c1_min, not the fraction.
    let mut m = model_at("bicycle-suspension", 5);
    let preset = m
        .step()
        .presets
        .iter()
        .position(|p| p.name.starts_with("just below"))
        .expect("the just-below preset");
    // 0.99868·c1_min/100 is step 3's ratio: the preset waits for it.
    play(&mut m, &(preset + 1).to_string(), W, H);
    let kept_back = m.notice.clone().unwrap_or_default();
    assert_eq!(
        kept_back,
        format!(
            "preset {} uses c1_min, which step 3's exercise asks for: solve it or reveal it (R) there first",
            preset + 1
        )
    );
    update(
        &mut m,
        Action::RestoreRevealed(vec!["bicycle-suspension/first-guess-ratio".to_string()]),
    );
    for mass in ["3", "4"] {
        set_parameter(&mut m, "m", mass);
        play(&mut m, &(preset + 1).to_string(), W, H);
        let zeta = live(&m, "zeta");
        assert!(zeta < 1.0 && zeta > 0.998, "m = {mass}: ζ = {zeta}");
        let rebound = live(&m, "overshoot");
        assert!(
            (2.5e-27..3.5e-27).contains(&rebound),
            "m = {mass}: {rebound}"
        );
    }
}

#[test]
fn the_bicycles_simulation_difference_is_of_the_order_the_step_says() {
    // "of the order of 1e−12 m or less", down to no damper at all.
    let mut m = model_at("bicycle-suspension", 4);
    set_parameter(&mut m, "c1", "0");
    let text = play(&mut m, "", 120, 40);
    let readout = text
        .split("max |Δy| = ")
        .nth(1)
        .and_then(|rest| rest.split(" m").next())
        .unwrap_or_else(|| panic!("{text}"));
    let difference: f64 = readout.parse().expect("a number");
    assert!(difference < 1e-11, "{difference}");
    assert!(m.step().text.contains("of the order of 1e−12 m or less"));
}

#[test]
fn the_worked_examples_problems_give_their_numbers_as_the_tutorials() {
    // The panel changes m, l, k1 …: the problem statement quotes the source.
    for (lesson, quoted) in [
        ("spring-pendulum", "in the tutorial's data a 2 kg bob"),
        ("spring-pendulum", "the tutorial's k = 20 N/m"),
        ("bicycle-suspension", "the tutorial's ≈ 3 kg"),
        (
            "bicycle-suspension",
            "In the tutorial's data each spring has k1 = 50000 N/m",
        ),
    ] {
        let m = model_at(lesson, 1);
        assert!(
            m.step().text.contains(quoted),
            "{lesson}: {}",
            m.step().text
        );
    }
}

#[test]
fn a_later_step_hides_an_open_answer_says_where_and_keeps_its_preset_back() {
    // Step 7 asks for c_design by eye; step 8 solves it. A student who
    // steps ahead sees neither the number nor the preset's c.
    let mut m = model_at("spring-pendulum", 7);
    let ahead = play(&mut m, "n", W, H);
    assert_eq!(m.step_index(), 7);
    assert!(
        ahead.contains("┃step 7's exercise gives c_design:     ┃"),
        "{ahead}"
    );
    assert!(!ahead.contains("21.08"), "{ahead}");
    insta::assert_snapshot!("later-step-hides-c-design", frame(&m));
    let whole = whole_pane(&mut m);
    assert!(
        whole.contains("c_design") && whole.contains("= ? N·s/m"),
        "{whole}"
    );
    assert!(!whole.contains("21.08"), "{whole}");
    // The design preset would put c_design in the parameter panel.
    play(&mut m, "2", W, H);
    assert_eq!(
        m.notice.as_deref(),
        Some(
            "preset 2 uses c_design, which step 7's exercise asks for: solve it or reveal it (R) there first"
        )
    );
    assert_eq!(m.setting().value("c"), Some(10.0), "not applied");
    play(&mut m, "3", W, H);
    assert_eq!(
        m.notice.as_deref(),
        Some(
            "preset 3 sets c to the number step 7's exercise asks for: solve it or reveal it (R) there first"
        )
    );
    // Back on step 7, nothing found ahead is typed in; solved by nudging,
    // step 8 shows everything.
    play(&mut m, "p", W, H);
    let design = live(&m, "c_design");
    set_parameter(&mut m, "c", &format!("{design:.2}"));
    play(&mut m, &format!("a{design:.2}<enter><esc>"), W, H);
    assert!(m.is_solved());
    play(&mut m, "n", W, H);
    let shown = whole_pane(&mut m);
    assert!(!shown.contains("step 7's exercise"), "{shown}");
    assert!(shown.contains("= 21.082 N·s/m"), "{shown}");
    play(&mut m, "2", W, H);
    assert_eq!(
        m.notice.as_deref(),
        Some("preset: the design (c = c_design)")
    );
}

#[test]
fn a_formula_asked_for_is_hidden_on_the_step_that_uses_it() {
    // Step 3 asks for ẍ(0) as a formula; step 4 computes it.
    let mut m = model_at("viscous-damping", 4);
    let ahead = whole_pane(&mut m);
    assert!(!ahead.contains("(−k·x0 − c·v0)/m"), "{ahead}");
    assert!(
        ahead.contains("┃step 3's exercise asks for a formula  ┃"),
        "{ahead}"
    );
    update(
        &mut m,
        Action::RestoreSolved(vec!["viscous-damping/initial-acceleration".to_string()]),
    );
    let solved = whole_pane(&mut m);
    assert!(solved.contains("(−k·x0 − c·v0)/m"), "{solved}");
}

#[test]
fn a_parameters_name_alone_is_not_graded() {
    // The tutorial's ζ: typing `c` (0.5) or `k` is refused, not graded.
    let mut m = model_at("underdamped", 2);
    for name in ["c", "k"] {
        play(&mut m, &format!("a<c-u>{name}<enter>"), W, H);
        assert_eq!(
            verdict(&m),
            format!("{name} is the value you set; type its number")
        );
        play(&mut m, "<esc>", W, H);
    }
    let refused = play(&mut m, "a<c-u>c<enter>", W, H);
    assert!(
        refused.contains("│✗ c is the value you set; type its    │"),
        "{refused}"
    );
    insta::assert_snapshot!("bare-name-refused", frame(&m));
}

#[test]
fn the_first_frame_that_hides_something_says_what_a_question_mark_is() {
    let mut m = model_at("underdamped", 1);
    let first = play(&mut m, "", W, H);
    let footer = first.lines().last().unwrap_or_default();
    assert!(
        footer.starts_with("? marks the answer of an open exercise"),
        "{footer}"
    );
    let next = play(&mut m, "n", W, H);
    assert!(!next.contains("? marks the answer"), "said once: {next}");
    // In ASCII the rest value is `xbar`, never `x?`.
    let lab = model_at("lab-decrement", 1);
    let ascii_theme = zeta::ui::theme::Theme::new(false, true);
    let (buf, _) = zeta::ui::render::frame(&lab, &ascii_theme, 100, 30);
    let ascii = zeta::ui::render::text(&buf);
    assert!(ascii.contains("xbar"), "{ascii}");
    assert!(!ascii.contains("x?"), "{ascii}");
}
