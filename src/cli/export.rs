//! `bbfm export FILE --to c [-o OUT] [--prefix NAME] [--fusion NAME]`.

use super::files::load_with_fusion;
use super::{OK, USAGE};
use crate::export::c;
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct ExportArgs {
    /// The rule file.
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
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum Format {
    /// A C99 header with the tables and a `decide()` (same decisions as the engine).
    C,
}

pub fn run(args: &ExportArgs) -> u8 {
    let (_, _, tables) = match load_with_fusion(&args.file, args.fusion.as_deref()) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let Format::C = args.to;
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
    let header = match c::header(&tables, &options) {
        Ok(header) => header,
        Err(error) => {
            errln!("error: {error}");
            return USAGE;
        }
    };
    match &args.output {
        None => {
            out!("{}", header.text);
            OK
        }
        Some(path) => write(path, &header),
    }
}

fn write(path: &Path, header: &c::Header) -> u8 {
    if let Err(error) = std::fs::write(path, &header.text) {
        errln!("error: cannot write `{}`: {error}", path.display());
        return USAGE;
    }
    outln!(
        "wrote {}: {} bytes; tables {} bytes, {} bytes of arrays on the stack per decision",
        path.display(),
        header.text.len(),
        header.table_bytes,
        header.stack_array_bytes
    );
    OK
}
