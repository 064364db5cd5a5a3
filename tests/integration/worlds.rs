//! `bbfm worlds generate`: determinism, solvability checked independently of
//! the generator, scenarios that `sim` loads, and the command end to end.

use super::common::bbfm;
use bbfm::sim::scenario;
use bbfm::sim::world::Grid;
use bbfm::source::SourceFile;
use bbfm::worlds::{self, Kind, OutputFile, Request, Robot};
use std::collections::{BTreeMap, VecDeque};
use std::path::{Path, PathBuf};

fn request(kind: Kind, count: usize, seed: u64) -> Request {
    Request {
        kind,
        count,
        seed,
        robot: Robot::Paper,
        runs: 1,
        command: "bbfm worlds generate (test)".into(),
    }
}

fn files_of(request: &Request) -> Vec<OutputFile> {
    let generated = worlds::generate(request).expect("solvable worlds");
    worlds::files(request, &generated)
}

#[test]
fn a_seed_gives_the_same_bytes_and_another_seed_others() {
    for kind in Kind::ALL {
        let a = files_of(&request(kind, 4, 7));
        let again = files_of(&request(kind, 4, 7));
        assert_eq!(a.len(), again.len());
        for (x, y) in a.iter().zip(&again) {
            assert!(
                x == y,
                "{} {} differs between two runs",
                kind.name(),
                x.path
            );
        }
        let b = files_of(&request(kind, 4, 8));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b).filter(|(x, _)| !x.path.ends_with(".yaml")) {
            assert!(
                x.bytes != y.bytes,
                "{} {} is the same for another seed",
                kind.name(),
                x.path
            );
        }
        // A world does not depend on how many come after it (only the
        // comment saying "world 0 of N" does).
        let longer = files_of(&request(kind, 6, 7));
        let settings = |f: &OutputFile| -> String {
            String::from_utf8_lossy(&f.bytes)
                .lines()
                .filter(|l| !l.starts_with("# "))
                .collect()
        };
        for (x, y) in a[..3].iter().zip(&longer[..3]) {
            assert!(settings(x) == settings(y), "{} {}", kind.name(), x.path);
        }
    }
}

/// Whether a robot of half-width `half_width` can go from `start` to `goal`:
/// a brute-force clearance (distance to every occupied cell's nearest point)
/// and a 4-connected breadth-first search, sharing nothing with the generator.
fn solvable(grid: &Grid, start: (f64, f64), goal: (f64, f64), half_width: f64) -> bool {
    let (w, h, res) = (grid.width as i64, grid.height as i64, grid.resolution);
    let reach = (half_width / res).ceil() as i64 + 1;
    let clear = |col: i64, row: i64| {
        let (x, y) = ((col as f64 + 0.5) * res, (row as f64 + 0.5) * res);
        for r in (row - reach).max(0)..=(row + reach).min(h - 1) {
            for c in (col - reach).max(0)..=(col + reach).min(w - 1) {
                if grid.occupied[(r * w + c) as usize] {
                    // The nearest point of the square cell to (x, y).
                    let nx = x.clamp(c as f64 * res, (c + 1) as f64 * res);
                    let ny = y.clamp(r as f64 * res, (r + 1) as f64 * res);
                    // The generator measures centre to centre less half a
                    // cell, up to 0.21 cell generous diagonally: allow that.
                    if ((nx - x).powi(2) + (ny - y).powi(2)).sqrt() < half_width - 0.22 * res {
                        return false;
                    }
                }
            }
        }
        true
    };
    let cell = |p: (f64, f64)| ((p.0 / res) as i64, (p.1 / res) as i64);
    let ((sc, sr), (gc, gr)) = (cell(start), cell(goal));
    if !clear(sc, sr) || !clear(gc, gr) {
        return false;
    }
    let mut seen = vec![false; (w * h) as usize];
    let mut queue = VecDeque::from([(sc, sr)]);
    seen[(sr * w + sc) as usize] = true;
    while let Some((c, r)) = queue.pop_front() {
        if (c, r) == (gc, gr) {
            return true;
        }
        for (dc, dr) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
            let (nc, nr) = (c + dc, r + dr);
            if nc >= 0 && nr >= 0 && nc < w && nr < h && !seen[(nr * w + nc) as usize] {
                seen[(nr * w + nc) as usize] = true;
                if clear(nc, nr) {
                    queue.push_back((nc, nr));
                }
            }
        }
    }
    false
}

/// Whether the straight segment from `a` to `b` crosses an occupied cell.
fn blocked(grid: &Grid, a: (f64, f64), b: (f64, f64)) -> bool {
    (0..=1000).any(|k| {
        let t = k as f64 / 1000.0;
        let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        let (c, r) = (
            (x / grid.resolution) as usize,
            (y / grid.resolution) as usize,
        );
        grid.occupied[r * grid.width + c]
    })
}

#[test]
fn every_kind_gives_solvable_worlds_that_sim_loads() {
    for kind in Kind::ALL {
        let request = request(kind, 6, 11);
        let generated = worlds::generate(&request).expect("solvable worlds");
        let files: BTreeMap<PathBuf, Vec<u8>> = worlds::files(&request, &generated)
            .into_iter()
            .map(|f| (Path::new("set").join(f.path), f.bytes))
            .collect();
        let read = |p: &Path| {
            files
                .get(p)
                .cloned()
                .ok_or_else(|| format!("no {}", p.display()))
        };
        for world in &generated {
            let d = &world.draft;
            assert!(
                solvable(
                    &d.grid,
                    (d.start.x, d.start.y),
                    (d.goal.x, d.goal.y),
                    d.half_width_m
                ),
                "{} is not solvable",
                world.name
            );
            if matches!(kind, Kind::UTrap | Kind::ETrap) {
                assert!(
                    blocked(&d.grid, (d.start.x, d.start.y), (d.goal.x, d.goal.y)),
                    "{}: the straight line misses the trap",
                    world.name
                );
            }
            let toml = String::from_utf8(
                files[&Path::new("set").join(format!("{}.toml", world.name))].clone(),
            )
            .expect("utf-8");
            assert!(toml.starts_with("# generated by `bbfm worlds generate (test)`\n"));
            let file = SourceFile::new(format!("{}.toml", world.name), toml);
            let loaded = scenario::load(&file, Path::new("set"), &read)
                .unwrap_or_else(|f| panic!("{}: {:?}", world.name, f.diagnostics));
            assert_eq!(
                loaded.world.grids(),
                std::slice::from_ref(&d.grid),
                "{}: the map reads back",
                world.name
            );
            assert_eq!(loaded.runs, 1);
            assert!((loaded.start.position - d.start).norm() < 1e-9);
            assert!((loaded.goal - d.goal).norm() < 1e-9);
            assert!(loaded.time_limit_s >= 60.0);
        }
        let csv = String::from_utf8(files[Path::new("set/metrics.csv")].clone()).expect("utf-8");
        assert_eq!(csv.lines().count(), 7, "{csv}");
        for line in csv.lines().skip(1) {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells[1], kind.name());
            let numbers: Vec<f64> = cells[3..]
                .iter()
                .map(|c| c.parse().expect("number"))
                .collect();
            assert!(numbers.iter().all(|v| v.is_finite() && *v >= 0.0), "{line}");
            assert!(numbers[1] >= 1.0 - 1e-3, "tortuosity below 1: {line}");
        }
    }
}

#[test]
fn the_real_robot_set_carries_its_limits() {
    let mut request = request(Kind::ObstacleField, 1, 3);
    request.robot = Robot::Real;
    request.runs = 4;
    let files = files_of(&request);
    let toml = String::from_utf8(files[0].bytes.clone()).expect("utf-8");
    for line in [
        "control_period_s = 0.3",
        "u_max = 0.5",
        "omega_max = 3.7",
        "wheel_speed_max = 0.5",
        "runs = 4",
    ] {
        assert!(toml.lines().any(|l| l == line), "{line} in\n{toml}");
    }
}

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-worlds-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn the_command_writes_a_set_that_bbfm_sim_runs() {
    let dir = scratch_dir("cli");
    let out = bbfm(&[
        "worlds",
        "generate",
        "--kind",
        "obstacle-field",
        "--count",
        "3",
        "--seed",
        "5",
        "--out",
        dir.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in [
        "obstacle-field-0000.toml",
        "obstacle-field-0002.toml",
        "maps/obstacle-field-0001.yaml",
        "maps/obstacle-field-0001.pgm",
        "metrics.csv",
    ] {
        assert!(dir.join(name).is_file(), "{name}");
    }
    let pgm = std::fs::read(dir.join("maps/obstacle-field-0001.pgm")).expect("pgm");
    assert!(pgm.starts_with(b"P5\n"));
    let toml = std::fs::read_to_string(dir.join("obstacle-field-0000.toml")).expect("toml");
    assert!(toml.starts_with(&format!(
        "# generated by `bbfm worlds generate --kind obstacle-field --count 3 --seed 5 --out {} --robot paper`\n",
        dir.display()
    )));
    let scenario = dir.join("obstacle-field-0000.toml");
    let sim = bbfm(&["sim", scenario.to_str().expect("utf-8"), "--runs", "1"]);
    assert_eq!(
        sim.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_arguments_are_usage_errors() {
    let dir = scratch_dir("bad");
    let out_dir = dir.to_str().expect("utf-8 path");
    let unknown = bbfm(&[
        "worlds", "generate", "--kind", "maze", "--count", "1", "--seed", "1", "--out", out_dir,
    ]);
    assert_eq!(unknown.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&unknown.stderr);
    assert!(
        stderr.contains("`maze` is not a kind of world; the kinds are"),
        "{stderr}"
    );
    for kind in Kind::ALL {
        assert!(stderr.contains(kind.name()), "{stderr}");
    }
    for (flag, value) in [
        ("--count", "0"),
        ("--runs", "0"),
        ("--robot", "fast"),
        ("--count", "many"),
    ] {
        let mut args = vec![
            "worlds",
            "generate",
            "--kind",
            "obstacle-field",
            "--count",
            "1",
            "--seed",
            "1",
            "--out",
            out_dir,
        ];
        if flag == "--count" {
            args[5] = value;
        } else {
            args.extend([flag, value]);
        }
        let out = bbfm(&args);
        assert_eq!(out.status.code(), Some(2), "{flag} {value}");
        assert!(!out.stderr.is_empty());
    }
    assert!(!dir.exists(), "nothing is written on a usage error");
}
