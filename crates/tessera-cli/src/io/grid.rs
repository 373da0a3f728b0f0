//! Gridded heights as x y z points: ESRI ASCII grids, and matrices of heights placed with
//! `--grid`.
//!
//! * **ESRI ASCII grid** (`.asc`, recognised by its `ncols` line): the header keys `ncols`,
//!   `nrows`, `xllcorner` or `xllcenter`, `yllcorner` or `yllcenter`, `cellsize` (or GDAL's
//!   `dx` and `dy`) and the optional `NODATA_value`, in any order and any case; then `nrows`
//!   rows of `ncols` values, the **first row the northernmost** (top). Each value becomes the
//!   point at its cell centre: with `xllcorner`, column `j` of row `i` (both from 0) is at
//!   `x = xll + (j + 0.5)·dx`, `y = yll + (nrows − i − 0.5)·dy`; with `xllcenter`,
//!   `x = xll + j·dx`, `y = yll + (nrows − 1 − i)·dy`. NODATA (and NaN) cells are skipped and a
//!   note says how many.
//! * **Matrix** (text with `--grid X0,Y0,DX[,DY]`): rows of numbers (separated as in point
//!   text, `#` comments, no header); every row the same length. The value in row `i`, column
//!   `j` (both from 0, row 0 the first line) is the point `(X0 + j·DX, Y0 + i·DY, value)`. DY
//!   defaults to −DX, so row 0 is the top row and rows go south, as in images and ESRI grids;
//!   a matrix whose first row is the southern one (R's `volcano` printed as a matrix,
//!   matplotlib's `topobathy`) takes a positive DY. NaN values are missing cells, skipped with
//!   a note (numpy writes them as `nan`).
//!
//! Coordinates are constructions (one product and one sum per coordinate, rounded).

use super::text::split_lenient;
use super::{at_line, Coords, GridSpec, Origin, PointSet};
use crate::error::{CliError, Result};
use std::io::{BufRead, BufReader, Read};

/// Lines with comments (`#`) and the end of line removed, numbered from 1.
struct Lines<R> {
    reader: R,
    buf: Vec<u8>,
    line: u64,
    name: String,
}

impl<R: BufRead> Lines<R> {
    /// The next line (possibly blank) with its number, or `None` at the end.
    fn next(&mut self) -> Result<Option<(u64, &[u8])>> {
        self.buf.clear();
        let got = self.reader.read_until(b'\n', &mut self.buf).map_err(|e| {
            CliError::io(
                &format!("{}:{}", self.name, self.line + 1),
                "cannot read",
                &e,
            )
        })?;
        if got == 0 {
            return Ok(None);
        }
        self.line += 1;
        let mut l = &self.buf[..];
        if self.line == 1 {
            l = l.strip_prefix(b"\xef\xbb\xbf").unwrap_or(l);
        }
        if let Some(k) = l.iter().position(|&b| b == b'#' || b == b'\n') {
            l = &l[..k];
        }
        Ok(Some((self.line, l)))
    }
}

fn lines(reader: impl Read, name: &str) -> Lines<impl BufRead> {
    Lines {
        reader: BufReader::with_capacity(1 << 16, reader),
        buf: Vec::new(),
        line: 0,
        name: name.to_string(),
    }
}

/// A cell value: `Ok(None)` for a missing cell (NaN), an error for an unparsable or infinite
/// value.
fn value(name: &str, line: u64, tok: &[u8], nodata: Option<f64>) -> Result<Option<f64>> {
    let v = std::str::from_utf8(tok)
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .ok_or_else(|| {
            at_line(
                name,
                line,
                format!(
                    "cannot parse \"{}\" as a height",
                    String::from_utf8_lossy(tok)
                ),
                "fix the value (missing cells: NODATA_value, or nan)",
            )
        })?;
    if v.is_nan() || Some(v) == nodata {
        return Ok(None);
    }
    if v.is_infinite() {
        return Err(at_line(
            name,
            line,
            format!("an infinite height \"{}\"", String::from_utf8_lossy(tok)),
            "fix the value (missing cells: NODATA_value, or nan)",
        ));
    }
    Ok(Some(v))
}

fn skipped_note(name: &str, skipped: u64, total: u64, what: &str) -> Option<String> {
    (skipped > 0).then(|| {
        format!(
            "{name}: {skipped} of {total} cells are {what} and were skipped ({} points read)",
            total - skipped
        )
    })
}

/// Reads a matrix of heights placed by `grid` (`--grid`).
///
/// # Errors
/// An unparsable or infinite value, a row of another length than the first (with its line).
pub fn read_matrix(reader: impl Read, name: &str, grid: &GridSpec) -> Result<PointSet> {
    let mut lines = lines(reader, name);
    let mut ranges = Vec::new();
    let mut points: Vec<[f64; 3]> = Vec::new();
    let mut origin = Origin::Lines(Vec::new());
    let mut width: Option<(usize, u64)> = None;
    let mut row = 0u64;
    let mut skipped = 0u64;
    while let Some((line, l)) = lines.next()? {
        split_lenient(l, &mut ranges);
        if ranges.is_empty() {
            continue;
        }
        match width {
            None => width = Some((ranges.len(), line)),
            Some((w, first)) if w != ranges.len() => {
                return Err(at_line(
                    name,
                    line,
                    format!(
                        "row {} has {} values, but the first row (line {first}) has {w}",
                        row + 1,
                        ranges.len()
                    ),
                    "a matrix of heights needs rows of one length",
                ))
            }
            Some(_) => {}
        }
        let y = grid.y0 + row as f64 * grid.dy;
        for (j, &(a, b)) in ranges.iter().enumerate() {
            match value(name, line, &l[a..b], None)? {
                Some(z) => {
                    origin.push_line(points.len(), line);
                    points.push([grid.x0 + j as f64 * grid.dx, y, z]);
                }
                None => skipped += 1,
            }
        }
        row += 1;
    }
    let mut notes = Vec::new();
    if let Some((w, _)) = width {
        notes.push(format!(
            "{name}: a {row} × {w} matrix (rows × columns); row 1, column 1 at ({}, {}), columns step {} in x, rows step {} in y",
            grid.x0, grid.y0, grid.dx, grid.dy
        ));
        notes.extend(skipped_note(name, skipped, row * w as u64, "nan"));
    }
    Ok(PointSet::read(
        name,
        Coords::D3(points),
        origin,
        Vec::new(),
        notes,
    ))
}

/// The header of an ESRI ASCII grid.
#[derive(Default)]
struct Esri {
    ncols: Option<u64>,
    nrows: Option<u64>,
    x: Option<(f64, bool)>,
    y: Option<(f64, bool)>,
    dx: Option<f64>,
    dy: Option<f64>,
    nodata: Option<f64>,
}

fn header_err(name: &str, line: u64, what: String) -> CliError {
    at_line(
        name,
        line,
        what,
        "an ESRI ASCII grid starts with ncols, nrows, xllcorner, yllcorner, cellsize (NODATA_value)",
    )
}

/// Reads an ESRI ASCII grid.
///
/// # Errors
/// A missing or malformed header key, an unparsable or infinite value, too few or too many
/// values (with the line).
pub fn read_esri(reader: impl Read, name: &str) -> Result<PointSet> {
    let mut lines = lines(reader, name);
    let mut h = Esri::default();
    let mut ranges = Vec::new();
    let mut pending: Option<(Vec<u8>, u64)> = None;
    // The header: `key value` lines until the first line that starts with a number.
    while let Some((line, l)) = lines.next()? {
        split_lenient(l, &mut ranges);
        if ranges.is_empty() {
            continue;
        }
        let key = String::from_utf8_lossy(&l[ranges[0].0..ranges[0].1]).to_ascii_lowercase();
        if key.parse::<f64>().is_ok() || key == "nan" {
            pending = Some((l.to_vec(), line));
            break;
        }
        if ranges.len() != 2 {
            return Err(header_err(
                name,
                line,
                format!("expected `key value`, found \"{}\"", super::quote(l)),
            ));
        }
        let text = String::from_utf8_lossy(&l[ranges[1].0..ranges[1].1]).to_string();
        let num = || -> Result<f64> {
            match text.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(header_err(
                    name,
                    line,
                    format!("{key}: \"{text}\" is not a finite number"),
                )),
            }
        };
        let count = || -> Result<u64> {
            match text.parse::<u64>() {
                Ok(v) if v > 0 && v < 1 << 31 => Ok(v),
                _ => Err(header_err(
                    name,
                    line,
                    format!("{key}: \"{text}\" is not a positive whole number"),
                )),
            }
        };
        match key.as_str() {
            "ncols" => h.ncols = Some(count()?),
            "nrows" => h.nrows = Some(count()?),
            "xllcorner" => h.x = Some((num()?, false)),
            "xllcenter" => h.x = Some((num()?, true)),
            "yllcorner" => h.y = Some((num()?, false)),
            "yllcenter" => h.y = Some((num()?, true)),
            "cellsize" => {
                let c = num()?;
                h.dx = Some(c);
                h.dy = Some(c);
            }
            "dx" => h.dx = Some(num()?),
            "dy" => h.dy = Some(num()?),
            "nodata_value" => h.nodata = Some(num()?),
            _ => {
                return Err(header_err(
                    name,
                    line,
                    format!("unknown header key \"{key}\""),
                ));
            }
        }
    }
    let line = lines.line;
    let missing = |k: &str| header_err(name, line, format!("the header has no {k}"));
    let ncols = h.ncols.ok_or_else(|| missing("ncols"))?;
    let nrows = h.nrows.ok_or_else(|| missing("nrows"))?;
    let (x0, xc) = h.x.ok_or_else(|| missing("xllcorner or xllcenter"))?;
    let (y0, yc) = h.y.ok_or_else(|| missing("yllcorner or yllcenter"))?;
    let dx = h.dx.ok_or_else(|| missing("cellsize"))?;
    let dy = h.dy.ok_or_else(|| missing("cellsize (or dy)"))?;
    if dx <= 0.0 || dy <= 0.0 {
        return Err(header_err(
            name,
            line,
            "the cell size must be positive".into(),
        ));
    }
    let total = ncols * nrows;
    let (cx, cy) = (if xc { 0.0 } else { 0.5 }, if yc { 0.0 } else { 0.5 });
    let mut points: Vec<[f64; 3]> = Vec::with_capacity(total.min(1 << 20) as usize);
    let mut origin = Origin::Lines(Vec::new());
    let mut k = 0u64;
    let mut skipped = 0u64;
    let mut take = |l: &[u8], line: u64, ranges: &[(usize, usize)]| -> Result<()> {
        for &(a, b) in ranges {
            if k == total {
                return Err(at_line(
                    name,
                    line,
                    format!("more than ncols × nrows = {total} values"),
                    "fix ncols/nrows or remove the extra values",
                ));
            }
            let (i, j) = (k / ncols, k % ncols);
            if let Some(z) = value(name, line, &l[a..b], h.nodata)? {
                let x = x0 + (j as f64 + cx) * dx;
                let y = y0 + ((nrows - 1 - i) as f64 + cy) * dy;
                origin.push_line(points.len(), line);
                points.push([x, y, z]);
            } else {
                skipped += 1;
            }
            k += 1;
        }
        Ok(())
    };
    if let Some((l, line)) = pending {
        split_lenient(&l, &mut ranges);
        take(&l, line, &ranges)?;
    }
    while let Some((line, l)) = lines.next()? {
        split_lenient(l, &mut ranges);
        take(l, line, &ranges)?;
    }
    if k < total {
        return Err(at_line(
            name,
            lines.line,
            format!("the grid ends after {k} of ncols × nrows = {total} values"),
            "the file is incomplete, or ncols/nrows are wrong",
        ));
    }
    let mut notes = Vec::new();
    notes.extend(skipped_note(name, skipped, total, "NODATA"));
    Ok(PointSet::read(
        name,
        Coords::D3(points),
        origin,
        Vec::new(),
        notes,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::Loc;

    const ESRI: &str = "ncols 3\nnrows 2\nxllcorner 100\nyllcorner 200\ncellsize 10\nNODATA_value -9999\n1 2 3\n4 -9999 6\n";

    #[test]
    fn esri_cells_at_their_centres_first_row_north() {
        let s = read_esri(ESRI.as_bytes(), "g.asc").unwrap();
        assert_eq!(
            s.coords,
            Coords::D3(vec![
                [105.0, 215.0, 1.0],
                [115.0, 215.0, 2.0],
                [125.0, 215.0, 3.0],
                [105.0, 205.0, 4.0],
                [125.0, 205.0, 6.0],
            ])
        );
        assert_eq!(s.origin.locate(3), Some(Loc::Line(8)));
        assert!(
            s.notes[0].contains("1 of 6 cells are NODATA"),
            "{:?}",
            s.notes
        );
        // xllcenter: the corner value sits on the given point; values may wrap lines.
        let s = read_esri(
            "NCOLS 2\nNROWS 2\nXLLCENTER 0\nYLLCENTER 0\nCELLSIZE 1\n1 2 3\n4\n".as_bytes(),
            "g.asc",
        )
        .unwrap();
        assert_eq!(
            s.coords,
            Coords::D3(vec![
                [0.0, 1.0, 1.0],
                [1.0, 1.0, 2.0],
                [0.0, 0.0, 3.0],
                [1.0, 0.0, 4.0]
            ])
        );
    }

    #[test]
    fn esri_errors() {
        let e = read_esri("ncols 3\nnrows 2\ncellsize 1\n1 2 3\n".as_bytes(), "g.asc").unwrap_err();
        assert!(
            e.to_string()
                .contains("g.asc:4: the header has no xllcorner"),
            "{e}"
        );
        let e = read_esri(ESRI.replace("4 -9999 6", "4 6").as_bytes(), "g.asc").unwrap_err();
        assert!(
            e.to_string().contains("ends after 5 of ncols × nrows = 6"),
            "{e}"
        );
        let e = read_esri(format!("{ESRI}7\n").as_bytes(), "g.asc").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("g.asc:9: more than ncols × nrows = 6"),
            "{e}"
        );
        let e = read_esri(ESRI.replace("6\n", "x\n").as_bytes(), "g.asc").unwrap_err();
        assert!(
            e.to_string().starts_with("g.asc:8: cannot parse \"x\""),
            "{e}"
        );
        let e = read_esri("ncols -3\n".as_bytes(), "g.asc").unwrap_err();
        assert!(e.to_string().contains("not a positive whole number"), "{e}");
        let e = read_esri("ncols 3\nfoo 1\n".as_bytes(), "g.asc").unwrap_err();
        assert!(e.to_string().contains("unknown header key \"foo\""), "{e}");
    }

    /// See: ../shared/data/terrain: `values[j*87+i] = R_volcano[i+1, 61−j]` in volcano.json.
    #[test]
    fn volcano_matrix_matches_the_json() {
        let dir =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/terrain");
        let (Ok(csv), Ok(json)) = (
            std::fs::read(dir.join("volcano_R_87x61.csv")),
            std::fs::read_to_string(dir.join("volcano.json")),
        ) else {
            // Under CI the data must be there (see .ci/run): a skip would pass untested.
            assert!(
                std::env::var_os("CI").is_none(),
                "../shared/data/terrain is missing under CI"
            );
            println!("note: ../shared/data/terrain is missing; skipping (under CI this fails)");
            return;
        };
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        let values: Vec<f64> = v["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        // Row i (from 0) at y = i, column j at x = j: the point's place gives R's indices.
        let g = GridSpec {
            x0: 0.0,
            y0: 0.0,
            dx: 1.0,
            dy: 1.0,
        };
        let s = read_matrix(&csv[..], "volcano.csv", &g).unwrap();
        let Coords::D3(p) = &s.coords else {
            panic!("3D")
        };
        assert_eq!(p.len(), 87 * 61);
        for q in p {
            let (i, j) = (q[1] as usize, q[0] as usize);
            assert_eq!(q[2], values[(60 - j) * 87 + i], "R[{}, {}]", i + 1, j + 1);
        }
        assert_eq!(p[0], [0.0, 0.0, 100.0]);
        assert_eq!(p[87 * 61 - 1], [60.0, 86.0, 94.0]);
    }

    #[test]
    fn matrix_rows_and_columns() {
        let g = GridSpec {
            x0: 0.0,
            y0: 0.0,
            dx: 10.0,
            dy: -10.0,
        };
        let s = read_matrix("1,2,3\n4,nan,6\n".as_bytes(), "m.csv", &g).unwrap();
        assert_eq!(
            s.coords,
            Coords::D3(vec![
                [0.0, 0.0, 1.0],
                [10.0, 0.0, 2.0],
                [20.0, 0.0, 3.0],
                [0.0, -10.0, 4.0],
                [20.0, -10.0, 6.0],
            ])
        );
        assert!(s.notes[0].contains("a 2 × 3 matrix"), "{:?}", s.notes);
        assert!(s.notes[1].contains("1 of 6 cells are nan"), "{:?}", s.notes);
        let e = read_matrix("1 2 3\n4 5\n".as_bytes(), "m.csv", &g).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("m.csv:2: row 2 has 2 values, but the first row (line 1) has 3"),
            "{e}"
        );
        let e = read_matrix("x,y\n1,2\n".as_bytes(), "m.csv", &g).unwrap_err();
        assert!(
            e.to_string().starts_with("m.csv:1: cannot parse \"x\""),
            "{e}"
        );
        let e = read_matrix("1 inf\n".as_bytes(), "m.csv", &g).unwrap_err();
        assert!(e.to_string().contains("an infinite height"), "{e}");
    }
}
