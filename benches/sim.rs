//! Speed of the simulator (issue 6): control steps per second on the bundled
//! scenarios with the bundled controller (sensing, decision, driving and the
//! collision checks all included), and how one sensing step scales with the
//! size of the world (10, 1,000 and 100,000 wall segments; a 2000 x 2000
//! cell map_server-style grid). Run with
//! `cargo bench --bench sim -- --warm-up-time 1 --measurement-time 3`;
//! medians go in BENCHMARKS.md.

use bbfm::engine::Engine;
use bbfm::rng::Noise;
use bbfm::sim::controller::FuzzyController;
use bbfm::sim::geometry::{Point, Segment, Vector};
use bbfm::sim::robot::Pose;
use bbfm::sim::run::run;
use bbfm::sim::scenario::{Scenario, load};
use bbfm::sim::sonar::{SonarNoise, SonarParams};
use bbfm::sim::world::{Grid, World};
use bbfm::source::SourceFile;
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn controller() -> FuzzyController {
    let text = std::fs::read_to_string(root().join("rules/bbfm.bbfm")).expect("rules");
    let (_, tables) = bbfm::frontend::build(&SourceFile::new("rules/bbfm.bbfm", text))
        .expect("the bundled controller compiles");
    FuzzyController::new(Engine::new(tables)).expect("binds")
}

fn scenario(name: &str) -> Scenario {
    let path = root().join("scenarios").join(name);
    let text = std::fs::read_to_string(&path).expect("scenario");
    let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
    load(
        &SourceFile::new(name, text),
        &root().join("scenarios"),
        &read,
    )
    .expect("bundled scenarios load")
}

/// Whole runs of each bundled scenario, reported per control step.
fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("control steps");
    let controller = controller();
    for name in [
        "scenario1.toml",
        "scenario2.toml",
        "scenario3.toml",
        "office1.toml",
    ] {
        let s = scenario(name);
        let taken = run(&s, &mut controller.clone(), 1).steps.len() as u64;
        group.throughput(Throughput::Elements(taken));
        group.bench_function(BenchmarkId::new("run", name), |b| {
            b.iter(|| run(black_box(&s), &mut controller.clone(), 1).steps.len())
        });
    }
    group.finish();
}

/// `n` random wall segments up to 1 m long in a square that holds them at a
/// constant density (about one per 4 square metres), around a robot at the centre.
fn random_walls(n: usize) -> World {
    let mut rng = Noise::new(11);
    let side = (4.0 * n as f64).sqrt().max(10.0);
    let segments = (0..n)
        .map(|_| {
            let a = Point::new((rng.uniform() - 0.5) * side, (rng.uniform() - 0.5) * side);
            Segment::new(a, a + Vector::new(rng.uniform() - 0.5, rng.uniform() - 0.5))
        })
        .filter(|s| s.distance(&Point::origin()) > 0.5)
        .collect();
    World::new(segments, vec![], vec![])
}

/// A 2000 x 2000 grid at 5 cm (100 m x 100 m) with a wall every 5 m.
fn big_grid() -> World {
    let (width, height) = (2000, 2000);
    let mut occupied = vec![false; width * height];
    for row in 0..height {
        for col in 0..width {
            if (col % 100 == 0 || row % 100 == 0) && (col + row) % 7 != 0 {
                occupied[row * width + col] = true;
            }
        }
    }
    World::new(
        vec![],
        vec![],
        vec![Grid {
            origin: Point::new(-52.0, -52.0),
            resolution: 0.05,
            width,
            height,
            occupied,
        }],
    )
}

/// One sensing step (8 sonars x 7 rays) plus one clearance query.
fn sensing(c: &mut Criterion) {
    let mut group = c.benchmark_group("sensing step");
    let sonar = SonarParams::default();
    let pose = Pose {
        position: Point::origin(),
        theta: 0.3,
    };
    let worlds = [
        ("10 segments", random_walls(10)),
        ("1000 segments", random_walls(1000)),
        ("100000 segments", random_walls(100_000)),
        ("2000x2000 grid", big_grid()),
    ];
    for (name, world) in &worlds {
        let mut rng = Noise::new(1);
        group.bench_function(*name, |b| {
            b.iter(|| {
                let r = sonar.read(world, &pose, 0.2, &SonarNoise::default(), &mut rng);
                r.front + world.clearance(black_box(&pose.position), 10.0)
            })
        });
    }
    group.finish();
}

// No HTML plots: criterion draws them with plotters, whose text needs a
// registered font (bbfm registers its own only when it draws figures).
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = steps, sensing
}
criterion_main!(benches);
