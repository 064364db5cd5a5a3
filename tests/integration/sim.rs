//! The simulator: runs against closed forms, collisions, bad scenarios, and
//! a snapshot of every bundled scenario's metrics for fixed seeds.

use super::common::{build, files_with_extension, relative, root, source};
use bbfm::engine::Engine;
use bbfm::sim::controller::FuzzyController;
use bbfm::sim::run::{Outcome, run};
use bbfm::sim::scenario::{Scenario, load};
use std::path::Path;
use std::process::Command;

/// A controller that always drives straight at `u`, reading only rho.
fn straight(u: f64) -> Engine {
    let text = format!(
        "input rho in [0, 100] {{ Any = trapezoid(0, 0, 100, 100) }}
output u in [0, 1.3] step 0.01 {{ Go = singleton({u}) }}
output omega in [-4.3, 4.3] step 0.01 {{ Zero = singleton(0) }}
behaviour go {{ table (rho) => (u, omega) {{\n - => Go Zero\n }} }}
fusion lexicographic {{ priority go  tiebreak u largest  tiebreak omega smallest_magnitude }}"
    );
    let file = bbfm::source::SourceFile::new("straight", text);
    let (_, tables) = bbfm::frontend::build(&file)
        .unwrap_or_else(|d| panic!("{}", bbfm::render::render(&file, &d)));
    Engine::new(tables)
}

fn scenario(text: &str) -> Scenario {
    let file = bbfm::source::SourceFile::new("test.toml", text);
    let read = |p: &Path| std::fs::read(root().join(p)).map_err(|e| e.to_string());
    load(&file, Path::new("scenarios"), &read)
        .unwrap_or_else(|f| panic!("{}", bbfm::render::render(&f.file, &f.diagnostics)))
}

#[test]
fn driving_straight_matches_the_closed_form_metrics() {
    let engine = straight(1.0);
    let mut engine = FuzzyController::new(engine).expect("binds");
    let s = scenario("start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 5, y = 0 }\n");
    let r = run(&s, &mut engine, 1);
    assert_eq!(r.outcome, Outcome::Reached);
    // 1 m/s for 5 m: reached within the 0.05 m tolerance after 49-50 periods of 0.1 s.
    assert!((r.time_s - 5.0).abs() <= 0.11, "{}", r.time_s);
    assert!((r.distance_m - r.time_s * 1.0).abs() < 1e-9);
    assert_eq!(r.smoothness_deg, 0.0);
    assert!(r.target_error_m <= 0.05);
    assert!((r.u_avg - 1.0).abs() < 1e-9);
}

#[test]
fn a_thin_wall_is_hit_at_full_speed_not_tunnelled() {
    let engine = straight(1.3);
    let mut engine = FuzzyController::new(engine).expect("binds");
    let s = scenario(
        "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 5, y = 0 }\n[[rectangle]]\nmin = [2.0, -1.0]\nmax = [2.01, 1.0]\n",
    );
    let r = run(&s, &mut engine, 1);
    assert_eq!(r.outcome, Outcome::Collision);
    let last = r.steps.last().expect("steps");
    assert!(last.x < 2.0, "the robot passed the wall: {}", last.x);
}

#[test]
fn no_progress_ends_as_stuck_and_time_as_timeout() {
    let engine = straight(0.0);
    let mut engine = FuzzyController::new(engine).expect("binds");
    let stuck = scenario(
        "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 5, y = 0 }\nstuck_time_s = 3\n",
    );
    let r = run(&stuck, &mut engine, 1);
    assert_eq!(r.outcome, Outcome::Stuck);
    assert!((r.time_s - 3.0).abs() < 0.11);
    let timeout = scenario(
        "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 50, y = 0 }\ntime_limit_s = 2\n",
    );
    let mut fast = FuzzyController::new(straight(1.0)).expect("binds");
    assert_eq!(run(&timeout, &mut fast, 1).outcome, Outcome::Timeout);
}

#[test]
fn a_controller_with_unknown_signals_is_refused() {
    let file = bbfm::source::SourceFile::new(
        "x",
        "input lidar in [0, 1] { A = sshape(0, 1) }\noutput u in [0, 1] step 0.5 { S = singleton(0) }\noutput omega in [-1, 1] step 0.5 { Z = singleton(0) }\nbehaviour b { table (lidar) => (u, omega) {\n A => S Z\n } }\nfusion lexicographic { priority b  tiebreak u largest  tiebreak omega largest }",
    );
    let (_, tables) = bbfm::frontend::build(&file).expect("valid");
    let error = FuzzyController::new(Engine::new(tables)).expect_err("no such signal");
    assert_eq!(
        error,
        bbfm::sim::controller::BindError::NoSignal("lidar".into())
    );
    let error = error.to_string();
    assert!(
        error.contains("no signal `lidar`") && error.contains("d_l, d_f, d_r"),
        "{error}"
    );
}

/// Every bundled scenario run by a bundled controller with seeds 1 and 2.
fn bundled_scenario_metrics(rules: &str) -> String {
    let (_, tables) = build(rules);
    let engine = Engine::new(tables);
    let engine = FuzzyController::new(engine).expect("binds");
    let mut text = String::new();
    for path in files_with_extension("scenarios", "toml") {
        let file = source(&relative(&path));
        let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
        let s = load(&file, path.parent().expect("a folder"), &read)
            .unwrap_or_else(|f| panic!("{}", bbfm::render::render(&f.file, &f.diagnostics)));
        for seed in [1, 2] {
            let r = run(&s, &mut engine.clone(), seed);
            text.push_str(&format!(
                "{:<11} seed {seed}: {:<9} distance {:.2} m, time {:.1} s, smoothness {:.2} deg, target error {:.3} m, u avg {:.2}, min clearance {:.3} m\n",
                s.name,
                format!("{:?}", r.outcome).to_lowercase(),
                r.distance_m,
                r.time_s,
                r.smoothness_deg,
                r.target_error_m,
                r.u_avg,
                r.min_clearance_m
            ));
        }
    }
    text
}

#[test]
fn bundled_scenarios_metrics_for_fixed_seeds() {
    insta::assert_snapshot!(bundled_scenario_metrics("rules/bbfm.bbfm"));
}

#[test]
fn bundled_scenarios_metrics_of_the_extended_controller_for_fixed_seeds() {
    insta::assert_snapshot!(bundled_scenario_metrics("rules/bbfm-plus.bbfm"));
}

/// A controller reused for a second run (as rayon's workers reuse theirs)
/// starts with no memory of the first: the same seed gives the same run.
#[test]
fn a_controller_remembers_nothing_from_its_last_run() {
    let (_, tables) = build("rules/bbfm-plus.bbfm");
    let mut controller = FuzzyController::new(Engine::new(tables)).expect("binds");
    let path = root().join("scenarios/scenario3.toml");
    let file = source("scenarios/scenario3.toml");
    let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
    let s = load(&file, path.parent().expect("a folder"), &read).expect("loads");
    let first = run(&s, &mut controller, 1);
    let again = run(&s, &mut controller, 1);
    assert_eq!(first, again);
}

#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    let run_with = |threads: &str| {
        Command::new(env!("CARGO_BIN_EXE_bbfm"))
            .args(["sim", "scenarios/scenario1.toml", "--runs", "4", "--json"])
            .env("RAYON_NUM_THREADS", threads)
            .current_dir(root())
            .output()
            .expect("runs")
            .stdout
    };
    assert_eq!(run_with("1"), run_with("2"));
}

#[test]
fn bad_scenarios_give_file_line_column_errors() {
    let cases = [
        (
            "malformed.toml",
            "start = { x = 0, y = 0, theta_deg = 0 \ngoal = { x = 1, y = 1 }\n",
            "malformed.toml:2:1",
        ),
        (
            "unknown-key.toml",
            "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\nspeed = 3\n",
            "unknown-key.toml:3:1",
        ),
        (
            "inside.toml",
            "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 3, y = 3 }\n[[circle]]\ncenter = [0.1, 0]\nradius = 0.5\n",
            "inside.toml:1:9",
        ),
        (
            "no-map.toml",
            "map = \"missing.yaml\"\nstart = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\n",
            "no-map.toml:1:7",
        ),
        (
            "no-goal.toml",
            "start = { x = 0, y = 0, theta_deg = 0 }\n",
            "missing field `goal`",
        ),
        // Values that would hang, overflow or panic a run are refused.
        (
            "no-body.toml",
            "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\n[robot]\nbody_radius_m = 0\n",
            "every [robot] size, speed and rate limit must be a positive finite number",
        ),
        (
            "nan-range.toml",
            "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\n[sonar]\nrange_m = nan\n",
            "a positive range",
        ),
        (
            "bad-group.toml",
            "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\n[sonar]\nright = [99]\n",
            "groups that name existing sensors",
        ),
        (
            "endless-stuck.toml",
            "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\nstuck_time_s = inf\n",
            "stuck_time_s must be a positive finite number",
        ),
    ];
    let dir = std::env::temp_dir().join(format!("bbfm-sim-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(
        dir.join("bad.yaml"),
        "image: bad.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
    )
    .expect("write");
    std::fs::write(dir.join("bad.pgm"), "P5\n10 10\n255\n").expect("write");
    std::fs::write(
        dir.join("bad-map.toml"),
        "map = \"bad.yaml\"\nstart = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\n",
    )
    .expect("write");
    for (name, text, expected) in
        cases
            .iter()
            .map(|(n, t, e)| (*n, *t, *e))
            .chain([("bad-map.toml", "", "bad.yaml:1:8")])
    {
        let path = dir.join(name);
        if !text.is_empty() {
            std::fs::write(&path, text).expect("write");
        }
        let out = Command::new(env!("CARGO_BIN_EXE_bbfm"))
            .args(["sim", path.to_str().expect("utf-8"), "--runs", "1"])
            .current_dir(root())
            .output()
            .expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {stderr}");
        assert!(
            stderr.contains(expected) && !stderr.contains("panicked"),
            "{name}: expected `{expected}` in\n{stderr}"
        );
    }
}

/// Drives a compiled rule file by hand: each reading of the front sonar
/// group in turn (0.1 s apart, everything else far), returning each step's u.
fn decide_in_turn(rules: &str, fronts: &[f64]) -> Vec<f64> {
    use bbfm::sim::controller::{Controller, Memory, Sensed};
    use bbfm::sim::robot::RobotParams;
    use bbfm::sim::sonar::{Readings, SonarParams};
    let file = bbfm::source::SourceFile::new("memory.bbfm", rules);
    let (_, tables) = bbfm::frontend::build(&file)
        .unwrap_or_else(|d| panic!("{}", bbfm::render::render(&file, &d)));
    let mut controller = FuzzyController::new(Engine::new(tables)).expect("binds");
    let (sonar, robot) = (SonarParams::default(), RobotParams::default());
    fronts
        .iter()
        .map(|&front| {
            let readings = Readings {
                sensors: vec![4.0; 8],
                right: 4.0,
                front,
                left: 4.0,
            };
            let sensed = Sensed {
                readings: &readings,
                alpha: 0.0,
                rho: 5.0,
                e_d: 0.0,
                memory: Memory::default(),
                sonar: &sonar,
                robot: &robot,
                control_period_s: 0.1,
                pose: Default::default(),
                goal: Default::default(),
            };
            controller.decide(&sensed).u
        })
        .collect()
}

#[test]
fn an_output_fed_back_as_x_prev_gives_a_rule_file_memory() {
    // u alternates: high after a low decision, low after a high one, and
    // the first previous decision is 0.
    let rules = "input u_prev in [0, 1] { LOW = zshape(0.4, 0.6) HIGH = sshape(0.4, 0.6) }\n\
                 output u in [0, 1] step 0.01 { LOW = triangle(-0.5, 0, 0.5) HIGH = triangle(0.5, 1, 1.5) }\n\
                 output omega in [-1, 1] step 0.1 { Z = triangle(-1, 0, 1) }\n\
                 behaviour flip { rule 1: if u_prev is LOW then u is HIGH, omega is Z\n rule 2: if u_prev is HIGH then u is LOW }\n\
                 fusion lexicographic { priority flip  tiebreak u largest  tiebreak omega smallest_magnitude }\n";
    assert_eq!(decide_in_turn(rules, &[4.0; 4]), [1.0, 0.0, 1.0, 0.0]);
}

#[test]
fn a_held_reading_falls_at_once_and_rises_at_half_a_metre_per_second() {
    // u = 1 while the held front reading is below 0.5 m. One reading of
    // 0.2 m then open space: held 0.2, 0.25, ..., so 0.5 is passed after 6
    // periods of 0.1 s (0.5 m/s); the plain reading would drop at once.
    let rules = "input d_f_hold in [0, 4] { NEAR = trapezoid(0, 0, 0.5, 0.5001) FAR = trapezoid(0.5, 0.5001, 4, 4) }\n\
                 output u in [0, 1] step 0.5 { STOP = triangle(-0.5, 0, 0.5) GO = triangle(0.5, 1, 1.5) }\n\
                 output omega in [-1, 1] step 0.1 { Z = triangle(-1, 0, 1) }\n\
                 behaviour hold { rule 1: if d_f_hold is NEAR then u is GO, omega is Z\n rule 2: if d_f_hold is FAR then u is STOP }\n\
                 fusion lexicographic { priority hold  tiebreak u largest  tiebreak omega smallest_magnitude }\n";
    let mut fronts = vec![0.2];
    fronts.extend([4.0; 9]);
    let u = decide_in_turn(rules, &fronts);
    assert_eq!(
        u,
        [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
        "{u:?}"
    );
}

/// Every bundled world has room for the robot: a path from the start to the
/// goal on a 5 cm lattice whose points all keep the body radius clear of
/// every obstacle. (The first office1 reconstruction had none: its two
/// bulkhead corners were 0.35 m apart, less than the 0.4 m body.)
#[test]
fn every_bundled_world_has_room_for_the_robot() {
    use bbfm::sim::geometry::Point;
    use std::collections::VecDeque;
    const CELL: f64 = 0.05;
    for path in files_with_extension("scenarios", "toml") {
        let file = source(&relative(&path));
        let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
        let s = load(&file, path.parent().expect("a folder"), &read).expect("loads");
        let (lo, hi) = s.world.bounds().expect("obstacles");
        let (cols, rows) = (
            ((hi.x - lo.x) / CELL).ceil() as usize + 1,
            ((hi.y - lo.y) / CELL).ceil() as usize + 1,
        );
        let at = |c: usize, r: usize| Point::new(lo.x + c as f64 * CELL, lo.y + r as f64 * CELL);
        let cell = |p: Point| {
            (
                ((p.x - lo.x) / CELL).round() as usize,
                ((p.y - lo.y) / CELL).round() as usize,
            )
        };
        let free =
            |(c, r): (usize, usize)| s.world.clearance(&at(c, r), 1.0) >= s.robot.body_radius_m;
        let (start, goal) = (cell(s.start.position), cell(s.goal));
        let mut seen = vec![false; cols * rows];
        let mut queue = VecDeque::from([start]);
        seen[start.1 * cols + start.0] = true;
        let mut reached = false;
        while let Some((c, r)) = queue.pop_front() {
            if (c, r) == goal {
                reached = true;
                break;
            }
            for (dc, dr) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
                let (nc, nr) = (c as i64 + dc, r as i64 + dr);
                if nc < 0 || nr < 0 || nc >= cols as i64 || nr >= rows as i64 {
                    continue;
                }
                let next = (nc as usize, nr as usize);
                if !seen[next.1 * cols + next.0] && free(next) {
                    seen[next.1 * cols + next.0] = true;
                    queue.push_back(next);
                }
            }
        }
        assert!(reached, "{}: no path keeps the body clear", s.name);
    }
}
