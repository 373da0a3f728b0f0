//! Divide and conquer 3D hull (being written).

use super::Hull3;
use crate::{Error, Point3};

pub(crate) fn hull(points: &[Point3]) -> Result<Hull3, Error> {
    super::incremental::hull(points)
}
