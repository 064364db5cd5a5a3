//! World generation (`bbfm worlds generate`): sets of random scenario worlds
//! of several kinds, each checked solvable and measured for difficulty.
//!
//! Pure: a request goes in, the worlds and the texts (and PGM bytes) of the
//! files to write come out; only the CLI writes them. A world depends only on
//! the set's seed, its kind and its index, so a set is the same whatever the
//! number of threads. It imports `sim` for geometry and the grid type and
//! `rng` for the seeded draws, nothing else of the crate.

pub mod boxes;
pub mod canvas;
pub mod clearance;
pub mod emit;
pub mod metrics;
pub mod obstacle_field;
pub mod office;
pub mod path;
pub mod trap;

use crate::rng::Noise;
use crate::sim::geometry::Point;
use crate::sim::world::Grid;
use clearance::Clearance;
use metrics::Metrics;
use path::Route;
use rayon::prelude::*;

/// The kinds of world the generator draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// BARN's cellular-automaton obstacle field between a start and a goal area.
    ObstacleField,
    /// Rooms on both sides of a corridor, start and goal in different rooms.
    Office,
    /// A U-shaped trap across the straight line to the goal.
    UTrap,
    /// An E-shaped trap (two pockets) across the straight line to the goal.
    ETrap,
    /// Random boxes and round posts in an open room.
    Boxes,
}

impl Kind {
    pub const ALL: [Kind; 5] = [
        Kind::ObstacleField,
        Kind::Office,
        Kind::UTrap,
        Kind::ETrap,
        Kind::Boxes,
    ];

    /// The name on the command line and in file names.
    pub fn name(self) -> &'static str {
        match self {
            Kind::ObstacleField => "obstacle-field",
            Kind::Office => "office",
            Kind::UTrap => "u-trap",
            Kind::ETrap => "e-trap",
            Kind::Boxes => "boxes",
        }
    }

    /// Another name a kind answers to: corridors and rooms are an office.
    const ALIASES: [(&'static str, Kind); 1] = [("corridors", Kind::Office)];

    pub fn from_name(name: &str) -> Option<Kind> {
        Kind::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .or_else(|| {
                Kind::ALIASES
                    .iter()
                    .find(|(a, _)| *a == name)
                    .map(|(_, k)| *k)
            })
    }

    /// Every kind's name, for messages: "a, b (or c), d".
    pub fn names() -> String {
        Kind::ALL
            .map(|k| match Kind::ALIASES.iter().find(|(_, of)| *of == k) {
                Some((alias, _)) => format!("{} (or {alias})", k.name()),
                None => k.name().to_string(),
            })
            .join(", ")
    }

    /// One random draft of this kind, before the solvability check.
    fn draft(self, rng: &mut Noise) -> Draft {
        match self {
            Kind::ObstacleField => obstacle_field::draft(rng),
            Kind::Office => office::draft(rng),
            Kind::UTrap => trap::draft(rng, trap::Shape::U),
            Kind::ETrap => trap::draft(rng, trap::Shape::E),
            Kind::Boxes => boxes::draft(rng),
        }
    }
}

/// Uniform in [lo, hi).
pub fn between(rng: &mut Noise, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.uniform()
}

/// Uniform among lo..=hi.
pub fn integer_between(rng: &mut Noise, lo: u64, hi: u64) -> u64 {
    lo + rng.next_u64() % (hi - lo + 1)
}

/// The robot a set is for: its speed limits and control period go into every scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Robot {
    /// The simulator's defaults, the paper's simulations: u <= 1.3 m/s, T = 0.1 s.
    Paper,
    /// The paper's real robot (section 4.2): u <= 0.5 m/s, |omega| <= 3.7 rad/s, T = 0.3 s.
    Real,
}

impl Robot {
    pub const ALL: [Robot; 2] = [Robot::Paper, Robot::Real];

    pub fn name(self) -> &'static str {
        match self {
            Robot::Paper => "paper",
            Robot::Real => "real",
        }
    }

    pub fn from_name(name: &str) -> Option<Robot> {
        Robot::ALL.into_iter().find(|r| r.name() == name)
    }

    /// The top speed, for the time limit.
    pub fn u_max(self) -> f64 {
        match self {
            Robot::Paper => 1.3,
            Robot::Real => 0.5,
        }
    }
}

/// What to generate.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    pub kind: Kind,
    pub count: usize,
    pub seed: u64,
    pub robot: Robot,
    /// `runs` of every scenario.
    pub runs: usize,
    /// The command that asked, for the first comment line of every scenario.
    pub command: String,
}

/// A world as a kind draws it: the grid, the start pose, the goal, and the
/// clearance its route must keep.
#[derive(Debug, Clone, PartialEq)]
pub struct Draft {
    pub grid: Grid,
    pub start: Point,
    /// The start heading, radians from +x.
    pub heading: f64,
    pub goal: Point,
    /// The half-width of the corridor a solving path must have.
    pub half_width_m: f64,
    /// The drawn parameters, in words, for the scenario's comments.
    pub description: String,
}

impl Draft {
    /// The same world a quarter turn anticlockwise.
    fn turned(self) -> Draft {
        let (grid, turn) = canvas::turn_quarter(&self.grid);
        Draft {
            grid,
            start: turn(self.start),
            heading: self.heading + std::f64::consts::FRAC_PI_2,
            goal: turn(self.goal),
            ..self
        }
    }
}

/// One solvable world of a set.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedWorld {
    /// `KIND-0000`: the scenario's name and the stem of its files.
    pub name: String,
    pub kind: Kind,
    pub index: usize,
    /// The world's own seed (its draws, and the scenario's `seed`).
    pub seed: u32,
    pub draft: Draft,
    pub route: Route,
    pub metrics: Metrics,
}

/// The most drafts one world may take before the generator gives up.
pub const MAX_ATTEMPTS: usize = 10_000;

/// A world that found no solvable draft.
#[derive(Debug, Clone, PartialEq)]
pub struct Exhausted {
    pub name: String,
}

impl std::fmt::Display for Exhausted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "no solvable draft of `{}` in {MAX_ATTEMPTS} attempts",
            self.name
        )
    }
}

/// The seed of world `index` of a set: a SplitMix64 step from the set's seed,
/// cut to 32 bits so that it reads well and fits a TOML integer.
pub fn world_seed(set_seed: u64, index: usize) -> u32 {
    let mut rng =
        Noise::new(set_seed.wrapping_add((index as u64).wrapping_mul(0xD1B5_4A32_D192_ED03)));
    (rng.next_u64() >> 32) as u32
}

/// World `index` of a set: drafts from its seed's stream, turned a random
/// number of quarter turns, until one has a route with its clearance.
pub fn generate_world(
    kind: Kind,
    set_seed: u64,
    index: usize,
) -> Result<GeneratedWorld, Exhausted> {
    let name = format!("{}-{index:04}", kind.name());
    let seed = world_seed(set_seed, index);
    let mut rng = Noise::new(u64::from(seed));
    for _ in 0..MAX_ATTEMPTS {
        let mut draft = kind.draft(&mut rng);
        for _ in 0..rng.next_u64() % 4 {
            draft = draft.turned();
        }
        let clearance = Clearance::of(&draft.grid);
        if let Some(route) = path::shortest(
            &draft.grid,
            &clearance,
            draft.start,
            draft.goal,
            draft.half_width_m,
        ) {
            let metrics = metrics::measure(&draft.grid, &clearance, &route);
            return Ok(GeneratedWorld {
                name,
                kind,
                index,
                seed,
                draft,
                route,
                metrics,
            });
        }
    }
    Err(Exhausted { name })
}

/// Every world of a request, in order (generated in parallel).
pub fn generate(request: &Request) -> Result<Vec<GeneratedWorld>, Exhausted> {
    (0..request.count)
        .into_par_iter()
        .map(|index| generate_world(request.kind, request.seed, index))
        .collect()
}

/// A file to write, relative to the output folder.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputFile {
    pub path: String,
    pub bytes: Vec<u8>,
}

/// The files of a generated set: per world its scenario, map YAML and PGM,
/// and `metrics.csv`.
pub fn files(request: &Request, worlds: &[GeneratedWorld]) -> Vec<OutputFile> {
    let mut out = Vec::with_capacity(3 * worlds.len() + 1);
    for world in worlds {
        out.push(OutputFile {
            path: format!("{}.toml", world.name),
            bytes: emit::scenario_toml(request, world).into_bytes(),
        });
        out.push(OutputFile {
            path: format!("maps/{}.yaml", world.name),
            bytes: emit::map_yaml(world).into_bytes(),
        });
        out.push(OutputFile {
            path: format!("maps/{}.pgm", world.name),
            bytes: emit::pgm(&world.draft.grid, &world.name),
        });
    }
    out.push(OutputFile {
        path: "metrics.csv".into(),
        bytes: emit::metrics_csv(worlds).into_bytes(),
    });
    out
}
