//! Which Voronoi cells lie wholly inside or wholly outside a polygon region, decided once per
//! connected boundary-free set of a grid: [`BoundaryGrid`].
//!
//! The grid cells are the preimages of a *monotone* rounded index map per axis,
//! `idx(x) = clamp(floor(fl(fl(x − x0) · k)))`: each rounding step is monotone, so
//! `x ≤ y ⇒ idx(x) ≤ idx(y)`, each index's points form an interval, and the cells tile the
//! whole plane (points beyond the region's box clamp to the border cells). Every point of a
//! box `[lo, hi]` therefore has its indices in `idx(lo)..=idx(hi)`: the box's *block*.
//!
//! A cell is *marked* when the region's boundary may pass through it; an unmarked cell is
//! certainly boundary-free. A block without marked cells is a connected set (a rectangle)
//! without boundary points, so it lies wholly in the region's interior or wholly outside,
//! whichever holds for any one of its points. The same goes for a connected component of
//! unmarked cells, which is why each component's side is decided once (exactly) and cached.

use crate::predicates::{orient2d, Orientation};
use crate::Point2;

/// Where a Voronoi cell lies relative to the region.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Side {
    /// Wholly in the region's interior.
    Inside,
    /// Wholly in its exterior.
    Outside,
    /// Not decided here: the boundary may meet it.
    Near,
}

/// `u = 2⁻⁵³`, the unit roundoff of `f64`.
const UNIT_ROUNDOFF: f64 = 1.0 / 9_007_199_254_740_992.0;

/// The grid cells the region's boundary may touch, their connected components, and the
/// boundary edges by grid row (for exact point-in-region tests by ray crossing).
pub(super) struct BoundaryGrid<'a> {
    points: &'a [Point2],
    origin: Point2,
    /// Grid cells per unit length, per axis.
    scale: [f64; 2],
    n: [usize; 2],
    /// Marked cells in `[0, i) × [0, j)` at `j · (n[0] + 1) + i`.
    sums: Vec<u32>,
    /// The component of each unmarked cell (row-major); `u32::MAX` for marked ones.
    component: Vec<u32>,
    /// Each component's side, once decided.
    sides: Vec<Option<bool>>,
    /// Boundary edges (point index pairs) meeting grid row `j`:
    /// `row_edges[row_start[j]..row_start[j + 1]]`.
    row_start: Vec<u32>,
    row_edges: Vec<[u32; 2]>,
}

impl<'a> BoundaryGrid<'a> {
    /// The grid of a polygon with `points` (the rings flattened, ring `r` of `lengths[r]`
    /// points, each closing on its first), with about `cells` grid cells. `None` when the
    /// region is too large or too thin for the grid's float arithmetic (never for finite
    /// regions of ordinary size): the caller then clips every cell.
    pub(super) fn new(
        points: &'a [Point2],
        lengths: &[usize],
        cells: usize,
    ) -> Option<BoundaryGrid<'a>> {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        let mut big = 0.0f64;
        for p in points {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
                big = big.max(p[k].abs());
            }
        }
        // Below 1e300 no difference of two coordinates overflows (the split points' error
        // bound in `mark` needs that).
        if big.is_nan() || big >= 1e300 {
            return None;
        }
        let size = [hi[0] - lo[0], hi[1] - lo[1]];
        if !(size[0] > 0.0 && size[1] > 0.0) {
            return None;
        }
        let cells = cells.clamp(1, 1 << 22);
        let aspect = size[0] / size[1];
        let nx = ((cells as f64 * aspect).sqrt().round() as usize).clamp(1, cells);
        let ny = (cells / nx).clamp(1, cells);
        let scale = [nx as f64 / size[0], ny as f64 / size[1]];
        if !(scale.iter().all(|s| s.is_finite() && *s > 0.0)) {
            return None;
        }
        let mut grid = BoundaryGrid {
            points,
            origin: lo,
            scale,
            n: [nx, ny],
            sums: Vec::new(),
            component: Vec::new(),
            sides: Vec::new(),
            row_start: Vec::new(),
            row_edges: Vec::new(),
        };
        let edges = ring_edges(lengths);
        let marked = grid.mark(&edges, big);
        grid.sum(&marked);
        grid.label(&marked);
        grid.rows(&edges);
        Some(grid)
    }

    /// The grid index of coordinate `x` along axis `k` (monotone in `x`).
    #[inline]
    fn index(&self, k: usize, x: f64) -> usize {
        let f = (x - self.origin[k]) * self.scale[k];
        // `as` saturates and floors non-negative values; NaN fails the test.
        if f >= 0.0 {
            (f as usize).min(self.n[k] - 1)
        } else {
            0
        }
    }

    /// The block of box `[lo, hi]`: the index ranges `[i0, i1]`, `[j0, j1]`.
    fn block(&self, lo: Point2, hi: Point2) -> [usize; 4] {
        [
            self.index(0, lo[0]),
            self.index(0, hi[0]),
            self.index(1, lo[1]),
            self.index(1, hi[1]),
        ]
    }

    /// Marks every grid cell a boundary edge may touch.
    ///
    /// Each edge `a → b` is split at `p_i = fl(a + fl(fl(b − a) · fl(i / m)))` into pieces
    /// about a grid cell long. With `|a|, |b| ≤ M` (so `|b − a| ≤ 2M`, no overflow below
    /// 1e300) and `u` the unit roundoff, the four roundings put `p_i` within
    /// `3.01 u · 2M + u · 3.02 M < 10 M u` of the exact point at parameter `i / m`, plus
    /// at most `4 · 2⁻¹⁰⁷⁵` where a product underflows. So the box of `p_i`, `p_{i+1}` grown
    /// by `δ = 16 M u + 2⁻¹⁰²²` covers the box of the exact points, hence the exact piece
    /// between them; the pieces' boxes together cover the edge. The ends are `a` and `b`
    /// themselves.
    fn mark(&self, edges: &[[u32; 2]], big: f64) -> Vec<bool> {
        let [nx, ny] = self.n;
        let mut marked = vec![false; nx * ny];
        let delta = 16.0 * big * UNIT_ROUNDOFF + f64::MIN_POSITIVE;
        // A cap on the pieces per edge for pathological inputs: fewer, longer pieces still
        // cover the edge (only more cells get marked).
        let most = 4 * (nx + ny) + 4;
        for &[i, j] in edges {
            let (a, b) = (self.points[i as usize], self.points[j as usize]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let cells = (d[0].abs() * self.scale[0]).max(d[1].abs() * self.scale[1]);
            let m = if cells.is_finite() {
                (cells.ceil() as usize).clamp(1, most)
            } else {
                most
            };
            let mut prev = a;
            for step in 1..=m {
                let p = if step == m {
                    b
                } else {
                    let t = step as f64 / m as f64;
                    [a[0] + d[0] * t, a[1] + d[1] * t]
                };
                let lo = [
                    down(prev[0].min(p[0]) - delta),
                    down(prev[1].min(p[1]) - delta),
                ];
                let hi = [up(prev[0].max(p[0]) + delta), up(prev[1].max(p[1]) + delta)];
                let [i0, i1, j0, j1] = self.block(lo, hi);
                for row in j0..=j1 {
                    marked[row * nx + i0..=row * nx + i1].fill(true);
                }
                prev = p;
            }
        }
        marked
    }

    /// The summed-area table of the marks.
    fn sum(&mut self, marked: &[bool]) {
        let [nx, ny] = self.n;
        let w = nx + 1;
        let mut sums = vec![0u32; w * (ny + 1)];
        for j in 0..ny {
            let mut row = 0u32;
            for i in 0..nx {
                row += u32::from(marked[j * nx + i]);
                sums[(j + 1) * w + i + 1] = sums[j * w + i + 1] + row;
            }
        }
        self.sums = sums;
    }

    /// Labels the 4-connected components of unmarked cells.
    fn label(&mut self, marked: &[bool]) {
        let [nx, ny] = self.n;
        let mut component = vec![u32::MAX; nx * ny];
        let mut count = 0u32;
        let mut stack: Vec<usize> = Vec::new();
        for start in 0..nx * ny {
            if marked[start] || component[start] != u32::MAX {
                continue;
            }
            component[start] = count;
            stack.push(start);
            while let Some(c) = stack.pop() {
                let (i, j) = (c % nx, c / nx);
                let mut visit = |d: usize| {
                    if !marked[d] && component[d] == u32::MAX {
                        component[d] = count;
                        stack.push(d);
                    }
                };
                if i > 0 {
                    visit(c - 1);
                }
                if i + 1 < nx {
                    visit(c + 1);
                }
                if j > 0 {
                    visit(c - nx);
                }
                if j + 1 < ny {
                    visit(c + nx);
                }
            }
            count += 1;
        }
        self.component = component;
        self.sides = vec![None; count as usize];
    }

    /// Files each edge under the rows its y-range meets.
    fn rows(&mut self, edges: &[[u32; 2]]) {
        let ny = self.n[1];
        let range = |e: &[u32; 2]| {
            let (a, b) = (self.points[e[0] as usize], self.points[e[1] as usize]);
            (self.index(1, a[1].min(b[1])), self.index(1, a[1].max(b[1])))
        };
        let mut start = vec![0u32; ny + 1];
        for e in edges {
            let (j0, j1) = range(e);
            for s in &mut start[j0 + 1..=j1 + 1] {
                *s += 1;
            }
        }
        for j in 0..ny {
            start[j + 1] += start[j];
        }
        let mut at: Vec<u32> = start[..ny].to_vec();
        let mut row_edges = vec![[0u32; 2]; start[ny] as usize];
        for e in edges {
            let (j0, j1) = range(e);
            for slot in &mut at[j0..=j1] {
                row_edges[*slot as usize] = *e;
                *slot += 1;
            }
        }
        self.row_start = start;
        self.row_edges = row_edges;
    }

    /// Where the cell of site `site` lies, given a box `[lo, hi]` that contains the whole
    /// (exact) cell, hence the site.
    pub(super) fn classify(&mut self, site: Point2, lo: Point2, hi: Point2) -> Side {
        if !lo.iter().chain(&hi).all(|v| v.is_finite()) {
            return Side::Near;
        }
        let [i0, i1, j0, j1] = self.block(lo, hi);
        let w = self.n[0] + 1;
        let s = &self.sums;
        let marks =
            s[(j1 + 1) * w + i1 + 1] + s[j0 * w + i0] - s[j0 * w + i1 + 1] - s[(j1 + 1) * w + i0];
        if marks > 0 {
            return Side::Near;
        }
        // The site is in its cell, so its grid cell is in the block: one component.
        let c = self.component[self.index(1, site[1]) * self.n[0] + self.index(0, site[0])];
        let Some(side) = self.sides.get(c as usize).copied() else {
            return Side::Near;
        };
        let inside = match side {
            Some(inside) => inside,
            None => match self.contains(site) {
                Some(inside) => {
                    self.sides[c as usize] = Some(inside);
                    inside
                }
                None => return Side::Near,
            },
        };
        if inside {
            Side::Inside
        } else {
            Side::Outside
        }
    }

    /// Is `p` (off the boundary) inside the region? Exact: the parity of the boundary edges
    /// crossing the horizontal ray from `p` to the right. Each crossing point has `p`'s y, so
    /// its edge is filed under `p`'s row. `None` if `p` is on the boundary.
    fn contains(&self, p: Point2) -> Option<bool> {
        let j = self.index(1, p[1]);
        let edges = &self.row_edges[self.row_start[j] as usize..self.row_start[j + 1] as usize];
        let mut inside = false;
        for &[i, k] in edges {
            let (a, b) = (self.points[i as usize], self.points[k as usize]);
            // Half-open in y, so a vertex at p's height counts once (or not at all).
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let want = if b[1] > a[1] {
                    Orientation::Ccw
                } else {
                    Orientation::Cw
                };
                match orient2d(a, b, p) {
                    Orientation::Collinear => return None,
                    o => inside ^= o == want,
                }
            }
        }
        Some(inside)
    }

    /// Is `p` in a marked grid cell?
    pub(super) fn is_marked(&self, p: Point2) -> bool {
        let c = self.index(1, p[1]) * self.n[0] + self.index(0, p[0]);
        self.component.get(c).map_or(true, |&k| k == u32::MAX)
    }
}

/// The edges of rings of `lengths` points flattened in order, each ring closing on its first.
fn ring_edges(lengths: &[usize]) -> Vec<[u32; 2]> {
    let mut edges = Vec::with_capacity(lengths.iter().sum());
    let mut first = 0u32;
    for &len in lengths {
        let len = len as u32;
        for k in 0..len {
            edges.push([first + k, first + (k + 1) % len]);
        }
        first += len;
    }
    edges
}

/// The largest float below `x` (`x` itself when infinite or NaN). Applied to a rounded
/// result `x = fl(y)`, it gives a float below the exact `y`: rounding to nearest moves `y` by
/// at most half the gap below `x`.
#[inline]
pub(super) fn down(x: f64) -> f64 {
    if !x.is_finite() {
        x
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else if x < 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        -f64::from_bits(1)
    }
}

/// The smallest float above `x`: see [`down`].
#[inline]
pub(super) fn up(x: f64) -> f64 {
    -down(-x)
}

/// Is the box `[lo, hi]` certainly disjoint from the counter-clockwise triangle `t`, all of
/// it strictly right of one of the triangle's edge lines? A float filter, `false` when
/// unsure. For each edge `a → b` only the box corner farthest to the left matters; the signs
/// of the computed `b − a` are exact, so that corner is chosen exactly. Its orientation
/// `l − r` (`l = (b − a)ₓ (c − a)_y`, `r = (b − a)_y (c − a)ₓ`) is off by at most
/// `(3u + 16u²)(|l| + |r|)` (the classic first-stage bound), plus `2⁻¹⁰²²` for products
/// that underflow; `4u` covers the first. Infinite or NaN values fail the comparison.
pub(super) fn surely_apart(lo: Point2, hi: Point2, t: [Point2; 3]) -> bool {
    (0..3).any(|k| {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        // The left normal is (−ey, ex): the corner maximising it.
        let c = [
            if ey < 0.0 { hi[0] } else { lo[0] },
            if ex > 0.0 { hi[1] } else { lo[1] },
        ];
        let (l, r) = (ex * (c[1] - a[1]), ey * (c[0] - a[0]));
        let bound = 4.0 * UNIT_ROUNDOFF * (l.abs() + r.abs()) + f64::MIN_POSITIVE;
        l - r < -bound
    })
}
