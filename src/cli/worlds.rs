//! `bbfm worlds generate --kind KIND --count N --seed S --out DIR [--robot
//! paper|real] [--runs N]`: writes the scenario files, maps and metrics table
//! that `worlds` generates.

use super::{INPUT_ERRORS, OK, USAGE};
use crate::worlds::{self, Kind, Request, Robot};
use std::path::{Path, PathBuf};

/// The most worlds one command may generate.
pub const MAX_COUNT: usize = 100_000;

#[derive(clap::Subcommand, Debug)]
pub enum WorldsCommand {
    /// Generate N random, solvable scenario worlds of a kind, with maps and metrics.csv.
    Generate(GenerateArgs),
}

#[derive(clap::Args, Debug)]
pub struct GenerateArgs {
    /// The kind of world (see `Kind`).
    #[arg(long, value_parser = parse_kind)]
    kind: Kind,
    /// How many worlds.
    #[arg(long)]
    count: usize,
    /// The set's seed: the same seed gives the same files.
    #[arg(long)]
    seed: u64,
    /// The folder to write: KIND-0000.toml ..., maps/, metrics.csv.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// The robot the scenarios are for: `paper` (the simulator's defaults) or `real`.
    #[arg(long, value_parser = parse_robot, default_value = "paper")]
    robot: Robot,
    /// `runs` of every scenario.
    #[arg(long, default_value_t = 1)]
    runs: usize,
}

fn parse_kind(name: &str) -> Result<Kind, String> {
    Kind::from_name(name).ok_or_else(|| {
        format!(
            "`{name}` is not a kind of world; the kinds are {}",
            Kind::names()
        )
    })
}

fn parse_robot(name: &str) -> Result<Robot, String> {
    Robot::from_name(name).ok_or_else(|| format!("`{name}` is not a robot: `paper` or `real`"))
}

pub fn run(command: &WorldsCommand) -> u8 {
    match command {
        WorldsCommand::Generate(args) => generate(args),
    }
}

fn generate(args: &GenerateArgs) -> u8 {
    if !(1..=MAX_COUNT).contains(&args.count) {
        fail!("--count must be between 1 and {MAX_COUNT}");
        return USAGE;
    }
    if !(1..=super::sim::MAX_RUNS).contains(&args.runs) {
        fail!("--runs must be between 1 and {}", super::sim::MAX_RUNS);
        return USAGE;
    }
    let mut command = format!(
        "bbfm worlds generate --kind {} --count {} --seed {} --out {} --robot {}",
        args.kind.name(),
        args.count,
        args.seed,
        args.out.display(),
        args.robot.name()
    );
    if args.runs != 1 {
        command.push_str(&format!(" --runs {}", args.runs));
    }
    let request = Request {
        kind: args.kind,
        count: args.count,
        seed: args.seed,
        robot: args.robot,
        runs: args.runs,
        command,
    };
    let generated = match worlds::generate(&request) {
        Ok(generated) => generated,
        Err(exhausted) => {
            fail!("{exhausted}; try another --seed");
            return INPUT_ERRORS;
        }
    };
    if let Err(error) = write_all(&args.out, &worlds::files(&request, &generated)) {
        fail!("cannot write `{}`: {error}", args.out.display());
        return USAGE;
    }
    outln!(
        "wrote {} {} worlds to {} (scenarios, maps/, metrics.csv)",
        generated.len(),
        args.kind.name(),
        args.out.display()
    );
    OK
}

fn write_all(dir: &Path, files: &[worlds::OutputFile]) -> std::io::Result<()> {
    std::fs::create_dir_all(dir.join("maps"))?;
    for file in files {
        std::fs::write(dir.join(&file.path), &file.bytes)?;
    }
    Ok(())
}
