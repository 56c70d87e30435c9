//! Randomised robustness run of `zeta::expr`: parses and evaluates N inputs
//! (structured random expressions, mutations of valid ones, random pieces of
//! expressions, arbitrary Unicode, deep nesting, sets of definitions) and
//! counts Ok, Err and panics. Every Ok must be finite.
//!
//! `cargo run --release --example fuzz_expr -- 10000000 [seed]`, or
//! `cargo run --release --example fuzz_expr -- exhaustive 5` for every
//! string of up to 5 symbols of a small alphabet.
//! Exits with status 1 if any input panicked or broke the contract: a
//! non-finite value, an empty or multi-line message, or a position outside
//! the input.

use std::panic::{self, AssertUnwindSafe};
use std::process::ExitCode;
use std::time::Instant;

use zeta::expr::{Arity, CallError, Expr, Scope, resolve};

/// SplitMix64: a small, fast, deterministic generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (`n` > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

/// The variables and functions a lesson would provide.
struct Lesson;

impl Scope for Lesson {
    fn var(&self, name: &str) -> Option<f64> {
        Some(match name {
            "m" => 0.1,
            "c" => 0.5,
            "k" => 40.0,
            "t" => 0.25,
            "zeta" => 0.125,
            "omega_n" => 20.0,
            "big" => 1e308,
            "tiny" => 1e-308,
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
            "env" => one(|t| (-2.5 * t).exp()),
            "inf" => one(|_| f64::INFINITY),
            "fail" => Err(CallError::Failed("refused".to_string())),
            _ => return None,
        })
    }
}

const NUMBERS: &[&str] = &[
    "0",
    "1",
    "2",
    "40",
    "0.1",
    "1.",
    "2.5e-3",
    "1e308",
    "1e-308",
    "1e999",
    "9e99",
    "1E3",
    "0.000001",
    "123456789012345678901234567890",
];
const NAMES: &[&str] = &[
    "m", "c", "k", "t", "zeta", "omega_n", "big", "tiny", "pi", "e", "kk", "ζ", "ωn", "π", "ω",
    "x0", "_",
];
const FUNCTIONS: &[&str] = &[
    "sqrt", "exp", "ln", "log10", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh",
    "cosh", "tanh", "asinh", "acosh", "atanh", "abs", "floor", "ceil", "round", "signum", "max",
    "min", "x", "env", "inf", "fail", "foo", "log",
];
const OPERATORS: &[&str] = &[
    "+", "-", "*", "/", "%", "^", "**", " + ", " - ", "·", "×", "÷", "−",
];
const PIECES: &[&str] = &[
    "0", "1", "2", "9", ".", "e", "E", "1e", "e1", "+", "-", "*", "/", "%", "^", "(", ")", ",",
    " ", "\t", "\n", "k", "m", "x", "n", "d", "_", "pi", "sqrt(", "max(", "x(", "f(", "√", "−",
    "×", "·", "⋅", "÷", "ζ", "ω", "ωn", "ωd", "π", "λ", "²", "³", "⁻", "₀", "ₙ", "é", "#", "=",
    "\u{0}", "\u{a0}", "\u{feff}", "(,)", ",,", "((", "))",
];

/// A random expression that is well formed (its value may still be an error).
fn expression(rng: &mut Rng, depth: usize) -> String {
    let leaf = depth == 0 || rng.chance(30);
    if leaf {
        return match rng.below(3) {
            0 => rng.pick(NUMBERS).to_string(),
            _ => rng.pick(NAMES).to_string(),
        };
    }
    match rng.below(7) {
        0 | 1 => format!(
            "{}{}{}",
            expression(rng, depth - 1),
            rng.pick(OPERATORS),
            expression(rng, depth - 1)
        ),
        2 => format!("({})", expression(rng, depth - 1)),
        3 => format!(
            "{}{}",
            rng.pick(&["-", "+", "−", "--"]),
            expression(rng, depth - 1)
        ),
        4 => {
            let count = 1 + rng.below(3);
            let args: Vec<String> = (0..count).map(|_| expression(rng, depth - 1)).collect();
            format!(
                "{}({})",
                rng.pick(FUNCTIONS),
                args.join(rng.pick(&[",", ", "]))
            )
        }
        5 => format!("√{}", expression(rng, depth - 1)),
        _ => format!(
            "{}{}",
            expression(rng, depth - 1),
            rng.pick(&["²", "³", "⁻¹", "²³"])
        ),
    }
}

/// `valid` with a few random characters inserted, deleted or replaced.
fn mutate(rng: &mut Rng, valid: &str) -> String {
    let mut chars: Vec<char> = valid.chars().collect();
    for _ in 0..1 + rng.below(3) {
        let at = rng.below(chars.len() + 1);
        match rng.below(3) {
            0 => {
                chars.splice(at..at, rng.pick(PIECES).chars());
            }
            1 if at < chars.len() => {
                chars.remove(at);
            }
            _ if at < chars.len() => {
                let piece: Vec<char> = rng.pick(PIECES).chars().collect();
                chars.splice(at..at + 1, piece);
            }
            _ => chars.push(')'),
        }
    }
    chars.into_iter().collect()
}

fn pieces(rng: &mut Rng) -> String {
    (0..rng.below(40)).map(|_| rng.pick(PIECES)).collect()
}

/// Arbitrary Unicode scalar values, biased towards ASCII.
fn unicode(rng: &mut Rng) -> String {
    (0..rng.below(30))
        .filter_map(|_| {
            let limit = if rng.chance(70) { 0x80 } else { 0x11_0000 };
            char::from_u32(rng.below(limit) as u32)
        })
        .collect()
}

fn nesting(rng: &mut Rng) -> String {
    let open = rng.below(300);
    let close = if rng.chance(50) { open } else { rng.below(300) };
    format!(
        "{}{}{}",
        "(".repeat(open),
        rng.pick(&["1", "", "k", ","]),
        ")".repeat(close)
    )
}

fn input(rng: &mut Rng) -> String {
    match rng.below(10) {
        0..=2 => {
            let depth = 1 + rng.below(5);
            expression(rng, depth)
        }
        3..=5 => {
            let depth = 1 + rng.below(4);
            let valid = expression(rng, depth);
            mutate(rng, &valid)
        }
        6 | 7 => pieces(rng),
        8 => unicode(rng),
        _ => nesting(rng),
    }
}

/// What one input did.
enum Outcome {
    Ok,
    Err,
    /// A finite value or a proper error was not what came back.
    Violation(String),
}

#[derive(Default)]
struct Tally {
    ok: u64,
    err: u64,
    panics: u64,
    violations: u64,
}

impl Tally {
    fn record(&mut self, input: &str, outcome: std::thread::Result<Outcome>) {
        match outcome {
            Ok(Outcome::Ok) => self.ok += 1,
            Ok(Outcome::Err) => self.err += 1,
            Ok(Outcome::Violation(what)) => {
                self.violations += 1;
                if self.violations <= 10 {
                    eprintln!("{what} for {input:?}");
                }
            }
            Err(_) => {
                self.panics += 1;
                if self.panics <= 10 {
                    eprintln!("panic for {input:?}");
                }
            }
        }
    }
}

/// Checks an error's message (one non-empty line) and position (inside the input).
fn judge_error(message: String, position: Option<usize>, input_len: usize) -> Outcome {
    if message.is_empty() || message.contains('\n') {
        Outcome::Violation(format!("bad message {message:?}"))
    } else if position.is_some_and(|p| p > input_len) {
        Outcome::Violation(format!("position {position:?} outside the input"))
    } else {
        Outcome::Err
    }
}

fn judge_value(value: f64) -> Outcome {
    if value.is_finite() {
        Outcome::Ok
    } else {
        Outcome::Violation(format!("non-finite value {value}"))
    }
}

/// Parses and evaluates `input`.
fn run_one(input: &str) -> Outcome {
    let len = input.chars().count();
    let expr = match Expr::parse(input) {
        Ok(expr) => expr,
        Err(e) => return judge_error(e.to_string(), e.position(), len),
    };
    let _ = (expr.variables(), expr.functions());
    match expr.eval(&Lesson) {
        Ok(value) => judge_value(value),
        Err(e) => judge_error(e.to_string(), e.position(), len),
    }
}

/// Resolves three definitions that may refer to each other.
fn run_definitions(bodies: &[String]) -> Outcome {
    const NAMES: [&str; 3] = ["a", "b", "k"];
    let definitions: Vec<(&str, &str)> = NAMES
        .into_iter()
        .zip(bodies.iter().map(String::as_str))
        .collect();
    match resolve(&definitions, &Lesson) {
        Ok(values) => values
            .iter()
            .map(|&(_, v)| judge_value(v))
            .find(|o| matches!(o, Outcome::Violation(_)))
            .unwrap_or(Outcome::Ok),
        Err(e) => {
            let failed = NAMES.iter().position(|&n| n == e.name());
            let len = failed
                .and_then(|i| bodies.get(i))
                .map_or(0, |body| body.chars().count());
            judge_error(e.to_string(), e.position(), len)
        }
    }
}

/// `count` random inputs from `seed`; every 20th is a set of definitions.
fn random(count: u64, seed: u64, tally: &mut Tally) {
    let mut rng = Rng(seed);
    for i in 0..count {
        if i % 20 == 19 {
            let bodies: Vec<String> = (0..3)
                .map(|_| {
                    let name = rng.pick(&["a", "b", "k", "m", "a+b", "2*k"]);
                    let depth = 1 + rng.below(3);
                    let body = expression(&mut rng, depth);
                    format!("{body}{}{name}", rng.pick(OPERATORS))
                })
                .collect();
            let outcome = panic::catch_unwind(AssertUnwindSafe(|| run_definitions(&bodies)));
            tally.record(&format!("{bodies:?}"), outcome);
        } else {
            let text = input(&mut rng);
            let outcome = panic::catch_unwind(AssertUnwindSafe(|| run_one(&text)));
            tally.record(&text, outcome);
        }
    }
}

/// The symbols of the exhaustive mode.
const SYMBOLS: &[&str] = &[
    "1", "0", "e", ".", "+", "-", "*", "/", "^", "(", ")", ",", " ", "k", "x(", "√", "²", "⁻", "ω",
    "n",
];

/// Every string of 1 to `max_len` symbols of [`SYMBOLS`]; returns how many.
fn exhaustive(max_len: usize, tally: &mut Tally) -> u64 {
    let mut count = 0;
    for len in 1..=max_len {
        let mut digits = vec![0usize; len];
        loop {
            let text: String = digits.iter().map(|&d| SYMBOLS[d]).collect();
            let outcome = panic::catch_unwind(AssertUnwindSafe(|| run_one(&text)));
            tally.record(&text, outcome);
            count += 1;
            // Next combination, like an odometer; done when it wraps around.
            let Some(position) = digits.iter().position(|&d| d + 1 < SYMBOLS.len()) else {
                break;
            };
            digits[position] += 1;
            digits[..position].fill(0);
        }
    }
    count
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |i: usize, default: u64| {
        args.get(i)
            .and_then(|a: &String| a.parse().ok())
            .unwrap_or(default)
    };
    panic::set_hook(Box::new(|_| {}));
    let mut tally = Tally::default();
    let started = Instant::now();
    let (count, mode) = if args.first().map(String::as_str) == Some("exhaustive") {
        let max_len = number(1, 4) as usize;
        let count = exhaustive(max_len, &mut tally);
        (count, format!("exhaustive, up to {max_len} symbols"))
    } else {
        let (count, seed) = (number(0, 1_000_000), number(1, 1));
        random(count, seed, &mut tally);
        (count, format!("random, seed {seed}"))
    };
    println!(
        "mode: {mode}\ninputs: {count}\nok: {}\nerr: {}\npanics: {}\ncontract violations: {}\nelapsed: {:.1} s",
        tally.ok,
        tally.err,
        tally.panics,
        tally.violations,
        started.elapsed().as_secs_f64()
    );
    if tally.panics == 0 && tally.violations == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
