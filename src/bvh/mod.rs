//! A bounding volume hierarchy (chapter 8): a binary tree of boxes over the scene's bounded
//! objects, so that a ray tests only the objects whose boxes it passes through.
//!
//! **Building.** Start with every object in one node; split a node's objects in two along
//! one axis, and recurse, until a node holds a few objects (a *leaf*). Where to split:
//!
//! - [`BvhKind::Midpoint`]: at the middle of the node's centres along its longest axis
//!   (falling back to halving the list when every centre lands on one side);
//! - [`BvhKind::Sah`]: where the *surface area heuristic* says a ray will do the least work.
//!   A ray that passes through a box passes through a child box with probability about
//!   area(child)/area(parent), so the expected cost of a split is
//!   `C_node + Σ area(child)/area(parent) · objects(child)·C_object`. The centres are
//!   sorted into 12 bins along each axis and every boundary between bins is costed
//!   (binning: Wald 2007; pbrt-v4 §7.3). A node becomes a leaf when no split beats testing
//!   its objects one by one.
//!
//! Infinite planes have no box; they stay outside the tree and are tested by every ray.
//!
//! **Traversal.** Closest hit: visit the child whose box the ray enters first, keep the
//! other on a stack with its entry distance, and drop it unvisited if a hit nearer than that
//! entry is found meanwhile. Any hit (shadow rays): stop at the first object that blocks.
//!
//! **The same answer as testing everything.** The tree must change how fast the answer
//! comes, never the answer: the same object and the same `t`, bit for bit. Each object's
//! test gives the same `t` whatever the range, as long as it is in range; what differs is
//! the order objects are tested in. So a tie — two objects hit at exactly the same `t`, as
//! two triangles are along their shared edge — goes to the object earlier in the scene's
//! list, as it does in the list's own loop: an object before the best so far may also hit
//! at the best `t`, one after it must beat it.

use glam::Vec3;

use crate::intersection::{Aabb, Shape, SphereFormula, gamma};
use crate::ray::{Ray, TRange};
use crate::tally::{self, HeatMap, PixelStats, Tally};

/// How the tree is split; `None` tests every object, as chapters 1–7 do.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BvhKind {
    #[default]
    Sah,
    Midpoint,
    None,
}

impl BvhKind {
    /// The name on the command line and in the summary.
    pub fn name(self) -> &'static str {
        match self {
            BvhKind::Sah => "sah",
            BvhKind::Midpoint => "midpoint",
            BvhKind::None => "none",
        }
    }
}

/// One node: its box and either two children (`count == 0`; at `first` and `first + 1`) or
/// `count` objects (`items[first..first + count]`).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Node {
    bounds: Aabb,
    first: u32,
    count: u32,
}

/// The tree over a scene's bounded objects, with the unbounded ones (planes) beside it.
#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    pub kind: BvhKind,
    nodes: Vec<Node>,
    /// Object indices, leaf by leaf.
    items: Vec<u32>,
    /// Objects with no box, tested by every ray.
    unbounded: Vec<u32>,
    /// How many objects the scene had when the tree was built.
    pub objects: usize,
    /// Levels below the root.
    pub depth: u32,
    pub build_seconds: f64,
}

/// Nodes a ray may have to come back to: the closest-hit search keeps at most one per level
/// above the node it is in, the any-hit search one per level and the node itself, so a tree
/// of [`MAX_DEPTH`] levels needs `MAX_DEPTH + 1`. (Each query clears its stack; 128 entries
/// cost chapter 11's card 5 % of its time in clearing them.)
const STACK: usize = MAX_DEPTH as usize + 1;
/// No tree is deeper than this many levels below the root, by construction: a node whose
/// `m` objects could not all be split down to leaves of one within the levels left
/// (`depth + ⌈log₂ m⌉ ≥ MAX_DEPTH`) is split at the median, which halves it, so its
/// children keep `depth + ⌈log₂ m⌉` within the bound. The builder asserts it.
pub const MAX_DEPTH: u32 = 48;
/// Objects in a leaf that the midpoint split stops at.
const LEAF: usize = 4;
/// The SAH's cost of visiting a node (two box tests and a stack step), against 1 for
/// testing an object. On the spheres scene at 320×240, one thread, median of 5: 1.0 made
/// 2.4–2.5× the nodes of 2.0 and ran 1.05–1.13× slower at 10⁴–10⁵ spheres; 4.0 ran within 3 %
/// of 2.0 with larger leaves.
const NODE_COST: f32 = 2.0;
const BINS: usize = 12;
/// Up to this many bounded objects no tree is built: at 320×240 on one thread, 10 spheres
/// took 120 ns per ray through a SAH tree against 98 ns tested one by one, and chapter 6's
/// four spheres 1.31× as long; 100 spheres were 3× faster through the tree
/// (`docs/ch08_acceleration.md`).
const SMALL: usize = 16;

/// Tree nodes visited by the queries (counted where the traversal runs; the summary gives
/// them per ray, the heat map per pixel).
pub static NODES: Tally = Tally {
    name: "nodes",
    what: "tree nodes visited",
    slot: 1,
};

/// Objects tested by the queries through a tree.
pub static TESTS: Tally = Tally {
    name: "tests",
    what: "objects tested through the tree",
    slot: 2,
};

/// The heat map of [`NODES`], written beside the image of a run with a tree.
pub const NODES_MAP: HeatMap = HeatMap {
    suffix: "nodes",
    field: |s: &PixelStats| s.get(&NODES),
    title: "tree nodes visited per pixel (all rays)",
    unit: "nodes",
};

/// Nodes visited and objects tested so far on this thread.
pub fn thread_counts() -> (u64, u64) {
    (NODES.read(), TESTS.read())
}

/// Adds one query's nodes and tests to this thread's counts.
#[inline]
pub(crate) fn count(nodes: u64, tests: u64) {
    tally::add_two((&NODES, nodes), (&TESTS, tests));
}

mod build;

/// The bookkeeping of [`Bvh::closest`]'s walk down the tree: the objects tested (an object
/// before the best may tie with it, one after must beat it), the best hit so far, and the
/// nodes entered and objects tested, counted for the summary and the heat map when the
/// walk is done.
pub struct Walk<'a, S> {
    shapes: &'a [S],
    ray: &'a Ray,
    inv: Vec3,
    range: TRange,
    formula: SphereFormula,
    best: Option<(u32, f32)>,
    visited: u64,
    tests: u64,
}

impl<'a, S: AsRef<Shape>> Walk<'a, S> {
    fn new(shapes: &'a [S], ray: &'a Ray, range: TRange, formula: SphereFormula) -> Self {
        Walk {
            shapes,
            ray,
            inv: ray.dir().recip(),
            range,
            formula,
            best: None,
            visited: 0,
            tests: 0,
        }
    }

    /// Tests object `i`, which becomes the best hit when it is nearer (or ties from a
    /// lower index).
    #[inline]
    pub fn test(&mut self, i: u32) {
        self.tests += 1;
        let max = match self.best {
            Some((b, t)) if i < b => t.next_up(),
            Some((_, t)) => t,
            None => self.range.max(),
        };
        let r = TRange::between(self.range.min(), max);
        if let Some(t) = self.shapes[i as usize]
            .as_ref()
            .hit_t(self.ray, r, self.formula)
        {
            self.best = Some((i, t));
        }
    }

    /// Where the ray enters `node`'s box with `t` short of `max` (the slab test, widened
    /// against rounding), counted as one node visited.
    #[inline]
    fn enter(&mut self, node: &Node, max: f32) -> Option<f32> {
        self.visited += 1;
        (node.bounds).enter::<true>(self.ray, self.inv, self.range.min(), max)
    }

    /// How far a hit can still count: the best hit's `t` so far, or the range's end.
    #[inline]
    pub fn limit(&self) -> f32 {
        self.best.map_or(self.range.max(), |(_, t)| t)
    }

    /// Whether a box the ray enters at `entry` can still hold the closest hit. Widened as
    /// the slab test widens its exit: an entry rounded up past the best hit must not drop a
    /// box that holds a tie.
    #[inline]
    pub fn worth_entering(&self, entry: f32) -> bool {
        entry <= self.limit() * (1.0 + 2.0 * gamma(3))
    }

    /// The best hit, `(object, t)`, with the walk's nodes and tests counted.
    fn finish(self) -> Option<(usize, f32)> {
        count(self.visited, self.tests);
        self.best.map(|(i, t)| (i as usize, t))
    }
}

impl Bvh {
    /// Nodes in the tree.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    // ANCHOR: closest
    /// The closest hit among the scene's objects: `(object, t)` of the smallest `t` in
    /// `range`, ties to the lower index (the same answer as testing every object in order).
    /// The nearer child first, the farther kept on a stack and dropped when a hit already
    /// lies before it; [`Walk`] tests the objects, keeps the best hit and counts.
    pub fn closest<S: AsRef<Shape>>(
        &self,
        shapes: &[S],
        ray: &Ray,
        range: TRange,
        formula: SphereFormula,
    ) -> Option<(usize, f32)> {
        let mut walk = Walk::new(shapes, ray, range, formula);
        // Objects with no box (planes): every ray tests them.
        for &i in &self.unbounded {
            walk.test(i);
        }
        let mut stack = [(0u32, 0f32); STACK];
        let mut top = 0;
        let root = self.nodes.first();
        let mut node = root.and_then(|root| walk.enter(root, range.max()).map(|_| 0u32));
        while let Some(n) = node {
            let Node { first, count, .. } = self.nodes[n as usize];
            node = None;
            if count > 0 {
                for &i in &self.items[first as usize..(first + count) as usize] {
                    walk.test(i);
                }
            } else {
                // Both children, entered short of the best hit so far: the nearer first, the
                // farther kept for later.
                let (a, b) = (first, first + 1);
                let max = walk.limit();
                let enter_a = walk.enter(&self.nodes[a as usize], max);
                let enter_b = walk.enter(&self.nodes[b as usize], max);
                match (enter_a, enter_b) {
                    (Some(ta), Some(tb)) => {
                        let (near, far) = if tb < ta {
                            ((b, tb), (a, ta))
                        } else {
                            ((a, ta), (b, tb))
                        };
                        stack[top] = far;
                        top += 1;
                        node = Some(near.0);
                    }
                    (Some(_), None) => node = Some(a),
                    (None, Some(_)) => node = Some(b),
                    (None, None) => {}
                }
            }
            // Nothing chosen: come back to a kept node, unless a hit now lies before it.
            while node.is_none() && top > 0 {
                top -= 1;
                let (kept, entry) = stack[top];
                if walk.worth_entering(entry) {
                    node = Some(kept);
                }
            }
        }
        walk.finish()
    }
    // ANCHOR_END: closest

    /// Some hit in `range` (shadow rays): the first blocker found, `(object, t)`.
    pub fn any<S: AsRef<Shape>>(
        &self,
        shapes: &[S],
        ray: &Ray,
        range: TRange,
        formula: SphereFormula,
    ) -> Option<(usize, f32)> {
        let (mut visited, mut tests) = (0u64, 0u64);
        let found = self.any_counted(shapes, ray, range, formula, &mut visited, &mut tests);
        count(visited, tests);
        found
    }

    fn any_counted<S: AsRef<Shape>>(
        &self,
        shapes: &[S],
        ray: &Ray,
        range: TRange,
        formula: SphereFormula,
        visited: &mut u64,
        tests: &mut u64,
    ) -> Option<(usize, f32)> {
        let test = |i: u32, tests: &mut u64| {
            *tests += 1;
            let hit = shapes[i as usize].as_ref().hit_t(ray, range, formula);
            hit.map(|t| (i as usize, t))
        };
        for &i in &self.unbounded {
            if let Some(hit) = test(i, tests) {
                return Some(hit);
            }
        }
        let inv = ray.dir().recip();
        let mut stack = [0u32; STACK];
        let mut top = 0;
        if !self.nodes.is_empty() {
            stack[0] = 0;
            top = 1;
        }
        while top > 0 {
            top -= 1;
            let node = self.nodes[stack[top] as usize];
            *visited += 1;
            if node
                .bounds
                .enter::<true>(ray, inv, range.min(), range.max())
                .is_none()
            {
                continue;
            }
            if node.count > 0 {
                let leaf = &self.items[node.first as usize..(node.first + node.count) as usize];
                for &i in leaf {
                    if let Some(hit) = test(i, tests) {
                        return Some(hit);
                    }
                }
            } else {
                stack[top] = node.first + 1;
                stack[top + 1] = node.first;
                top += 2;
            }
        }
        None
    }

    /// The boxes `ray` enters with `t` in `range` (where its search may go), with their
    /// depth and whether each is a leaf, root first (for the diagram).
    pub fn boxes_entered(&self, ray: &Ray, range: TRange) -> Vec<(Aabb, u32, bool)> {
        let inv = ray.dir().recip();
        self.walk(|b| {
            b.enter::<true>(ray, inv, range.min(), range.max())
                .is_some()
        })
    }

    /// The boxes of the tree with their depth, root first (for the diagram).
    pub fn boxes(&self) -> Vec<(Aabb, u32, bool)> {
        self.walk(|_| true)
    }

    /// The boxes that pass `keep`, below boxes that passed it, with their depth and whether
    /// each is a leaf, root first.
    fn walk(&self, keep: impl Fn(&Aabb) -> bool) -> Vec<(Aabb, u32, bool)> {
        let mut out = Vec::new();
        let mut stack = vec![(0u32, 0u32)];
        while let Some((n, depth)) = stack.pop() {
            let Some(node) = self.nodes.get(n as usize) else {
                break;
            };
            if !keep(&node.bounds) {
                continue;
            }
            out.push((node.bounds, depth, node.count > 0));
            if node.count == 0 {
                stack.push((node.first + 1, depth + 1));
                stack.push((node.first, depth + 1));
            }
        }
        out
    }
}
