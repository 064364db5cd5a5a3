//! Stage 7: tuning a rule file's declared parameters (`param`) for the
//! simulator's worlds with CMA-ES.
//!
//! A candidate is a value per parameter; the search runs on each parameter's
//! range normalised to [0, 1], starting at the file's own values with step
//! size `INITIAL_SIGMA`. A sample outside the unit box is evaluated at its
//! projection onto the box and pays `BOX_PENALTY` times its squared distance
//! to it, so the distribution comes back inside. A candidate is the original
//! text rewritten with its values (`rewrite`), which goes through the whole
//! front end: what is scored is exactly the file that would be written. A
//! candidate that the front end rejects, or that breaks a constraint
//! (`constraints`), is infeasible: it is not simulated and scores
//! `INFEASIBLE` plus how far it is from feasible. Such a sample is first
//! drawn again, up to `REDRAWS` times (resampling, the simplest of CMA-ES's
//! constraint treatments): building a candidate takes milliseconds, a
//! simulation of it seconds, and with ordered terms most samples of a wide
//! distribution break an order. A feasible one is simulated
//! in every world, each with its runs and noise seeds, and scores its mean
//! run cost (`score`).
//!
//! Evaluation runs in parallel over (candidate, world) pairs; results are
//! collected in order and summed in world order, so a seed gives the same
//! search whatever the number of threads. This module reads no file and
//! prints nothing: the caller passes the text and the loaded worlds and is
//! told of each finished pair.

pub mod cmaes;
pub mod constraints;
pub mod plot;
pub mod rewrite;
pub mod score;

use crate::engine::Engine;
use crate::ir::{Controller, Parameter};
use crate::sim::controller::FuzzyController;
use crate::sim::run::run_recording;
use crate::sim::scenario::Scenario;
use crate::source::SourceFile;
use cmaes::Cmaes;
use constraints::Constraints;
use rayon::prelude::*;
use score::Tally;

/// The initial step size, in normalised units (a third of every range).
pub const INITIAL_SIGMA: f64 = 0.3;
/// The score of an infeasible candidate, above any feasible one (a run
/// costs at most 102).
pub const INFEASIBLE: f64 = 1000.0;
/// How many times an infeasible sample is drawn again before it is scored
/// as infeasible.
pub const REDRAWS: usize = 50;
/// Per squared normalised unit outside the box.
pub const BOX_PENALTY: f64 = 100.0;

/// Worlds to run a controller in, each `runs` times (`None`: the world's own
/// `runs`), run k with noise seed `seed + k` of the world.
#[derive(Debug, Clone, Copy)]
pub struct Training<'a> {
    pub worlds: &'a [Scenario],
    pub runs: Option<usize>,
}

impl Training<'_> {
    fn runs_of(&self, world: &Scenario) -> usize {
        self.runs.unwrap_or(world.runs)
    }

    /// The number of (world, run) simulations of one candidate.
    pub fn runs_per_candidate(&self) -> usize {
        self.worlds.iter().map(|w| self.runs_of(w)).sum()
    }
}

/// One evaluated candidate.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluated {
    /// The parameters' values as written in `text`.
    pub values: Vec<f64>,
    pub text: String,
    /// Lower is better.
    pub score: f64,
    /// Per world, in world order; empty when infeasible.
    pub tallies: Vec<Tally>,
    /// Why it is infeasible, if it is.
    pub infeasible: Vec<String>,
}

/// One generation's scores.
#[derive(Debug, Clone, PartialEq)]
pub struct Generation {
    pub index: usize,
    pub best: f64,
    pub median: f64,
    /// The best score so far, the original's included.
    pub best_so_far: f64,
    pub feasible: usize,
    /// How many samples were drawn again because they were infeasible.
    pub redrawn: usize,
    pub candidates: usize,
    /// Why the first infeasible candidate is, if one is.
    pub infeasible_because: Option<String>,
}

/// A tuning run in progress.
pub struct Tuner<'a> {
    name: String,
    text: String,
    parameters: Vec<Parameter>,
    constraints: Constraints,
    training: Training<'a>,
    search: Cmaes,
    pub original: Evaluated,
    pub best: Evaluated,
    pub history: Vec<Generation>,
}

/// Why tuning cannot start.
#[derive(Debug, Clone, PartialEq)]
pub enum TuneError {
    NoParameters,
    /// The original controller cannot drive the simulated robot.
    Unsimulable(String),
}

impl std::fmt::Display for TuneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TuneError::NoParameters => write!(
                f,
                "the file declares no parameters to tune; declare some with `param NAME = VALUE in [MIN, MAX]` and use them in place of numbers"
            ),
            TuneError::Unsimulable(why) => write!(f, "{why}"),
        }
    }
}

impl<'a> Tuner<'a> {
    /// A tuner for the checked file `source` (its IR is `controller`),
    /// evaluating the original first; `on_pair` is called after each world.
    pub fn new(
        source: &SourceFile,
        controller: &Controller,
        training: Training<'a>,
        population: usize,
        seed: u64,
        on_pair: &(dyn Fn() + Sync),
    ) -> Result<Tuner<'a>, TuneError> {
        let parameters = controller.tuning.parameters.clone();
        if parameters.is_empty() {
            return Err(TuneError::NoParameters);
        }
        let tables = crate::compile::compile(controller);
        FuzzyController::new(Engine::new(tables))
            .map_err(|e| TuneError::Unsimulable(e.to_string()))?;
        let start: Vec<f64> = parameters.iter().map(|p| normalise(p, p.value)).collect();
        let mut tuner = Tuner {
            name: source.name.clone(),
            text: source.text.clone(),
            constraints: Constraints::of(controller),
            search: Cmaes::new(&start, INITIAL_SIGMA, population, seed),
            parameters,
            training,
            original: placeholder(),
            best: placeholder(),
            history: Vec::new(),
        };
        let values: Vec<f64> = tuner.parameters.iter().map(|p| p.value).collect();
        let original = tuner
            .evaluate_all(&[values], on_pair)
            .pop()
            .expect("one candidate");
        tuner.original = original.clone();
        tuner.best = original;
        Ok(tuner)
    }

    /// The parameters as declared.
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }

    /// Samples, evaluates and learns from one generation.
    pub fn generation(&mut self, on_pair: &(dyn Fn() + Sync)) -> Generation {
        let mut samples = self.search.ask();
        let mut redrawn = 0;
        for (k, sample) in samples.iter_mut().enumerate() {
            for _ in 0..REDRAWS {
                if self.build(&self.values_of(&project(sample))).is_ok() {
                    break;
                }
                *sample = self.search.redraw(k);
                redrawn += 1;
            }
        }
        let projected: Vec<Vec<f64>> = samples.iter().map(|x| project(x)).collect();
        let candidates: Vec<Vec<f64>> = projected.iter().map(|x| self.values_of(x)).collect();
        let evaluated = self.evaluate_all(&candidates, on_pair);
        let penalised: Vec<f64> = samples
            .iter()
            .zip(&projected)
            .zip(&evaluated)
            .map(|((x, inside), e)| {
                let outside: f64 = x.iter().zip(inside).map(|(a, b)| (a - b).powi(2)).sum();
                e.score + BOX_PENALTY * outside
            })
            .collect();
        self.search.tell(&penalised);
        let mut scores: Vec<f64> = evaluated.iter().map(|e| e.score).collect();
        scores.sort_by(f64::total_cmp);
        let feasible = evaluated.iter().filter(|e| e.infeasible.is_empty()).count();
        let infeasible_because = evaluated.iter().find_map(|e| e.infeasible.first().cloned());
        for e in evaluated {
            if e.score < self.best.score {
                self.best = e;
            }
        }
        let generation = Generation {
            index: self.history.len() + 1,
            best: scores[0],
            median: scores[scores.len() / 2],
            best_so_far: self.best.score,
            feasible,
            redrawn,
            candidates: scores.len(),
            infeasible_because,
        };
        self.history.push(generation.clone());
        generation
    }

    /// A normalised sample's parameter values.
    fn values_of(&self, normalised: &[f64]) -> Vec<f64> {
        self.parameters
            .iter()
            .zip(normalised)
            .map(|(p, &u)| p.min + u * (p.max - p.min))
            .collect()
    }

    /// Every candidate, in parallel over (candidate, world) pairs.
    fn evaluate_all(&self, candidates: &[Vec<f64>], on_pair: &(dyn Fn() + Sync)) -> Vec<Evaluated> {
        let built: Vec<Result<(Evaluated, FuzzyController), Evaluated>> =
            candidates.iter().map(|values| self.build(values)).collect();
        let worlds = self.training.worlds;
        let pairs: Vec<(usize, &FuzzyController, &Scenario)> = built
            .iter()
            .enumerate()
            .filter_map(|(c, b)| b.as_ref().ok().map(|(_, controller)| (c, controller)))
            .flat_map(|(c, controller)| worlds.iter().map(move |w| (c, controller, w)))
            .collect();
        let tallies: Vec<Tally> = pairs
            .par_iter()
            .map(|&(_, controller, world)| {
                let tally = simulate(world, controller, self.training.runs_of(world));
                on_pair();
                tally
            })
            .collect();
        let mut per_candidate: Vec<Vec<Tally>> = vec![Vec::new(); candidates.len()];
        for (&(c, _, _), tally) in pairs.iter().zip(tallies) {
            per_candidate[c].push(tally);
        }
        built
            .into_iter()
            .zip(per_candidate)
            .map(|(built, tallies)| match built {
                Ok((mut evaluated, _)) => {
                    evaluated.score = Tally::sum(&tallies).score();
                    evaluated.tallies = tallies;
                    evaluated
                }
                Err(infeasible) => infeasible,
            })
            .collect()
    }

    /// The candidate's file and controller, or the candidate scored infeasible.
    fn build(&self, values: &[f64]) -> Result<(Evaluated, FuzzyController), Evaluated> {
        let text = rewrite::rewrite(&self.text, &self.parameters, values);
        let mut evaluated = Evaluated {
            values: values.to_vec(),
            text: text.clone(),
            score: INFEASIBLE,
            tallies: Vec::new(),
            infeasible: Vec::new(),
        };
        let (controller, tables) =
            match crate::frontend::build(&SourceFile::new(self.name.clone(), text)) {
                Ok(built) => built,
                Err(diagnostics) => {
                    evaluated.score = INFEASIBLE + diagnostics.len() as f64;
                    evaluated.infeasible = diagnostics.into_iter().map(|d| d.message).collect();
                    return Err(evaluated);
                }
            };
        evaluated.values = controller
            .tuning
            .parameters
            .iter()
            .map(|p| p.value)
            .collect();
        if let Some(violation) = self.constraints.violation(&controller) {
            evaluated.score = INFEASIBLE + violation.amount;
            evaluated.infeasible = violation.reasons;
            return Err(evaluated);
        }
        match FuzzyController::new(Engine::new(tables)) {
            Ok(fuzzy) => Ok((evaluated, fuzzy)),
            Err(why) => {
                evaluated.infeasible = vec![why.to_string()];
                Err(evaluated)
            }
        }
    }
}

/// Runs a checked controller in worlds, for reports: one tally per world.
pub fn tally_worlds(
    controller: &Controller,
    training: Training,
    on_pair: &(dyn Fn() + Sync),
) -> Result<Vec<Tally>, String> {
    let fuzzy = FuzzyController::new(Engine::new(crate::compile::compile(controller)))
        .map_err(|e| e.to_string())?;
    Ok(training
        .worlds
        .par_iter()
        .map(|world| {
            let tally = simulate(world, &fuzzy, training.runs_of(world));
            on_pair();
            tally
        })
        .collect())
}

/// Every run of one world, in seed order.
fn simulate(world: &Scenario, controller: &FuzzyController, runs: usize) -> Tally {
    let mut controller = controller.clone();
    let mut tally = Tally::default();
    for k in 0..runs as u64 {
        let run = run_recording(world, &mut controller, world.seed.wrapping_add(k), false);
        tally.add(world, &run);
    }
    tally
}

/// A sample projected onto the unit box.
fn project(sample: &[f64]) -> Vec<f64> {
    sample.iter().map(|v| v.clamp(0.0, 1.0)).collect()
}

fn normalise(p: &Parameter, value: f64) -> f64 {
    ((value - p.min) / (p.max - p.min)).clamp(0.0, 1.0)
}

fn placeholder() -> Evaluated {
    Evaluated {
        values: Vec::new(),
        text: String::new(),
        score: f64::INFINITY,
        tallies: Vec::new(),
        infeasible: Vec::new(),
    }
}
