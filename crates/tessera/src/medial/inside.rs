//! Which triangles are inside the shape: a flood from the boundary edges, exact.

use super::recovery::Recovered;
use crate::triangulation::NONE;
use crate::Error;

/// Barrier half-edges (both directions of each boundary piece) and the inside flag of every
/// triangle, by flood fill from the pieces' sides.
pub(super) fn label(r: &Recovered, rings: &[Vec<u32>]) -> Result<Inside, Error> {
    let (tri, rep) = (&r.tri, &r.rep);
    let half = tri.halfedges();
    let mut barrier = vec![false; half.len()];
    let mut fill = Fill {
        state: vec![0; tri.triangles().len()],
        stack: Vec::new(),
    };
    for ring in rings {
        let n = ring.len();
        for i in 0..n {
            let (u, v) = (rep[ring[i] as usize], rep[ring[(i + 1) % n] as usize]);
            if u == v {
                continue;
            }
            // A recovered piece with no triangle on its left has the unbounded face there.
            let e = r.out_edges.find(tri, u, v).ok_or_else(inconsistent)?;
            barrier[e as usize] = true;
            fill.set(e / 3, INSIDE)?;
            let twin = half[e as usize];
            if twin != NONE {
                barrier[twin as usize] = true;
                fill.set(twin / 3, OUTSIDE)?;
            }
        }
    }
    // The unbounded face is outside.
    for e in 0..half.len() {
        if half[e] == NONE && !barrier[e] {
            fill.set(e as u32 / 3, OUTSIDE)?;
        }
    }
    while let Some(t) = fill.stack.pop() {
        let s = fill.state[t as usize];
        for k in 0..3 {
            let e = 3 * t as usize + k;
            if !barrier[e] && half[e] != NONE {
                fill.set(half[e] / 3, s)?;
            }
        }
    }
    Ok(Inside {
        inside: fill.state.iter().map(|&s| s == INSIDE).collect(),
        barrier,
    })
}

pub(super) const INSIDE: u8 = 1;
pub(super) const OUTSIDE: u8 = 2;

pub(super) fn inconsistent() -> Error {
    Error::Degenerate {
        what: "the sampled rings do not bound a consistent interior",
    }
}

/// Triangle labels (0 = not yet reached) and the triangles whose neighbours are still to visit.
pub(super) struct Fill {
    pub(super) state: Vec<u8>,
    pub(super) stack: Vec<u32>,
}

impl Fill {
    pub(super) fn set(&mut self, t: u32, s: u8) -> Result<(), Error> {
        match self.state[t as usize] {
            0 => {
                self.state[t as usize] = s;
                self.stack.push(t);
                Ok(())
            }
            x if x == s => Ok(()),
            _ => Err(inconsistent()),
        }
    }
}

pub(super) struct Inside {
    pub(super) inside: Vec<bool>,
    pub(super) barrier: Vec<bool>,
}
