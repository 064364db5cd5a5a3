//! The fuzz targets: one per kind of file a user hands bbfm, each running
//! what the CLI runs on that kind (check, lint, import, eval with hostile
//! numbers, every export, a short simulation). A case passes when it ends in
//! diagnostics or a result; it fails when the pipeline panics, says
//! "internal", or writes a file that its own reader rejects.

use crate::cli::table_input::{self, Layout};
use crate::compile::{Tables, compile};
use crate::diagnostic::Problem;
use crate::engine::Engine;
use crate::export::c;
use crate::frontend::{Format, analyse_as};
use crate::interchange::profile::{self, Profile};
use crate::interchange::{bbfm_text, fcl, fll};
use crate::ir::{Controller, Fusion};
use crate::lint::Options;
use crate::render::{render, summary};
use crate::sim::controller::FuzzyController;
use crate::sim::run::run_recording;
use crate::sim::scenario::{self, Scenario};
use crate::source::{SourceFile, Span};
use std::path::Path;

/// The kinds of input the fuzzer feeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    Bbfm,
    Fll,
    Fis,
    Fcl,
    Scenario,
    MapYaml,
    MapPgm,
    Csv,
    Fld,
}

impl Target {
    pub const ALL: [Target; 9] = [
        Target::Bbfm,
        Target::Fll,
        Target::Fis,
        Target::Fcl,
        Target::Scenario,
        Target::MapYaml,
        Target::MapPgm,
        Target::Csv,
        Target::Fld,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Target::Bbfm => "bbfm",
            Target::Fll => "fll",
            Target::Fis => "fis",
            Target::Fcl => "fcl",
            Target::Scenario => "scenario",
            Target::MapYaml => "map-yaml",
            Target::MapPgm => "map-pgm",
            Target::Csv => "csv",
            Target::Fld => "fld",
        }
    }

    /// The extension a crashing input is saved with, so that `bbfm` reads it as this kind.
    pub fn extension(self) -> &'static str {
        match self {
            Target::Bbfm => "bbfm",
            Target::Fll => "fll",
            Target::Fis => "fis",
            Target::Fcl => "fcl",
            Target::Scenario => "toml",
            Target::MapYaml => "yaml",
            Target::MapPgm => "pgm",
            Target::Csv => "csv",
            Target::Fld => "fld",
        }
    }

    pub fn from_name(name: &str) -> Option<Target> {
        Target::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The kind a file's name says (a saved crash, a regression fixture).
    pub fn of_path(path: &Path) -> Option<Target> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        Target::ALL.into_iter().find(|t| t.extension() == extension)
    }

    fn format(self) -> Option<Format> {
        match self {
            Target::Bbfm => Some(Format::Bbfm),
            Target::Fll => Some(Format::Fll),
            Target::Fis => Some(Format::Fis),
            Target::Fcl => Some(Format::Fcl),
            _ => None,
        }
    }
}

/// What the fixed parts of the non-controller targets are: the paper's
/// controller (for CSV rows and simulations) and a scenario with a map.
pub struct Fixtures {
    pub paper: Tables,
    pub scenario_text: String,
    pub map_yaml: Vec<u8>,
    pub map_pgm: Vec<u8>,
}

impl Fixtures {
    /// Reads the bundled files under `root` (the repository).
    pub fn load(root: &Path) -> Result<Fixtures, String> {
        let read = |p: &str| std::fs::read(root.join(p)).map_err(|e| format!("{p}: {e}"));
        let paper_text = String::from_utf8_lossy(&read("rules/bbfm.bbfm")?).into_owned();
        let (_, paper) = crate::frontend::build(&SourceFile::new("bbfm.bbfm", paper_text))
            .map_err(|_| "rules/bbfm.bbfm has errors".to_string())?;
        let scenario_text = String::from_utf8_lossy(&read("scenarios/office1.toml")?).into_owned();
        Ok(Fixtures {
            paper,
            scenario_text,
            map_yaml: read("scenarios/maps/office1.yaml")?,
            map_pgm: read("scenarios/maps/office1.pgm")?,
        })
    }
}

/// Runs one case; `Err` is a finding (a panic is caught by the caller).
pub fn run(target: Target, bytes: &[u8], fixtures: &Fixtures) -> Result<(), String> {
    let name = format!("case.{}", target.extension());
    if target == Target::MapPgm {
        return scenario_with_map(fixtures, &fixtures.map_yaml, bytes);
    }
    let Some(source) = source_of(&name, bytes) else {
        return Ok(());
    };
    if let Some(format) = target.format() {
        return controller_file(&source, format);
    }
    match target {
        Target::Scenario => scenario_file(&source, fixtures),
        Target::MapYaml => scenario_with_map(fixtures, source.text.as_bytes(), &fixtures.map_pgm),
        Target::Csv => table_file(&source, Layout::Csv, &fixtures.paper),
        _ => table_file(&source, Layout::Fld, &fixtures.paper),
    }
}

/// The text as `cli::files::read_source` makes it, or `None` after rendering
/// the not-UTF-8 error as the CLI does.
fn source_of(name: &str, bytes: &[u8]) -> Option<SourceFile> {
    let bytes = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes);
    match std::str::from_utf8(bytes) {
        Ok(text) => Some(SourceFile::new(name, text.to_string())),
        Err(error) => {
            let at = error.valid_up_to();
            let file = SourceFile::new(name, String::from_utf8_lossy(bytes).into_owned());
            shown(&file, &[Problem::NotUtf8.at(Span::new(at, at + 1))]);
            None
        }
    }
}

/// Renders diagnostics as the CLI prints them (the renderer is part of the
/// pipeline: a span past the end of a line must not panic it).
fn shown(file: &SourceFile, diagnostics: &[crate::diagnostic::Diagnostic]) {
    if !diagnostics.is_empty() {
        std::hint::black_box(render(file, diagnostics));
        std::hint::black_box(summary(file, diagnostics));
    }
}

/// `bbfm check`, `lint`, `import`, `eval` (every fusion and profile), `export --to c|fll|fcl`
/// and a short `sim` of a controller file.
fn controller_file(source: &SourceFile, format: Format) -> Result<(), String> {
    let analysis = analyse_as(source, format);
    shown(source, &analysis.diagnostics);
    let options = Options {
        max_findings: Some(crate::lint::MAX_FINDINGS),
        ..Options::default()
    };
    shown(source, &crate::frontend::lint_file(source, &options));
    if analysis.has_errors() {
        return Ok(());
    }
    let controller = analysis.controller;
    import(&controller, "")?;
    if crate::check::not_a_controller(&controller).is_some() {
        return Ok(());
    }
    let tables = compile(&controller);
    decisions(&tables)?;
    exports(&controller, &tables)?;
    for alternative in &controller.alternatives {
        let mut chosen = controller.clone();
        if chosen.select_fusion(&alternative.name).is_ok() {
            let tables = compile(&chosen);
            decisions(&tables)?;
            exports(&chosen, &tables)?;
        }
    }
    if matches!(controller.fusion, Fusion::Aggregate { .. }) {
        for profile in Profile::ALL {
            let mut conventions = controller.clone();
            profile::apply(profile, &mut conventions);
            decisions(&compile(&conventions))?;
            crate::frontend::import::fix_resolutions(&mut conventions);
            import(&conventions, profile.name())?;
        }
    }
    if let Ok(mut driver) = FuzzyController::new(Engine::new(tables)) {
        let fixtures = short_scenario();
        if let Ok(scenario) = fixtures {
            std::hint::black_box(run_recording(&scenario, &mut driver, 1, true));
        }
    }
    Ok(())
}

/// `bbfm import --from bbfm` (and `--profile`): the written rule file must read back.
fn import(controller: &Controller, profile: &str) -> Result<(), String> {
    let Ok(text) = bbfm_text::write(controller, "Fuzzed.") else {
        return Ok(());
    };
    crate::frontend::import::reads_back(controller, &text).map_err(|difference| {
        format!(
            "internal: import{profile} writes a rule file that does not read back ({difference})"
        )
    })
}

/// The inputs `bbfm eval` is given: the ends and middle of every universe,
/// then one input at a time NaN, infinite or far outside.
fn hostile_inputs(tables: &Tables) -> Vec<Vec<f64>> {
    let middle: Vec<f64> = tables
        .inputs
        .iter()
        .map(|i| 0.5 * (i.min + i.max))
        .collect();
    let mut cases = vec![
        middle.clone(),
        tables.inputs.iter().map(|i| i.min).collect(),
        tables.inputs.iter().map(|i| i.max).collect(),
    ];
    for k in 0..tables.inputs.len().min(8) {
        for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1e300, 1e300] {
            let mut case = middle.clone();
            case[k] = value;
            cases.push(case);
        }
    }
    cases
}

/// Every way `bbfm eval` decides: `--set` (traced, text and JSON) and `--csv` (untraced).
fn decisions(tables: &Tables) -> Result<(), String> {
    let mut engine = Engine::new(tables.clone());
    for inputs in hostile_inputs(tables) {
        std::hint::black_box(engine.decide(&inputs).map(<[f64]>::to_vec).ok());
        if let Ok(trace) = engine.decide_traced(&inputs) {
            std::hint::black_box(crate::cli::eval::describe(tables, &trace));
            std::hint::black_box(serde_json::to_string(&trace).ok());
        }
    }
    std::hint::black_box(serde_json::to_string(tables).ok());
    Ok(())
}

/// `bbfm export --to c|fll|fcl`: what is written must read back without errors.
fn exports(controller: &Controller, tables: &Tables) -> Result<(), String> {
    let options = c::Options {
        prefix: "fuzz".into(),
        source: "case".into(),
    };
    std::hint::black_box(c::header(tables, &options).ok());
    if let Ok(text) = fll::write(controller) {
        let (_, diagnostics) = fll::import(&text);
        if let Some(error) = diagnostics.iter().find(|d| d.is_error()) {
            return Err(format!(
                "export --to fll writes FLL its own reader rejects: {} {}",
                error.code, error.message
            ));
        }
    }
    if let Ok(text) = fcl::write(controller) {
        let (_, diagnostics) = fcl::import(&text);
        if let Some(error) = diagnostics.iter().find(|d| d.is_error()) {
            return Err(format!(
                "export --to fcl writes FCL its own reader rejects: {} {}",
                error.code, error.message
            ));
        }
    }
    Ok(())
}

/// Scenario 1 of the paper, cut to a few seconds: the simulation of a fuzzed controller.
fn short_scenario() -> Result<Scenario, ()> {
    static SCENARIO: std::sync::OnceLock<Option<Scenario>> = std::sync::OnceLock::new();
    SCENARIO
        .get_or_init(|| {
            let text = "start = { x = 0.0, y = 0.0, theta_deg = 90.0 }\n\
                goal = { x = 2.0, y = 3.0 }\ntime_limit_s = 3.0\n\
                [[circle]]\ncenter = [0.5, 1.5]\nradius = 0.3\n";
            let source = SourceFile::new("short.toml", text.to_string());
            let none = |_: &Path| Err("no maps".to_string());
            scenario::load(&source, Path::new("."), &none).ok()
        })
        .clone()
        .ok_or(())
}

/// At most this many control steps per simulated case.
const MAX_STEPS: f64 = 60.0;

/// `bbfm sim` of a scenario with the paper's controller, a few seconds of it.
fn simulate(mut scenario: Scenario, paper: &Tables) {
    if scenario.control_period_s > 0.0 {
        scenario.time_limit_s = scenario
            .time_limit_s
            .min(MAX_STEPS * scenario.control_period_s);
    }
    if let Ok(mut driver) = FuzzyController::new(Engine::new(paper.clone())) {
        std::hint::black_box(run_recording(&scenario, &mut driver, scenario.seed, true));
    }
}

/// `bbfm sim SCENARIO`: the scenario's maps come from the fixtures.
fn scenario_file(source: &SourceFile, fixtures: &Fixtures) -> Result<(), String> {
    let read = |path: &Path| match path.extension().and_then(|e| e.to_str()) {
        Some("yaml") => Ok(fixtures.map_yaml.clone()),
        Some("pgm") => Ok(fixtures.map_pgm.clone()),
        _ => Err("not a file of the fixture".to_string()),
    };
    match scenario::load(source, Path::new("scenarios"), &read) {
        Ok(scenario) => simulate(scenario, &fixtures.paper),
        Err(failure) => shown(&failure.file, &failure.diagnostics),
    }
    Ok(())
}

/// `bbfm sim` of the bundled office scenario with its map's YAML or image fuzzed.
fn scenario_with_map(fixtures: &Fixtures, yaml: &[u8], pgm: &[u8]) -> Result<(), String> {
    let read = |path: &Path| match path.extension().and_then(|e| e.to_str()) {
        Some("yaml") => Ok(yaml.to_vec()),
        Some("pgm") => Ok(pgm.to_vec()),
        _ => Err("no such file".to_string()),
    };
    let source = SourceFile::new("office1.toml", fixtures.scenario_text.clone());
    match scenario::load(&source, Path::new("scenarios"), &read) {
        Ok(scenario) => simulate(scenario, &fixtures.paper),
        Err(failure) => shown(&failure.file, &failure.diagnostics),
    }
    Ok(())
}

/// `bbfm eval rules/bbfm.bbfm --csv FILE` (or a `.fld`).
fn table_file(source: &SourceFile, layout: Layout, paper: &Tables) -> Result<(), String> {
    let inputs: Vec<String> = paper.inputs.iter().map(|i| i.name.clone()).collect();
    let outputs: Vec<String> = paper.outputs.iter().map(|o| o.name.clone()).collect();
    match table_input::parse(source, &inputs, &outputs, layout) {
        Ok(table) => {
            let mut engine = Engine::new(paper.clone());
            for row in table.rows().take(10_000) {
                std::hint::black_box(engine.decide(row).map(<[f64]>::to_vec).ok());
            }
        }
        Err(diagnostics) => shown(source, &diagnostics),
    }
    Ok(())
}
