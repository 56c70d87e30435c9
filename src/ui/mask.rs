//! Masking drawn cells: every number in an area of the buffer that shows a
//! hidden value ([`Giveaway`]) becomes `?` followed by blanks, in place,
//! so that a widget drawn without masking (a plot's legend, its axis
//! labels) gives nothing away and keeps its layout.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use crate::lesson::giveaway::Giveaway;

/// Masks each row of `area` in `buf`.
pub fn area(giveaway: &Giveaway, area: Rect, buf: &mut Buffer) {
    let area = area.intersection(buf.area);
    for y in area.top()..area.bottom() {
        // One character per cell: a cell's symbol other than one
        // character (a wide glyph's continuation) reads as a blank.
        let row: String = (area.left()..area.right())
            .map(|x| {
                let symbol = buf[(x, y)].symbol();
                let mut chars = symbol.chars();
                match (chars.next(), chars.next()) {
                    (Some(c), None) => c,
                    _ => ' ',
                }
            })
            .collect();
        for columns in giveaway.columns(&row) {
            for (i, column) in columns.enumerate() {
                let x = area.left() + column as u16;
                buf[(x, y)].set_symbol(if i == 0 { "?" } else { " " });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_that_show_a_value_become_a_question_mark_in_place() {
        let mut buf = Buffer::with_lines(["ζ=0.125 under  ζ=1 critical", "t 0.125|"]);
        let hidden = Giveaway::new(vec![0.125], 0.005);
        area(&hidden, Rect::new(0, 0, 27, 1), &mut buf);
        assert_eq!(
            buf,
            Buffer::with_lines(["ζ=?     under  ζ=1 critical", "t 0.125|"])
        );
    }
}
