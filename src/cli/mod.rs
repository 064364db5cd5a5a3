//! The command line: the only module that reads files, parses arguments and
//! prints. Every command returns an exit code: 0 ok, 1 the input has errors,
//! 2 usage or I/O error.

/// `print!` to stdout that never panics: a closed pipe (`bbfm ... | head`)
/// or a full disk is not a reason to crash, so write errors are ignored.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout().lock(), $($arg)*);
    }};
}

/// `eprint!` that never panics.
macro_rules! err {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stderr().lock(), $($arg)*);
    }};
}

/// `eprintln!` that never panics.
macro_rules! errln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr().lock(), $($arg)*);
    }};
}

/// `error: ...` on stderr, worded by `cli::errors` (never panics).
macro_rules! fail {
    ($($arg:tt)*) => {
        crate::cli::errors::report(format_args!($($arg)*))
    };
}

/// `println!` that never panics; see `out!`.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}

mod bundled;
mod check;
mod compare;
mod controllers;
mod default_job;
mod diff;
mod drive;
mod dump;
mod errors;
pub mod eval;
mod export;
pub mod files;
mod fmt;
pub mod fuzz;
mod import;
mod lint;
mod lsp;
mod plot;
mod sets;
mod sim;
pub mod table_input;
mod test_cases;
mod tune;
mod worlds;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Exit codes, as documented in README.
pub const OK: u8 = 0;
pub const INPUT_ERRORS: u8 = 1;
pub const USAGE: u8 = 2;

#[derive(Parser, Debug)]
#[command(
    name = "bbfm",
    version,
    about = "Behaviour-based fuzzy navigation: rule language, compiler and engine"
)]
#[command(
    after_help = "With no command, bbfm checks the paper's controller rules/bbfm.bbfm and the extended rules/bbfm-plus.bbfm, runs each on every scenarios/*.toml (each with its runs, the paper's 15), writes report/bbfm/ and report/bbfm-plus/ and prints their summaries side by side."
)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Check rule files and report every error (exit 0 clean, 1 errors, 2 I/O).
    Check {
        /// The rule files (or .fll, .fis, .fcl engines) to check.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Evaluate one decision (--set) or one per CSV row (--csv).
    Eval(eval::EvalArgs),
    /// Lint rule files: find what is wrong with a controller before it runs.
    Lint(lint::LintArgs),
    /// Explain a lint (L001...) or an error code (E0102...), by code or name.
    Explain { code: String },
    /// Simulate the robot in scenario worlds with a controller.
    Sim(sim::SimArgs),
    /// Run several controllers on the scenarios and compare with the paper's numbers.
    Compare(compare::CompareArgs),
    /// Rewrite rule files in the canonical layout (--check: only say which would change, with a diff).
    Fmt(fmt::FmtArgs),
    /// Drive a robot with a rule file over the plain UDP protocol (README "Driving a robot").
    Drive(drive::DriveArgs),
    /// Re-evaluate a drive log with another rule file and say where its decisions differ.
    Replay(drive::replay::ReplayArgs),
    /// Serve rule files to an editor: a language server (LSP) over stdio.
    Lsp,
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell) to stdout.
    Completions { shell: clap_complete::Shell },
    /// Print the IR of a rule file as JSON.
    Ir {
        /// The rule file (or .fll, .fis, .fcl engine).
        file: PathBuf,
    },
    /// Print the compiled lookup tables of a rule file as JSON.
    Tables {
        /// The rule file (or .fll, .fis, .fcl engine).
        file: PathBuf,
    },
    /// Export a controller: `--to fll` or `--to fcl` (another tool's file), `--to c` (a C99 header with `decide()`).
    Export(export::ExportArgs),
    /// Write another tool's controller (fuzzylite FLL, MATLAB FIS, IEC 61131-7 FCL) as a bbfm rule file.
    Import(import::ImportArgs),
    /// Tune a rule file's `param`s for a set of worlds with CMA-ES; writes the tuned file and a report.
    Tune(tune::TuneArgs),
    /// Where two controllers' decisions differ (exit 0 equal within the tolerance, 1 not).
    Diff(diff::DiffArgs),
    /// Decide the golden cases beside each file (NAME.cases.csv) again; exit 1 on a change, --update writes them.
    Test(test_cases::TestArgs),
    /// Draw each variable's terms over its universe (SVG or PNG), an input's --set value with its degrees.
    Plot(plot::PlotArgs),
    /// Draw a control surface: one output over two inputs, the others held (or print it as CSV).
    Surface(plot::SurfaceArgs),
    /// Generate random, solvable scenario worlds (`bbfm worlds generate --kind obstacle-field ...`).
    #[command(subcommand)]
    Worlds(worlds::WorldsCommand),
}

/// Runs the command line and returns the process exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(error) => {
            // Help and version go to stdout, usage errors to stderr.
            if error.use_stderr() {
                err!("{}", error.render());
            } else {
                out!("{}", error.render());
            }
            return ExitCode::from(if error.use_stderr() { USAGE } else { OK });
        }
    };
    let code = match cli.command {
        None => default_job::run(),
        Some(Command::Check { files }) => check::run(&files),
        Some(Command::Eval(args)) => eval::run(&args),
        Some(Command::Lint(args)) => lint::run(&args),
        Some(Command::Explain { code }) => lint::explain(&code),
        Some(Command::Sim(args)) => sim::run_cli(&args),
        Some(Command::Compare(args)) => compare::run(&args),
        Some(Command::Fmt(args)) => fmt::run(&args),
        Some(Command::Lsp) => lsp::run(),
        Some(Command::Drive(args)) => drive::run(&args),
        Some(Command::Replay(args)) => drive::replay::run(&args),
        Some(Command::Completions { shell }) => {
            use clap::CommandFactory as _;
            // Into a buffer, then printed: a closed pipe must not panic.
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "bbfm", &mut script);
            out!("{}", String::from_utf8_lossy(&script));
            OK
        }
        Some(Command::Ir { file }) => dump::ir(&file),
        Some(Command::Tables { file }) => dump::tables(&file),
        Some(Command::Export(args)) => export::run(&args),
        Some(Command::Import(args)) => import::run(&args),
        Some(Command::Tune(args)) => tune::run(&args),
        Some(Command::Diff(args)) => diff::run(&args),
        Some(Command::Test(args)) => test_cases::run(&args),
        Some(Command::Plot(args)) => plot::run_plot(&args),
        Some(Command::Surface(args)) => plot::run_surface(&args),
        Some(Command::Worlds(command)) => worlds::run(&command),
    };
    ExitCode::from(code)
}
