//! `bbfm import FILE [--from FORMAT] [-o OUT.bbfm]`: another tool's
//! controller as a bbfm rule file that reads back to the same IR.

use super::files::{parse_profile, read_source, report};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::frontend::Format;
use crate::frontend::import::{ImportFailure, rule_file};
use crate::interchange::profile::Profile;
use crate::source::SourceFile;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct ImportArgs {
    /// The controller file: fuzzylite `.fll`, MATLAB `.fis`, IEC 61131-7 `.fcl`.
    file: PathBuf,
    /// Its format (fll, fis, fcl); by default the file's extension says.
    #[arg(long = "from", value_name = "FORMAT", value_parser = parse_format)]
    from: Option<Format>,
    /// Write the engine under another tool's conventions: fuzzylite (C++), pyfuzzylite, matlab.
    #[arg(long, value_name = "TOOL", value_parser = parse_profile)]
    profile: Option<Profile>,
    /// Write the rule file here instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    output: Option<PathBuf>,
}

fn parse_format(name: &str) -> Result<Format, String> {
    Format::from_name(name)
        .ok_or_else(|| format!("`{name}` is not a format (fll, fis, fcl or bbfm)"))
}

pub fn run(args: &ImportArgs) -> u8 {
    let source = match read_source(&args.file) {
        Ok(source) => source,
        Err(code) => return code,
    };
    let format = args.from.unwrap_or_else(|| Format::of(&source.name));
    let imported = match rule_file(&source, format, args.profile) {
        Ok(imported) => imported,
        Err(failure) => return failed(args, &source, failure),
    };
    report(&source, &imported.warnings);
    match &args.output {
        None => {
            out!("{}", imported.text);
            OK
        }
        Some(path) => match std::fs::write(path, &imported.text) {
            Ok(()) => {
                outln!("wrote {} ({} bytes)", path.display(), imported.text.len());
                OK
            }
            Err(error) => {
                fail!("cannot write `{}`: {error}", path.display());
                USAGE
            }
        },
    }
}

/// Reports why the import failed; the exit code.
fn failed(args: &ImportArgs, source: &SourceFile, failure: ImportFailure) -> u8 {
    match failure {
        ImportFailure::Diagnostics(diagnostics) => {
            report(source, &diagnostics);
            INPUT_ERRORS
        }
        ImportFailure::NotAnEngine { fusion } => {
            let profile = args.profile.map_or("", |p| p.name());
            fail!(
                "{}: `--profile {profile}` sets the conventions of an imported engine (the aggregate fusion); this controller's fusion is {fusion}",
                args.file.display(),
            );
            USAGE
        }
        ImportFailure::Unwritable(problems) => {
            fail!("{} cannot be written as a bbfm rule file:", source.name);
            for problem in problems {
                errln!("  - {problem}");
            }
            INPUT_ERRORS
        }
        ImportFailure::DoesNotReadBack(difference) => {
            fail!(
                "internal: the rule file written for {} does not read back to the same controller ({difference}); please report this",
                source.name
            );
            USAGE
        }
    }
}
