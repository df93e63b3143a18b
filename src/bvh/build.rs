//! Building the tree: the objects' boxes, split by the midpoint or the binned SAH until a
//! node holds a few (see the module's introduction in [`super`]).

use glam::Vec3;

use super::{BINS, Bvh, BvhKind, LEAF, MAX_DEPTH, NODE_COST, Node, SMALL};
use crate::intersection::{Aabb, Shape};

/// A box and centre for each bounded object; `None` for the unbounded.
struct Item {
    index: u32,
    bounds: Aabb,
    center: Vec3,
}

impl Bvh {
    /// Builds the tree of `kind` over `shapes` (the scene's objects, in order). With
    /// [`BvhKind::None`] there is no tree: every object is tested in order, as chapters 1–7
    /// do, but counted like the tree's tests.
    pub fn build<S: AsRef<Shape>>(kind: BvhKind, shapes: &[S]) -> Bvh {
        let start = std::time::Instant::now();
        let mut unbounded = Vec::new();
        let mut items = Vec::new();
        let bounded = shapes
            .iter()
            .filter(|s| s.as_ref().bounds().is_some())
            .count();
        for (i, s) in shapes.iter().enumerate() {
            let bounds = match kind {
                BvhKind::None => None,
                // A few objects are tested faster one by one than through boxes.
                _ if bounded <= SMALL => None,
                BvhKind::Sah | BvhKind::Midpoint => s.as_ref().bounds(),
            };
            match bounds {
                Some(b) => items.push(Item {
                    index: i as u32,
                    bounds: b,
                    center: b.center(),
                }),
                None => unbounded.push(i as u32),
            }
        }
        let mut bvh = Bvh {
            kind,
            nodes: Vec::with_capacity(2 * items.len().max(1)),
            items: Vec::new(),
            unbounded,
            objects: shapes.len(),
            depth: 0,
            build_seconds: 0.0,
        };
        if !items.is_empty() {
            bvh.nodes.push(Node {
                bounds: Aabb::EMPTY,
                first: 0,
                count: 0,
            });
            let n = items.len();
            bvh.split(0, &mut items, 0, n, 0);
        }
        bvh.items = items.iter().map(|i| i.index).collect();
        bvh.build_seconds = start.elapsed().as_secs_f64();
        bvh
    }

    /// Makes `node` hold `items[lo..hi]`: a leaf, or two children split as `kind` says.
    fn split(&mut self, node: usize, items: &mut [Item], lo: usize, hi: usize, depth: u32) {
        assert!(
            depth <= MAX_DEPTH,
            "the tree reached {depth} levels, past MAX_DEPTH = {MAX_DEPTH}: the traversal's stack would overflow"
        );
        self.depth = self.depth.max(depth);
        let here = &mut items[lo..hi];
        let bounds = here.iter().fold(Aabb::EMPTY, |b, i| b.union(i.bounds));
        let centers = here.iter().fold(Aabb::EMPTY, |b, i| b.grow(i.center));
        self.nodes[node] = Node {
            bounds,
            first: lo as u32,
            count: (hi - lo) as u32,
        };
        let extent = centers.max - centers.min;
        let axis = extent.max_position();
        if hi - lo <= 1 || extent[axis] <= 0.0 {
            return; // one object, or all centres at one point: nothing to split
        }
        // Too few levels left to split these objects down to one each: halve them.
        let levels_needed = (hi - lo).next_power_of_two().trailing_zeros();
        let mid = if depth + levels_needed >= MAX_DEPTH {
            median(here, axis)
        } else {
            match self.kind {
                BvhKind::Midpoint if hi - lo <= LEAF => return,
                BvhKind::Midpoint | BvhKind::None => midpoint(here, axis, centers),
                BvhKind::Sah => match sah(here, bounds, centers) {
                    Some(m) => m,
                    None => return, // no split beats a leaf
                },
            }
        };
        let children = self.nodes.len();
        let empty = Node {
            bounds: Aabb::EMPTY,
            first: 0,
            count: 0,
        };
        self.nodes.extend([empty, empty]);
        self.nodes[node] = Node {
            bounds,
            first: children as u32,
            count: 0,
        };
        self.split(children, items, lo, lo + mid, depth + 1);
        self.split(children + 1, items, lo + mid, hi, depth + 1);
    }
}

/// Sorts `items` by their centre along `axis` about the middle and returns the split.
fn median(items: &mut [Item], axis: usize) -> usize {
    let mid = items.len() / 2;
    items.select_nth_unstable_by(mid, |a, b| a.center[axis].total_cmp(&b.center[axis]));
    mid
}

/// Splits at the middle of the centres' box along `axis`; halves the list when every
/// centre falls on one side.
fn midpoint(items: &mut [Item], axis: usize, centers: Aabb) -> usize {
    let middle = centers.center()[axis];
    let mut left = 0;
    for i in 0..items.len() {
        if items[i].center[axis] < middle {
            items.swap(i, left);
            left += 1;
        }
    }
    if left == 0 || left == items.len() {
        median(items, axis)
    } else {
        left
    }
}

// ANCHOR: split_cost
/// The surface area heuristic's cost of a split, in object tests, for a ray that reaches
/// the node: one visit, then each child's objects weighted by the chance that the ray
/// passes through the child, the ratio of its surface area to its parent's. Areas are half
/// areas (`xy + yz + zx`): only their ratios count.
pub(crate) fn split_cost(
    parent: f32,
    (left, n_left): (f32, usize),
    (right, n_right): (f32, usize),
) -> f32 {
    NODE_COST + (left * n_left as f32 + right * n_right as f32) / parent
}
// ANCHOR_END: split_cost

/// The binned SAH split: the place to split, or `None` when a leaf is cheaper.
fn sah(items: &mut [Item], bounds: Aabb, centers: Aabb) -> Option<usize> {
    let parent = bounds.half_area();
    let mut best: Option<(f32, usize, usize)> = None; // (cost, axis, boundary)
    for axis in 0..3 {
        let (lo, extent) = (centers.min[axis], centers.max[axis] - centers.min[axis]);
        if extent <= 0.0 {
            continue;
        }
        let bin = |c: Vec3| (((c[axis] - lo) / extent * BINS as f32) as usize).min(BINS - 1);
        let mut boxes = [Aabb::EMPTY; BINS];
        let mut counts = [0usize; BINS];
        for item in items.iter() {
            let b = bin(item.center);
            boxes[b] = boxes[b].union(item.bounds);
            counts[b] += 1;
        }
        // Sweep from the right, then from the left, costing each of the 11 boundaries.
        let mut right = [(0.0f32, 0usize); BINS];
        let (mut acc, mut n) = (Aabb::EMPTY, 0);
        for b in (1..BINS).rev() {
            acc = acc.union(boxes[b]);
            n += counts[b];
            right[b] = (acc.half_area(), n);
        }
        let (mut acc, mut n) = (Aabb::EMPTY, 0);
        for b in 0..BINS - 1 {
            acc = acc.union(boxes[b]);
            n += counts[b];
            let (ra, rn) = right[b + 1];
            if n == 0 || rn == 0 {
                continue;
            }
            let cost = split_cost(parent, (acc.half_area(), n), (ra, rn));
            if best.is_none_or(|(c, ..)| cost < c) {
                best = Some((cost, axis, b));
            }
        }
    }
    let (cost, axis, boundary) = best?;
    if cost >= items.len() as f32 && items.len() <= 2 * LEAF {
        return None;
    }
    let (lo, extent) = (centers.min[axis], centers.max[axis] - centers.min[axis]);
    let bin = |c: Vec3| (((c[axis] - lo) / extent * BINS as f32) as usize).min(BINS - 1);
    let mut left = 0;
    for i in 0..items.len() {
        if bin(items[i].center) <= boundary {
            items.swap(i, left);
            left += 1;
        }
    }
    Some(left)
}

#[cfg(test)]
mod tests {
    use super::split_cost;
    use crate::intersection::Aabb;
    use glam::Vec3;

    #[test]
    fn the_sah_costs_a_split_by_the_childrens_surface_areas() {
        // A 2 × 1 × 1 box cut into two unit cubes holding 3 and 5 objects. Half areas: the
        // parent 2·1 + 1·1 + 1·2 = 5, each cube 3. A ray through the parent passes through
        // each cube with a chance of 3/5, so the split costs one visit (NODE_COST = 2) and
        // (3/5)·3 + (3/5)·5 = 4.8 object tests: 6.8. (Weighed by volume, 1/2 each, it would
        // be 2 + 4 = 6.0; by object count alone, 2 + 8 = 10.)
        let cube = |x: f32| Aabb {
            min: Vec3::new(x, 0.0, 0.0),
            max: Vec3::new(x + 1.0, 1.0, 1.0),
        };
        let parent = cube(0.0).union(cube(1.0));
        let cost = split_cost(
            parent.half_area(),
            (cube(0.0).half_area(), 3),
            (cube(1.0).half_area(), 5),
        );
        assert!(
            (cost - 6.8).abs() < 1e-5,
            "the SAH costs this split {cost}, not 6.8 = 2 + (3/5)·3 + (3/5)·5: a child's \
             objects count by the ratio of its surface area to its parent's (not its volume), \
             plus one node visit"
        );
    }
}
