//! Figures counted where they happen: what a module counts as rays are traced (shadow acne,
//! tree nodes visited, objects tested), and what one pixel cost.
//!
//! A module declares each of its figures as a [`Tally`] with a name and a slot of its own,
//! and adds to it where the thing happens (the shadow query counts acne, the tree's
//! traversal its nodes). The render loop knows no figure by name: it reads every slot of
//! the thread's counts before and after each pixel, so each pixel's share, the heat maps
//! and the totals come out the same for any number of threads (each row is traced by one
//! thread). The summary and the heat maps then ask for a figure by its `Tally`.

use std::cell::Cell;

/// How many figures can be counted at once (the slots of [`Tally::slot`]).
pub const SLOTS: usize = 4;

thread_local! {
    /// This thread's running count of each slot since it started.
    static COUNTS: [Cell<u64>; SLOTS] = const { [const { Cell::new(0) }; SLOTS] };
}

/// A figure one module counts: its name (in the JSON and the summary), what it counts, and
/// its slot among the [`SLOTS`] (each figure its own; `tests/robustness.rs` checks that
/// no two share one).
#[derive(Debug, PartialEq, Eq)]
pub struct Tally {
    pub name: &'static str,
    pub what: &'static str,
    pub slot: usize,
}

impl Tally {
    /// Adds `n` to this thread's count.
    #[inline]
    pub fn add(&self, n: u64) {
        COUNTS.with(|c| c[self.slot].set(c[self.slot].get() + n));
    }

    /// This thread's count so far.
    pub fn read(&self) -> u64 {
        COUNTS.with(|c| c[self.slot].get())
    }
}

/// Adds to two figures at once (one look-up of the thread's counts, for the tree's
/// traversal, which counts both on every query).
#[inline]
pub fn add_two((a, m): (&Tally, u64), (b, n): (&Tally, u64)) {
    COUNTS.with(|c| {
        c[a.slot].set(c[a.slot].get() + m);
        c[b.slot].set(c[b.slot].get() + n);
    });
}

/// Every slot's count on this thread so far: what the render loop reads around a pixel.
#[inline]
pub fn read_all() -> [u64; SLOTS] {
    COUNTS.with(|c| std::array::from_fn(|i| c[i].get()))
}

/// What one pixel cost: the rays traced for it (all kinds, all samples), the deepest
/// reflection or refraction level its rays reached, and its share of every slot's figure.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelStats {
    pub rays: u32,
    pub depth: u32,
    pub tallies: [u32; SLOTS],
}

impl PixelStats {
    /// The pixel's share of figure `tally`.
    pub fn get(&self, tally: &Tally) -> u32 {
        self.tallies[tally.slot]
    }
}

/// A heat map of one per-pixel figure: the file name's suffix, the figure, the title and
/// the unit.
pub struct HeatMap {
    pub suffix: &'static str,
    pub field: fn(&PixelStats) -> u32,
    pub title: &'static str,
    pub unit: &'static str,
}
