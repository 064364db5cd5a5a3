//! Speed of the parts a user waits for: one decision of the bundled
//! controller, parse + check + compile of its file, and a full lint of it.
//! Run with `cargo bench --bench bbfm -- --warm-up-time 1 --measurement-time 3`;
//! medians go in BENCHMARKS.md.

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
    c.bench_function("decide rules/bbfm.bbfm (one situation, trace off)", |b| {
        b.iter(|| {
            engine
                .decide(black_box(&inputs))
                .map(|d| d[0])
                .unwrap_or(f64::NAN)
        })
    });
    c.bench_function("decide rules/bbfm.bbfm (dense pass, one situation)", |b| {
        b.iter(|| {
            engine
                .decide_dense(black_box(&inputs))
                .map(|d| d[0])
                .unwrap_or(f64::NAN)
        })
    });
    let situations = situations();
    let mut next = 0;
    c.bench_function(
        "decide rules/bbfm.bbfm (256 varied situations, per decision)",
        |b| {
            b.iter(|| {
                next = (next + 1) % situations.len();
                engine
                    .decide(black_box(&situations[next]))
                    .map(|d| d[0])
                    .unwrap_or(f64::NAN)
            })
        },
    );
}

/// One decision of the extended controller (`rules/bbfm-plus.bbfm`: 8
/// behaviours, 22 inputs, 3 outputs), wall-following in a trap.
fn decide_extended(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/rules/bbfm-plus.bbfm");
    let file = SourceFile::new(
        "rules/bbfm-plus.bbfm",
        std::fs::read_to_string(path).expect("rules/bbfm-plus.bbfm"),
    );
    let (_, tables) = bbfm::frontend::build(&file).expect("the extended controller compiles");
    let mut engine = Engine::new(tables);
    // d_f_hold d_3_hold d_6_hold, d_1 ... d_8, rho_gap, d_l d_r d_l_hold d_r_hold,
    // alpha rho omega_prev u_prev follow_prev stall_s
    let inputs = [
        0.6, 0.3, 2.0, 0.35, 0.35, 0.3, 0.6, 0.6, 2.0, 1.5, 1.8, 1.0, 1.5, 0.35, 1.5, 0.35, 2.4,
        4.0, 0.2, 0.5, 0.75, 6.0,
    ];
    assert!(engine.decide(&inputs).is_ok(), "the inputs fit the file");
    c.bench_function(
        "decide rules/bbfm-plus.bbfm (one situation, trace off)",
        |b| {
            b.iter(|| {
                engine
                    .decide(black_box(&inputs))
                    .map(|d| d[0])
                    .unwrap_or(f64::NAN)
            })
        },
    );
}

/// Inputs d_l, d_f, d_r, alpha, rho, e_d: a few situations of the rule file's
/// comments, then seeded random ones, half of them with an obstacle within
/// 1 m so that obstacle avoidance (and at times local-minimum avoidance) acts.
fn situations() -> Vec<[f64; 6]> {
    let mut situations = vec![
        [4.0, 4.0, 4.0, 0.0, 10.0, -0.1], // open space, target ahead
        [4.0, 0.6, 1.2, 0.5, 6.0, -0.05], // wall ahead, target to the left
        [0.3, 0.4, 4.0, 0.0, 5.0, -0.05], // left and front near
        [0.3, 0.3, 0.3, 2.6, 5.0, 0.0],   // boxed in, target behind
        [0.6, 4.0, 0.6, 0.1, 8.0, -0.1],  // corridor
        [1.7, 2.0, 0.3, 1.6, 6.0, 0.05],  // wall on the right, target behind left
        [4.0, 4.0, 4.0, 2.0, 3.0, 0.1],   // receding, target behind left
        [4.0, 4.0, 4.0, -0.3, 0.05, 0.0], // at the target
    ];
    let mut noise = bbfm::rng::Noise::new(6);
    while situations.len() < 256 {
        let near = situations.len() % 2 == 0;
        let mut distance = || {
            let u = noise.uniform();
            if near { 0.2 + 0.8 * u } else { 4.0 * u }
        };
        let (d_l, d_f, d_r) = (distance(), distance(), distance());
        let alpha = std::f64::consts::PI * (2.0 * noise.uniform() - 1.0);
        let rho = 20.0 * noise.uniform();
        let e_d = 0.3 * (2.0 * noise.uniform() - 1.0);
        situations.push([d_l, d_f, d_r, alpha, rho, e_d]);
    }
    situations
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

// No HTML plots: criterion draws them with plotters, whose text needs a
// registered font (bbfm registers its own only when it draws figures).
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = decide, decide_extended, front_end, lint
}
criterion_main!(benches);
