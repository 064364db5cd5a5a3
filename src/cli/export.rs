//! `bbfm export FILE --to c|fll|fcl [-o OUT] [--prefix NAME] [--fusion NAME] [--profile TOOL]`.

use super::files::{load_with, parse_profile};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::export::c;
use crate::interchange::profile::Profile;
use crate::interchange::{fcl, fll};
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct ExportArgs {
    /// The controller file (bbfm, or an engine bbfm imports: .fll, .fis, .fcl).
    file: PathBuf,
    /// The format to write.
    #[arg(long = "to", value_enum, value_name = "FORMAT")]
    to: Format,
    /// Write here instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    output: Option<PathBuf>,
    /// C only: the prefix of every name in the header (default: the file stem as a C identifier).
    #[arg(long, value_name = "NAME")]
    prefix: Option<String>,
    /// Export the file's named fusion NAME (`fusion NAME: ...`) instead of its default.
    #[arg(long, value_name = "NAME")]
    fusion: Option<String>,
    /// An imported engine under another tool's conventions: fuzzylite (C++), pyfuzzylite, matlab.
    #[arg(long, value_name = "TOOL", value_parser = parse_profile)]
    profile: Option<Profile>,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum Format {
    /// A C99 header with the tables and a `decide()` (same decisions as the engine).
    C,
    /// fuzzylite's FLL (reads back through `bbfm` and fuzzylite to the same decisions).
    Fll,
    /// IEC 61131-7 FCL in fuzzylite's dialect.
    Fcl,
}

pub fn run(args: &ExportArgs) -> u8 {
    let (_, controller, tables) = match load_with(&args.file, args.fusion.as_deref(), args.profile)
    {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let written = match args.to {
        Format::C => return run_c(args, &tables),
        Format::Fll => fll::write(&controller),
        Format::Fcl => fcl::write(&controller),
    };
    match written {
        Ok(text) => emit(args.output.as_deref(), &text, None),
        Err(problems) => {
            let format = if matches!(args.to, Format::Fll) {
                "FLL"
            } else {
                "FCL"
            };
            fail!("{} cannot be written as {format}:", args.file.display());
            for problem in problems {
                errln!("  - {problem}");
            }
            INPUT_ERRORS
        }
    }
}

fn run_c(args: &ExportArgs, tables: &crate::compile::Tables) -> u8 {
    let stem = args
        .file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let options = c::Options {
        prefix: args
            .prefix
            .clone()
            .unwrap_or_else(|| c::identifier_from(&stem)),
        source: args.file.display().to_string(),
    };
    match c::header(tables, &options) {
        Ok(header) => {
            let summary = format!(
                "tables {} bytes, {} bytes of arrays on the stack per decision",
                header.table_bytes, header.stack_array_bytes
            );
            emit(args.output.as_deref(), &header.text, Some(&summary))
        }
        Err(error) => {
            fail!("{error}");
            USAGE
        }
    }
}

/// The text to stdout, or to `path` with a line saying what was written.
fn emit(path: Option<&Path>, text: &str, summary: Option<&str>) -> u8 {
    let Some(path) = path else {
        out!("{text}");
        return OK;
    };
    if let Err(error) = std::fs::write(path, text) {
        fail!("cannot write `{}`: {error}", path.display());
        return USAGE;
    }
    match summary {
        Some(summary) => outln!("wrote {}: {} bytes; {summary}", path.display(), text.len()),
        None => outln!("wrote {}: {} bytes", path.display(), text.len()),
    }
    OK
}
