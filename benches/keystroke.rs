//! The workbook's latency: a keystroke through the keymap and update to a
//! full frame, and a model change to a full frame, drawn into a ratatui
//! `TestBackend` by the same `view` as the terminal. Run with
//! `cargo bench --bench keystroke`; the figures are in docs/performance.md.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
use zeta::app::{Action, Focus, Model, update};
use zeta::keymap::action_for_event;
use zeta::lesson::loader;
use zeta::ui::{self, theme::Theme};

/// The workbook at the underdamped lesson, step 3, the parameter panel
/// focused and c selected, as a student nudging c would have it.
fn model() -> Model {
    let lessons = loader::load_embedded().expect("the built-in lessons load");
    let index = lessons
        .iter()
        .position(|l| l.id == "underdamped")
        .expect("the underdamped lesson exists");
    let mut model = Model::new(lessons).expect("there are lessons");
    model.open(index, 2);
    model.focus = Focus::Params;
    model.selected = 1;
    model
}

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

/// `+` then `-` (c up 1 %, then down 1 %, so the model does not drift),
/// each mapped, applied and drawn at 120×40: the time per keystroke is
/// half of each iteration.
fn keystroke(criterion: &mut Criterion) {
    let theme = Theme::new(true, false);
    let mut model = model();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test terminal");
    draw(&mut terminal, &mut model, &theme);
    let keys = [key(KeyCode::Char('+')), key(KeyCode::Char('-'))];
    criterion.bench_function("keystroke/nudge c and draw 120x40 (two keys)", |bencher| {
        bencher.iter(|| {
            for event in &keys {
                if let Some(action) = action_for_event(&model, event) {
                    update(&mut model, action);
                }
                draw(&mut terminal, &mut model, &theme);
            }
            black_box(terminal.backend().buffer().area)
        })
    });
}

/// A full frame after a model change: c alternates between two values so
/// every formula, readout and plot is recomputed and redrawn, at 120×40
/// and 240×70.
fn frame(criterion: &mut Criterion) {
    let theme = Theme::new(true, false);
    let mut group = criterion.benchmark_group("frame after a change of c");
    for (width, height) in [(120, 40), (240, 70)] {
        let mut model = model();
        let mut terminal = Terminal::new(TestBackend::new(width, height)).expect("a test terminal");
        let mut texts = model.texts().clone();
        let mut values = ["0.5", "0.6"].iter().cycle();
        group.bench_function(
            BenchmarkId::from_parameter(format!("{width}x{height}")),
            |bencher| {
                bencher.iter(|| {
                    texts.texts[1] = values.next().copied().unwrap_or("0.5").to_string();
                    model.set_texts(texts.clone()).expect("c is valid");
                    draw(&mut terminal, &mut model, &theme);
                    black_box(terminal.backend().buffer().area)
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, keystroke, frame);
criterion_main!(benches);
