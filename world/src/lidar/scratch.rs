//! Per-thread buffers a scan fills and drops nothing of: the rays, their f64 directions, the
//! nearest hit per beam, the noise draws, the sweep's edge list and the beams whose noise
//! takes an uncommon branch. Kept in a thread-local (as the A* search keeps its `Scratch`)
//! because `World::scan` takes `&self`; they grow to the largest scan a thread has taken and
//! are reused from then on, so a scan allocates only the ranges it returns.

use std::cell::RefCell;

use rapier2d::prelude::*;

use super::noise::Draw;
use super::sweep::EdgeRun;

/// One scan's working buffers (see the module doc).
#[derive(Default)]
pub(super) struct Scratch {
    /// The rays parry casts, beam by beam.
    pub rays: Vec<Ray>,
    /// Ray directions widened to f64, x and y apart (for the sweep's edge loop).
    pub dx: Vec<f64>,
    /// See `dx`.
    pub dy: Vec<f64>,
    /// Nearest true hit per beam, metres (`range_max` = none).
    pub best: Vec<f64>,
    /// The noise's three words per beam, drawn in beam order.
    pub draws: Vec<Draw>,
    /// The sweep's facing-edge runs.
    pub runs: Vec<EdgeRun>,
    /// Beams whose noise takes an uncommon branch (see `noise::measure_scan`).
    pub pending: Vec<usize>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// Runs `f` on this thread's scratch. Not re-entrant (nothing a scan calls takes a scan).
pub(super) fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with_borrow_mut(f)
}
