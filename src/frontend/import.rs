//! `bbfm import` as a library call: another tool's controller file as a
//! bbfm rule file that reads back to the same IR (the CLI and the Python
//! package's `import_engine` both call it).

use super::{Format, analyse_as};
use crate::diagnostic::Diagnostic;
use crate::interchange::bbfm_text;
use crate::interchange::profile::{self, Profile};
use crate::ir::{Controller, Fusion};
use crate::source::SourceFile;

/// Why a file was not imported.
#[derive(Debug)]
pub enum ImportFailure {
    /// The file's diagnostics, errors among them.
    Diagnostics(Vec<Diagnostic>),
    /// A profile given for a controller that is not an imported engine.
    NotAnEngine { fusion: String },
    /// What the rule language cannot say, one line each.
    Unwritable(Vec<String>),
    /// The written text does not read back to the controller (a bug of bbfm).
    DoesNotReadBack(String),
}

/// The imported rule file.
#[derive(Debug)]
pub struct Imported {
    pub text: String,
    /// The file's warnings.
    pub warnings: Vec<Diagnostic>,
}

/// `source` (read as `format`) as rule-file text, under `profile`'s
/// conventions if one is given.
pub fn rule_file(
    source: &SourceFile,
    format: Format,
    profile: Option<Profile>,
) -> Result<Imported, ImportFailure> {
    let analysis = analyse_as(source, format);
    if analysis.has_errors() {
        return Err(ImportFailure::Diagnostics(analysis.diagnostics));
    }
    let mut controller = analysis.controller;
    let mut header = format!(
        "Imported by bbfm {} from {} ({}).",
        env!("CARGO_PKG_VERSION"),
        source.name,
        format.name()
    );
    if let Some(profile) = profile {
        if !matches!(controller.fusion, Fusion::Aggregate { .. }) {
            return Err(ImportFailure::NotAnEngine {
                fusion: controller.fusion.strategy().to_string(),
            });
        }
        profile::apply(profile, &mut controller);
        fix_resolutions(&mut controller);
        header.push_str(&format!(
            "\nWith {}'s conventions (--profile {}).",
            profile.name(),
            profile.name()
        ));
    }
    let text = bbfm_text::write(&controller, &header).map_err(|problems| {
        ImportFailure::Unwritable(problems.iter().map(ToString::to_string).collect())
    })?;
    reads_back(&controller, &text).map_err(ImportFailure::DoesNotReadBack)?;
    Ok(Imported {
        text,
        warnings: analysis.diagnostics,
    })
}

/// After a profile, an output's sampling is settled: it is the file's
/// resolution, which the rule file then writes as `midpoints N`; on
/// MATLAB's grid of steps (no midpoints) the file's resolution means
/// nothing, and the rule file has no way to say it.
pub fn fix_resolutions(controller: &mut Controller) {
    if let Fusion::Aggregate { outputs, .. } = &mut controller.fusion {
        for (setting, output) in outputs.iter_mut().zip(&controller.outputs) {
            if output.midpoints.is_some() || output.step.is_some() {
                setting.resolution = output.midpoints;
            }
        }
    }
}

/// Whether `text` means what `controller` means (the IR without spans).
pub fn reads_back(controller: &Controller, text: &str) -> Result<(), String> {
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
