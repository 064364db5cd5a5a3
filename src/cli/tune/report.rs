//! What `bbfm tune` writes beside the tuned file: `report.md` (the
//! parameters before and after, the score per generation, reached,
//! collision, timeout and stuck counts of the training and validation worlds
//! before and after) and `scores.svg`, `scores.png` (the score per
//! generation).

use crate::ir::Controller;
use crate::sim::plot::render;
use crate::sim::scenario::Scenario;
use crate::source::SourceFile;
use crate::tune::plot::Scores;
use crate::tune::rewrite::significant;
use crate::tune::score::Tally;
use crate::tune::{Training, Tuner, tally_worlds};
use std::fmt::Write as _;
use std::path::Path;

pub fn write(
    dir: &Path,
    tuner: &Tuner,
    original: &Controller,
    worlds: &[Scenario],
    validation: &[Scenario],
    runs: Option<usize>,
) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let figure = render(&Scores {
        history: &tuner.history,
        original: tuner.original.score,
    })?;
    std::fs::write(dir.join("scores.svg"), figure.svg).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("scores.png"), figure.png).map_err(|e| e.to_string())?;
    let tuned = crate::frontend::build(&SourceFile::new("tuned", tuner.best.text.clone()))
        .map_err(|_| "the tuned file does not check".to_string())?
        .0;
    let quiet = || {};
    let validation_runs = |c: &Controller| {
        tally_worlds(
            c,
            Training {
                worlds: validation,
                runs,
            },
            &quiet,
        )
    };
    let validated = if validation.is_empty() {
        None
    } else {
        Some((validation_runs(original)?, validation_runs(&tuned)?))
    };
    let mut md = String::new();
    let _ = writeln!(md, "# Tuning report\n");
    let _ = writeln!(
        md,
        "Score: the mean run cost over every run of every training world (lower is better; `src/tune/score.rs`). {} generation(s) of {} candidates; {} training world(s), {} validation world(s).\n",
        tuner.history.len(),
        tuner.history.first().map_or(0, |g| g.candidates),
        worlds.len(),
        validation.len()
    );
    let _ = writeln!(md, "## Parameters\n");
    let _ = writeln!(md, "| parameter | range | before | after |");
    let _ = writeln!(md, "|---|---|---|---|");
    for (p, after) in tuner.parameters().iter().zip(&tuner.best.values) {
        let _ = writeln!(
            md,
            "| `{}` | [{}, {}] | {} | {} |",
            p.name,
            significant(p.min, 6),
            significant(p.max, 6),
            significant(p.value, 6),
            significant(*after, 6)
        );
    }
    let _ = writeln!(md, "\n## Results\n");
    let _ = writeln!(
        md,
        "| set | controller | score | runs | reached | collision | timeout | stuck |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
    let mut row = |set: &str, who: &str, tallies: &[Tally]| {
        let t = Tally::sum(tallies);
        let _ = writeln!(
            md,
            "| {set} | {who} | {:.4} | {} | {} | {} | {} | {} |",
            t.score(),
            t.runs,
            t.reached,
            t.collision,
            t.timeout,
            t.stuck
        );
    };
    row("training", "before", &tuner.original.tallies);
    row("training", "after", &tuner.best.tallies);
    if let Some((before, after)) = &validated {
        row("validation", "before", before);
        row("validation", "after", after);
    }
    let _ = writeln!(md, "\n## Score per generation\n");
    let _ = writeln!(md, "![score per generation](scores.svg)\n");
    let _ = writeln!(
        md,
        "| generation | best | median | best so far | feasible | redrawn |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|");
    for g in &tuner.history {
        let _ = writeln!(
            md,
            "| {} | {:.4} | {:.4} | {:.4} | {}/{} | {} |",
            g.index, g.best, g.median, g.best_so_far, g.feasible, g.candidates, g.redrawn
        );
    }
    std::fs::write(dir.join("report.md"), md).map_err(|e| e.to_string())
}
