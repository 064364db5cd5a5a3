//! The comparison report: per scenario a table in the paper's layout with the
//! paper's own numbers beside ours, a figure with every controller's paths,
//! and a paragraph that says, from the numbers, where we agree with the paper.

use crate::sim::plot::{self, Paths};
use crate::sim::run::Run;
use crate::sim::scenario::{PaperOutcome, PaperResult, Scenario};
use crate::sim::summary::{Stat, Summary};
use std::fmt::Write as _;
use std::path::Path;

pub struct Comparison<'a> {
    pub scenarios: &'a [Scenario],
    /// Controller names, in column order.
    pub names: &'a [&'a str],
    /// `results[controller][scenario]`: the runs with their seeds.
    pub results: &'a [Vec<Vec<(u64, Run)>>],
    /// `summaries[controller][scenario]`.
    pub summaries: &'a [Vec<Summary>],
}

/// The paper's indices, with how to read each from our summary and the paper's entry.
type Index = (
    &'static str,
    fn(&Summary) -> Stat,
    fn(&PaperResult) -> Option<f64>,
);

const INDICES: [Index; 5] = [
    ("Traveled distance (m)", |s| s.distance_m, |p| p.distance_m),
    ("Elapsed time (s)", |s| s.time_s, |p| p.time_s),
    (
        "Smoothness (deg)",
        |s| s.smoothness_deg,
        |p| p.smoothness_deg,
    ),
    (
        "Target error (m)",
        |s| s.target_error_m,
        |p| p.target_error_m,
    ),
    ("u average (m/s)", |s| s.u_avg, |p| p.u_avg),
];

/// The verdict rule on outcomes: the paper reports one outcome per controller
/// and scenario; ours agrees with "reached" when at least this share of our
/// runs reach, with "failed" when at most `1 - AGREE_SHARE` do, and is mixed
/// between the two (neither agreeing nor not).
const AGREE_SHARE: f64 = 0.8;

/// The rule as the report states it.
fn outcome_rule() -> String {
    format!(
        "Outcomes: ours agrees with the paper's \"reached\" when at least {:.0}% of our runs reach the target, with its \"failed\" when at most {:.0}% do; in between it is mixed. Orderings: ours agrees when our means are in the paper's order.",
        100.0 * AGREE_SHARE,
        100.0 * (1.0 - AGREE_SHARE)
    )
}

/// Whether our runs agree with the paper's outcome: `Some(true)`, `Some(false)`, or mixed.
fn outcome_agrees(summary: &Summary, paper: PaperOutcome) -> Option<bool> {
    let reached = if summary.success_rate >= AGREE_SHARE {
        true
    } else if summary.success_rate <= 1.0 - AGREE_SHARE {
        false
    } else {
        return None;
    };
    Some(reached == (paper == PaperOutcome::Reached))
}

impl Comparison<'_> {
    fn paper(&self, scenario: usize, controller: usize) -> Option<&PaperResult> {
        self.scenarios[scenario].paper.get(self.names[controller])
    }

    /// One scenario's table: our mean +- std per controller, the paper's value beside it.
    fn table(&self, s: usize) -> String {
        let mut header = String::from("| Index |");
        let mut rule = String::from("|---|");
        for (c, name) in self.names.iter().enumerate() {
            header.push_str(&format!(" {name} |"));
            rule.push_str("---|");
            if self.paper(s, c).is_some() {
                header.push_str(&format!(" {name} (paper) |"));
                rule.push_str("---|");
            }
        }
        let mut out = format!("{header}\n{rule}\n");
        let mut row = |label: &str,
                       ours: &dyn Fn(&Summary) -> String,
                       theirs: &dyn Fn(&PaperResult) -> String| {
            let mut line = format!("| {label} |");
            for c in 0..self.names.len() {
                line.push_str(&format!(" {} |", ours(&self.summaries[c][s])));
                if let Some(paper) = self.paper(s, c) {
                    line.push_str(&format!(" {} |", theirs(paper)));
                }
            }
            let _ = writeln!(out, "{line}");
        };
        row(
            "Success",
            &|x| format!("{:.0}% ({})", 100.0 * x.success_rate, x.outcomes),
            &|p| match p.outcome {
                Some(PaperOutcome::Reached) => "reached".into(),
                Some(PaperOutcome::Failed) => "failed".into(),
                None => "-".into(),
            },
        );
        for (label, ours, theirs) in INDICES {
            row(
                label,
                &|x| {
                    let stat = ours(x);
                    format!("{:.2} +- {:.2}", stat.mean, stat.std)
                },
                &|p| theirs(p).map_or("-".into(), |v| format!("{v}")),
            );
        }
        out
    }

    /// What the numbers say about the paper's claims in scenario `s`.
    fn verdict(&self, s: usize) -> String {
        let mut agree = Vec::new();
        let mut disagree = Vec::new();
        let mut mixed = Vec::new();
        for c in 0..self.names.len() {
            let Some(outcome) = self.paper(s, c).and_then(|p| p.outcome) else {
                continue;
            };
            let ours = &self.summaries[c][s];
            let text = format!(
                "{}: the paper says {}, ours reached in {:.0}% of {} runs",
                self.names[c],
                if outcome == PaperOutcome::Reached {
                    "reached"
                } else {
                    "failed"
                },
                100.0 * ours.success_rate,
                ours.runs
            );
            match outcome_agrees(ours, outcome) {
                Some(true) => agree.push(text),
                Some(false) => disagree.push(text),
                None => mixed.push(text),
            }
        }
        // Orderings: where the paper gives an index for two controllers, is our order the same?
        for (label, ours, theirs) in INDICES {
            for a in 0..self.names.len() {
                for b in a + 1..self.names.len() {
                    let (Some(pa), Some(pb)) = (
                        self.paper(s, a).and_then(theirs),
                        self.paper(s, b).and_then(theirs),
                    ) else {
                        continue;
                    };
                    if pa == pb {
                        continue;
                    }
                    let (oa, ob) = (
                        ours(&self.summaries[a][s]).mean,
                        ours(&self.summaries[b][s]).mean,
                    );
                    let lower = |x: f64, y: f64, nx: &str, ny: &str| {
                        if x < y {
                            format!("{nx} < {ny}")
                        } else {
                            format!("{ny} < {nx}")
                        }
                    };
                    let (na, nb) = (self.names[a], self.names[b]);
                    let text = format!(
                        "{}: the paper has {} ({pa} vs {pb}), ours {} ({oa:.2} vs {ob:.2})",
                        label.to_lowercase(),
                        lower(pa, pb, na, nb),
                        lower(oa, ob, na, nb)
                    );
                    if (pa < pb) == (oa < ob) {
                        agree.push(text);
                    } else {
                        disagree.push(text);
                    }
                }
            }
        }
        let mut out = String::new();
        if agree.is_empty() && disagree.is_empty() {
            out.push_str("The paper reports nothing for these controllers here.\n");
        }
        if !agree.is_empty() {
            let _ = writeln!(out, "Agrees with the paper:\n");
            for line in &agree {
                let _ = writeln!(out, "- {line}");
            }
        }
        if !disagree.is_empty() {
            let _ = writeln!(out, "\nDoes not agree with the paper:\n");
            for line in &disagree {
                let _ = writeln!(out, "- {line}");
            }
        }
        if !mixed.is_empty() {
            let _ = writeln!(out, "\nMixed (neither agrees nor disagrees):\n");
            for line in &mixed {
                let _ = writeln!(out, "- {line}");
            }
        }
        let _ = writeln!(out, "\n{}", outcome_rule());
        out.push_str("\nOur indices are means over all runs, reached or not; the paper's are its Tables. The worlds are reconstructions (see each scenario file), so only orderings and outcomes, not the values, can be expected to carry over.\n");
        out
    }

    /// Every scenario's table, without figures.
    pub fn markdown(&self) -> String {
        let mut out = String::new();
        for (s, scenario) in self.scenarios.iter().enumerate() {
            let _ = write!(
                out,
                "## {}\n\n{}\n{}\n",
                scenario.name,
                self.table(s),
                self.verdict(s)
            );
        }
        out
    }

    pub fn json(&self) -> String {
        let scenarios: Vec<serde_json::Value> = self
            .scenarios
            .iter()
            .enumerate()
            .map(|(s, scenario)| {
                let controllers: Vec<serde_json::Value> = (0..self.names.len())
                    .map(|c| {
                        serde_json::json!({
                            "controller": self.names[c],
                            "summary": self.summaries[c][s],
                            "paper": self.paper(s, c),
                        })
                    })
                    .collect();
                serde_json::json!({ "scenario": scenario.name, "controllers": controllers })
            })
            .collect();
        serde_json::to_string_pretty(&serde_json::json!({ "scenarios": scenarios }))
            .unwrap_or_default()
    }

    /// report.md with a figure per scenario (every controller's paths), and summary.json.
    pub fn write(&self, dir: &Path) -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        let mut report = String::from(
            "# bbfm compare\n\nEvery controller on every scenario; the paper's numbers beside ours where it has them.\n\n",
        );
        for (s, scenario) in self.scenarios.iter().enumerate() {
            let stem: String = scenario
                .name
                .chars()
                .map(|c| if c.is_alphanumeric() { c } else { '-' })
                .collect();
            let groups = self
                .names
                .iter()
                .zip(self.results)
                .map(|(name, per_scenario)| {
                    (
                        name.to_string(),
                        per_scenario[s].iter().map(|(_, r)| r).collect(),
                    )
                })
                .collect();
            let _ = write!(report, "## {}\n\n{}\n", scenario.name, self.table(s));
            match plot::render(&Paths { scenario, groups }) {
                Ok(figure) => {
                    std::fs::write(dir.join(format!("{stem}-compare.svg")), figure.svg)?;
                    std::fs::write(dir.join(format!("{stem}-compare.png")), figure.png)?;
                    let _ = writeln!(report, "![{stem}]({stem}-compare.svg)\n");
                }
                Err(error) => errln!("warning: could not draw {stem}-compare: {error}"),
            }
            report.push_str(&self.verdict(s));
            report.push('\n');
        }
        std::fs::write(dir.join("report.md"), report)?;
        std::fs::write(dir.join("summary.json"), self.json())
    }
}
