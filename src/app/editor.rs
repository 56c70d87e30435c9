//! A one-line text editor for parameter values and exercise answers.

/// What the student can do to the text being edited.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EditorAction {
    Insert(char),
    /// Pasted text; line breaks and other control characters are dropped.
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

    pub fn apply(&mut self, action: &EditorAction) {
        match action {
            EditorAction::Insert(c) => self.insert(*c),
            EditorAction::Paste(text) => self.insert_text(text),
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
    }

    fn insert(&mut self, c: char) {
        if !c.is_control() && self.chars.len() < MAX_CHARS {
            self.chars.insert(self.cursor, c);
            self.cursor += 1;
        }
    }

    fn insert_text(&mut self, text: &str) {
        for c in text.chars() {
            self.insert(if c == '\t' { ' ' } else { c });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::EditorAction::*;
    use super::*;

    fn edit(text: &str, actions: &[EditorAction]) -> (String, usize) {
        let mut editor = LineEditor::new(text);
        for action in actions {
            editor.apply(action);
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
        let long = "1".repeat(MAX_CHARS + 50);
        assert_eq!(edit("", &[Paste(long)]).0.chars().count(), MAX_CHARS);
    }
}
