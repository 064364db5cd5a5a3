//! What `--controller` and `--controllers` name: a rule file, a controller
//! named in `rules/controllers.toml` (a rule file with one of its named
//! fusions selected and behaviours left out),
//! or a built-in baseline.

use super::files::{read_source, report};
use super::{INPUT_ERRORS, USAGE};
use crate::baseline::Baseline;
use crate::diagnostic::Problem;
use crate::engine::Engine;
use crate::sim::controller::{Command, Controller, FuzzyController, Sensed};
use crate::source::Span;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Where the named controllers are listed.
pub const NAMED: &str = "rules/controllers.toml";

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Named {
    rules: String,
    #[serde(default)]
    disable: Vec<String>,
    /// One of the rule file's named fusions, instead of its default.
    #[serde(default)]
    fusion: Option<String>,
    #[serde(default)]
    #[allow(dead_code)] // documentation for the reader of the file
    description: Option<String>,
}

/// Any controller the simulator can run.
#[derive(Debug, Clone)]
pub enum SimController {
    Fuzzy(Box<FuzzyController>),
    Baseline(Baseline),
}

impl Controller for SimController {
    fn behaviours(&self) -> Vec<String> {
        match self {
            SimController::Fuzzy(c) => c.behaviours(),
            SimController::Baseline(c) => c.behaviours(),
        }
    }

    fn decide(&mut self, sensed: &Sensed) -> Command {
        match self {
            SimController::Fuzzy(c) => c.decide(sensed),
            SimController::Baseline(c) => c.decide(sensed),
        }
    }
}

/// A resolved controller and the name results are shown under.
#[derive(Debug, Clone)]
pub struct Resolved {
    pub name: String,
    pub controller: SimController,
    /// The rule file it was built from, if any (what `--watch` watches).
    pub rules: Option<PathBuf>,
}

/// The named controllers of `rules/controllers.toml`, or the exit code after
/// reporting why the file is malformed. A missing file names nothing.
fn named() -> Result<BTreeMap<String, Named>, u8> {
    let path = Path::new(NAMED);
    if !path.is_file() {
        return Ok(BTreeMap::new());
    }
    let source = read_source(path)?;
    toml::from_str(&source.text).map_err(|error| {
        let at = error.span().map(|r| Span::new(r.start, r.end)).unwrap_or_default();
        let problem = Problem::ControllersInvalid {
            message: error.message().to_string(),
            help: "each entry is `[NAME]` with `rules = \"FILE.bbfm\"` and optionally `disable = [\"behaviour\", ...]`, `fusion = \"NAME\"` and `description`".into(),
        };
        report(&source, &[problem.at(at)]);
        INPUT_ERRORS
    })
}

/// Every name `resolve` knows besides file paths: the named controllers,
/// then the built-in baselines.
pub fn known_names() -> Result<Vec<String>, u8> {
    let mut names: Vec<String> = named()?.into_keys().collect();
    names.extend(crate::baseline::NAMES.iter().map(|n| n.to_string()));
    Ok(names)
}

/// A rule file as a controller, with its named fusion `fusion` (if any)
/// active and the `disable` behaviours left out.
fn fuzzy(path: &Path, fusion: Option<&str>, disable: &[String]) -> Result<SimController, u8> {
    let (_, mut ir, _) = super::files::load(path)?;
    if let Some(name) = fusion
        && let Err(message) = ir.select_fusion(name)
    {
        fail!("{}: {message}", path.display());
        return Err(INPUT_ERRORS);
    }
    for name in disable {
        if let Err(message) = ir.disable_behaviour(name) {
            fail!("{}: {message}", path.display());
            return Err(INPUT_ERRORS);
        }
    }
    let tables = crate::compile::compile(&ir);
    if tables.priority.is_empty() {
        fail!(
            "{}: no behaviour is left to drive the robot\n  = help: disable fewer behaviours",
            path.display()
        );
        return Err(INPUT_ERRORS);
    }
    match FuzzyController::new(Engine::new(tables)) {
        Ok(c) => Ok(SimController::Fuzzy(Box::new(c))),
        Err(message) => {
            fail!("{}: {message}", path.display());
            Err(INPUT_ERRORS)
        }
    }
}

/// Resolves `spec`: an existing file is a rule file; otherwise a name.
pub fn resolve(spec: &str) -> Result<Resolved, u8> {
    if spec.is_empty() {
        fail!("an empty controller name");
        return Err(USAGE);
    }
    let path = PathBuf::from(spec);
    if path.exists() {
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| spec.to_string());
        return Ok(Resolved {
            name,
            controller: fuzzy(&path, None, &[])?,
            rules: Some(path),
        });
    }
    let named = named()?;
    if let Some(entry) = named.get(spec) {
        let folder = Path::new(NAMED).parent().unwrap_or(Path::new("."));
        let rules = folder.join(&entry.rules);
        return Ok(Resolved {
            name: spec.to_string(),
            controller: fuzzy(&rules, entry.fusion.as_deref(), &entry.disable)?,
            rules: Some(rules),
        });
    }
    if let Some(baseline) = Baseline::by_name(spec) {
        return Ok(Resolved {
            name: spec.to_string(),
            controller: SimController::Baseline(baseline),
            rules: None,
        });
    }
    let mut names: Vec<&str> = named.keys().map(String::as_str).collect();
    names.extend(crate::baseline::NAMES);
    fail!(
        "`{spec}` is neither a rule file nor a known controller\n  = help: give a path to a .bbfm file, or one of: {}",
        names.join(", ")
    );
    Err(USAGE)
}
