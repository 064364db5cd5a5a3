//! A decision allocates nothing (issue 6). Its own test binary, because it
//! installs a counting global allocator. Only allocations of the thread that
//! runs the measured closure are counted, so the harness's threads cannot
//! make it fail or pass.

use bbfm::engine::Engine;
use bbfm::source::SourceFile;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    /// Allocations of this thread while `COUNTING` is set.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    // `try_with`: the allocator also runs while thread-locals are torn down.
    let _ = COUNTING.try_with(|counting| {
        if counting.get() {
            let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        }
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// How many allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.with(|n| n.get())
}

fn bundled() -> bbfm::compile::Tables {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/rules/bbfm.bbfm");
    let file = SourceFile::new(
        "rules/bbfm.bbfm",
        std::fs::read_to_string(path).expect("reads"),
    );
    bbfm::frontend::build(&file).expect("compiles").1
}

/// Situations that wake every behaviour, on a fixed lattice.
fn situations() -> Vec<[f64; 6]> {
    let mut all = Vec::new();
    for d_l in [0.3, 0.7, 1.2, 4.0] {
        for d_f in [0.3, 0.8, 4.0] {
            for d_r in [0.3, 0.7, 1.6, 4.0] {
                for alpha in [-2.5, -0.5, 0.0, 0.4, 1.7, 3.0] {
                    all.push([d_l, d_f, d_r, alpha, 5.0, 0.05]);
                    all.push([d_l, d_f, d_r, alpha, 0.1, -0.2]);
                }
            }
        }
    }
    all
}

fn assert_decisions_allocate_nothing(mut engine: Engine) {
    let situations = situations();
    let mut sum = 0.0;
    let count = allocations(|| {
        for x in &situations {
            sum += engine.decide(x).expect("valid")[1];
            sum += engine.narrowed_any(1) as u8 as f64;
        }
    });
    assert_eq!(
        count,
        0,
        "{} decisions allocated {count} times",
        situations.len()
    );
    assert!(sum.is_finite());
}

#[test]
fn the_counter_sees_an_allocation() {
    let count = allocations(|| drop(std::hint::black_box(vec![1u8; 16])));
    assert_eq!(count, 1);
}

#[test]
fn a_decision_allocates_nothing_on_the_fast_path() {
    let engine = Engine::new(bundled());
    assert!(engine.is_fast(0) && engine.is_fast(1));
    assert_decisions_allocate_nothing(engine);
}

#[test]
fn a_decision_allocates_nothing_on_the_dense_pass() {
    // A second bump on a term of each output sends both to the dense pass.
    let mut tables = bundled();
    for output in &mut tables.outputs {
        let last = output.samples[0].len() - 1;
        output.samples[0][last] = 1.0;
    }
    let engine = Engine::new(tables);
    assert!(!engine.is_fast(0) && !engine.is_fast(1));
    assert_decisions_allocate_nothing(engine);
}

#[test]
fn a_blend_decision_allocates_nothing() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/rules/bbfm.bbfm");
    let file = SourceFile::new(
        "rules/bbfm.bbfm",
        std::fs::read_to_string(path).expect("reads"),
    );
    let (controller, _) = bbfm::frontend::build(&file).expect("compiles");
    for name in ["cdb", "defuzzify_then_combine", "combine_then_defuzzify"] {
        let mut controller = controller.clone();
        controller.select_fusion(name).expect("a named fusion");
        let engine = Engine::new(bbfm::compile::compile(&controller));
        assert!(!engine.is_fast(0) && !engine.is_fast(1), "{name}");
        assert_decisions_allocate_nothing(engine);
    }
}
