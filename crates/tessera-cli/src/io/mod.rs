//! Reading point sets from files and writing results. Readers stream and remember, for every
//! point, where it came from (line or byte offset) so that errors can name the place.

pub mod atomic;
pub mod detect;
pub mod geojson;
pub mod json;
pub mod mesh;
pub mod obj_off;
pub mod ply;
pub mod text;

use crate::error::{CliError, Result};
use std::io::Read;

/// The coordinates read from a file: two or three per point, as the file gave them.
#[derive(Clone, Debug, PartialEq)]
pub enum Coords {
    /// `x y` points.
    D2(Vec<[f64; 2]>),
    /// `x y z` points.
    D3(Vec<[f64; 3]>),
}

impl Coords {
    /// Number of points.
    pub fn len(&self) -> usize {
        match self {
            Coords::D2(p) => p.len(),
            Coords::D3(p) => p.len(),
        }
    }

    /// Coordinates per point (2 or 3).
    pub fn dimension(&self) -> usize {
        match self {
            Coords::D2(_) => 2,
            Coords::D3(_) => 3,
        }
    }

    /// The points as 2D: a 3D set loses its z (the caller says so in a note).
    pub fn into_2d(self) -> Vec<[f64; 2]> {
        match self {
            Coords::D2(p) => p,
            Coords::D3(p) => p.into_iter().map(|[x, y, _]| [x, y]).collect(),
        }
    }
}

/// Where each point came from, compactly: text formats record runs of consecutive lines, binary
/// formats a fixed record stride.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// Runs `(first point, its line)`: point `p` of a run is on line `line + (p - first)`.
    /// A file with one point per line after a header is a single run.
    Lines(Vec<(u32, u64)>),
    /// Point `p` starts at byte `start + p * stride`.
    Bytes {
        /// Byte offset of point 0.
        start: u64,
        /// Bytes per vertex record.
        stride: u64,
    },
    /// Formats without useful positions (GeoJSON values): points are named by index only.
    Index,
}

/// A place in the input file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Loc {
    /// A 1-based line number.
    Line(u64),
    /// A 0-based byte offset.
    Byte(u64),
}

impl Origin {
    /// Records that point `index` is on `line`, extending the current run when consecutive.
    pub fn push_line(&mut self, index: usize, line: u64) {
        if let Origin::Lines(runs) = self {
            if let Some(&(first, start)) = runs.last() {
                if start + (index as u64 - first as u64) == line {
                    return;
                }
            }
            // Past u32::MAX points the library refuses the input anyway; saturating keeps the
            // map well-formed until that error is reported.
            runs.push((u32::try_from(index).unwrap_or(u32::MAX), line));
        }
    }

    /// Where point `index` came from, when known.
    pub fn locate(&self, index: usize) -> Option<Loc> {
        match self {
            Origin::Lines(runs) => {
                let k = runs.partition_point(|&(first, _)| first as usize <= index);
                let (first, line) = *runs.get(k.checked_sub(1)?)?;
                Some(Loc::Line(line + (index as u64 - first as u64)))
            }
            Origin::Bytes { start, stride } => Some(Loc::Byte(start + index as u64 * stride)),
            Origin::Index => None,
        }
    }
}

/// A point set read from one source.
#[derive(Clone, Debug, PartialEq)]
pub struct PointSet {
    /// The name used in messages: the path as given, or `<stdin>`.
    pub name: String,
    /// The coordinates.
    pub coords: Coords,
    /// Where each point came from.
    pub origin: Origin,
    /// Polygonal faces (PLY, OBJ, OFF) as indices into the points; checked to be in range.
    pub faces: Vec<Vec<u32>>,
    /// Polygon rings (GeoJSON Polygon/MultiPolygon) as indices into the points, closing vertex
    /// dropped.
    pub rings: Vec<Vec<u32>>,
    /// Where each polygon starts in `rings` (its first ring is the outer boundary, the
    /// others up to the next start its holes).
    pub polygons: Vec<usize>,
    /// Notes about the reading worth telling the user (count line mismatch, ...).
    pub notes: Vec<String>,
    /// The GeoJSON Feature of each point and polygon, and the features' properties (empty
    /// for the other formats).
    pub features: geojson::Features,
}

impl PointSet {
    /// Moves the coordinates out, leaving the name and origin for messages.
    pub fn take_coords(&mut self) -> Coords {
        std::mem::replace(&mut self.coords, Coords::D2(Vec::new()))
    }

    /// `file:line` (or `file: byte N`, or `file`) for point `index`.
    pub fn place_of(&self, index: usize) -> String {
        match self.origin.locate(index) {
            Some(Loc::Line(l)) => format!("{}:{l}", self.name),
            Some(Loc::Byte(b)) => format!("{}: byte {b}", self.name),
            None => self.name.clone(),
        }
    }

    /// "point 12 at line 14" (0-based point index, as in the json output).
    pub fn describe(&self, index: usize) -> String {
        match self.origin.locate(index) {
            Some(Loc::Line(l)) => format!("point {index} at line {l}"),
            Some(Loc::Byte(b)) => format!("point {index} at byte {b}"),
            None => format!("point {index}"),
        }
    }

    /// Turns a library error into a CLI error naming the file and, when it concerns a point,
    /// its line.
    pub fn lib_error(&self, err: tessera::Error) -> CliError {
        match err {
            tessera::Error::NonFinite { index } => CliError::input(
                self.place_of(index),
                format!("{} has a NaN or infinite coordinate", self.describe(index)),
                "fix or remove that point",
            ),
            tessera::Error::TooFewPoints { needed, found } => CliError::input(
                self.name.clone(),
                format!("too few distinct points: {found} given, at least {needed} needed"),
                "give more (distinct) points",
            ),
            tessera::Error::Degenerate { what } => CliError::input(
                self.name.clone(),
                format!("degenerate input: {what}"),
                "for a flat 3d set, drop --3d to get the 2d hull of x y",
            ),
            other => CliError::input(self.name.clone(), other.to_string(), ""),
        }
    }
}

/// What kind of file an input is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputFormat {
    /// `x y [z]` per line (`.txt .xyz .csv .tsv`).
    Text,
    /// GeoJSON (`.geojson .json`), also a bare JSON array of `[x, y]` positions.
    GeoJson,
    /// PLY, ascii or binary.
    Ply,
    /// Wavefront OBJ.
    Obj,
    /// OFF.
    Off,
}

/// Reads a point set in `format` from `reader`; `name` is used in messages and `total` (the
/// file size, when known) drives the progress bar.
pub fn read_points(
    reader: impl Read,
    format: InputFormat,
    name: &str,
    progress: &crate::progress::Progress,
) -> Result<PointSet> {
    let reader = crate::progress::Counting::new(reader, progress);
    let set = match format {
        InputFormat::Text => text::read(reader, name)?,
        InputFormat::GeoJson => geojson::read(reader, name)?,
        InputFormat::Ply => ply::read(reader, name)?,
        InputFormat::Obj => obj_off::read_obj(reader, name)?,
        InputFormat::Off => obj_off::read_off(reader, name)?,
    };
    progress.finish();
    if set.coords.len() == 0 {
        return Err(CliError::input(
            name,
            "no points found (the file is empty or has only comments/headers)",
            "give a file with one point per line, `x y` or `x y z`",
        ));
    }
    Ok(set)
}

/// An error at `name:line`.
pub(crate) fn at_line(name: &str, line: u64, what: String, hint: &str) -> CliError {
    CliError::input(format!("{name}:{line}"), what, hint)
}

/// Rejects a NaN or infinite coordinate right where it was read.
pub(crate) fn check_finite(name: &str, line: u64, point: usize, coords: &[f64]) -> Result<()> {
    if let Some(c) = coords.iter().find(|c| !c.is_finite()) {
        let what = if c.is_nan() { "a NaN" } else { "an infinite" };
        return Err(at_line(
            name,
            line,
            format!("point {point} at line {line} has {what} coordinate"),
            "fix or remove that point",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn origin_runs_compress_consecutive_lines() {
        let mut o = Origin::Lines(Vec::new());
        for (i, line) in [(0, 3), (1, 4), (2, 5), (3, 9), (4, 10)] {
            o.push_line(i, line);
        }
        assert_eq!(o, Origin::Lines(vec![(0, 3), (3, 9)]));
        assert_eq!(o.locate(0), Some(Loc::Line(3)));
        assert_eq!(o.locate(2), Some(Loc::Line(5)));
        assert_eq!(o.locate(4), Some(Loc::Line(10)));
        let b = Origin::Bytes {
            start: 100,
            stride: 12,
        };
        assert_eq!(b.locate(2), Some(Loc::Byte(124)));
        assert_eq!(Origin::Index.locate(1), None);
    }
}
