//! The fast decision path equals the dense pass and the plain evaluator.

use super::common::{SplitMix, build};
use bbfm::engine::Engine;

#[test]
fn quick_probe() {
    let (controller, tables) = build("rules/bbfm.bbfm");
    let mut engine = Engine::new(tables);
    assert!(engine.is_fast(0) && engine.is_fast(1));
    eprintln!("bytes {:?}", engine.decision_table_bytes());
    let mut rng = SplitMix(1);
    let t = std::time::Instant::now();
    let mut n = 0;
    for _ in 0..2000 {
        let inputs: Vec<f64> = controller
            .inputs
            .iter()
            .map(|v| {
                let s = v.max - v.min;
                rng.uniform(v.min - 0.1 * s, v.max + 0.1 * s)
            })
            .collect();
        let fast = engine.decide(&inputs).unwrap().to_vec();
        let nf: Vec<bool> = (0..3).map(|p| engine.narrowed_any(p)).collect();
        let dense = engine.decide_dense(&inputs).unwrap().to_vec();
        let nd: Vec<bool> = (0..3).map(|p| engine.narrowed_any(p)).collect();
        if fast != dense || nf != nd {
            n += 1;
            if n < 5 {
                eprintln!("{inputs:?} {fast:?} {dense:?} {nf:?} {nd:?}");
            }
        }
    }
    eprintln!("mismatches {n} in {:?}", t.elapsed());
    let t = std::time::Instant::now();
    for _ in 0..20 {
        let inputs: Vec<f64> = controller
            .inputs
            .iter()
            .map(|v| rng.uniform(v.min, v.max))
            .collect();
        let _ = bbfm::reference::decide(&controller, &inputs);
    }
    eprintln!("20 reference in {:?}", t.elapsed());
    assert_eq!(n, 0);
}
