//! `bbfm-fuzz`: see `bbfm::cli::fuzz`. This file holds only what must live in
//! a binary: the allocator that counts the heap and refuses past 1 GiB, so a
//! case that blows up memory aborts its worker ("memory allocation of N
//! bytes failed") instead of the machine.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded to the system allocator unchanged; only
// the counters are added, and an allocation over the limit returns null,
// which the caller handles as any failed allocation.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let now = CURRENT.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        if now > bbfm::cli::fuzz::MEMORY_LIMIT {
            CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
            return std::ptr::null_mut();
        }
        PEAK.fetch_max(now, Ordering::Relaxed);
        // SAFETY: the layout is the caller's, passed on as is.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn main() -> std::process::ExitCode {
    bbfm::cli::fuzz::main(bbfm::cli::fuzz::Memory {
        current: || CURRENT.load(Ordering::Relaxed),
        peak: || PEAK.load(Ordering::Relaxed),
        reset_peak: || PEAK.store(CURRENT.load(Ordering::Relaxed), Ordering::Relaxed),
    })
}
