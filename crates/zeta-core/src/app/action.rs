//! What the student means by a key: intents, with no terminal types in them.

pub use super::editor::EditorAction;

/// One intent; [`super::update`] is the only place that acts on it.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    NextStep,
    PrevStep,
    NextLesson,
    PrevLesson,
    /// Open the list of lessons to jump to.
    OpenLessonList,
    /// Move the selection in the lesson list.
    ListMove(isize),
    /// Open the lesson selected in the list.
    ListOpen,
    FocusNext,
    FocusPrev,
    /// Show the next (or previous) plot.
    CyclePlot(isize),
    /// Show this plot (a click on its tab).
    ShowPlot(crate::lesson::PlotKind),
    /// Go to step N (0-based) of the lesson (a click on its marker).
    GoToStep(usize),
    /// Focus this panel (a click in it).
    FocusOn(super::Focus),
    /// Focus the parameters and select parameter N (a click on its row).
    PickParam(usize),
    /// Open lesson N of the list (a click on its row).
    OpenLesson(usize),
    /// Give the focused panel the whole body, or share it again.
    ToggleZoom,
    /// Write what the plot pane shows as an SVG and a CSV into the export folder.
    Export,
    ToggleHelp,
    /// Close what is open (help, list, editor); at the top, focus the lesson.
    Back,
    /// Quit: `q` when no text field has focus, Ctrl-C anywhere.
    Quit,
    /// Move the parameter selection.
    SelectParam(isize),
    /// Scroll the lesson pane by lines.
    Scroll(isize),
    /// Start editing the selected parameter.
    EditParam,
    /// Change the selected parameter by this fraction of its size (±0.01, ±0.1).
    Nudge(f64),
    /// Back to the lesson's parameters.
    ResetParams,
    /// Apply preset N (0-based) of the current step.
    Preset(usize),
    /// Start typing an answer to the step's exercise.
    StartAnswer,
    /// Show the exercise's next hint.
    Hint,
    /// Show the exercise's answer.
    Reveal,
    /// Edit the text being typed.
    Editor(EditorAction),
    /// Commit the text being typed.
    Commit,
    /// The view's limit of lesson scrolling, after a redraw.
    ScrollLimit(usize),
    /// Play or pause the animation.
    TogglePlay,
    /// Pause and move the animation by this many frames.
    StepFrame(isize),
    /// Multiply the animation's speed by this factor.
    Speed(f64),
    /// Real seconds have passed while the animation plays.
    Tick(f64),
    /// Go to step `step` (0-based) of lesson `lesson`, both clamped, with
    /// the lesson's own parameters: a place restored from progress or asked
    /// for on the command line.
    OpenAt {
        lesson: usize,
        step: usize,
    },
    /// Replace the parameter texts (one per parameter, in the panel's
    /// order); texts that give no system change nothing, and the notice
    /// says why.
    SetTexts(Vec<String>),
    /// Count these exercises solved (keys restored from the progress file).
    RestoreSolved(Vec<String>),
    /// Mark these exercises (progress keys) revealed, as restored from progress.
    RestoreRevealed(Vec<String>),
    /// Say this on the notice line (what the progress file's autosave found).
    Notice(String),
    /// Write exports into this folder from now on (`--export-dir`).
    ExportTo(std::path::PathBuf),
    /// The front end wrote an export into `dir` ([`super::Effect::Export`]):
    /// the paths written, or why not.
    Exported {
        dir: std::path::PathBuf,
        outcome: Result<Vec<std::path::PathBuf>, String>,
    },
    /// Move the cursor along the lesson's record.
    MoveCursor(super::lab::CursorMove),
    /// Pick the peak under the record's cursor, or unpick it.
    TogglePick,
    /// Draw every lesson's numbers for this key (`zeta --student ID`).
    DrawFor(crate::draw::Key),
    /// Draw every lesson's numbers for an assignment's key: the student's
    /// own, which the fresh-numbers key does not change.
    DrawAssignment(crate::draw::Key),
    /// Draw a fresh practice set of numbers for the current lesson.
    Redraw,
    /// The view has said once what a `?` stands for (the first frame that
    /// masked something): it is not said again.
    MaskExplained,
}
