//! A one-line text editor for parameter values and exercise answers.

/// What the student can do to the text being edited.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EditorAction {
    Insert(char),
    /// Pasted text; line breaks and other control characters are dropped,
    /// tabs become spaces. A paste that would not fit is refused whole.
    Paste(String),
    Backspace,
    Delete,
    Left,
    Right,
    Home,
    End,
    /// Delete everything (Ctrl-U).
    Clear,
}

/// The longest text the editor holds: as much as an expression may be.
pub const MAX_CHARS: usize = crate::expr::MAX_LEN;

/// A line of text and a cursor between its characters (0 = before the first).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LineEditor {
    chars: Vec<char>,
    cursor: usize,
}

impl LineEditor {
    /// An editor holding `text`, cursor at the end.
    pub fn new(text: &str) -> LineEditor {
        let mut editor = LineEditor::default();
        editor.insert_text(text);
        editor
    }

    pub fn text(&self) -> String {
        self.chars.iter().collect()
    }

    /// The cursor position in characters.
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    /// Applies `action`; a character or paste that would make the text
    /// longer than [`MAX_CHARS`] is refused whole, with the reason, and the
    /// text stays as it was.
    pub fn apply(&mut self, action: &EditorAction) -> Result<(), String> {
        match action {
            EditorAction::Insert(c) => {
                if self.chars.len() >= MAX_CHARS && !c.is_control() {
                    return Err(format!("at most {MAX_CHARS} characters"));
                }
                self.insert(*c);
            }
            EditorAction::Paste(text) => {
                let pasted: Vec<char> = text.chars().filter_map(pastable).collect();
                let length = self.chars.len() + pasted.len();
                if length > MAX_CHARS {
                    return Err(format!("too long to paste: {length} > {MAX_CHARS} chars"));
                }
                pasted.into_iter().for_each(|c| self.insert(c));
            }
            EditorAction::Backspace => {
                if self.cursor > 0 {
                    self.cursor -= 1;
                    self.chars.remove(self.cursor);
                }
            }
            EditorAction::Delete => {
                if self.cursor < self.chars.len() {
                    self.chars.remove(self.cursor);
                }
            }
            EditorAction::Left => self.cursor = self.cursor.saturating_sub(1),
            EditorAction::Right => self.cursor = (self.cursor + 1).min(self.chars.len()),
            EditorAction::Home => self.cursor = 0,
            EditorAction::End => self.cursor = self.chars.len(),
            EditorAction::Clear => {
                self.chars.clear();
                self.cursor = 0;
            }
        }
        Ok(())
    }

    fn insert(&mut self, c: char) {
        if !c.is_control() && self.chars.len() < MAX_CHARS {
            self.chars.insert(self.cursor, c);
            self.cursor += 1;
        }
    }

    fn insert_text(&mut self, text: &str) {
        text.chars()
            .filter_map(pastable)
            .for_each(|c| self.insert(c));
    }
}

/// What a character of pasted text becomes: a tab a space, other control
/// characters (line breaks) nothing.
fn pastable(c: char) -> Option<char> {
    match c {
        '\t' => Some(' '),
        c if c.is_control() => None,
        c => Some(c),
    }
}

#[cfg(test)]
mod tests {
    use super::EditorAction::*;
    use super::*;

    fn edit(text: &str, actions: &[EditorAction]) -> (String, usize) {
        let mut editor = LineEditor::new(text);
        for action in actions {
            let _ = editor.apply(action);
        }
        (editor.text(), editor.cursor())
    }

    #[test]
    fn moves_and_edits_at_the_cursor() {
        assert_eq!(
            edit("0.5", &[Home, Insert('2'), Insert('*')]),
            ("2*0.5".into(), 2)
        );
        assert_eq!(edit("0.5", &[Left, Backspace]), ("05".into(), 1));
        assert_eq!(edit("0.5", &[Home, Delete, End]), (".5".into(), 2));
        assert_eq!(edit("ζ·2", &[Left, Left, Backspace]), ("·2".into(), 0));
        assert_eq!(edit("0.5", &[Clear, Insert('4')]), ("4".into(), 1));
    }

    #[test]
    fn stays_inside_the_text() {
        assert_eq!(
            edit("", &[Backspace, Delete, Left, Right]),
            (String::new(), 0)
        );
        assert_eq!(edit("ab", &[Right, Right, Right]), ("ab".into(), 2));
    }

    #[test]
    fn paste_drops_line_breaks_and_caps_the_length() {
        assert_eq!(
            edit("", &[Paste("2*sqrt(\nk*m)\r".into())]),
            ("2*sqrt(k*m)".into(), 11)
        );
    }

    #[test]
    fn what_would_not_fit_is_refused_whole_and_said() {
        let mut editor = LineEditor::new("2*");
        let long = "1".repeat(MAX_CHARS - 1);
        assert_eq!(
            editor.apply(&Paste(long.clone())),
            Err(format!(
                "too long to paste: {} > {MAX_CHARS} chars",
                MAX_CHARS + 1
            ))
        );
        assert_eq!(editor.text(), "2*", "the text is as it was");
        assert_eq!(editor.apply(&Paste(long[1..].to_string())), Ok(()));
        assert_eq!(
            editor.text().chars().count(),
            MAX_CHARS,
            "a paste that fits, whole"
        );
        assert_eq!(
            editor.apply(&Insert('1')),
            Err(format!("at most {MAX_CHARS} characters"))
        );
        assert_eq!(editor.apply(&Backspace), Ok(()));
        assert_eq!(editor.apply(&Insert('1')), Ok(()));
    }
}
