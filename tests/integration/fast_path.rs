//! The fast decision path (`Engine::decide`) gives exactly the decisions and
//! narrowed bits of the dense pass (`Engine::decide_dense`) and the decisions
//! of the plain evaluator, on the bundled controller and on other ones.

use super::common::{SplitMix, build};
use bbfm::engine::Engine;
use bbfm::ir::{Controller, Fusion, TieBreak};

/// Random inputs that reach the interesting cases: half of them with an
/// obstacle within 1 m, a quarter mirror-symmetric (left = right, the target
/// dead ahead or behind: exact ties between mirrored plateaus), some outside
/// the universes (clamping).
fn situation(rng: &mut SplitMix, controller: &Controller) -> Vec<f64> {
    let near = rng.uniform(0.0, 1.0) < 0.5;
    let mut x: Vec<f64> = controller
        .inputs
        .iter()
        .map(|v| {
            let span = v.max - v.min;
            match v.name.as_str() {
                "d_l" | "d_f" | "d_r" if near => rng.uniform(0.1, 1.2),
                _ => rng.uniform(v.min - 0.05 * span, v.max + 0.05 * span),
            }
        })
        .collect();
    if rng.uniform(0.0, 1.0) < 0.25 {
        x[2] = x[0];
        x[3] = [0.0, std::f64::consts::PI][(rng.next_u64() % 2) as usize];
    }
    x
}

/// Decides `count` situations on both paths and the plain evaluator, split
/// over two threads (the engine is cloned per thread).
fn assert_paths_agree(controller: &Controller, engine: &Engine, count: usize, seed: u64) {
    std::thread::scope(|scope| {
        for part in 0..2u64 {
            let mut engine = engine.clone();
            scope.spawn(move || {
                let mut rng = SplitMix(seed + part);
                for _ in 0..count / 2 {
                    let x = situation(&mut rng, controller);
                    let fast = engine.decide(&x).expect("valid").to_vec();
                    let fast_narrowed = engine.narrowed_masks().to_vec();
                    let dense = engine.decide_dense(&x).expect("valid").to_vec();
                    assert_eq!(fast, dense, "fast and dense at {x:?}");
                    assert_eq!(fast_narrowed, engine.narrowed_masks(), "narrowed at {x:?}");
                    let plain = bbfm::reference::decide(controller, &x).expect("valid");
                    assert_eq!(fast, plain, "fast and plain at {x:?}");
                }
            });
        }
    });
}

#[test]
fn the_bundled_controller_decides_alike_on_100_000_random_situations() {
    let (controller, tables) = build("rules/bbfm.bbfm");
    let engine = Engine::new(tables);
    assert!(
        engine.is_fast(0) && engine.is_fast(1),
        "both outputs take the fast path"
    );
    assert_paths_agree(&controller, &engine, 100_000, 2026);
}

/// Every tie-break on both outputs, and tolerances from none to coarse: the
/// tie-break indices and the tolerance cut are the dense pass's own.
#[test]
fn every_tiebreak_and_tolerance_decides_alike() {
    let (controller, _) = build("rules/bbfm.bbfm");
    let tiebreaks = [
        TieBreak::Largest,
        TieBreak::Smallest,
        TieBreak::SmallestMagnitude,
        TieBreak::Middle,
    ];
    for (k, tolerance) in [0.0, 1e-9, 1e-3, 0.05, 0.3].into_iter().enumerate() {
        for (j, &tiebreak) in tiebreaks.iter().enumerate() {
            let mut controller = controller.clone();
            let Fusion::Lexicographic {
                tolerance: t,
                tiebreaks: ts,
                ..
            } = &mut controller.fusion;
            *t = tolerance;
            ts[0] = tiebreak;
            ts[1] = tiebreaks[(j + k) % 4];
            let engine = Engine::new(bbfm::compile::compile(&controller));
            assert_paths_agree(&controller, &engine, 400, 40 + k as u64 * 4 + j as u64);
        }
    }
}
