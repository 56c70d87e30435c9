//! The `zeta` binary: everything lives in the library.

use std::process::ExitCode;

fn main() -> ExitCode {
    zeta::cli::run(std::env::args_os())
}
