//! Speed of the parts a user waits for: one decision of the bundled
//! controller, parse + check + compile of its file, and a full lint of it.
//! Run with `cargo bench --bench bbfm`; medians go in BENCHMARKS.md.

use bbfm::engine::Engine;
use bbfm::source::SourceFile;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn source() -> SourceFile {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/rules/bbfm.bbfm");
    SourceFile::new(
        "rules/bbfm.bbfm",
        std::fs::read_to_string(path).expect("rules/bbfm.bbfm"),
    )
}

fn decide(c: &mut Criterion) {
    let (_, tables) = bbfm::frontend::build(&source()).expect("the bundled controller compiles");
    let mut engine = Engine::new(tables);
    // A wall ahead with the target to the left: obstacle avoidance and goal reaching both act.
    let inputs = [4.0, 0.6, 1.2, 0.5, 6.0, -0.05];
    c.bench_function("decide rules/bbfm.bbfm (dense, trace off)", |b| {
        b.iter(|| {
            engine
                .decide(black_box(&inputs))
                .map(|d| d[0])
                .unwrap_or(f64::NAN)
        })
    });
}

fn front_end(c: &mut Criterion) {
    let file = source();
    c.bench_function("parse + check + compile rules/bbfm.bbfm", |b| {
        b.iter(|| bbfm::frontend::build(black_box(&file)).is_ok())
    });
}

fn lint(c: &mut Criterion) {
    let file = source();
    let analysis = bbfm::frontend::analyse(&file);
    let tables = bbfm::frontend::compile_for_lint(&analysis).expect("compiles");
    let options = bbfm::lint::Options::default();
    c.bench_function("lint rules/bbfm.bbfm (every lint)", |b| {
        b.iter(|| bbfm::lint::lint(black_box(&analysis.controller), &tables, &options).len())
    });
}

criterion_group!(benches, decide, front_end, lint);
criterion_main!(benches);
