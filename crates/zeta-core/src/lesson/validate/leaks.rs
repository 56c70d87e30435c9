//! The third pass (at [`Depth::Full`](super::Depth::Full)): texts that give
//! an exercise's answer away. For each exercise, at the starting
//! parameters and with each preset of its step:
//!
//! - its hints, its mistakes' messages and the lesson's summary must not
//!   show its answer as a number ([`Giveaway`]: the masking's rule; a
//!   formula exercise has no number to show);
//! - no piece of any text of the lesson — the summary, every step's prose,
//!   formula notes, preset names and target labels, every exercise's hints
//!   and messages, the other exercises' questions and explanations — may
//!   be typed as the answer and graded right (`2·π/19.843`, `ln(50)/δ`,
//!   `ωd/√(1 − ζ²)`): a student could copy it. A piece is a run of up to
//!   [`WORDS`] words between `=`, `:`, `;`, `,` and the ends of sentences;
//!   a plain number is left to the number rule above (on screen it is
//!   masked).
//!
//! Each problem is reported where the piece is written, at its line and
//! column (the start of the text when it cannot be found as written).

use crate::expr::{Expr, Token, builtin_constant, is_builtin_function};

use super::super::Lesson;
use super::super::giveaway::Giveaway;
use super::super::schema::LessonFile;
use super::super::setting::Setting;
use super::Checker;

/// The most words a piece that could be typed as an answer has.
const WORDS: usize = 8;

/// A text of the lesson and where to look for it in the file.
struct Text<'a> {
    /// "the summary", "a hint", "the prose of step 3", …
    what: String,
    text: &'a str,
    /// Where the search for it in the file starts (its table's header).
    from: usize,
    /// Whose text it is: the exercise (step index) it belongs to, if any.
    exercise: Option<usize>,
    /// Whether it is shown while the exercise is open at the screen's
    /// level of the masking's number rule: hints, messages and the summary
    /// must not show the answer as a number either.
    numbers: bool,
}

/// A piece that parses as an expression: its text and the expression.
struct Piece<'a> {
    text: String,
    expr: Expr,
    of: &'a Text<'a>,
}

impl Checker<'_> {
    /// Reports the texts of `lesson` that give an exercise's answer away.
    pub(super) fn leaks(&mut self, lesson: &Lesson, file: &LessonFile) {
        let texts = texts(lesson, file);
        let names: Vec<&str> = lesson
            .steps
            .iter()
            .filter_map(|step| step.exercise.as_ref())
            .flat_map(|exercise| exercise.given.iter().map(String::as_str))
            .collect();
        let pieces: Vec<Piece> = texts
            .iter()
            .flat_map(|text| {
                let names = &names;
                pieces(text.text, names)
                    .into_iter()
                    .filter_map(move |piece| {
                        Some(Piece {
                            expr: Expr::parse(&piece).ok()?,
                            text: piece,
                            of: text,
                        })
                    })
            })
            .collect();
        for (s, step) in lesson.steps.iter().enumerate() {
            let Some(exercise) = &step.exercise else {
                continue;
            };
            let id = exercise.id.as_deref().unwrap_or(&step.title);
            let mut reported: Vec<(usize, String)> = Vec::new();
            for (said, setting) in setups(lesson, s) {
                let setting = if exercise.at_start {
                    &lesson.start
                } else {
                    &setting
                };
                let scope = step.scope(setting);
                let expected = exercise.expected(&scope).ok();
                let giveaway = expected
                    .filter(|_| !exercise.formula)
                    .map(|value| Giveaway::new(vec![value], exercise.tolerance));
                for text in texts.iter().filter(|t| t.numbers && shown_with(t, s)) {
                    let Some(column) = giveaway.as_ref().and_then(|g| g.find(text.text)) else {
                        continue;
                    };
                    let number: String = text
                        .text
                        .chars()
                        .skip(column)
                        .take_while(|c| !c.is_whitespace())
                        .collect();
                    let number = number.trim_end_matches(['.', ',', ';', ':', ')']);
                    if self.first_report(&mut reported, text.from, number) {
                        let at = self.find(text, number);
                        self.at(
                            at,
                            format!(
                                "{} shows the answer of exercise '{id}' {said}: {number}",
                                text.what
                            ),
                        );
                    }
                }
                // Its own question and explanation may say what they like;
                // a plain number is the number rule's (and masked on screen).
                let read = pieces
                    .iter()
                    .filter(|p| (p.of.exercise != Some(s) || p.of.numbers) && !is_number(&p.expr));
                for piece in read {
                    if !exercise.answered_by(&piece.expr, &scope) {
                        continue;
                    }
                    if self.first_report(&mut reported, piece.of.from, &piece.text) {
                        let at = self.find(piece.of, &piece.text);
                        self.at(
                            at,
                            format!(
                                "{} gives the answer of exercise '{id}' away {said}: '{}', typed, is graded right",
                                piece.of.what, piece.text
                            ),
                        );
                    }
                }
            }
        }
    }

    /// Whether (`from`, `piece`) is reported for the first time for this exercise.
    fn first_report(&self, reported: &mut Vec<(usize, String)>, from: usize, piece: &str) -> bool {
        let key = (from, piece.to_string());
        if reported.contains(&key) {
            return false;
        }
        reported.push(key);
        true
    }

    /// The byte offset of `piece` of `text` in the file: its first
    /// occurrence after the text's table, else the table's header.
    fn find(&self, text: &Text, piece: &str) -> usize {
        let file = &self.source.text;
        let from = text.from.min(file.len());
        file[from..].find(piece).map_or(from, |at| from + at)
    }
}

/// Whether `text` is shown while the exercise of step `s` is open on its
/// own step: its hints and messages, and the summary.
fn shown_with(text: &Text, s: usize) -> bool {
    text.exercise.is_none_or(|e| e == s)
}

/// The starting parameters and each preset of step `s` applied to them,
/// with how each is said.
fn setups(lesson: &Lesson, s: usize) -> Vec<(String, Setting)> {
    let presets = lesson.steps[s].presets.iter().filter_map(|preset| {
        let setting = preset.apply(&lesson.inputs, &lesson.start).ok()?;
        Some((format!("with preset '{}'", preset.name), setting))
    });
    std::iter::once((
        "at the starting parameters".to_string(),
        lesson.start.clone(),
    ))
    .chain(presets)
    .collect()
}

/// Every text of `lesson` a student reads, with where it is in `file`.
fn texts<'a>(lesson: &'a Lesson, file: &LessonFile) -> Vec<Text<'a>> {
    let mut texts = vec![Text {
        what: "the summary".to_string(),
        text: &lesson.summary,
        from: 0,
        exercise: None,
        numbers: true,
    }];
    let headers: Vec<usize> = file
        .steps
        .get_ref()
        .iter()
        .map(|s| s.span().start)
        .collect();
    for (s, step) in lesson.steps.iter().enumerate() {
        let from = headers.get(s).copied().unwrap_or(0);
        let of_step = |what: &str, text: &'a str| Text {
            what: format!("{what} of step {}", s + 1),
            text,
            from,
            exercise: None,
            numbers: false,
        };
        texts.push(of_step("the prose", &step.text));
        texts.push(of_step("the prose", &step.after));
        for formula in &step.formulas {
            texts.push(of_step("a formula's note", &formula.note));
        }
        for preset in &step.presets {
            texts.push(of_step("a preset's name", &preset.name));
        }
        for target in &step.targets {
            texts.push(of_step("a target's label", &target.label));
        }
        let Some(exercise) = &step.exercise else {
            continue;
        };
        let own = |what: &str, text: &'a str, numbers: bool| Text {
            what: format!("{what} of step {}", s + 1),
            text,
            from,
            exercise: Some(s),
            numbers,
        };
        texts.push(own("the question", &exercise.question, false));
        texts.push(own("the explanation", &exercise.explanation, false));
        for hint in &exercise.hints {
            texts.push(own("a hint", hint, true));
        }
        for mistake in &exercise.mistakes {
            texts.push(own("a mistake's message", &mistake.say, true));
        }
    }
    texts
}

/// The runs of up to [`WORDS`] words of `text` between `=`, `:`, `;`, `,`
/// and the ends of sentences, each word one an expression can hold (see
/// [`in_expression`]; `names` are those an answer may use), trimmed of
/// quotes, a final full stop and unmatched brackets.
fn pieces(text: &str, names: &[&str]) -> Vec<String> {
    let mut found: Vec<String> = Vec::new();
    let sentences = text
        .split(['=', ':', ';', ',', '\n'])
        .flat_map(|part| part.split(". "));
    for part in sentences {
        let words: Vec<&str> = part.split_whitespace().collect();
        for start in 0..words.len() {
            let run = words[start..]
                .iter()
                .take(WORDS)
                .take_while(|word| in_expression(word, names))
                .count();
            for end in start + 1..=start + run {
                let piece = trimmed(&words[start..end].join(" "));
                if !piece.is_empty() && !found.contains(&piece) {
                    found.push(piece);
                }
            }
        }
    }
    found
}

/// Whether `word` can be part of an answer typed: it holds a digit, an
/// operator, a bracket or a symbol, or is a name an answer may use, a
/// built-in function or constant, or one letter. Prose words ("the",
/// "spring") cannot, which keeps the pieces few.
fn in_expression(word: &str, names: &[&str]) -> bool {
    let bare = word.trim_matches(|c: char| !c.is_alphanumeric() && c != '_');
    word.chars()
        .any(|c| c.is_ascii_digit() || "+-*/^()·−×√²³".contains(c) || !c.is_ascii())
        || bare.chars().count() <= 1
        || names.contains(&bare)
        || is_builtin_function(bare)
        || builtin_constant(bare).is_some()
}

/// `piece` without quotes or a full stop around it, and without a bracket
/// that opens or closes nothing in it.
fn trimmed(piece: &str) -> String {
    let quotes = ['"', '“', '”', '\'', '`', '‘', '’'];
    let mut piece = piece
        .trim_matches(|c| quotes.contains(&c) || c == '.')
        .to_string();
    let count = |s: &str, c: char| s.chars().filter(|&x| x == c).count();
    while count(&piece, '(') > count(&piece, ')') && piece.starts_with('(') {
        piece.remove(0);
    }
    while count(&piece, ')') > count(&piece, '(') && piece.ends_with(')') {
        piece.pop();
    }
    piece
        .trim_matches(|c| quotes.contains(&c) || c == '.')
        .to_string()
}

/// Whether `expr` is a plain number, signed or not.
fn is_number(expr: &Expr) -> bool {
    matches!(
        expr.rpn(),
        [Token::Number(_)] | [Token::Number(_), Token::Unary(_)]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_are_runs_of_words_between_separators() {
        let found = pieces(
            "The period is 2·π/19.843. Or: T = 2·π/ωd, about 0.3 s. Use sqrt(k/m) or k",
            &["k", "m"],
        );
        for piece in ["2·π/19.843", "2·π/ωd", "T", "sqrt(k/m)", "k"] {
            assert!(found.iter().any(|p| p == piece), "{piece}: {found:?}");
        }
        // Prose words end a piece.
        assert!(
            !found
                .iter()
                .any(|p| p.contains("period") || p.contains("or")),
            "{found:?}"
        );
        assert_eq!(trimmed("ωd/√(1 − ζ²))."), "ωd/√(1 − ζ²)");
        assert_eq!(trimmed("(ωd/√(1 − ζ²))"), "(ωd/√(1 − ζ²))");
        assert_eq!(trimmed("“ln(50)/δ”"), "ln(50)/δ");
    }
}
