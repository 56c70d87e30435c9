//! The characters a plot is drawn with, in Unicode and in ASCII mode.

use crate::ui::plot::figure::Stroke;
use crate::ui::theme::Series;

/// The glyph of a curve in ASCII mode, where one cell is one dot: distinct
/// for the curves shown together, so that they stay apart without colour.
pub fn ascii(series: Series) -> char {
    match series {
        Series::Primary | Series::Underdamped | Series::Total => '*',
        Series::Secondary | Series::Critical | Series::Potential => 'o',
        Series::Overdamped | Series::Kinetic => '+',
        Series::Dissipated => '#',
        Series::Guide => '.',
        Series::Marker => 'X',
    }
}

/// The glyph of a marker.
pub fn marker(ascii: bool) -> char {
    if ascii { 'X' } else { '×' }
}

/// The axis line and its tick mark.
pub fn axis(ascii: bool) -> (char, char) {
    if ascii { ('|', '+') } else { ('│', '┤') }
}

/// The glyph of a horizontal and of a vertical guide line in ASCII mode.
pub fn ascii_guide(horizontal: bool) -> char {
    if horizontal { '-' } else { '|' }
}

/// Cells in a legend sample.
const SAMPLE_CELLS: usize = 4;

/// A short piece of line drawn as the legend shows it: the stroke's own dash
/// pattern in Braille (two dots a cell), or the curve's glyph in ASCII mode.
pub fn sample(series: Series, stroke: Stroke, ascii_mode: bool) -> String {
    if ascii_mode {
        return ascii(series).to_string().repeat(2);
    }
    // The middle row of a Braille cell: dot 2 on the left, dot 5 on the right.
    const LEFT: u32 = 0x02;
    const RIGHT: u32 = 0x10;
    (0..SAMPLE_CELLS)
        .map(|cell| {
            let left = if stroke.draws(2 * cell) { LEFT } else { 0 };
            let right = if stroke.draws(2 * cell + 1) { RIGHT } else { 0 };
            char::from_u32(0x2800 + left + right).unwrap_or(' ')
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_show_the_dash_pattern() {
        assert_eq!(sample(Series::Primary, Stroke::Solid, false), "⠒⠒⠒⠒");
        assert_eq!(sample(Series::Guide, Stroke::Dashed, false), "⠒⠒⠂⠀");
        assert_eq!(sample(Series::Guide, Stroke::Dotted, false), "⠂⠂⠂⠂");
        assert_eq!(sample(Series::Guide, Stroke::Sparse, false), "⠂⠀⠂⠀");
        assert_eq!(sample(Series::Critical, Stroke::Dashed, true), "oo");
    }

    #[test]
    fn curves_shown_together_have_distinct_ascii_glyphs() {
        let groups = [
            [Series::Underdamped, Series::Critical, Series::Overdamped].as_slice(),
            &[
                Series::Total,
                Series::Kinetic,
                Series::Potential,
                Series::Dissipated,
            ],
            &[
                Series::Primary,
                Series::Secondary,
                Series::Guide,
                Series::Marker,
            ],
        ];
        for group in groups {
            let mut glyphs: Vec<char> = group.iter().map(|&s| ascii(s)).collect();
            glyphs.sort_unstable();
            glyphs.dedup();
            assert_eq!(glyphs.len(), group.len(), "{group:?}");
            assert!(glyphs.iter().all(char::is_ascii));
        }
    }
}
