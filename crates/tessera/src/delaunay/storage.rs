//! Where a build writes its triangles, and the clean-up of its arrays: the ghost ring, the
//! removal of ghosts in place, moving triangles with their twins.

use super::builder::INF;
use crate::triangulation::NONE;
use std::ops::DerefMut;

/// The hull, counter-clockwise from any vertex, in insertion ids, and the ghost triangles:
/// the finite edges of the ghosts, walked around their ring.
pub(super) fn ghost_ring(tri: &[[u32; 3]], twin: &[u32]) -> (Vec<u32>, Vec<u32>) {
    let Some(first) = tri.iter().position(|t| t.contains(&INF)) else {
        return (Vec::new(), Vec::new());
    };
    let (mut hull, mut ghosts) = (Vec::new(), Vec::new());
    let mut g = first;
    loop {
        ghosts.push(g as u32);
        let v = tri[g];
        let k = v.iter().position(|&x| x == INF).unwrap_or(0);
        // Ghost (∞, x, y) holds hull edge y → x; its edge ∞ → x leads to the ghost of the
        // next hull edge, x → z.
        hull.push(v[(k + 2) % 3]);
        g = (twin[3 * g + k] / 3) as usize;
        if g == first || hull.len() > tri.len() {
            break;
        }
    }
    (hull, ghosts)
}

/// Removes the ghost triangles in place. Work and memory O(h) for h ghosts: the hull edges
/// facing a ghost get `NONE`, then each ghost below the final count is overwritten by a real
/// triangle from past it, whose neighbours are told its new place. The triangle order changes,
/// the triangle set does not.
pub(super) fn strip_ghosts(tri: &mut [[u32; 3]], twin: &mut [u32], mut ghosts: Vec<u32>) -> usize {
    let count = tri.len() - ghosts.len();
    for &g in &ghosts {
        for k in 0..3 {
            let e = 3 * g as usize + k;
            let f = twin[e] as usize;
            if !tri[f / 3].contains(&INF) {
                twin[f] = NONE;
            }
        }
    }
    ghosts.sort_unstable();
    let holes = ghosts.iter().map(|&g| g as usize).filter(|&g| g < count);
    let movers: Vec<usize> = (count..tri.len())
        .filter(|&j| !tri[j].contains(&INF))
        .collect();
    move_into(tri, twin, holes, movers);
    count
}

/// Moves triangle `movers[i]` into slot `holes[i]` (as far as both go), with its twins, and
/// tells its neighbours its new place. A neighbour that moves later carries the news along.
pub(crate) fn move_into(
    tri: &mut [[u32; 3]],
    twin: &mut [u32],
    holes: impl Iterator<Item = usize>,
    movers: Vec<usize>,
) {
    for (g, j) in holes.zip(movers) {
        tri[g] = tri[j];
        for k in 0..3 {
            let f = twin[3 * j + k];
            twin[3 * g + k] = f;
            if f != NONE {
                twin[f as usize] = (3 * g + k) as u32;
            }
        }
    }
}

/// Where a build writes its triangles and twins: vectors that grow (one build), or the front
/// of a slice of a buffer that the two pieces of the parallel build share, so that its output
/// needs no copy. Reads and writes go through the filled part.
pub(super) trait Grow<T>: DerefMut<Target = [T]> {
    fn push(&mut self, x: T);
    fn extend_from_slice(&mut self, xs: &[T]);
}

impl<T: Copy> Grow<T> for Vec<T> {
    #[inline]
    fn push(&mut self, x: T) {
        Vec::push(self, x);
    }
    #[inline]
    fn extend_from_slice(&mut self, xs: &[T]) {
        Vec::extend_from_slice(self, xs);
    }
}

/// A slice filled from the front; the build's bound on its size ([`capacity`]) is the
/// slice's length.
#[cfg(feature = "parallel")]
pub(super) struct Slab<'s, T> {
    buf: &'s mut [T],
    len: usize,
}

#[cfg(feature = "parallel")]
impl<'s, T> Slab<'s, T> {
    pub(super) fn new(buf: &'s mut [T]) -> Self {
        Slab { buf, len: 0 }
    }
}

#[cfg(feature = "parallel")]
impl<T> std::ops::Deref for Slab<'_, T> {
    type Target = [T];
    #[inline]
    fn deref(&self) -> &[T] {
        &self.buf[..self.len]
    }
}

#[cfg(feature = "parallel")]
impl<T> DerefMut for Slab<'_, T> {
    #[inline]
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.buf[..self.len]
    }
}

#[cfg(feature = "parallel")]
impl<T: Copy> Grow<T> for Slab<'_, T> {
    #[inline]
    fn push(&mut self, x: T) {
        self.buf[self.len] = x;
        self.len += 1;
    }
    #[inline]
    fn extend_from_slice(&mut self, xs: &[T]) {
        self.buf[self.len..self.len + xs.len()].copy_from_slice(xs);
        self.len += xs.len();
    }
}
