//! The fast decision path (`Engine::decide`) gives exactly the decisions and
//! narrowed bits of the dense pass (`Engine::decide_dense`) and the decisions
//! of the plain evaluator, on the bundled controller and on other ones.

use super::common::{SplitMix, build};
use bbfm::engine::Engine;
use bbfm::fuzzy::TieBreak;
use bbfm::ir::{Controller, Fusion};
use proptest::prelude::*;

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

/// 20,000 situations (5,000 of them mirrored, where the ties are): each costs
/// about 1 ms of a debug build's time, most of it in the plain evaluator.
#[test]
fn the_bundled_controller_decides_alike_on_20_000_random_situations() {
    let (controller, tables) = build("rules/bbfm.bbfm");
    let engine = Engine::new(tables);
    assert!(
        engine.is_fast(0) && engine.is_fast(1),
        "both outputs take the fast path"
    );
    assert_paths_agree(&controller, &engine, 20_000, 2026);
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
            } = &mut controller.fusion
            else {
                panic!("rules/bbfm.bbfm's default fusion is lexicographic")
            };
            *t = tolerance;
            ts[0] = tiebreak;
            ts[1] = tiebreaks[(j + k) % 4];
            let engine = Engine::new(bbfm::compile::compile(&controller));
            assert_paths_agree(&controller, &engine, 400, 40 + k as u64 * 4 + j as u64);
        }
    }
}

/// A shape call in the rule language with parameters in [-1.5, 1.5].
fn shape() -> impl Strategy<Value = String> {
    let p = -1.5..1.5f64;
    prop_oneof![
        (p.clone(), 0.01..1.0f64).prop_map(|(c, s)| format!("gaussian({c:.3}, {s:.3})")),
        (p.clone(), prop_oneof![-40.0..-1.0f64, 1.0..40.0f64])
            .prop_map(|(i, a)| format!("sigmoid({a:.2}, {i:.3})")),
        prop::array::uniform3(p.clone()).prop_map(|mut v| {
            v.sort_by(f64::total_cmp);
            format!("triangle({:.3}, {:.3}, {:.3})", v[0], v[1], v[2] + 0.01)
        }),
        prop::array::uniform4(p.clone()).prop_map(|mut v| {
            v.sort_by(f64::total_cmp);
            format!(
                "trapezoid({:.3}, {:.3}, {:.3}, {:.3})",
                v[0],
                v[1],
                v[2],
                v[3] + 0.01
            )
        }),
        (p.clone(), 0.01..1.0f64).prop_map(|(s, w)| format!("zshape({s:.3}, {:.3})", s + w)),
        (p.clone(), 0.01..1.0f64).prop_map(|(s, w)| format!("sshape({s:.3}, {:.3})", s + w)),
        p.prop_map(|at| format!("singleton({at:.3})")),
    ]
}

fn tiebreak() -> impl Strategy<Value = &'static str> {
    prop::sample::select(vec!["largest", "smallest", "smallest_magnitude", "middle"])
}

/// Two behaviours over one input and one output with three random terms, a
/// weighted expression rule, a random grid, tolerance and tie-break.
fn controller() -> impl Strategy<Value = String> {
    (
        prop::array::uniform3(shape()),
        prop::sample::select(vec![0.003, 0.01, 0.05, 0.1, 0.25]),
        prop::sample::select(vec![0.0, 1e-9, 0.01, 0.2]),
        0.1..1.0f64,
        tiebreak(),
    )
        .prop_map(|([a, b, c], step, tolerance, weight, tiebreak)| {
            format!(
                "input x in [0, 1] {{ Lo = triangle(-1, 0, 1)  Hi = triangle(0, 1, 2) }}
output y in [-1, 1] step {step} {{ A = {a}  B = {b}  C = {c} }}
behaviour first {{ table (x) => (y) {{ Lo => A \n Hi => B }} }}
behaviour second {{
  rule if x is Lo or not x is Hi then y is C with {weight:.2}
  rule if x is Hi then y is A
}}
fusion lexicographic {{ priority first > second  tolerance {tolerance}  tiebreak y {tiebreak} }}"
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Any controller, not only the bundled one: every shape the language has
    /// (all unimodal, so the fast path runs), every tie-break, any tolerance.
    #[test]
    fn random_controllers_decide_alike(text in controller(), xs in prop::collection::vec(-0.2..1.2f64, 20)) {
        let file = bbfm::source::SourceFile::new("random", text.clone());
        let Ok((controller, tables)) = bbfm::frontend::build(&file) else {
            return Err(TestCaseError::reject("not a valid controller"));
        };
        let mut engine = Engine::new(tables);
        prop_assert!(engine.is_fast(0), "{text}");
        for x in xs {
            let fast = engine.decide(&[x]).expect("valid").to_vec();
            let narrowed = engine.narrowed_masks().to_vec();
            prop_assert_eq!(&fast, &engine.decide_dense(&[x]).expect("valid").to_vec(), "{} at {}", text, x);
            prop_assert_eq!(&narrowed, &engine.narrowed_masks().to_vec(), "{} at {}", text, x);
            prop_assert_eq!(&fast, &bbfm::reference::decide(&controller, &[x]).expect("valid"), "{} at {}", text, x);
        }
    }
}
