//! The only file of zeta that talks to meval: its tokenizer and
//! shunting-yard turn the normalised text into reverse Polish notation, and
//! this file gives every token its column and every meval error a message.
//!
//! Guards, from reading meval 0.2.0 and an exhaustive search of its inputs
//! up to 7 characters: its tokenizer panics on input that is empty or all
//! whitespace (`safe_tokenize` never passes it any); its `bind*` helpers
//! `expect` (never called); its evaluator `unwrap`s and has no positions (we
//! evaluate the RPN ourselves). Tokenizing and shunting-yard are iterative,
//! so deep nesting cannot overflow the stack.

use std::ops::Range;

use meval::shunting_yard::{RPNError, to_rpn};
use meval::tokenizer::{Operation, ParseError, Token as Meval, tokenize};

use super::error::{ErrorKind, ExprError};
use super::normalize::{Normalized, word_len};
use super::{BinaryOp, Token, UnaryOp};

/// The expression in RPN, with the input columns of every token (of a
/// function: of its name).
pub(super) fn parse(text: &Normalized) -> Result<(Vec<Token>, Vec<Range<usize>>), ExprError> {
    let infix = match safe_tokenize(text.text()) {
        Some(Ok(tokens)) => tokens,
        Some(Err(error)) => return Err(tokenize_error(text, error)),
        None => return Err(ExprError::new(ErrorKind::Empty, None)),
    };
    let spans = measure(text.text(), &infix).ok_or_else(|| malformed("token positions"))?;
    for (token, &(start, end)) in infix.iter().zip(&spans) {
        if let Meval::Number(x) = token
            && !x.is_finite()
        {
            let what = text.quote(start, end);
            return Err(ExprError::at(
                ErrorKind::Infinite { what },
                text.column(start),
            ));
        }
    }
    let rpn = to_rpn(&tagged(&infix)).map_err(|error| rpn_error(text, &spans, error))?;
    let origins = locate(&infix, &rpn).ok_or_else(|| malformed("operator positions"))?;
    let mut tokens = Vec::with_capacity(rpn.len());
    let mut columns = Vec::with_capacity(rpn.len());
    for (token, &origin) in rpn.iter().zip(&origins) {
        let source = infix.get(origin).ok_or_else(|| malformed("token order"))?;
        tokens.push(convert(token, source).ok_or_else(|| malformed("unknown token"))?);
        let &(start, end) = spans.get(origin).ok_or_else(|| malformed("token order"))?;
        columns.push(text.columns(start, end));
    }
    Ok((tokens, columns))
}

fn malformed(detail: &str) -> ExprError {
    ExprError::new(
        ErrorKind::Malformed {
            detail: detail.to_string(),
        },
        None,
    )
}

/// meval's tokenizer, never given input it panics on; `None` for blank input.
fn safe_tokenize(text: &str) -> Option<Result<Vec<Meval>, ParseError>> {
    (!text.trim().is_empty()).then(|| tokenize(text))
}

fn op_char(op: Operation) -> u8 {
    match op {
        Operation::Plus => b'+',
        Operation::Minus => b'-',
        Operation::Times => b'*',
        Operation::Div => b'/',
        Operation::Rem => b'%',
        Operation::Pow => b'^',
    }
}

/// Length of the number at the start of `bytes`, by meval's grammar:
/// digits, optionally `.` and digits, optionally `e`, a sign and digits.
fn number_len(bytes: &[u8]) -> usize {
    let digits = |from: usize| {
        bytes
            .iter()
            .skip(from)
            .take_while(|b| b.is_ascii_digit())
            .count()
    };
    let mut len = digits(0);
    if bytes.get(len) == Some(&b'.') {
        len += 1 + digits(len + 1);
    }
    if matches!(bytes.get(len), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(bytes.get(len + 1), Some(b'+' | b'-')));
        let exponent = digits(len + 1 + sign);
        if exponent > 0 {
            len += 1 + sign + exponent;
        }
    }
    len
}

/// The byte range of every token in `text`, found by walking the text along
/// the token stream; `None` if the two disagree.
fn measure(text: &str, tokens: &[Meval]) -> Option<Vec<(usize, usize)>> {
    let bytes = text.as_bytes();
    let skip_spaces = |at: usize| at + bytes.iter().skip(at).take_while(|&&b| b == b' ').count();
    let mut spans = Vec::with_capacity(tokens.len());
    let mut at = 0;
    for token in tokens {
        at = skip_spaces(at);
        let expect = |c: u8| (bytes.get(at) == Some(&c)).then_some(1);
        let len = match token {
            Meval::Binary(op) | Meval::Unary(op) => expect(op_char(*op))?,
            Meval::LParen => expect(b'(')?,
            Meval::RParen => expect(b')')?,
            Meval::Comma => expect(b',')?,
            Meval::Number(_) => Some(number_len(bytes.get(at..)?)).filter(|&n| n > 0)?,
            Meval::Var(name) | Meval::Func(name, _) => {
                (text.get(at..at + name.len())? == name).then_some(name.len())?
            }
        };
        spans.push((at, at + len));
        at += len;
        if let Meval::Func(..) = token {
            at = skip_spaces(at);
            (bytes.get(at) == Some(&b'(')).then_some(())?;
            at += 1;
        }
    }
    Some(spans)
}

/// The tokens with every operand and function renamed to its index, so that
/// the shunting-yard's output says where each came from.
fn tagged(infix: &[Meval]) -> Vec<Meval> {
    infix
        .iter()
        .enumerate()
        .map(|(index, token)| match token {
            Meval::Number(_) | Meval::Var(_) => Meval::Var(index.to_string()),
            Meval::Func(_, args) => Meval::Func(index.to_string(), *args),
            other => other.clone(),
        })
        .collect()
}

/// The index in `infix` of every token of the tagged `rpn`. Operands and
/// functions carry it; an operator is found from the infix range of its
/// operands: a binary one is the first binary token after its left operand,
/// a unary one the last unary token before its operand.
fn locate(infix: &[Meval], rpn: &[Meval]) -> Option<Vec<usize>> {
    let mut ranges: Vec<(usize, usize)> = Vec::with_capacity(rpn.len());
    let mut origins = Vec::with_capacity(rpn.len());
    for token in rpn {
        let (origin, range) = match token {
            Meval::Var(tag) => {
                let index = tag.parse().ok()?;
                (index, (index, index))
            }
            Meval::Func(tag, Some(args)) => {
                let index = tag.parse().ok()?;
                let first_arg = ranges.len().checked_sub(*args)?;
                let last = ranges.drain(first_arg..).map(|(_, end)| end).max();
                (index, (index, last.unwrap_or(index)))
            }
            Meval::Binary(_) => {
                let (_, right_end) = ranges.pop()?;
                let (left_start, left_end) = ranges.pop()?;
                let op = (left_end + 1..right_end)
                    .find(|&i| matches!(infix.get(i), Some(Meval::Binary(_))))?;
                (op, (left_start, right_end))
            }
            Meval::Unary(_) => {
                let (start, end) = ranges.pop()?;
                let op = (0..start)
                    .rev()
                    .find(|&i| matches!(infix.get(i), Some(Meval::Unary(_))))?;
                (op, (op, end))
            }
            _ => return None,
        };
        origins.push(origin);
        ranges.push(range);
    }
    Some(origins)
}

fn convert(token: &Meval, source: &Meval) -> Option<Token> {
    Some(match (token, source) {
        (Meval::Var(_), Meval::Number(x)) => Token::Number(*x),
        (Meval::Var(_), Meval::Var(name)) => Token::Var(name.clone()),
        (Meval::Func(_, Some(args)), Meval::Func(name, _)) => Token::Func(name.clone(), *args),
        (Meval::Binary(op), Meval::Binary(same)) if op == same => Token::Binary(match op {
            Operation::Plus => BinaryOp::Add,
            Operation::Minus => BinaryOp::Sub,
            Operation::Times => BinaryOp::Mul,
            Operation::Div => BinaryOp::Div,
            Operation::Rem => BinaryOp::Rem,
            Operation::Pow => BinaryOp::Pow,
        }),
        (Meval::Unary(Operation::Plus), Meval::Unary(Operation::Plus)) => {
            Token::Unary(UnaryOp::Plus)
        }
        (Meval::Unary(Operation::Minus), Meval::Unary(Operation::Minus)) => {
            Token::Unary(UnaryOp::Minus)
        }
        _ => return None,
    })
}

fn tokenize_error(text: &Normalized, error: ParseError) -> ExprError {
    match error {
        ParseError::UnexpectedToken(byte) => unexpected(text, byte),
        ParseError::MissingRParen(count) => ExprError::new(
            ErrorKind::MissingClose {
                count: usize::try_from(count).unwrap_or(1).max(1),
            },
            innermost_unclosed(text).map(|byte| text.column(byte)),
        ),
        ParseError::MissingArgument => missing_value(text, text.text()),
    }
}

/// A value should follow the last character of `prefix`.
fn missing_value(text: &Normalized, prefix: &str) -> ExprError {
    match prefix.trim_end().char_indices().next_back() {
        Some((byte, c)) => ExprError::at(
            ErrorKind::MissingValue {
                after: text.quote(byte, byte + c.len_utf8()),
            },
            text.column(byte),
        ),
        None => malformed("nothing before a missing value"),
    }
}

/// The byte of the last `(` the user typed that has no `)`.
fn innermost_unclosed(text: &Normalized) -> Option<usize> {
    let mut open = Vec::new();
    for (byte, c) in text.text().bytes().enumerate() {
        match c {
            _ if text.is_synthetic(byte) => {}
            b'(' => open.push(byte),
            b')' => {
                open.pop();
            }
            _ => {}
        }
    }
    open.last().copied()
}

fn is_expression_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || "_.+-*/%^(), ".contains(c)
}

/// Whether the tokenizer, having read `prefix`, wants a value next (rather
/// than an operator, `)` or `,`).
fn expects_value(prefix: &str) -> bool {
    matches!(
        safe_tokenize(prefix.trim_end()),
        None | Some(Err(ParseError::MissingArgument))
    )
}

/// Explains meval's "unexpected token at byte `byte`".
fn unexpected(text: &Normalized, byte: usize) -> ExprError {
    let mut byte = byte.min(text.text().len());
    while !text.text().is_char_boundary(byte) {
        byte -= 1;
    }
    let (before, rest) = text.text().split_at(byte);
    if text.is_synthetic(byte) {
        // An inserted ')' closes a group that ends too early, as in `x³⁻`.
        return missing_value(text, before);
    }
    let column = text.column(byte);
    let rest: Vec<char> = rest.chars().collect();
    let Some(&c) = rest.first() else {
        return malformed("unexpected end");
    };
    if !is_expression_char(c) {
        return ExprError::at(ErrorKind::UnexpectedChar { found: c }, column);
    }
    let found = text.quote(byte, byte + word_len(&rest).max(1));
    let kind = if expects_value(before) {
        if c.is_ascii_digit() || c == '.' {
            ErrorKind::MalformedNumber { text: found }
        } else {
            ErrorKind::ExpectedValue { found }
        }
    } else {
        match c {
            ')' => ErrorKind::UnmatchedClose,
            ',' => ErrorKind::MisplacedComma {
                decimal: before.ends_with(|b: char| b.is_ascii_digit())
                    && rest.get(1).is_some_and(|d| d.is_ascii_digit()),
            },
            _ => ErrorKind::MissingOperator { found },
        }
    };
    ExprError::at(kind, column)
}

/// meval's shunting-yard errors; its tokenizer already rejects all of them
/// that we know of, so these are a safety net.
fn rpn_error(text: &Normalized, spans: &[(usize, usize)], error: RPNError) -> ExprError {
    let column = |index: usize| spans.get(index).map(|&(start, _)| text.column(start));
    match error {
        RPNError::MismatchedLParen(index) => {
            ExprError::new(ErrorKind::MissingClose { count: 1 }, column(index))
        }
        RPNError::MismatchedRParen(index) => {
            ExprError::new(ErrorKind::UnmatchedClose, column(index))
        }
        RPNError::UnexpectedComma(index) => {
            ExprError::new(ErrorKind::MisplacedComma { decimal: false }, column(index))
        }
        RPNError::NotEnoughOperands(_) | RPNError::TooManyOperands => malformed(&error.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_measured_by_meval_grammar() {
        assert_eq!(number_len(b"12.5e-3*x"), 7);
        assert_eq!(number_len(b"1.e5"), 4);
        assert_eq!(number_len(b"1."), 2);
        assert_eq!(number_len(b"2e+x"), 1);
        assert_eq!(number_len(b"x"), 0);
    }

    #[test]
    fn operators_are_located_in_the_infix_tokens() {
        // infix: - ( 2 * - x ) ^ 3   →   indices 0 1 2 3 4 5 6 7 8
        let infix = tokenize("-(2*-x)^3").expect("valid");
        let rpn = to_rpn(&tagged(&infix)).expect("valid");
        let origins = locate(&infix, &rpn).expect("consistent");
        let ops: Vec<_> = rpn
            .iter()
            .zip(&origins)
            .map(|(t, &o)| (t.clone(), o))
            .collect();
        // -(2*-x)^3 = -((2*(-x))^3): 2 x neg * 3 ^ neg
        let expected = [2, 5, 4, 3, 8, 7, 0];
        assert_eq!(origins, expected, "{ops:?}");
    }
}
