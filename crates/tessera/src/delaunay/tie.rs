//! The cocircular tie rule (see the module docs of `delaunay`): the in-circle test after the
//! symbolic perturbation of the lifting.

use crate::order::cmp_xy;
use crate::predicates::{incircle, orient2d, CircleSide, Orientation};
use crate::Point2;

/// Exact in-circle test with the symbolic perturbation of the module docs: is `d` inside the
/// circle through the counter-clockwise triangle `a, b, c` after perturbation? Never a tie.
/// Inlined into the flip loop (which the compiler does not always choose on its own: a
/// separate call cost 10 % of the build); the tie-break is out of line.
#[inline(always)]
pub(super) fn inside_perturbed(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    match incircle(a, b, c, d) {
        CircleSide::Inside => true,
        CircleSide::Outside => false,
        CircleSide::On => inside_after_perturbation(a, b, c, d),
    }
}

/// [`inside_perturbed`] for four cocircular points (common on lattices: not cold).
#[inline(never)]
fn inside_after_perturbation(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    let mut ranked = [(a, 0u8), (b, 1), (c, 2), (d, 3)];
    ranked.sort_unstable_by(|p, q| cmp_xy(p.0, q.0));
    // The coefficient of the largest perturbation is a 3×3 orientation of the other three
    // points; when it vanishes (they are collinear) the next one decides.
    for &(_, who) in ranked[2..].iter().rev() {
        let o = match who {
            3 => return false,
            2 => orient2d(a, b, d),
            1 => orient2d(a, d, c),
            _ => orient2d(d, b, c),
        };
        if o != Orientation::Collinear {
            return o == Orientation::Ccw;
        }
    }
    // Four distinct cocircular points never have two collinear triples among the two
    // largest; kept for totality.
    false
}
