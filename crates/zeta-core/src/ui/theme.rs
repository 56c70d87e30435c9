//! Every style and symbol of the view, in one place. With `NO_COLOR` set (or
//! colour off) nothing is coloured: focus, regime and selection are always
//! also shown by a symbol or a modifier, never by colour alone.
//!
//! One palette serves dark and light terminals alike: text is in the
//! terminal's own foreground (bold for emphasis), and every colour is a
//! mid-tone of the 256-colour palette (whose entries 16–255 are the same
//! in every terminal, unlike the 16 named colours, which each terminal
//! theme redefines) with a contrast of at least 3:1 on black and on white.

use std::borrow::Cow;

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::border;

use super::ascii;

/// The roles a style is chosen by.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Ordinary prose.
    Text,
    /// Secondary text: units, hints, axis labels.
    Muted,
    /// Panel titles and headings.
    Title,
    /// A formula in symbols.
    Symbolic,
    /// A formula with numbers substituted.
    Substituted,
    /// A computed value.
    Value,
    /// The damping ratio readout.
    Zeta,
    /// A passed check, a right answer.
    Good,
    /// An error, a failed check, a wrong answer.
    Bad,
    /// The selected row of a list.
    Selected,
    /// Keys in the footer and help.
    Key,
}

/// The curves of a plot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Series {
    /// The main curve (x(t), v(t), θ(t) …).
    Primary,
    /// A second curve compared with the first (e.g. the linear model).
    Secondary,
    /// Envelopes, bands and guide lines.
    Guide,
    Underdamped,
    Critical,
    Overdamped,
    Kinetic,
    Potential,
    Total,
    Dissipated,
    /// A highlighted point: the current roots, a target.
    Marker,
}

/// Colour on or off, Unicode or ASCII.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    pub color: bool,
    pub ascii: bool,
}

impl Theme {
    pub fn new(color: bool, ascii: bool) -> Theme {
        Theme { color, ascii }
    }

    fn paint(&self, style: Style, color: Color) -> Style {
        if self.color { style.fg(color) } else { style }
    }

    /// The style of a role.
    pub fn style(&self, role: Role) -> Style {
        let plain = Style::default();
        let bold = plain.add_modifier(Modifier::BOLD);
        match role {
            Role::Text => plain,
            Role::Muted => self.paint(plain, palette::GREY),
            Role::Title => bold,
            Role::Symbolic => self.paint(plain, palette::OCHRE),
            Role::Substituted => self.paint(plain, palette::SLATE),
            Role::Value => bold,
            Role::Zeta => self.paint(bold, palette::BLUE),
            Role::Good => self.paint(plain, palette::GREEN),
            Role::Bad => self.paint(bold, palette::RED),
            Role::Selected => plain.add_modifier(Modifier::REVERSED),
            Role::Key => self.paint(bold, palette::TEAL),
        }
    }

    /// The style of a curve.
    pub fn series(&self, series: Series) -> Style {
        let color = match series {
            Series::Primary | Series::Underdamped => palette::BLUE,
            Series::Secondary => palette::MAGENTA,
            Series::Guide => palette::GREY,
            Series::Critical => palette::GREEN,
            Series::Overdamped => palette::OCHRE,
            Series::Kinetic | Series::Marker => palette::RED,
            Series::Potential => palette::ROYAL,
            Series::Total => Color::Reset,
            Series::Dissipated => palette::BROWN,
        };
        self.paint(Style::default(), color)
    }

    /// The border style of a panel; the focused one is bold (and coloured).
    pub fn border(&self, focused: bool) -> Style {
        if focused {
            self.paint(Style::default().add_modifier(Modifier::BOLD), palette::TEAL)
        } else {
            self.paint(Style::default(), palette::GREY)
        }
    }

    /// The border characters: thick for the focused panel, ASCII in ASCII mode.
    pub fn border_set(&self, focused: bool) -> border::Set<'static> {
        match (self.ascii, focused) {
            (true, false) => ASCII_BORDER,
            (true, true) => ASCII_FOCUSED_BORDER,
            (false, false) => border::PLAIN,
            (false, true) => border::THICK,
        }
    }

    /// `text` as this theme writes it: unchanged, or spelled in ASCII.
    pub fn text<'a>(&self, text: &'a str) -> Cow<'a, str> {
        if self.ascii {
            ascii::transliterate(text)
        } else {
            Cow::Borrowed(text)
        }
    }

    /// Between items of a list in one line: ` · `, or ` | ` in ASCII.
    pub fn separator(&self) -> &'static str {
        if self.ascii { " | " } else { " · " }
    }

    /// The mark in front of a focused panel's title and a selected row.
    pub fn pointer(&self) -> &'static str {
        if self.ascii { ">" } else { "▸" }
    }
}

/// The colours, from the 256-colour palette's 6×6×6 cube (16 + 36r + 6g +
/// b, each level 0, 95, 135, 175, 215, 255) and its greys (232 + n:
/// 8 + 10n): each has a contrast of at least 3:1 on black and on white.
pub mod palette {
    use ratatui::style::Color;

    /// #808080: units, hints, unfocused borders, guides.
    pub const GREY: Color = Color::Indexed(244);
    /// #5f8787: formulas with numbers substituted.
    pub const SLATE: Color = Color::Indexed(66);
    /// #af8700: formulas in symbols; overdamped curves.
    pub const OCHRE: Color = Color::Indexed(136);
    /// #0087af: ζ; the main curve.
    pub const BLUE: Color = Color::Indexed(31);
    /// #008787: keys, the focused border.
    pub const TEAL: Color = Color::Indexed(30);
    /// #008700: a passed check; critically damped curves.
    pub const GREEN: Color = Color::Indexed(28);
    /// #d70000: errors; kinetic energy and markers.
    pub const RED: Color = Color::Indexed(160);
    /// #af00af: a second curve compared with the first.
    pub const MAGENTA: Color = Color::Indexed(127);
    /// #005fd7: potential energy.
    pub const ROYAL: Color = Color::Indexed(26);
    /// #af5f00: dissipated energy.
    pub const BROWN: Color = Color::Indexed(130);

    /// Every colour above.
    pub const ALL: [Color; 10] = [
        GREY, SLATE, OCHRE, BLUE, TEAL, GREEN, RED, MAGENTA, ROYAL, BROWN,
    ];
}

const ASCII_BORDER: border::Set<'static> = border::Set {
    top_left: "+",
    top_right: "+",
    bottom_left: "+",
    bottom_right: "+",
    vertical_left: "|",
    vertical_right: "|",
    horizontal_top: "-",
    horizontal_bottom: "-",
};

const ASCII_FOCUSED_BORDER: border::Set<'static> = border::Set {
    top_left: "#",
    top_right: "#",
    bottom_left: "#",
    bottom_right: "#",
    vertical_left: "#",
    vertical_right: "#",
    horizontal_top: "=",
    horizontal_bottom: "=",
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_colour_no_style_has_a_colour() {
        let theme = Theme::new(false, false);
        let roles = [
            Role::Text,
            Role::Muted,
            Role::Title,
            Role::Value,
            Role::Zeta,
            Role::Good,
            Role::Bad,
        ];
        for role in roles {
            assert_eq!(theme.style(role).fg, None, "{role:?}");
        }
        assert_eq!(theme.series(Series::Critical).fg, None);
        // Focus is still visible: bold border, thick lines.
        assert!(theme.border(true).add_modifier.contains(Modifier::BOLD));
        assert_ne!(theme.border_set(true), theme.border_set(false));
    }

    #[test]
    fn ascii_borders_are_ascii() {
        let theme = Theme::new(true, true);
        for set in [theme.border_set(true), theme.border_set(false)] {
            let all = [
                set.top_left,
                set.top_right,
                set.bottom_left,
                set.bottom_right,
                set.vertical_left,
                set.horizontal_top,
            ];
            assert!(all.iter().all(|s| s.is_ascii()));
        }
    }
}
