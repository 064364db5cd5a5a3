//! The memory budget of issue 6: the tables a decision of `rules/bbfm.bbfm`
//! reads fit in 32 KiB. Measured by `Engine::decision_table_bytes` (struct
//! sizes plus the heap buffers they own; see `engine/footprint.rs` for what
//! it counts and what a fast decision never reads).

use super::common::build;
use bbfm::engine::Engine;

#[test]
fn the_bundled_decision_tables_fit_in_32_kib() {
    let (_, tables) = build("rules/bbfm.bbfm");
    let engine = Engine::new(tables);
    let bytes = engine
        .decision_table_bytes()
        .expect("every output takes the fast path");
    assert!(bytes <= 32 * 1024, "{bytes} bytes");
    // The f32 guides of the 131 + 861 grid points of the 3 + 5 output terms
    // are most of it; a count that missed them would be far smaller.
    assert!(bytes > (3 * 131 + 5 * 861) * 4, "{bytes} bytes");
}
