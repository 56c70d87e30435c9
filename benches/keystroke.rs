//! The workbook's latency: a keystroke through the keymap and update to a
//! full frame (on four steps in detail, and on every step of every
//! built-in lesson, the lab's included), and a model change to a full
//! frame, drawn into a ratatui `TestBackend` by the same `view` as the
//! terminal. Run with `cargo bench --bench keystroke`; the figures are in
//! docs/performance.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::measurement::WallTime;
use criterion::{
    BatchSize, BenchmarkGroup, BenchmarkId, Criterion, criterion_group, criterion_main,
};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use zeta::app::{Action, Focus, Model, update};
use zeta::keymap::action_for_event;
use zeta::keymap::event::{Event, KeyCode, KeyEvent, KeyModifiers};
use zeta::lesson::loader;
use zeta::ui::{self, theme::Theme};

/// The workbook at step `step` (from 1) of lesson `id`, the parameter panel
/// focused and the damping (c or c1) selected, as a student nudging it
/// would have it.
fn model_at(id: &str, step: usize) -> Model {
    let lessons = loader::load_embedded().expect("the built-in lessons load");
    let index = lessons
        .iter()
        .position(|l| l.id == id)
        .expect("the lesson exists");
    opened(
        Model::new(lessons).expect("there are lessons"),
        index,
        step - 1,
    )
}

/// `model` at step `step` of lesson `lesson` (indices), the parameter
/// panel focused.
fn opened(mut model: Model, lesson: usize, step: usize) -> Model {
    model.open(lesson, step);
    model.focus = Focus::Params;
    model
}

/// The lessons and steps timed: a theory step, the pendulum's graphical
/// solution (its setting solves a linear and a nonlinear design goal), its
/// animation, and the wheel's trial and error.
const CASES: [(&str, usize, [&str; 2]); 4] = [
    ("underdamped", 3, ["0.5", "0.6"]),
    ("spring-pendulum", 8, ["10", "12"]),
    ("spring-pendulum", 14, ["10", "12"]),
    ("bicycle-suspension", 5, ["100", "120"]),
];

/// One frame of `model`, as the event loop draws it.
fn draw(terminal: &mut Terminal<TestBackend>, model: &mut Model, theme: &Theme) {
    let mut info = ui::ViewInfo::default();
    terminal
        .draw(|frame| info = ui::view(model, theme, frame))
        .expect("the test backend draws");
    update(model, Action::ScrollLimit(info.scroll_limit));
}

fn key(code: KeyCode) -> Event {
    Event::Key(KeyEvent::new(code, KeyModifiers::NONE))
}

/// One keystroke, `+` (the damping up 1 %), mapped by the keymap, applied
/// by update and drawn at 120×40. The model before the key is a fresh copy
/// of one of two (two damping values, taken in turn, copied outside the
/// timing), so every frame differs from the one before, as after a real
/// keystroke.
fn keystroke(criterion: &mut Criterion) {
    let theme = Theme::new(true, false);
    let mut group = criterion.benchmark_group("keystroke: nudge the damping and draw 120x40");
    for (id, step, values) in CASES {
        let starts = values.map(|value| with_damping(model_at(id, step), value));
        let name = format!("{id}-{step}");
        time_keystroke(&mut group, &name, &starts, &theme);
    }
    group.finish();
}

/// The same keystroke on every step of every built-in lesson, the lab's
/// included, from the step's starting parameters and from those after one
/// nudge, in turn; fewer and shorter samples, as there are seventy steps.
fn every_step(criterion: &mut Criterion) {
    let theme = Theme::new(true, false);
    let base = Model::new(loader::load_embedded().expect("the built-in lessons load"))
        .expect("there are lessons");
    let mut group = criterion.benchmark_group("keystroke on every step, 120x40");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(100))
        .measurement_time(Duration::from_millis(400));
    for (l, lesson) in base.lessons().iter().enumerate() {
        for s in 0..lesson.steps.len() {
            let start = opened(base.clone(), l, s);
            let mut nudged = start.clone();
            update(&mut nudged, Action::Nudge(0.01));
            let name = format!("{}-{}", lesson.id, s + 1);
            time_keystroke(&mut group, &name, &[start, nudged], &theme);
        }
    }
    group.finish();
}

/// Times `+` mapped by the keymap, applied by update and drawn at 120×40,
/// on a fresh copy of one of the two `starts` (taken in turn, copied
/// outside the timing).
fn time_keystroke(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    starts: &[Model; 2],
    theme: &Theme,
) {
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test terminal");
    let nudge = key(KeyCode::Char('+'));
    let mut turn = 0;
    group.bench_function(BenchmarkId::from_parameter(name), |bencher| {
        bencher.iter_batched_ref(
            || {
                turn += 1;
                starts[turn % 2].clone()
            },
            |model| {
                if let Some(action) = action_for_event(model, &nudge) {
                    update(model, action);
                }
                draw(&mut terminal, model, theme);
                black_box(terminal.backend().buffer().area)
            },
            BatchSize::SmallInput,
        )
    });
}

/// A full frame after a model change: c alternates between two values so
/// every formula, readout and plot is recomputed and redrawn, at 120×40
/// and 240×70.
fn frame(criterion: &mut Criterion) {
    let theme = Theme::new(true, false);
    let mut group = criterion.benchmark_group("frame after a change of c");
    for (width, height) in [(120, 40), (240, 70)] {
        let mut model = model_at("underdamped", 3);
        let mut terminal = Terminal::new(TestBackend::new(width, height)).expect("a test terminal");
        let mut texts = model.texts().to_vec();
        let mut values = ["0.5", "0.6"].iter().cycle();
        group.bench_function(
            BenchmarkId::from_parameter(format!("{width}x{height}")),
            |bencher| {
                bencher.iter(|| {
                    texts[1] = values.next().copied().unwrap_or("0.5").to_string();
                    model.set_texts(texts.clone()).expect("c is valid");
                    draw(&mut terminal, &mut model, &theme);
                    black_box(terminal.backend().buffer().area)
                })
            },
        );
    }
    group.finish();
}

/// `model` with its selected parameter (the damping) set to `text`.
fn with_damping(mut model: Model, text: &str) -> Model {
    let mut texts = model.texts().to_vec();
    texts[model.selected] = text.to_string();
    model.set_texts(texts).expect("the damping is valid");
    model
}

criterion_group!(benches, keystroke, every_step, frame);
criterion_main!(benches);
