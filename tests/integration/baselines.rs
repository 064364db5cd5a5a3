//! The hand-written baselines in the bundled worlds, and MOASM's promise:
//! it never drives into what its sonars see within one control period.

use super::common::root;
use bbfm::baseline::{Baseline, Moasm, NAMES};
use bbfm::rng::Noise;
use bbfm::sim::controller::{Controller, Sensed};
use bbfm::sim::geometry::{Point, heading};
use bbfm::sim::robot::{Pose, RobotParams};
use bbfm::sim::run::{Outcome, run};
use bbfm::sim::scenario::{Scenario, load};
use bbfm::sim::sonar::{Readings, SonarParams};
use std::path::Path;

fn bundled(name: &str) -> Scenario {
    let path = root().join("scenarios").join(format!("{name}.toml"));
    let text = std::fs::read_to_string(&path).expect("readable");
    let file = bbfm::source::SourceFile::new(format!("scenarios/{name}.toml"), text);
    let read =
        |p: &Path| std::fs::read(root().join("scenarios").join(p)).map_err(|e| e.to_string());
    load(&file, Path::new("scenarios"), &read)
        .unwrap_or_else(|f| panic!("{}", bbfm::render::render(&f.file, &f.diagnostics)))
}

#[test]
fn each_baseline_runs_scenario_1_to_a_finite_end() {
    let scenario = bundled("scenario1");
    let mut outcomes = Vec::new();
    for name in NAMES {
        for seed in [1, 2] {
            let mut controller = Baseline::by_name(name).expect("known");
            let r = run(&scenario, &mut controller, seed);
            for metric in [
                r.distance_m,
                r.time_s,
                r.smoothness_deg,
                r.target_error_m,
                r.u_avg,
                r.min_clearance_m,
            ] {
                assert!(metric.is_finite(), "{name} seed {seed}: {r:?}");
            }
            assert_ne!(r.outcome, Outcome::Collision, "{name} seed {seed}");
            assert_eq!(
                r.narrowed_share.len(),
                controller.behaviours().len(),
                "{name}"
            );
            outcomes.push(format!("{name} {seed}: {:?}", r.outcome));
        }
    }
    // What actually happens in our reconstruction of the world: MOASM goes
    // round the box across the way, as the paper's Figure 10(b) does; the
    // potential field stalls in front of it, its classic local minimum.
    assert_eq!(
        outcomes,
        [
            "moasm 1: Reached",
            "moasm 2: Reached",
            "potential-field 1: Stuck",
            "potential-field 2: Stuck"
        ]
    );
}

/// What the sonars say is there: each reading as points across its cone.
fn seen(readings: &Readings, sonar: &SonarParams, body: f64) -> Vec<Point> {
    let half = sonar.cone_deg.to_radians() / 2.0;
    let mut points = Vec::new();
    for (angle, &d) in sonar.angles_deg.iter().zip(&readings.sensors) {
        if d >= sonar.range_m {
            continue;
        }
        let axis = angle.to_radians();
        let mount = Point::origin() + heading(axis) * body;
        for k in 0..5 {
            points.push(mount + heading(axis - half + half * k as f64 / 2.0) * d);
        }
    }
    points
}

#[test]
fn moasm_never_drives_into_a_seen_obstacle_within_one_period() {
    let (sonar, robot) = (SonarParams::default(), RobotParams::default());
    let period = 0.1;
    let mut rng = Noise::new(5);
    let mut moasm = Moasm::default();
    let mut moved = 0;
    for case in 0..1000 {
        // Random readings, many of them near, and a random target.
        let sensors: Vec<f64> = (0..8)
            .map(|_| match rng.uniform() {
                x if x < 0.4 => 4.0,
                _ => 0.02 + 2.5 * rng.uniform().powi(2),
            })
            .collect();
        let min = |r: std::ops::Range<usize>| sensors[r].iter().copied().fold(4.0, f64::min);
        let readings = Readings {
            right: min(0..3),
            front: min(3..5),
            left: min(5..8),
            sensors,
        };
        let sensed = Sensed {
            readings: &readings,
            alpha: (rng.uniform() * 2.0 - 1.0) * std::f64::consts::PI,
            rho: 10.0 * rng.uniform(),
            e_d: 0.0,
            memory: Default::default(),
            sonar: &sonar,
            robot: &robot,
            control_period_s: period,
            pose: Default::default(),
            goal: Default::default(),
        };
        let c = moasm.decide(&sensed);
        let points = seen(&readings, &sonar, robot.body_radius_m);
        // Drive the period in fine steps: the body never touches a point.
        let mut pose = Pose {
            position: Point::origin(),
            theta: 0.0,
        };
        for _ in 0..50 {
            pose = pose.advanced(c.u, c.omega, period / 50.0);
            for p in &points {
                assert!(
                    (p - pose.position).norm() > robot.body_radius_m,
                    "case {case}: {c:?} touches {p:?} with readings {:?}",
                    readings.sensors
                );
            }
        }
        if c.u > 0.0 {
            moved += 1;
        }
    }
    // It does not buy safety by never moving: in these random rings, near
    // on most sides, it drives in about one case in six and otherwise
    // turns on the spot towards the room it sees.
    assert!(moved > 100, "moved in {moved} of 1000 cases");
}
