//! A counting global allocator, shared by the allocation tests and the
//! `perf_report` report (`benches/`): include it with
//! `#[path = "support/alloc_counter.rs"] mod alloc_counter;` and it becomes the
//! binary's `#[global_allocator]`.
//!
//! Counts are per thread, so tests running in parallel on other threads do
//! not disturb a measurement.
// GlobalAlloc is an unsafe trait; the impl below only forwards to the system
// allocator, and this module is the only place the tests allow unsafe code.
#![allow(
    unsafe_code,
    reason = "a counting global allocator: GlobalAlloc is an unsafe trait"
)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
    static LIVE: Cell<i64> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: the thread-local may already be gone while a thread exits.
    let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
}

fn add_live(bytes: i64) {
    let _ = LIVE.try_with(|c| c.set(c.get() + bytes));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        add_live(layout.size() as i64);
        // SAFETY: forwarded verbatim to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add_live(-(layout.size() as i64));
        // SAFETY: forwarded verbatim to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        add_live(new_size as i64 - layout.size() as i64);
        // SAFETY: forwarded verbatim to the system allocator.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Heap allocations (and reallocations) made so far by the calling thread.
pub fn allocations() -> u64 {
    ALLOCS.with(|c| c.get())
}

/// Heap bytes allocated and not yet freed by the calling thread (negative
/// when it freed memory another thread allocated).
#[allow(
    dead_code,
    reason = "perf_report's heap figures; the tests count allocations only"
)]
pub fn live_bytes() -> i64 {
    LIVE.with(|c| c.get())
}
