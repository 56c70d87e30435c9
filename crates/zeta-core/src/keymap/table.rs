//! The key table: one row per binding, in the order the footer and help
//! list them and the keys are tried. A row is a context, its keys with what
//! they do (a pair, such as next and previous, is two entries), the help's
//! description and the footer's word with its rank (lowest first; see
//! [`super::ESSENTIALS`]). Keys are written as [`super::keys`] reads them,
//! separated by spaces; `1-9` is a range, and a key in parentheses works
//! but is left out of the label that help and footer show.

use super::Context::{self, *};
use crate::app::Action::{self, *};
use crate::app::Focus;
use crate::app::action::EditorAction as Edit;
use crate::app::lab::CursorMove::{Samples, Turning};

/// What a row's keys do: an action, or for a range the action for the
/// key's place in it (`1` → `Preset(0)`).
pub enum Does {
    Act(Action),
    Each(fn(usize) -> Action),
}
use Does::*;

/// One row: where it works, its keys with what they do, the help's words
/// and the footer's word with its rank.
pub struct Row(
    pub Context,
    pub &'static [(&'static str, Does)],
    pub &'static str,
    pub Option<(&'static str, usize)>,
);

#[rustfmt::skip]
pub static ROWS: &[Row] = &[
    Row(Always, &[("<c-c>", Act(Quit))], "quit at once", None),
    Row(Editing, &[("<enter>", Act(Commit))], "commit the text (an error keeps it for you to fix)", Some(("commit", 1))),
    Row(Editing, &[("<esc>", Act(Back))], "cancel: the last good value stays", Some(("cancel", 2))),
    Row(Editing, &[("<left>", Act(Editor(Edit::Left))), ("<right>", Act(Editor(Edit::Right)))], "move the cursor", Some(("move", 21))),
    Row(Editing, &[("<home> (<c-a>)", Act(Editor(Edit::Home))), ("<end> (<c-e>)", Act(Editor(Edit::End)))], "to the start or the end", None),
    Row(Editing, &[("<bksp>", Act(Editor(Edit::Backspace))), ("<del>", Act(Editor(Edit::Delete)))], "delete before or after the cursor", None),
    Row(Editing, &[("<c-u>", Act(Editor(Edit::Clear)))], "clear the text", Some(("clear", 20))),
    Row(Help, &[("<esc> ? (q)", Act(ToggleHelp))], "close the help", Some(("close help", 3))),
    Row(Help, &[("<up> (k)", Act(Scroll(-1))), ("<down> (j)", Act(Scroll(1))), ("(<pgup>)", Act(Scroll(-10))), ("(<pgdn>) (<space>)", Act(Scroll(10)))], "scroll the help", Some(("scroll", 8))),
    Row(LessonList, &[("<up> (k)", Act(ListMove(-1))), ("<down> (j)", Act(ListMove(1)))], "choose a lesson", Some(("choose", 13))),
    Row(LessonList, &[("<enter>", Act(ListOpen))], "open the lesson", Some(("open", 5))),
    Row(LessonList, &[("<esc> (L)", Act(Back))], "close the list", Some(("close", 4))),
    Row(Animation, &[("<space>", Act(TogglePlay))], "play or pause the animation", Some(("play/pause", 12))),
    Row(Animation, &[(".", Act(StepFrame(1))), (",", Act(StepFrame(-1)))], "one frame forward or back (pauses)", Some(("frame", 24))),
    Row(Animation, &[("f", Act(Speed(2.0))), ("s", Act(Speed(0.5)))], "the animation faster or slower", Some(("speed", 25))),
    Row(Focused(Focus::Lesson), &[("<right> l", Act(NextStep)), ("<left> h", Act(PrevStep))], "previous or next step", Some(("step", 7))),
    Row(Focused(Focus::Lesson), &[("<up> k", Act(Scroll(-1))), ("<down> j", Act(Scroll(1)))], "scroll the lesson", Some(("scroll", 8))),
    Row(Focused(Focus::Lesson), &[("<pgup>", Act(Scroll(-10))), ("<pgdn> (<space>)", Act(Scroll(10)))], "scroll by a page", None),
    Row(Focused(Focus::Params), &[("<up> k", Act(SelectParam(-1))), ("<down> j", Act(SelectParam(1)))], "select a parameter", Some(("select", 9))),
    Row(Focused(Focus::Params), &[("<enter>", Act(EditParam))], "type a value or an expression (e.g. 2*sqrt(k*m))", Some(("edit", 10))),
    Row(Focused(Focus::Params), &[("<right> + (=)", Act(Nudge(0.01))), ("<left> -", Act(Nudge(-0.01))), ("(<s-right>) (<gt>)", Act(Nudge(0.1))), ("(<s-left>) (<lt>)", Act(Nudge(-0.1)))], "nudge the value by 1 % (with Shift: 10 %)", Some(("nudge", 11))),
    Row(Focused(Focus::Params), &[("r", Act(ResetParams))], "reset the parameters to the lesson's values", Some(("reset", 22))),
    // Before the plot pane's ←→: on the record they move the cursor.
    Row(Record, &[("<right> l", Act(MoveCursor(Samples(1)))), ("<left> h", Act(MoveCursor(Samples(-1))))], "move the cursor one sample along the record", Some(("cursor", 12))),
    Row(Record, &[("<s-right>", Act(MoveCursor(Samples(10)))), ("<s-left>", Act(MoveCursor(Samples(-10))))], "move the cursor ten samples", None),
    Row(Record, &[("<pgdn> ]", Act(MoveCursor(Turning(1)))), ("<pgup> [", Act(MoveCursor(Turning(-1))))], "move the cursor to the next or previous peak or trough", None),
    Row(Record, &[("<space> m", Act(TogglePick))], "pick the peak under the cursor, or unpick it", Some(("pick", 12))),
    Row(Focused(Focus::Plot), &[("<right> (l)", Act(CyclePlot(1))), ("<left> (h)", Act(CyclePlot(-1)))], "the next or previous plot", Some(("plot", 18))),
    Row(Browse, &[("n", Act(NextStep)), ("p", Act(PrevStep))], "next or previous step", Some(("step", 7))),
    Row(Browse, &[("] (N)", Act(NextLesson)), ("[ (P)", Act(PrevLesson))], "previous or next lesson", None),
    Row(Browse, &[("L", Act(OpenLessonList))], "the list of lessons", Some(("lessons", 23))),
    Row(Browse, &[("1-9", Each(Preset))], "apply one of the step's presets", Some(("preset", 19))),
    Row(Browse, &[("a", Act(StartAnswer))], "answer the step's exercise", Some(("answer", 15))),
    Row(Browse, &[("t", Act(Hint))], "a tip: the exercise's next hint", Some(("hint", 14))),
    Row(Browse, &[("R", Act(Reveal))], "reveal the exercise's answer", None),
    // The plot's tab strip shows `g:` too.
    Row(Browse, &[("g", Act(CyclePlot(1))), ("(G)", Act(CyclePlot(-1)))], "the next plot (G: the previous)", Some(("plot", 18))),
    Row(Browse, &[("e", Act(Export))], "export the plot as an SVG and a CSV", Some(("export", 26))),
    Row(Browse, &[("d", Act(Redraw))], "new numbers for this lesson, to practise (solved stays solved)", Some(("new numbers", 27))),
    Row(Browse, &[("<tab>", Act(FocusNext)), ("(<backtab>)", Act(FocusPrev))], "move focus: lesson, parameters, plot (Shift-Tab: back)", Some(("focus", 16))),
    Row(Browse, &[("z", Act(ToggleZoom))], "zoom: the focused panel gets the whole screen, and back", Some(("zoom", 17))),
    Row(Browse, &[("<esc>", Act(Back))], "back to the lesson pane", None),
    Row(Browse, &[("?", Act(ToggleHelp))], "this help", Some(("help", 6))),
    Row(Browse, &[("q", Act(Quit))], "quit (your place is saved)", Some(("quit", 0))),
];
