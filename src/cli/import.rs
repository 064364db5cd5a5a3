//! `bbfm import FILE [--from FORMAT] [-o OUT.bbfm]`: another tool's
//! controller as a bbfm rule file that reads back to the same IR.

use super::files::{apply_profile, parse_profile, read_source, report};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::frontend::{Format, analyse_as};
use crate::interchange::bbfm_text;
use crate::interchange::profile::Profile;
use crate::ir::Controller;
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
    let analysis = analyse_as(&source, format);
    report(&source, &analysis.diagnostics);
    if analysis.diagnostics.iter().any(|d| d.is_error()) {
        return INPUT_ERRORS;
    }
    let mut controller = analysis.controller;
    let mut header = format!(
        "Imported by bbfm {} from {} ({}).",
        env!("CARGO_PKG_VERSION"),
        source.name,
        format.name()
    );
    if let Some(profile) = args.profile {
        if let Err(code) = apply_profile(&args.file, &mut controller, profile) {
            return code;
        }
        fix_resolutions(&mut controller);
        header.push_str(&format!(
            "\nWith {}'s conventions (--profile {}).",
            profile.name(),
            profile.name()
        ));
    }
    let text = match bbfm_text::write(&controller, &header) {
        Ok(text) => text,
        Err(problems) => {
            fail!("{} cannot be written as a bbfm rule file:", source.name);
            for problem in problems {
                errln!("  - {problem}");
            }
            return INPUT_ERRORS;
        }
    };
    if let Err(difference) = reads_back(&controller, &text) {
        fail!(
            "internal: the rule file written for {} does not read back to the same controller ({difference}); please report this",
            source.name
        );
        return USAGE;
    }
    match &args.output {
        None => {
            out!("{text}");
            OK
        }
        Some(path) => match std::fs::write(path, &text) {
            Ok(()) => {
                outln!("wrote {} ({} bytes)", path.display(), text.len());
                OK
            }
            Err(error) => {
                fail!("cannot write `{}`: {error}", path.display());
                USAGE
            }
        },
    }
}

/// After a profile, an output's sampling is settled: it is the file's
/// resolution, which the rule file then writes as `midpoints N`; on
/// MATLAB's grid of steps (no midpoints) the file's resolution means
/// nothing, and the rule file has no way to say it.
pub(super) fn fix_resolutions(controller: &mut Controller) {
    if let crate::ir::Fusion::Aggregate { outputs, .. } = &mut controller.fusion {
        for (setting, output) in outputs.iter_mut().zip(&controller.outputs) {
            if output.midpoints.is_some() || output.step.is_some() {
                setting.resolution = output.midpoints;
            }
        }
    }
}

/// Whether `text` means what `controller` means (the IR without spans).
pub(super) fn reads_back(controller: &Controller, text: &str) -> Result<(), String> {
    let written = analyse_as(&SourceFile::new("written", text.to_string()), Format::Bbfm);
    if let Some(error) = written.diagnostics.iter().find(|d| d.is_error()) {
        return Err(format!("{} {}", error.code, error.message));
    }
    let meaning = |c: &Controller| serde_json::to_string(c).unwrap_or_default();
    // The text carries the numbers the engine sees, not a rule file's
    // `param` declarations (they are for `bbfm tune`).
    let mut numbers = controller.clone();
    numbers.tuning = Default::default();
    if meaning(&written.controller) == meaning(&numbers) {
        Ok(())
    } else {
        Err("the IR differs".into())
    }
}
