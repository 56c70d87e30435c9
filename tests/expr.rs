//! The expression module through its public API: the Unicode mappings, every
//! error kind with its position, definitions, and inputs that must not panic.

use std::collections::{BTreeMap, HashMap};
use std::f64::consts::PI;

use proptest::prelude::*;
use zeta::expr::{
    Arity, BinaryOp, CallError, DefinitionErrorKind, ErrorKind, Expr, ExprError, MAX_LEN, Scope,
    Token, UnaryOp, builtin_constant, eval_str, is_builtin_function, resolve, symbol_for,
};

/// Variables of the oscillator and the functions a lesson provides.
struct Lesson;

impl Scope for Lesson {
    fn var(&self, name: &str) -> Option<f64> {
        Some(match name {
            "m" => 0.1,
            "c" => 0.5,
            "k" => 40.0,
            "x0" => 0.1,
            "v0" => 10.0,
            "t" => 0.25,
            "zeta" => 0.125,
            "omega" => 3.0,
            "omega_n" => 20.0,
            "omega_d" => 19.8,
            "lambda" => -2.5,
            "theta" => 0.175,
            "big" => 1e308,
            _ => return None,
        })
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        let one = |f: fn(f64) -> f64| match args {
            [t] => Ok(f(*t)),
            _ => Err(CallError::WrongArgCount(Arity::Exactly(1))),
        };
        Some(match name {
            "x" => one(|t| 0.1 * (-2.5 * t).exp()),
            "v" => one(|t| -0.25 * (-2.5 * t).exp()),
            "env" => one(|t| (-2.5 * t).exp()),
            "fail" => Err(CallError::Failed("t must not be negative".to_string())),
            _ => return None,
        })
    }
}

fn value(input: &str) -> f64 {
    match eval_str(input, &Lesson) {
        Ok(v) => v,
        Err(e) => panic!("{input:?} failed: {e}"),
    }
}

fn error(input: &str) -> ExprError {
    match eval_str(input, &Lesson) {
        Ok(v) => panic!("{input:?} gave {v}, expected an error"),
        Err(e) => e,
    }
}

/// The error's kind and position.
fn failure(input: &str) -> (ErrorKind, Option<usize>) {
    let e = error(input);
    (e.kind().clone(), e.position())
}

fn text(s: &str) -> String {
    s.to_string()
}

// ---- values and mappings ----

#[test]
fn critical_damping_from_parameters() {
    let c_cr = eval_str("2*sqrt(k*m)", &[("k", 40.0), ("m", 0.1)]).expect("valid");
    assert!((c_cr - 4.0).abs() <= 1e-15, "{c_cr}");
}

#[test]
fn arithmetic_and_precedence() {
    assert_eq!(value("1 + 2*3"), 7.0);
    assert_eq!(value("(1 + 2)*3"), 9.0);
    assert_eq!(value("2^3^2"), 512.0);
    assert_eq!(value("-2^2"), -4.0);
    assert_eq!(value("2^-1"), 0.5);
    assert_eq!(value("1--1"), 2.0);
    assert_eq!(value("7 % 4"), 3.0);
    assert_eq!(value("1.5e3 + 1. + 2E-1"), 1501.2);
    assert_eq!(value("1e-999"), 0.0);
}

#[test]
fn built_in_constants_and_functions() {
    assert_eq!(value("pi"), PI);
    assert_eq!(value("e"), std::f64::consts::E);
    assert_eq!(value("sqrt(16) + exp(0) + ln(1) + log10(1000)"), 8.0);
    assert_eq!(value("abs(-2) + floor(1.7) + ceil(1.2) + round(2.5)"), 8.0);
    assert_eq!(value("signum(-3) + signum(0) + signum(2)"), 0.0);
    assert_eq!(value("max(3, 1, 2) - min(3, 1, 2)"), 2.0);
    assert_eq!(value("atan2(1, -1)"), 0.75 * PI);
    assert!((value("sin(pi/6) + cos(0) + tan(0)") - 1.5).abs() < 1e-15);
    assert!((value("asin(1) + acos(1) + atan(1)") - 0.75 * PI).abs() < 1e-15);
    assert_eq!(
        value("sinh(0) + cosh(0) + tanh(0) + asinh(0) + acosh(1) + atanh(0)"),
        1.0
    );
    assert_eq!(builtin_constant("pi"), Some(PI));
    assert_eq!(builtin_constant("k"), None);
    assert!(is_builtin_function("atan2") && is_builtin_function("sqrt"));
    assert!(!is_builtin_function("x") && !is_builtin_function("pi"));
}

#[test]
fn scope_variables_and_functions() {
    assert_eq!(value("c/(2*sqrt(k*m))"), 0.125);
    assert_eq!(value("x(0) + v(0) + env(0)"), 0.85);
    assert_eq!(value("x (0)"), 0.1);
    assert_eq!(value("x0 + v0*t"), 2.6);
}

#[test]
fn unicode_operators() {
    assert_eq!(value("5 − 3"), 2.0);
    assert_eq!(value("5–3"), 2.0);
    assert_eq!(value("5‐3"), 2.0);
    for times in ["×", "·", "⋅", "∙", "∗"] {
        assert_eq!(value(&format!("2{times}3")), 6.0, "{times}");
    }
    assert_eq!(value("6÷3"), 2.0);
    assert_eq!(value("6∕3"), 2.0);
    assert_eq!(value("2**3"), 8.0);
    assert_eq!(value("\t1\n+\u{a0}2\r\n"), 3.0);
}

#[test]
fn square_roots() {
    assert_eq!(value("√16"), 4.0);
    assert_eq!(value("√(k·m)"), 2.0);
    assert_eq!(value("√ 16"), 4.0);
    assert_eq!(value("√k/m"), 40f64.sqrt() / 0.1);
    assert_eq!(value("√√16"), 2.0);
    assert_eq!(value("√1.6e1"), 4.0);
    assert_eq!(value("√max(4, 16)"), 4.0);
    assert_eq!(value("2·√(k·m)"), 4.0);
    assert_eq!(value("√ωn"), 20f64.sqrt());
    assert_eq!(value("√4²"), 4.0);
}

#[test]
fn greek_names_powers_and_subscripts() {
    assert_eq!(value("π"), PI);
    assert_eq!(value("ζ"), 0.125);
    assert_eq!(value("ωn"), 20.0);
    assert_eq!(value("ωₙ"), 20.0);
    assert_eq!(value("ωd"), 19.8);
    assert_eq!(value("ω"), 3.0);
    assert_eq!(value("λ"), -2.5);
    assert_eq!(value("θ + ϑ"), 0.35);
    assert_eq!(value("−ζ·ωn"), -2.5);
    assert_eq!(value("x₀ + v₀"), 10.1);
    assert_eq!(value("ω²"), 9.0);
    assert_eq!(value("ω³"), 27.0);
    assert_eq!(value("10⁻³"), 0.001);
    assert_eq!(value("2¹⁰"), 1024.0);
    assert_eq!(symbol_for("omega_n").as_deref(), Some("ωn"));
    assert_eq!(symbol_for("zeta").as_deref(), Some("ζ"));
    assert_eq!(symbol_for("k"), None);
}

#[test]
fn positions_map_back_through_normalisation() {
    // ζ·ωn + kk: ζ=0 ·=1 ω=2 n=3 space=4 +=5 space=6 k=7
    assert_eq!(error("ζ·ωn + kk").position(), Some(7));
    assert_eq!(error("√(k·m)/qq").position(), Some(7));
    assert_eq!(error("  π·π·zz").position(), Some(6));
    assert_eq!(error("ω² + 1/0").position(), Some(6));
    let (kind, position) = failure("2·ζωn");
    assert_eq!(position, Some(2));
    assert_eq!(
        kind,
        ErrorKind::UnknownName {
            name: text("zetaomega_n"),
            written: text("ζωn")
        }
    );
}

// ---- the parsed form ----

#[test]
fn rpn_tokens() {
    let expr = Expr::parse("-2^x").expect("valid");
    assert_eq!(
        expr.rpn(),
        [
            Token::Number(2.0),
            Token::Var(text("x")),
            Token::Binary(BinaryOp::Pow),
            Token::Unary(UnaryOp::Minus),
        ]
    );
    let spans: Vec<_> = (0..4).map(|i| expr.span(i)).collect();
    assert_eq!(spans, [Some(1..2), Some(3..4), Some(2..3), Some(0..1)]);
    assert_eq!(expr.span(4), None);

    let expr = Expr::parse("max(1, ωn) % 3").expect("valid");
    assert_eq!(
        expr.rpn(),
        [
            Token::Number(1.0),
            Token::Var(text("omega_n")),
            Token::Func(text("max"), 2),
            Token::Number(3.0),
            Token::Binary(BinaryOp::Rem),
        ]
    );
    assert_eq!(expr.span(1), Some(7..9));
    assert_eq!(expr.span(2), Some(0..3));
    assert_eq!(expr.source(), "max(1, ωn) % 3");
    assert_eq!("√x".parse::<Expr>().map(|e| e.rpn().len()), Ok(2));
}

#[test]
fn operator_properties() {
    assert!(BinaryOp::Pow.precedence() > UnaryOp::PRECEDENCE);
    assert!(UnaryOp::PRECEDENCE > BinaryOp::Mul.precedence());
    assert!(BinaryOp::Mul.precedence() > BinaryOp::Sub.precedence());
    // `^` alone groups from the right: 2^(3^2), but (8/4)/2.
    assert_eq!((value("2^3^2"), value("8/4/2")), (512.0, 1.0));
    assert_eq!(BinaryOp::Rem.symbol(), '%');
    assert_eq!(UnaryOp::Minus.symbol(), '-');
}

#[test]
fn names_in_order_of_first_use() {
    let expr = Expr::parse("c/(2*sqrt(k*m)) + k*pi*e").expect("valid");
    assert_eq!(expr.variables(), ["c", "k", "m"]);
    assert!(expr.functions().is_empty());
    let expr = Expr::parse("env(t)*x(v(t)) + x(0) + sqrt(ζ)").expect("valid");
    assert_eq!(expr.variables(), ["t", "zeta"]);
    assert_eq!(expr.functions(), ["env", "x", "v"]);
}

// ---- every error kind, with its position ----

#[test]
fn empty_input() {
    for input in ["", " ", "   ", "\t\n", "\u{a0}"] {
        assert_eq!(failure(input), (ErrorKind::Empty, None), "{input:?}");
    }
    assert_eq!(
        error(" ").to_string(),
        "expected a number or expression, got nothing"
    );
}

#[test]
fn length_limit() {
    let longest = format!("11{}", "+1".repeat((MAX_LEN - 2) / 2));
    assert_eq!(longest.chars().count(), MAX_LEN);
    assert_eq!(
        value(&format!("  {longest}  ")),
        11.0 + ((MAX_LEN - 2) / 2) as f64
    );
    let too_long = format!("{longest}1");
    assert_eq!(
        failure(&too_long),
        (
            ErrorKind::TooLong {
                length: MAX_LEN + 1
            },
            None
        )
    );
    assert_eq!(
        error(&too_long).to_string(),
        "the expression is too long (257 characters; at most 256)"
    );
    assert!(matches!(
        failure(&"(".repeat(10_000)).0,
        ErrorKind::TooLong { length: 10_000 }
    ));
}

#[test]
fn unexpected_characters() {
    assert_eq!(
        failure("1 # 2"),
        (ErrorKind::UnexpectedChar { found: '#' }, Some(2))
    );
    assert_eq!(failure("c = 2").1, Some(2));
    assert_eq!(
        failure("é"),
        (ErrorKind::UnexpectedChar { found: 'é' }, Some(0))
    );
    assert_eq!(
        error("1+\u{7}").to_string(),
        "unexpected character '\\u{7}' at column 3"
    );
}

#[test]
fn malformed_numbers() {
    assert_eq!(
        failure("1e"),
        (ErrorKind::MalformedNumber { text: text("1e") }, Some(0))
    );
    assert_eq!(
        failure("3*2.5e+"),
        (ErrorKind::MalformedNumber { text: text("2.5e") }, Some(2))
    );
    assert_eq!(
        failure(".e5"),
        (ErrorKind::MalformedNumber { text: text(".e5") }, Some(0))
    );
    assert_eq!(error("1e").to_string(), "malformed number '1e' at column 1");
}

#[test]
fn a_number_may_start_with_its_point_where_a_value_is_expected() {
    assert_eq!(value(".5"), 0.5);
    assert_eq!(value("-.5 + 2*.25 + (.5) + max(1, .5) + .5e1 + 5."), 11.5);
    assert_eq!(value("2 ^ .5"), 2f64.sqrt());
    // Elsewhere the point is the error it was, at its own column.
    assert_eq!(
        failure("2 .5"),
        (ErrorKind::MissingOperator { found: text(".5") }, Some(2))
    );
    assert_eq!(
        failure(".5.5"),
        (ErrorKind::MissingOperator { found: text(".5") }, Some(2))
    );
    assert_eq!(error("1/.0").to_string(), "division by zero at column 2");
}

#[test]
fn missing_operators() {
    assert_eq!(
        failure("2x"),
        (ErrorKind::MissingOperator { found: text("x") }, Some(1))
    );
    assert_eq!(
        failure("2 (3)"),
        (ErrorKind::MissingOperator { found: text("(") }, Some(2))
    );
    assert_eq!(
        failure("2ωn"),
        (ErrorKind::MissingOperator { found: text("ωn") }, Some(1))
    );
    assert_eq!(failure("2√k").1, Some(1));
    assert_eq!(
        error("1 2").to_string(),
        "missing operator (such as *) before '2' at column 3"
    );
}

#[test]
fn values_expected() {
    assert_eq!(
        failure("1+*2"),
        (ErrorKind::ExpectedValue { found: text("*") }, Some(2))
    );
    assert_eq!(
        failure("f()"),
        (ErrorKind::ExpectedValue { found: text(")") }, Some(2))
    );
    assert_eq!(
        failure("max(,)"),
        (ErrorKind::ExpectedValue { found: text(",") }, Some(4))
    );
    assert_eq!(
        failure("1+"),
        (ErrorKind::MissingValue { after: text("+") }, Some(1))
    );
    assert_eq!(
        failure("sqrt( "),
        (ErrorKind::MissingValue { after: text("(") }, Some(4))
    );
    assert_eq!(
        failure("2×"),
        (ErrorKind::MissingValue { after: text("×") }, Some(1))
    );
    assert_eq!(
        error("1 +").to_string(),
        "expected a value after '+' at column 3"
    );
    // The group that `³⁻` becomes, `^(3-)`, ends too early.
    assert_eq!(
        failure("k³⁻ + 1"),
        (ErrorKind::MissingValue { after: text("⁻") }, Some(2))
    );
    assert_eq!(
        failure("√sin("),
        (ErrorKind::MissingValue { after: text("(") }, Some(4))
    );
}

#[test]
fn parentheses() {
    assert_eq!(failure("(1))"), (ErrorKind::UnmatchedClose, Some(3)));
    assert_eq!(
        failure(")"),
        (ErrorKind::ExpectedValue { found: text(")") }, Some(0))
    );
    assert_eq!(
        failure("sqrt(2"),
        (ErrorKind::MissingClose { count: 1 }, Some(4))
    );
    assert_eq!(
        failure("((1) + (2"),
        (ErrorKind::MissingClose { count: 2 }, Some(7))
    );
    assert_eq!(
        failure("√sin(x"),
        (ErrorKind::MissingClose { count: 1 }, Some(4))
    );
    assert_eq!(
        error("2*(k+m*(c").to_string(),
        "missing 2 ')', the innermost for '(' at column 8"
    );
    assert_eq!(
        error("1/(k*m").to_string(),
        "missing ')' for '(' at column 3"
    );
}

#[test]
fn deep_nesting_within_the_limit() {
    let depth = (MAX_LEN - 1) / 2;
    let nested = format!("{}k{}", "(".repeat(depth), ")".repeat(depth));
    assert_eq!(value(&nested), 40.0);
    let unclosed = format!("{}k", "(".repeat(MAX_LEN - 1));
    assert_eq!(
        failure(&unclosed),
        (
            ErrorKind::MissingClose { count: MAX_LEN - 1 },
            Some(MAX_LEN - 2)
        )
    );
    let roots = format!("{}16", "√".repeat(MAX_LEN - 2));
    assert_eq!(value(&roots), 1.0);
}

#[test]
fn commas() {
    assert_eq!(
        failure("0,5"),
        (ErrorKind::MisplacedComma { decimal: true }, Some(1))
    );
    assert_eq!(
        failure("(1, k)"),
        (ErrorKind::MisplacedComma { decimal: false }, Some(2))
    );
    assert_eq!(
        error("0,5").to_string(),
        "',' outside the arguments of a function (write a decimal point as '.') at column 2"
    );
}

#[test]
fn dangling_roots() {
    assert_eq!(failure("√-1"), (ErrorKind::DanglingRoot, Some(0)));
    assert_eq!(failure("2*√"), (ErrorKind::DanglingRoot, Some(2)));
    assert_eq!(
        error("√").to_string(),
        "'√' needs a number, a name or '(' after it at column 1"
    );
}

#[test]
fn unknown_names_and_functions() {
    assert_eq!(
        failure("k + kk"),
        (
            ErrorKind::UnknownName {
                name: text("kk"),
                written: text("kk")
            },
            Some(4)
        )
    );
    assert_eq!(error("kk").to_string(), "unknown name 'kk' at column 1");
    assert_eq!(error("  kk").position(), Some(2));
    assert_eq!(
        error("1+α").to_string(),
        "unknown name 'α' (read as 'alpha') at column 3"
    );
    assert_eq!(
        failure("1+foo(2)"),
        (
            ErrorKind::UnknownFunction {
                name: text("foo"),
                written: text("foo")
            },
            Some(2)
        )
    );
    assert_eq!(
        error("log(2)").to_string(),
        "unknown function 'log' (use ln or log10) at column 1"
    );
    assert_eq!(failure("sqrt").1, Some(0));
}

#[test]
fn argument_counts() {
    assert_eq!(
        failure("sqrt(1, 2)"),
        (
            ErrorKind::WrongArgCount {
                name: text("sqrt"),
                expected: Arity::Exactly(1),
                found: 2
            },
            Some(0)
        )
    );
    assert_eq!(
        error("1+atan2(1)").to_string(),
        "'atan2' takes 2 arguments, got 1 at column 3"
    );
    assert_eq!(
        error("x(1, 2)").to_string(),
        "'x' takes 1 argument, got 2 at column 1"
    );
    assert_eq!(Arity::AtLeast(1).to_string(), "at least 1 argument");
    assert!(Arity::AtLeast(1).accepts(3) && !Arity::Exactly(2).accepts(3));
}

#[test]
fn failing_scope_function() {
    assert_eq!(
        failure("2*fail(t)"),
        (
            ErrorKind::FunctionFailed {
                name: text("fail"),
                message: text("t must not be negative")
            },
            Some(2)
        )
    );
    assert_eq!(
        error("fail(1)").to_string(),
        "'fail': t must not be negative at column 1"
    );
}

#[test]
fn non_finite_values() {
    assert_eq!(failure("1/0"), (ErrorKind::DivisionByZero, Some(1)));
    assert_eq!(failure("0/0"), (ErrorKind::DivisionByZero, Some(1)));
    assert_eq!(failure("1 % (k-k)"), (ErrorKind::DivisionByZero, Some(2)));
    assert_eq!(error("1/0").to_string(), "division by zero at column 2");
    assert_eq!(
        failure("exp(1000)"),
        (
            ErrorKind::Infinite {
                what: text("exp(1000)")
            },
            Some(0)
        )
    );
    assert_eq!(
        failure("1 + 1e999"),
        (
            ErrorKind::Infinite {
                what: text("1e999")
            },
            Some(4)
        )
    );
    assert_eq!(
        failure("big*10"),
        (
            ErrorKind::Infinite {
                what: text("1e308*10")
            },
            Some(3)
        )
    );
    assert_eq!(error("ln(0)").to_string(), "ln(0) is infinite at column 1");
    assert_eq!(
        failure("sqrt(-1)"),
        (
            ErrorKind::NotANumber {
                what: text("sqrt(-1)")
            },
            Some(0)
        )
    );
    assert_eq!(
        error("(-8)^0.5").to_string(),
        "(-8)^0.5 is not a number at column 5"
    );
    assert_eq!(error("asin(2)").position(), Some(0));
    // Every step must be finite, even when the end result would not be.
    assert_eq!(error("1/exp(1000)").position(), Some(2));
}

// ---- scopes ----

#[test]
fn scope_implementations() {
    let map: HashMap<String, f64> = HashMap::from([(text("k"), 40.0)]);
    assert_eq!(eval_str("k/2", &map), Ok(20.0));
    let tree: BTreeMap<&str, f64> = BTreeMap::from([("m", 0.5)]);
    assert_eq!(eval_str("m*2", &tree), Ok(1.0));
    let pairs = vec![(text("a"), 1.0), (text("a"), 2.0)];
    assert_eq!(eval_str("a", &pairs), Ok(1.0));
    assert_eq!(eval_str("a", &&pairs[..]), Ok(1.0));
    assert_eq!(eval_str("2*pi", &()), Ok(2.0 * PI));
    // Layered: the first scope wins, functions come from either.
    let layered = ([("k", 1.0)], &Lesson);
    assert_eq!(eval_str("k*m + x(0)", &layered), Ok(0.2));
    // Built-ins cannot be shadowed.
    assert_eq!(eval_str("pi", &[("pi", 3.0)]), Ok(PI));
    // A non-finite value from the scope is an error at its use.
    assert_eq!(
        eval_str("1 + w", &[("w", f64::NAN)]).map_err(|e| e.position()),
        Err(Some(4))
    );
}

// ---- definitions ----

#[test]
fn definitions_in_dependency_order() {
    let values = resolve(&[("m", "0.1"), ("c", "2*sqrt(k*m)"), ("k", "40")], &()).expect("valid");
    let names: Vec<&str> = values.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["m", "c", "k"]);
    assert_eq!(values[0].1, 0.1);
    assert!((values[1].1 - 4.0).abs() <= 1e-15);
    assert_eq!(values[2].1, 40.0);
    assert_eq!(eval_str("c/2", &values), Ok(2.0));
}

#[test]
fn definitions_use_the_outer_scope_and_shadow_it() {
    let outer = [("g", 9.81), ("l", 100.0)];
    let values = resolve(&[("l", "0.5"), ("w2", "g/l")], &outer).expect("valid");
    assert_eq!(values[1], (text("w2"), 19.62));
    let values = resolve(&[("p", "x(0)*2")], &Lesson).expect("valid");
    assert_eq!(values[0].1, 0.2);
}

#[test]
fn circular_definitions() {
    let err = resolve(&[("c", "2*sqrt(k*m)"), ("k", "c/2"), ("m", "1")], &()).unwrap_err();
    assert_eq!(err.name(), "c");
    assert_eq!(err.to_string(), "c refers to itself through k → c");
    assert_eq!(
        err.kind(),
        &DefinitionErrorKind::Circular {
            cycle: vec![text("c"), text("k"), text("c")]
        }
    );
    assert_eq!(err.position(), Some(7));

    let err = resolve(&[("x", "1 + x")], &()).unwrap_err();
    assert_eq!(err.to_string(), "x refers to itself");
    assert_eq!(err.position(), Some(4));

    let err = resolve(
        &[("z", "1"), ("a", "b"), ("b", "c2 + z"), ("c2", "2*a")],
        &(),
    )
    .unwrap_err();
    assert_eq!(err.to_string(), "a refers to itself through b → c2 → a");
}

#[test]
fn failing_definitions_are_named() {
    let err = resolve(&[("m", "0.1"), ("c", "2*kk")], &()).unwrap_err();
    assert_eq!(err.name(), "c");
    assert_eq!(err.position(), Some(2));
    assert_eq!(err.to_string(), "c: unknown name 'kk' at column 3");

    // The failing dependency is named, not the definition that needs it.
    let err = resolve(&[("c", "2*sqrt(k*m)"), ("k", "1/0"), ("m", "1")], &()).unwrap_err();
    assert_eq!(err.name(), "k");
    assert_eq!(err.to_string(), "k: division by zero at column 2");

    let err = resolve(&[("m", " ")], &()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "m: expected a number or expression, got nothing"
    );
}

#[test]
fn definition_names() {
    let kind = |definitions: &[(&str, &str)]| resolve(definitions, &()).unwrap_err().kind().clone();
    assert_eq!(
        kind(&[("k", "1"), ("k", "2")]),
        DefinitionErrorKind::Duplicate
    );
    assert_eq!(kind(&[("pi", "3")]), DefinitionErrorKind::Reserved);
    for bad in ["", "2k", "k k", "ζ"] {
        assert_eq!(
            kind(&[(bad, "1")]),
            DefinitionErrorKind::InvalidName,
            "{bad:?}"
        );
    }
    assert_eq!(
        resolve(&[("e", "1")], &()).unwrap_err().to_string(),
        "'e' is a built-in constant and cannot be redefined"
    );
}

#[test]
fn long_chains_of_definitions_do_not_recurse() {
    let definitions: Vec<(String, String)> = (0..20_000)
        .map(|i| {
            let body = if i == 0 {
                text("1")
            } else {
                format!("a{}+1", i - 1)
            };
            (format!("a{i}"), body)
        })
        .rev()
        .collect();
    let values = resolve(&definitions, &()).expect("valid");
    assert_eq!(values[0], (text("a19999"), 20_000.0));
}

// ---- no panics, whatever the input ----

/// Pieces that expressions are made of, and some that break them.
const PIECES: &[&str] = &[
    "0", "1", "2", "9", ".", "e", "E", "1e308", "1e", "+", "-", "*", "/", "%", "^", "**", "(", ")",
    ",", " ", "\t", "k", "m", "t", "x", "n", "d", "_", "pi", "sqrt(", "max(", "atan2(", "x(",
    "fail(", "√", "−", "×", "·", "÷", "ζ", "ω", "ωn", "π", "²", "⁻", "₀", "é", "#", "\u{0}",
];

fn expression_like() -> impl Strategy<Value = String> {
    proptest::collection::vec(proptest::sample::select(PIECES), 0..40)
        .prop_map(|pieces| pieces.concat())
}

/// The contract for any input: a finite value, or an error whose position
/// lies inside the input and whose message is one line.
fn check(input: &str) -> Result<(), TestCaseError> {
    match eval_str(input, &Lesson) {
        Ok(v) => prop_assert!(v.is_finite(), "{input:?} gave {v}"),
        Err(e) => {
            let message = e.to_string();
            prop_assert!(
                !message.is_empty() && !message.contains('\n'),
                "{message:?}"
            );
            if let Some(position) = e.position() {
                prop_assert!(position <= input.chars().count(), "{input:?}: {message}");
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn arbitrary_strings_never_panic(input in any::<String>()) {
        check(&input)?;
    }

    #[test]
    fn expression_like_strings_never_panic(input in expression_like()) {
        check(&input)?;
    }

    #[test]
    fn definitions_never_panic(a in expression_like(), b in expression_like()) {
        if let Ok(values) = resolve(&[("a", a.as_str()), ("b", b.as_str())], &Lesson) {
            prop_assert!(values.iter().all(|(_, v)| v.is_finite()));
        }
    }
}
