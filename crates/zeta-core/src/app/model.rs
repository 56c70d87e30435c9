//! All the workbook's state. The view reads it; only [`super::update`]
//! changes it. Every number shown is computed from it: the current step's
//! ([`StepView`]) once after each change, kept until the next one, so no
//! readout can go stale and no frame evaluates a formula again.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

use crate::draw::accept::GUESSES;
use crate::draw::{self, Key};
use crate::format::number_text;
use crate::lesson::giveaway::Giveaway;
use crate::lesson::{
    Attempt, Grade, Lesson, ParameterSpec, PhysicsScope, PlotKind, Setting, SettingError, Step,
    display_name,
};
use crate::physics::Params;
use crate::ui::plot::kinds::RecordPlot;

use super::editor::LineEditor;
use super::lab::Lab;
use super::mask::{self, Answers, Mask, Place};
use super::step_view::StepView;

/// Why an open exercise keeps a preset back.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Blocked {
    /// The preset uses this goal, which the exercise's answer uses.
    Uses(String),
    /// The preset sets this parameter to a number that shows the answer.
    Sets(String),
}

/// The panel keys go to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    Lesson,
    Params,
    Plot,
}

impl Focus {
    /// The order Tab moves through.
    pub const ALL: [Focus; 3] = [Focus::Lesson, Focus::Params, Focus::Plot];

    /// The next (`+1`) or previous (`-1`) panel, wrapping around.
    pub fn cycle(self, by: isize) -> Focus {
        let index = Focus::ALL.iter().position(|&f| f == self).unwrap_or(0);
        Focus::ALL[cycled(index, by, Focus::ALL.len())]
    }
}

/// `index + by`, wrapped into `0..len` (`len > 0`).
pub fn cycled(index: usize, by: isize, len: usize) -> usize {
    let len = len as isize;
    ((index as isize + by) % len + len) as usize % len as usize
}

/// The parameter selected when a lesson opens: the damping (`c` or `c1`),
/// which most lessons are about, else the first.
fn default_selection(lesson: &Lesson) -> usize {
    let parameters = lesson.inputs.parameters();
    ["c", "c1"]
        .iter()
        .find_map(|name| parameters.iter().position(|p| p.name == *name))
        .unwrap_or(0)
}

/// `lesson-id/exercise-id`: the key of a step's exercise in the progress,
/// so retitling or moving the step keeps it; `lesson-id/step title` for an
/// exercise without an id (and for every exercise in older progress files).
fn exercise_key(lesson: &Lesson, step: &Step) -> String {
    match step.exercise.as_ref().and_then(|e| e.id.as_ref()) {
        Some(id) => format!("{}/{id}", lesson.id),
        None => title_key(lesson, step),
    }
}

/// `lesson-id/step title`: how progress files kept exercises before ids.
fn title_key(lesson: &Lesson, step: &Step) -> String {
    format!("{}/{}", lesson.id, step.title)
}

/// The current key of the exercise an old key (`lesson-id/step title`)
/// names in `lessons`, or the key itself when it names none (a lesson not
/// loaded now keeps its marks).
fn current_key(lessons: &[Lesson], key: String) -> String {
    lessons
        .iter()
        .flat_map(|lesson| lesson.steps.iter().map(move |step| (lesson, step)))
        .find(|(lesson, step)| step.exercise.is_some() && title_key(lesson, step) == key)
        .map_or(key, |(lesson, step)| exercise_key(lesson, step))
}

/// What is being typed into.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EditTarget {
    /// Parameter N of the lesson.
    Param(usize),
    /// The answer to the step's exercise.
    Answer,
}

/// A text field with focus.
#[derive(Debug, Clone, PartialEq)]
pub struct Editing {
    pub target: EditTarget,
    pub editor: LineEditor,
    /// Why the last commit was refused; the text stays for the student to fix.
    pub error: Option<String>,
}

/// What the screen is doing besides showing the lesson.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Browse,
    Editing(Editing),
    Help,
    /// The lesson list, with the row selected.
    LessonList {
        selected: usize,
    },
}

/// The verdict on the last answer to the current step's exercise.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AnswerFeedback {
    pub answer: String,
    pub grade: Grade,
}

/// The workbook.
#[derive(Debug, Clone)]
pub struct Model {
    lessons: Vec<Lesson>,
    lesson: usize,
    step: usize,
    /// The committed parameter texts, resolved: their values and what the
    /// physics says of them, replaced as a whole, so never stale.
    setting: Setting,
    /// The selected parameter (index into the lesson's parameters).
    pub selected: usize,
    pub focus: Focus,
    /// Whether one panel has the whole body (see [`Model::zoomed_pane`]).
    pub zoomed: bool,
    /// What the plot pane shows.
    pub plot: PlotKind,
    /// Lines scrolled off the top of the lesson pane.
    pub scroll: usize,
    /// The most the lesson pane can scroll, as the view last measured it.
    pub scroll_limit: usize,
    /// Keep the lesson pane scrolled to its end (where the exercise is),
    /// as it grows: set by answering, hints and reveals; cleared by scrolling.
    pub follow_end: bool,
    /// Lines of the help scrolled off its top, and the most it can scroll.
    pub help_scroll: usize,
    pub help_scroll_limit: usize,
    pub mode: Mode,
    attempts: BTreeMap<String, Attempt>,
    solved: BTreeSet<String>,
    /// The exercises whose answer was revealed, by key (kept in progress).
    revealed: BTreeSet<String>,
    feedback: Option<AnswerFeedback>,
    /// A one-line message for the student (a preset applied, a refused nudge…).
    pub notice: Option<String>,
    /// The clock of the animation plot.
    pub animation: Animation,
    /// Where `e` writes the plot's SVG and CSV (`--export-dir`; the current folder).
    pub export_dir: PathBuf,
    pub quit: bool,
    /// The cursor and picks on the lesson's record, if it has one.
    lab: Option<Lab>,
    /// The lessons as written, drawn again for the practice key.
    written: Arc<Vec<Lesson>>,
    /// Whose numbers the lessons show, when they are drawn.
    numbers: Option<Numbers>,
    /// What masking works out once: every lesson's answers at its starting
    /// values, the formulas that state formula answers.
    answers: Arc<Answers>,
    /// Whether the footer has said once what a `?` stands for.
    pub mask_explained: bool,
    /// The current step's view, worked out at its first read after a
    /// change of the lesson, the step, the parameters or what is solved
    /// or revealed (each of which empties it).
    view: OnceLock<StepView>,
}

/// Whose numbers the lessons show: the key they are drawn with, and the
/// practice sets drawn since (by lesson id; none is the student's own set).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Numbers {
    pub key: Key,
    pub rounds: BTreeMap<String, u32>,
    /// An assignment's numbers, which the practice key does not change.
    pub fixed: bool,
}

impl Numbers {
    /// The practice set lesson `id` shows (0: the student's own).
    pub fn round(&self, id: &str) -> u32 {
        self.rounds.get(id).copied().unwrap_or(0)
    }
}

/// The animation plot's clock: simulated time, whether it runs, how fast.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Animation {
    /// Simulated time shown, s.
    pub time: f64,
    pub playing: bool,
    /// Simulated seconds per real second.
    pub speed: f64,
}

impl Animation {
    /// Paused at t = 0, at real time.
    pub const START: Animation = Animation {
        time: 0.0,
        playing: false,
        speed: 1.0,
    };
    /// The slowest and fastest speeds offered.
    pub const SPEEDS: (f64, f64) = (1.0 / 16.0, 16.0);
    /// Simulated time one frame step moves, at speed 1, s.
    pub const FRAME: f64 = 1.0 / 25.0;
}

impl Model {
    /// The workbook at the first step of the first lesson; `None` without lessons.
    pub fn new(lessons: Vec<Lesson>) -> Option<Model> {
        let lessons_written = lessons.clone();
        let first = lessons.first()?;
        let setting = first.start.clone();
        let plot = first.steps.first()?.plot;
        let lab = setting.measured().cloned().map(Lab::new);
        let answers = Arc::new(Answers::new(&lessons));
        Some(Model {
            selected: default_selection(first),
            setting,
            lessons,
            lesson: 0,
            step: 0,
            focus: Focus::Lesson,
            zoomed: false,
            plot,
            scroll: 0,
            scroll_limit: 0,
            follow_end: false,
            help_scroll: 0,
            help_scroll_limit: 0,
            mode: Mode::Browse,
            attempts: BTreeMap::new(),
            solved: BTreeSet::new(),
            revealed: BTreeSet::new(),
            feedback: None,
            notice: None,
            animation: Animation::START,
            export_dir: PathBuf::from("."),
            quit: false,
            lab,
            written: Arc::new(lessons_written),
            numbers: None,
            answers,
            mask_explained: false,
            view: OnceLock::new(),
        })
    }

    pub fn lessons(&self) -> &[Lesson] {
        &self.lessons
    }

    pub fn lesson_index(&self) -> usize {
        self.lesson
    }

    pub fn step_index(&self) -> usize {
        self.step
    }

    pub fn lesson(&self) -> &Lesson {
        &self.lessons[self.lesson]
    }

    pub fn step(&self) -> &Step {
        &self.lesson().steps[self.step]
    }

    /// The lesson's parameters (name, unit, meaning) in panel order.
    pub fn parameters(&self) -> &[ParameterSpec] {
        self.lesson().inputs.parameters()
    }

    /// The committed parameter texts (numbers or expressions), one per parameter.
    pub fn texts(&self) -> &[String] {
        self.setting.source_texts()
    }

    /// The equivalent system of the committed texts: always a valid system.
    pub fn params(&self) -> &Params {
        self.setting.params()
    }

    /// Everything the physics layer says about the current parameters.
    pub fn physics(&self) -> &PhysicsScope {
        self.setting.physics()
    }

    /// The current parameters as the lesson engine evaluates them.
    pub fn setting(&self) -> &Setting {
        &self.setting
    }

    /// Replaces the parameter texts if they resolve to a valid system;
    /// otherwise nothing changes and the error names the parameter.
    pub fn set_texts(&mut self, texts: Vec<String>) -> Result<(), SettingError> {
        let setting = self
            .lesson()
            .inputs
            .resolve_after(&texts, Some(&self.setting))?;
        self.set_setting(setting);
        Ok(())
    }

    /// Replaces the setting (already resolved); the lab follows its record.
    pub(super) fn set_setting(&mut self, setting: Setting) {
        self.setting = setting;
        self.changed();
        if let (Some(lab), Some(measured)) = (&mut self.lab, self.setting.measured()) {
            lab.follow(measured);
        }
    }

    /// Back to the lesson's own starting parameters.
    pub fn reset_params(&mut self) {
        self.set_setting(self.lesson().start.clone());
    }

    /// Goes to step `step` of lesson `lesson` (both clamped); a new lesson
    /// starts from its own parameters.
    pub fn open(&mut self, lesson: usize, step: usize) {
        let lesson = lesson.min(self.lessons.len() - 1);
        if lesson != self.lesson {
            self.lesson = lesson;
            self.reset_params();
            self.lab = self.setting.measured().cloned().map(Lab::new);
            self.selected = default_selection(self.lesson());
        }
        self.step = step.min(self.lesson().steps.len() - 1);
        self.changed();
        self.plot = self.step().plot;
        self.scroll = 0;
        self.follow_end = false;
        self.feedback = None;
        self.animation = Animation::START;
    }

    /// Whose numbers the lessons show; `None` for the lessons' own.
    pub fn numbers(&self) -> Option<&Numbers> {
        self.numbers.as_ref()
    }

    /// Every lesson drawn for `key` (a lesson that cannot be drawn keeps
    /// its own numbers: the ids of those are returned); the current lesson
    /// starts again from its new values.
    pub(super) fn draw_for(&mut self, key: Key, fixed: bool) -> Vec<String> {
        let mut undrawn = Vec::new();
        for (lesson, written) in self.lessons.iter_mut().zip(self.written.iter()) {
            match draw::draw(written, &key, 0) {
                Ok(drawn) => *lesson = drawn,
                Err(_) => {
                    *lesson = written.clone();
                    undrawn.push(written.id.clone());
                }
            }
        }
        self.numbers = Some(Numbers {
            key,
            rounds: BTreeMap::new(),
            fixed,
        });
        self.restart_lesson();
        undrawn
    }

    /// The current lesson drawn again, a fresh practice set; what was
    /// solved stays solved. The error says why not (an assignment's numbers
    /// are fixed; a lesson without `[vary]` has one set).
    pub(super) fn redraw(&mut self) -> Result<u32, String> {
        let numbers = self.numbers.get_or_insert_with(|| Numbers {
            key: Key::practice(""),
            rounds: BTreeMap::new(),
            fixed: false,
        });
        if numbers.fixed {
            return Err(
                "your numbers are the assignment's: they are the ones graded, so they stay"
                    .to_string(),
            );
        }
        let written = &self.written[self.lesson];
        if written.vary.is_none() {
            return Err("this lesson has one set of numbers (it declares no [vary])".to_string());
        }
        let round = numbers.round(&written.id) + 1;
        let drawn = draw::draw(written, &numbers.key, round).map_err(|e| e.to_string())?;
        numbers.rounds.insert(written.id.clone(), round);
        self.lessons[self.lesson] = drawn;
        self.restart_lesson();
        Ok(round)
    }

    /// The current lesson from its starting values again, at the same step;
    /// what masking works out once follows the lessons' new numbers.
    fn restart_lesson(&mut self) {
        self.answers = Arc::new(Answers::new(&self.lessons));
        self.reset_params();
        self.lab = self.setting.measured().cloned().map(Lab::new);
        self.feedback = None;
        self.changed();
    }

    /// What the frame shows of the current step ([`StepView`]), worked
    /// out once after each change.
    pub fn view(&self) -> &StepView {
        self.view.get_or_init(|| StepView::new(self))
    }

    /// Something the view is worked out from changed: the next read works
    /// it out again.
    fn changed(&mut self) {
        self.view.take();
    }

    /// The cursor and picks on the lesson's record; `None` without one.
    pub fn lab(&self) -> Option<&Lab> {
        self.lab.as_ref()
    }

    pub(super) fn lab_mut(&mut self) -> Option<&mut Lab> {
        self.lab.as_mut()
    }

    /// What the record plot draws: the record, the cursor and the picks.
    pub fn record_plot(&self) -> Option<RecordPlot<'_>> {
        self.lab.as_ref().map(|lab| RecordPlot {
            record: lab.record(),
            trace: lab.trace(),
            rest: lab.rest(),
            cursor: lab.cursor(),
            picks: lab.picks(),
        })
    }

    /// The animation's simulated time, s.
    pub fn animation_time(&self) -> f64 {
        self.animation.time
    }

    /// The key progress keeps an exercise by: lesson id and exercise id,
    /// so reordering or retitling steps never mixes them up.
    pub fn exercise_key(&self) -> String {
        exercise_key(self.lesson(), self.step())
    }

    /// The student's attempt at the current step's exercise (revealed
    /// when its answer was revealed, in this session or an earlier one).
    pub fn attempt(&self) -> Attempt {
        let key = self.exercise_key();
        let mut attempt = self.attempts.get(&key).copied().unwrap_or_default();
        if self.revealed.contains(&key) {
            attempt.reveal();
        }
        attempt
    }

    /// Gives up on the current step's exercise: its answer is shown, and
    /// a right answer typed afterwards no longer solves it.
    pub(super) fn reveal(&mut self) {
        let key = self.exercise_key();
        self.revealed.insert(key);
        self.changed();
    }

    pub(super) fn attempt_mut(&mut self) -> &mut Attempt {
        self.changed();
        let key = self.exercise_key();
        self.attempts.entry(key).or_default()
    }

    /// Whether `step`'s exercise is open: it has one, never answered
    /// right and not revealed.
    fn is_open(&self, step: &Step) -> bool {
        self.is_open_in(self.lesson(), step)
    }

    /// Whether the exercise of `step` of `lesson` is open.
    fn is_open_in(&self, lesson: &Lesson, step: &Step) -> bool {
        let key = exercise_key(lesson, step);
        step.exercise.is_some() && !self.solved.contains(&key) && !self.revealed.contains(&key)
    }

    /// What the frame must not show while exercises are open (see
    /// [`mask`](super::mask)): every open value exercise's answer of this
    /// lesson, at any step, at the current parameters in its own step's
    /// scope, and the value of every goal it uses; those of the lessons
    /// with the same parameters at their starting values; and the formulas
    /// of this step that state an open formula exercise's answer. Worked
    /// out with the [`view`](Model::view), once after each change.
    pub fn mask(&self) -> &Mask {
        &self.view().mask
    }

    /// Works out [`Model::mask`]; `answer_here` is the current step's
    /// value answer at the live parameters, where it has one (the view has
    /// evaluated it already). An answer at the lesson's starting values is
    /// the one [`Answers`] worked out when the workbook opened.
    pub(super) fn build_mask(&self, answer_here: Option<f64>) -> Mask {
        let mut mask = Mask::default();
        let here = self.lesson;
        for (s, step) in self.lesson().steps.iter().enumerate() {
            let Some(exercise) = step.exercise.as_ref().filter(|e| !e.formula) else {
                continue;
            };
            if !self.is_open(step) {
                continue;
            }
            let source = mask.source(Place {
                lesson: here,
                step: s,
            });
            let used = exercise.answer.variables();
            let goals: Vec<_> = self
                .setting
                .goals()
                .iter()
                .filter(|g| used.contains(&g.name))
                .collect();
            let expected = if exercise.at_start {
                self.answers
                    .at_start(here)
                    .find_map(|(step, value, _)| (step == s).then_some(value))
            } else if s == self.step {
                answer_here
            } else {
                exercise
                    .expected(&step.scope(self.graded_setting(step)))
                    .ok()
            };
            let values = expected
                .into_iter()
                .chain(goals.iter().filter_map(|g| g.value.as_ref().ok().copied()))
                .collect();
            mask.giveaway
                .extend(Giveaway::for_source(values, exercise.tolerance, source));
            for goal in goals {
                if mask.hides_goal(&goal.name).is_none() {
                    mask.goals.push((goal.name.clone(), source));
                }
            }
        }
        let answers = Arc::clone(&self.answers);
        for (formula, e) in answers.stated_at(here, self.step) {
            if self.is_open(&self.lesson().steps[e]) {
                let source = mask.source(Place {
                    lesson: here,
                    step: e,
                });
                mask.formulas.push((formula, source));
            }
        }
        for &other in answers.kin(here) {
            let lesson = &self.lessons[other];
            for (s, value, tolerance) in answers.at_start(other) {
                if self.is_open_in(lesson, &lesson.steps[s]) {
                    let source = mask.source(Place {
                        lesson: other,
                        step: s,
                    });
                    mask.giveaway
                        .extend(Giveaway::for_source(vec![value], tolerance, source));
                }
            }
        }
        mask
    }

    /// The hidden values of [`Model::mask`], if any.
    pub fn giveaway(&self) -> Option<Giveaway> {
        Some(self.mask().giveaway.clone()).filter(|g| !g.is_empty())
    }

    /// The one line that says why `place`'s exercise hides something here
    /// ([`mask::why_hidden`]).
    pub fn why_hidden(&self, place: Place) -> String {
        mask::why_hidden(&self.lessons, self.lesson, place)
    }

    /// The steps whose open exercise keeps preset `index` of the step
    /// back, and why: the preset would put that exercise's answer in the
    /// parameter panel, because it uses a goal the answer uses
    /// ([`Blocked::Uses`]) or sets a parameter to a number that shows the
    /// answer ([`Blocked::Sets`]).
    pub fn preset_blockers(&self, index: usize) -> Vec<(usize, Blocked)> {
        let Some(preset) = self.step().presets.get(index) else {
            return Vec::new();
        };
        let uses = preset.uses();
        let mut blockers: Vec<(usize, Blocked)> = Vec::new();
        for (s, step) in self.lesson().steps.iter().enumerate() {
            let Some(exercise) = step.exercise.as_ref().filter(|_| self.is_open(step)) else {
                continue;
            };
            let answer = exercise.answer.variables();
            let goal = self
                .setting
                .goals()
                .iter()
                .find(|g| answer.contains(&g.name) && uses.contains(&g.name));
            if let Some(goal) = goal {
                blockers.push((s, Blocked::Uses(goal.name.clone())));
            }
        }
        let Ok(applied) = preset.apply(&self.lesson().inputs, &self.setting) else {
            return blockers;
        };
        let mask = self.mask();
        for (name, _) in preset.values() {
            let Some(value) = applied.value(name) else {
                continue;
            };
            let mut shown = Vec::new();
            mask.giveaway
                .mask_noting(&number_text(value), &mut |source| shown.push(source));
            for place in shown.into_iter().map(|source| mask.places[source]) {
                let here = place.lesson == self.lesson;
                if here && !blockers.iter().any(|(s, _)| *s == place.step) {
                    blockers.push((place.step, Blocked::Sets(name.clone())));
                }
            }
        }
        blockers
    }

    /// Why preset `index` of the step is not applied now
    /// ([`Model::preset_blockers`]): "preset 2 uses c_design, which step
    /// 7's exercise asks for: solve it or reveal it (R) there first", or
    /// "preset 3 sets c to the number step 7's exercise asks for: …".
    pub fn preset_refusal(&self, index: usize) -> Option<String> {
        let (s, blocked) = self.preset_blockers(index).into_iter().next()?;
        let what = match blocked {
            Blocked::Uses(goal) => format!(
                "uses {}, which step {}'s exercise asks for",
                display_name(&goal),
                s + 1
            ),
            Blocked::Sets(name) => format!(
                "sets {} to the number step {}'s exercise asks for",
                display_name(&name),
                s + 1
            ),
        };
        Some(format!(
            "preset {} {what}: solve it or reveal it (R) there first",
            index + 1
        ))
    }

    /// The answers of lesson `l`'s open value exercises at its starting
    /// values: what its summary in the lesson list must not show.
    pub fn start_giveaway(&self, l: usize) -> Giveaway {
        let mut giveaway = Giveaway::default();
        let Some(lesson) = self.lessons.get(l) else {
            return giveaway;
        };
        for (s, value, tolerance) in self.answers.at_start(l) {
            if self.is_open_in(lesson, &lesson.steps[s]) {
                giveaway.extend(Giveaway::new(vec![value], tolerance));
            }
        }
        giveaway
    }

    /// The lessons that share lesson `l`'s parameters, whose answers at
    /// their starting values are hidden in it too.
    pub fn kin(&self, l: usize) -> &[usize] {
        self.answers.kin(l)
    }

    /// The progress key of the exercise of step `s` of lesson `l`.
    pub fn key_of(&self, l: usize, s: usize) -> String {
        let lesson = &self.lessons[l];
        exercise_key(lesson, &lesson.steps[s])
    }

    /// The parameters `step`'s exercise is graded at: the lesson's
    /// starting ones when its question fixes them, else the live ones.
    pub fn graded_setting(&self, step: &Step) -> &Setting {
        match &step.exercise {
            Some(exercise) if exercise.at_start => &self.lesson().start,
            _ => &self.setting,
        }
    }

    /// The guess the live parameters make the current step's value
    /// exercise: its answer is 0, 1 or −1 here (within its tolerance) but
    /// not that at the lesson's starting parameters (c = 0 for "the new
    /// ζ?", v0 = 0 for "the kinetic share?", c1 = 0 for "the rebound's
    /// fraction?", which is then 1).
    pub fn trivial_answer_here(&self) -> Option<f64> {
        let step = self.step();
        let exercise = step.exercise.as_ref()?;
        if exercise.formula || exercise.at_start {
            return None;
        }
        let at = |setting: &Setting| exercise.expected(&step.scope(setting)).ok();
        let guess = |value: f64| {
            GUESSES
                .into_iter()
                .find(|&g| (value - g).abs() <= exercise.tolerance * g.abs())
        };
        let here = guess(at(&self.setting)?)?;
        let start = at(&self.lesson().start).and_then(guess);
        (start != Some(here)).then_some(here)
    }

    /// The goals the readouts leave out: those the answer of an open
    /// exercise of the lesson uses.
    pub fn hidden_goals(&self) -> Vec<String> {
        self.mask()
            .goals
            .iter()
            .map(|(name, _)| name.clone())
            .collect()
    }

    /// Whether the current step's exercise was ever answered right.
    pub fn is_solved(&self) -> bool {
        self.solved.contains(&self.exercise_key())
    }

    /// The exercises answered right, by key.
    pub fn solved(&self) -> &BTreeSet<String> {
        &self.solved
    }

    pub(super) fn mark_solved(&mut self) {
        let key = self.exercise_key();
        self.solved.insert(key);
        self.changed();
    }

    /// How many of `lesson`'s exercises were answered right.
    pub fn solved_in(&self, lesson: &Lesson) -> usize {
        lesson
            .steps
            .iter()
            .filter(|step| step.exercise.is_some())
            .filter(|step| self.solved.contains(&exercise_key(lesson, step)))
            .count()
    }

    /// The exercises whose answer was revealed, by key.
    pub fn revealed(&self) -> &BTreeSet<String> {
        &self.revealed
    }

    /// Exercises solved before this session (restored from progress);
    /// old keys by step title are mapped to the exercise's id.
    pub fn restore_solved(&mut self, keys: impl IntoIterator<Item = String>) {
        let keys = self.current_keys(keys);
        self.solved.extend(keys);
        self.changed();
    }

    /// Exercises revealed before this session, keyed as [`Model::restore_solved`].
    pub fn restore_revealed(&mut self, keys: impl IntoIterator<Item = String>) {
        let keys = self.current_keys(keys);
        self.revealed.extend(keys);
        self.changed();
    }

    /// `keys` from a progress file, old keys by step title mapped to ids.
    fn current_keys(&self, keys: impl IntoIterator<Item = String>) -> Vec<String> {
        keys.into_iter()
            .map(|key| current_key(&self.lessons, key))
            .collect()
    }

    pub fn feedback(&self) -> Option<&AnswerFeedback> {
        self.feedback.as_ref()
    }

    pub(super) fn set_feedback(&mut self, feedback: Option<AnswerFeedback>) {
        self.feedback = feedback;
    }

    /// The name of the selected parameter.
    pub fn selected_name(&self) -> &str {
        &self.parameters()[self.selected].name
    }

    /// The plots the student can cycle through here: the lesson's, and the
    /// step's own if it is not among them.
    pub fn plots(&self) -> Vec<PlotKind> {
        let mut plots = self.lesson().plots();
        if !plots.contains(&self.step().plot) {
            plots.push(self.step().plot);
        }
        plots
    }

    /// Whether the plot pane shows the animation (its keys work then).
    pub fn is_animating(&self) -> bool {
        self.plot == PlotKind::Animation
    }

    /// The panel that has the whole body when zoomed: the one being typed
    /// into (an answer is typed in the lesson pane), else the focused one.
    pub fn zoomed_pane(&self) -> Option<Focus> {
        let pane = match &self.mode {
            Mode::Editing(editing) => match editing.target {
                EditTarget::Param(_) => Focus::Params,
                EditTarget::Answer => Focus::Lesson,
            },
            _ => self.focus,
        };
        self.zoomed.then_some(pane)
    }

    /// Whether a text field has focus (then `q` types a q).
    pub fn is_editing(&self) -> bool {
        matches!(self.mode, Mode::Editing(_))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::loader;

    fn underdamped() -> Model {
        let mut model = Model::new(loader::load_embedded().unwrap()).unwrap();
        let index = model
            .lessons()
            .iter()
            .position(|l| l.id == "underdamped")
            .unwrap();
        model.open(index, 1);
        model
    }

    #[test]
    fn exercises_are_kept_by_their_id_so_a_retitled_step_keeps_its_mark() {
        let mut model = underdamped();
        assert_eq!(model.exercise_key(), "underdamped/caption-zeta");
        model.mark_solved();
        let mut lessons = model.lessons().to_vec();
        let lesson = lessons.iter_mut().find(|l| l.id == "underdamped").unwrap();
        lesson.steps[1].title = "A new title".to_string();
        let mut retitled = Model::new(lessons).unwrap();
        retitled.restore_solved(model.solved().iter().cloned());
        retitled.open(model.lesson_index(), 1);
        assert!(retitled.is_solved());
    }

    #[test]
    fn old_keys_by_step_title_map_to_the_exercise_and_unknown_keys_are_kept() {
        let mut model = underdamped();
        let old = format!("underdamped/{}", model.step().title);
        model.restore_solved([old, "elsewhere/some step".to_string()]);
        assert!(model.is_solved());
        let keys: Vec<&str> = model.solved().iter().map(String::as_str).collect();
        assert_eq!(keys, ["elsewhere/some step", "underdamped/caption-zeta"]);
    }
}
