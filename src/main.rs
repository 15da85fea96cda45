//! The `amdm` binary: argument parsing only; all work happens in the library.

mod cli;

fn main() {
    std::process::exit(cli::run());
}
