//! A bounding-box tree over the segments of a polyline, in path order, and the pairs
//! of segments whose boxes overlap: the candidates of a crossing test.
//!
//! # Algorithm
//! A bounding-volume hierarchy (C. Ericson, *Real-Time Collision Detection*, 2005,
//! §6.1–6.3), built bottom-up without sorting because a path is already ordered:
//! the leaves are runs of [`LEAF`] consecutive segments, and the node `i` of a level
//! bounds the nodes `2i` and `2i + 1` of the level below. Two subtrees are compared
//! only when their boxes overlap, by descending the higher one (§6.3.2, "descend the
//! larger volume"); the pairs within one subtree are its children's own pairs and the
//! pairs between them. On a sampled smooth path only the subtrees near one another
//! overlap, so the work is about proportional to the number of segments, with no
//! allocation but the tree (about n/2 boxes).
//!
//! Every pair of segments whose closed boxes overlap is reported exactly once, with
//! the earlier segment first within one path (where adjacent segments, which always
//! touch, are left out). The two lowest levels are compared by direct loops over
//! their segments. (A NaN end point drops out of the boxes, whose `min`/`max` ignore
//! it; the crossing test of its segment fails.)

/// Segments per leaf.
pub(crate) const LEAF: usize = 4;

/// A closed axis-aligned box `[x_lo, x_hi] × [y_lo, y_hi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Aabb {
    lo: (f64, f64),
    hi: (f64, f64),
}

impl Aabb {
    const EMPTY: Aabb = Aabb {
        lo: (f64::INFINITY, f64::INFINITY),
        hi: (f64::NEG_INFINITY, f64::NEG_INFINITY),
    };
    fn of_segment(a: (f64, f64), b: (f64, f64)) -> Self {
        Aabb {
            lo: (a.0.min(b.0), a.1.min(b.1)),
            hi: (a.0.max(b.0), a.1.max(b.1)),
        }
    }
    fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            lo: (self.lo.0.min(o.lo.0), self.lo.1.min(o.lo.1)),
            hi: (self.hi.0.max(o.hi.0), self.hi.1.max(o.hi.1)),
        }
    }
    fn overlaps(&self, o: &Aabb) -> bool {
        self.lo.0 <= o.hi.0 && o.lo.0 <= self.hi.0 && self.lo.1 <= o.hi.1 && o.lo.1 <= self.hi.1
    }
}

/// The boxes of a polyline's segments and of their runs (see the module docs).
pub(crate) struct BoxTree {
    /// `levels[0]` the segments' boxes, `levels[1]` the leaves', then one level per
    /// halving, up to a single root.
    levels: Vec<Vec<Aabb>>,
}

impl BoxTree {
    /// The tree of the polyline `p` (no segment: an empty tree).
    pub fn new(p: &[(f64, f64)]) -> Self {
        let segments: Vec<Aabb> = p.windows(2).map(|s| Aabb::of_segment(s[0], s[1])).collect();
        let mut levels = vec![segments];
        let mut width = LEAF;
        while levels[levels.len() - 1].len() > 1 {
            let below = &levels[levels.len() - 1];
            let up: Vec<Aabb> = below
                .chunks(width)
                .map(|c| c.iter().fold(Aabb::EMPTY, |u, b| u.union(b)))
                .collect();
            levels.push(up);
            width = 2;
        }
        BoxTree { levels }
    }
    fn segments(&self) -> usize {
        self.levels[0].len()
    }
    fn root(&self) -> Node {
        Node {
            level: self.levels.len() - 1,
            index: 0,
        }
    }
    fn bounds(&self, n: Node) -> &Aabb {
        &self.levels[n.level][n.index]
    }
    /// The children of a node above the segments: their level and indices (the
    /// last node of a level may have fewer).
    fn children(&self, n: Node) -> (usize, std::ops::Range<usize>) {
        let width = if n.level == 1 { LEAF } else { 2 };
        let below = self.levels[n.level - 1].len();
        (
            n.level - 1,
            n.index * width..((n.index + 1) * width).min(below),
        )
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Node {
    level: usize,
    index: usize,
}

/// Calls `visit(i, j)` for every pair of non-adjacent segments i + 1 < j of one
/// polyline whose boxes overlap.
pub(crate) fn overlapping_self_pairs(t: &BoxTree, mut visit: impl FnMut(usize, usize)) {
    if t.segments() > 2 {
        within(t, t.root(), &mut visit);
    }
}

/// Calls `visit(i, j)` for every segment i of `a` and j of `b` whose boxes overlap.
pub(crate) fn overlapping_pairs(a: &BoxTree, b: &BoxTree, mut visit: impl FnMut(usize, usize)) {
    if a.segments() > 0 && b.segments() > 0 {
        between((a, a.root()), (b, b.root()), 0, &mut visit);
    }
}

/// The segments under a node of the two lowest levels.
fn segments(t: &BoxTree, n: Node) -> std::ops::Range<usize> {
    match n.level {
        0 => n.index..n.index + 1,
        _ => n.index * LEAF..((n.index + 1) * LEAF).min(t.segments()),
    }
}

/// The pairs within a subtree: those within each child and between two children.
fn within(t: &BoxTree, n: Node, visit: &mut impl FnMut(usize, usize)) {
    if n.level <= 1 {
        let r = segments(t, n);
        for i in r.clone() {
            for j in i + 2..r.end {
                if t.levels[0][i].overlaps(&t.levels[0][j]) {
                    visit(i, j);
                }
            }
        }
        return;
    }
    let (level, kids) = t.children(n);
    for k in kids.clone() {
        let k = Node { level, index: k };
        within(t, k, visit);
        for l in k.index + 1..kids.end {
            between((t, k), (t, Node { level, index: l }), 2, visit);
        }
    }
}

/// The pairs between two subtrees whose segments i of `a` and j of `b` satisfy
/// j ≥ i + `gap` (0 for two trees; 2 within one tree, where `a` precedes `b`).
fn between(
    (ta, a): (&BoxTree, Node),
    (tb, b): (&BoxTree, Node),
    gap: usize,
    visit: &mut impl FnMut(usize, usize),
) {
    if !ta.bounds(a).overlaps(tb.bounds(b)) {
        return;
    }
    if a.level <= 1 && b.level <= 1 {
        let rb = segments(tb, b);
        for i in segments(ta, a) {
            let boxi = &ta.levels[0][i];
            for j in rb.clone() {
                if (gap == 0 || j >= i + gap) && boxi.overlaps(&tb.levels[0][j]) {
                    visit(i, j);
                }
            }
        }
    } else if a.level >= b.level {
        let (level, kids) = ta.children(a);
        for index in kids {
            between((ta, Node { level, index }), (tb, b), gap, visit);
        }
    } else {
        let (level, kids) = tb.children(b);
        for index in kids {
            between((ta, a), (tb, Node { level, index }), gap, visit);
        }
    }
}
