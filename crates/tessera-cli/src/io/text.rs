//! Text point files (`.txt .xyz .csv .tsv`): one point `x y` or `x y z` per line.
//!
//! * Separators: any mix of spaces, tabs, commas and semicolons (runs count as one, so `1, 2`
//!   and `1 ,2` both work; a decimal comma is not supported); double quotes around fields are
//!   ignored.
//! * `#` starts a comment that runs to the end of the line; blank lines are skipped.
//! * The first line that is not a point is a header when its first unparsable field starts like
//!   a word (`x,y,z`, `lon;lat`); a first line whose field starts like a number but does not
//!   parse (`1.2.3 4`) is an error instead, since it is more likely a broken point.
//! * Before the first point, lines holding one non-negative integer are count lines and are
//!   skipped: qhull's input format and qhull's `rbox` write `dim` (or `dim rbox ...`, a header
//!   by the rule above) on line 1 and the number of points on line 2. When the number of points
//!   read differs from the last count line, a note says so.
//! * Every point must have the same number of coordinates as the first one.
//!
//! The reader streams: it holds one line and the points, never the file.

use super::{at_line, check_finite, Coords, Origin, PointSet};
use crate::error::{CliError, Result};
use std::io::{BufRead, BufReader, Read};

/// Bytes that separate fields. Double quotes count as separators so that quoted CSV fields
/// (`"1.5","2"`, as spreadsheets export them) read like plain ones.
#[inline]
fn is_sep(b: u8) -> bool {
    matches!(
        b,
        b' ' | b'\t' | b',' | b';' | b'"' | b'\r' | b'\x0c' | b'\x0b'
    )
}

/// Up to `MAX_FIELDS` field slices of a line; `count` may exceed that (then the line is
/// rejected for its column count without looking at the rest).
struct Fields<'a> {
    items: [&'a [u8]; MAX_FIELDS],
    count: usize,
}

const MAX_FIELDS: usize = 4;

fn split(line: &[u8]) -> Fields<'_> {
    let mut items: [&[u8]; MAX_FIELDS] = [&[]; MAX_FIELDS];
    let mut count = 0;
    let mut i = 0;
    let n = line.len();
    while i < n {
        while i < n && is_sep(line[i]) {
            i += 1;
        }
        if i == n {
            break;
        }
        let start = i;
        while i < n && !is_sep(line[i]) {
            i += 1;
        }
        if count < MAX_FIELDS {
            items[count] = &line[start..i];
        }
        count += 1;
    }
    Fields { items, count }
}

#[inline]
fn parse_f64(field: &[u8]) -> Option<f64> {
    std::str::from_utf8(field).ok()?.parse::<f64>().ok()
}

/// A field that starts like a word rather than like a (broken) number.
fn looks_like_word(field: &[u8]) -> bool {
    match field.first() {
        Some(&b) => b.is_ascii_alphabetic() || matches!(b, b'"' | b'\'' | b'_') || !b.is_ascii(),
        None => false,
    }
}

fn show(field: &[u8]) -> String {
    String::from_utf8_lossy(field).into_owned()
}

/// Reads a text point file. `name` is used in error messages.
///
/// # Errors
/// Names the file and line for an unparsable number, a NaN or infinite coordinate, a wrong
/// column count, and an I/O failure.
pub fn read(reader: impl Read, name: &str) -> Result<PointSet> {
    let mut reader = BufReader::with_capacity(1 << 16, reader);
    let mut buf = Vec::with_capacity(256);
    let mut line_no: u64 = 0;
    let mut coords: Option<Coords> = None;
    let mut first_point_line = 0;
    let mut origin = Origin::Lines(Vec::new());
    let mut seen_content = false;
    let mut count_line: Option<(u64, u64)> = None;
    let mut count_lines_left = 2;
    let mut n = 0usize;
    loop {
        buf.clear();
        let got = reader
            .read_until(b'\n', &mut buf)
            .map_err(|e| CliError::io(&format!("{name}:{}", line_no + 1), "cannot read", &e))?;
        if got == 0 {
            break;
        }
        line_no += 1;
        let mut line = &buf[..];
        if let Some(hash) = line.iter().position(|&b| b == b'#') {
            line = &line[..hash];
        }
        if line.last() == Some(&b'\n') {
            line = &line[..line.len() - 1];
        }
        let fields = split(line);
        if fields.count == 0 {
            continue;
        }
        let first_content = !seen_content;
        seen_content = true;
        let shown = fields.count.min(MAX_FIELDS);
        if coords.is_none() {
            // Before the first point: headers and count lines.
            let mut values = [0.0; MAX_FIELDS];
            let mut bad = None;
            for (k, f) in fields.items[..shown].iter().enumerate() {
                match parse_f64(f) {
                    Some(v) => values[k] = v,
                    None => {
                        bad = Some(k);
                        break;
                    }
                }
            }
            match bad {
                Some(k) if first_content && looks_like_word(fields.items[k]) => continue,
                None if fields.count == 1
                    && count_lines_left > 0
                    && values[0] >= 0.0
                    && values[0].fract() == 0.0
                    && values[0] < 1e18 =>
                {
                    count_lines_left -= 1;
                    count_line = Some((values[0] as u64, line_no));
                    continue;
                }
                _ => {}
            }
        }
        let dim = match &coords {
            Some(c) => c.dimension(),
            None => {
                if !(2..=3).contains(&fields.count) {
                    return Err(at_line(
                        name,
                        line_no,
                        format!(
                            "found {} value{} on the first point line, expected 2 or 3 (x y [z])",
                            fields.count,
                            if fields.count == 1 { "" } else { "s" }
                        ),
                        "write one point per line as `x y` or `x y z`",
                    ));
                }
                fields.count
            }
        };
        if fields.count != dim {
            return Err(at_line(
                name,
                line_no,
                format!(
                    "found {} value{}, but the first point (line {first_point_line}) has {dim}",
                    fields.count,
                    if fields.count == 1 { "" } else { "s" }
                ),
                "give every point the same number of coordinates",
            ));
        }
        let mut values = [0.0; 3];
        for (k, f) in fields.items[..dim].iter().enumerate() {
            values[k] = parse_f64(f).ok_or_else(|| {
                at_line(
                    name,
                    line_no,
                    format!("cannot parse \"{}\" as a number", show(f)),
                    "fix the line or remove it",
                )
            })?;
        }
        check_finite(name, line_no, n, &values[..dim])?;
        match coords.get_or_insert_with(|| {
            first_point_line = line_no;
            if dim == 2 {
                Coords::D2(Vec::new())
            } else {
                Coords::D3(Vec::new())
            }
        }) {
            Coords::D2(p) => p.push([values[0], values[1]]),
            Coords::D3(p) => p.push([values[0], values[1], values[2]]),
        }
        origin.push_line(n, line_no);
        n += 1;
    }
    let mut notes = Vec::new();
    if let Some((count, line)) = count_line {
        if count != n as u64 {
            notes.push(format!(
                "{name}:{line}: the count line says {count} points but {n} were read"
            ));
        }
    }
    Ok(PointSet {
        name: name.to_string(),
        coords: coords.unwrap_or(Coords::D2(Vec::new())),
        origin,
        faces: Vec::new(),
        rings: Vec::new(),
        polygons: Vec::new(),
        notes,
        features: Default::default(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::Loc;

    fn read_str(s: &str) -> Result<PointSet> {
        read(s.as_bytes(), "t.txt")
    }

    #[test]
    fn separators_comments_and_header() {
        let s = read_str("x,y\n# c\n1 2\n3,4\n\n5;6 # tail\n7\t8\n 9 ,\t10 \r\n").unwrap();
        assert_eq!(
            s.coords,
            Coords::D2(vec![
                [1.0, 2.0],
                [3.0, 4.0],
                [5.0, 6.0],
                [7.0, 8.0],
                [9.0, 10.0]
            ])
        );
        assert_eq!(s.origin.locate(0), Some(Loc::Line(3)));
        assert_eq!(s.origin.locate(2), Some(Loc::Line(6)));
        assert_eq!(s.origin.locate(4), Some(Loc::Line(8)));
    }

    #[test]
    fn quoted_csv() {
        let s = read_str("\"x\",\"y\"\n\"1.5\",\"2\"\n3,\"4\"\n").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[1.5, 2.0], [3.0, 4.0]]));
    }

    #[test]
    fn rbox_header_and_count_line() {
        let s = read_str("3 rbox 3 D3\n3\n0 0 0\n1 0 0\n0 1 1\n").unwrap();
        assert_eq!(s.coords.dimension(), 3);
        assert_eq!(s.coords.len(), 3);
        assert!(s.notes.is_empty());
        let s = read_str("2\n5\n0 0\n1 1\n").unwrap();
        assert_eq!(s.coords.len(), 2);
        assert_eq!(s.notes.len(), 1, "{:?}", s.notes);
        assert!(s.notes[0].contains("says 5 points but 2"));
    }

    #[test]
    fn errors_name_the_line() {
        let e = read_str("0 0\n1 1\n1.2.3 4\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "t.txt:3: cannot parse \"1.2.3\" as a number — fix the line or remove it"
        );
        let e = read_str("1.2.3 4\n").unwrap_err();
        assert!(e.to_string().starts_with("t.txt:1: cannot parse"), "{e}");
        let e = read_str("0 0\n1 nan\n").unwrap_err();
        assert!(
            e.to_string()
                .contains("t.txt:2: point 1 at line 2 has a NaN coordinate"),
            "{e}"
        );
        let e = read_str("0 0\n1 -inf\n").unwrap_err();
        assert!(e.to_string().contains("has an infinite coordinate"), "{e}");
        let e = read_str("0 0\n1 1 1\n").unwrap_err();
        assert!(
            e.to_string()
                .contains("t.txt:2: found 3 values, but the first point (line 1) has 2"),
            "{e}"
        );
        let e = read_str("0 0 0 0\n").unwrap_err();
        assert!(e.to_string().contains("found 4 values"), "{e}");
        let e = read_str("0 0\n7\n").unwrap_err();
        assert!(e.to_string().contains("t.txt:2: found 1 value,"), "{e}");
    }

    #[test]
    fn empty_and_comment_only() {
        assert_eq!(read_str("").unwrap().coords.len(), 0);
        assert_eq!(read_str("# nothing\n\n").unwrap().coords.len(), 0);
        assert_eq!(read_str("x y\n").unwrap().coords.len(), 0);
    }

    #[test]
    fn extreme_values_round_trip() {
        let s = read_str("1e-300 -1e300\n5e-324 1.7976931348623157e308\n-0.0 0\n").unwrap();
        assert_eq!(
            s.coords,
            Coords::D2(vec![[1e-300, -1e300], [5e-324, f64::MAX], [-0.0, 0.0]])
        );
    }

    #[test]
    fn no_trailing_newline_and_crlf() {
        let s = read_str("1 2\r\n3 4").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[1.0, 2.0], [3.0, 4.0]]));
    }
}

/// Reading speed on a big file: `TESSERA_BIG_TEXT=/path/to/10M-lines.txt cargo test --release
/// -p tessera-cli --bin tessera -- --ignored --nocapture read_speed` prints MB/s.
#[cfg(test)]
mod speed {
    #[test]
    #[ignore = "needs a big file named by TESSERA_BIG_TEXT"]
    fn read_speed() {
        let Ok(path) = std::env::var("TESSERA_BIG_TEXT") else {
            eprintln!("note: set TESSERA_BIG_TEXT to a big point file");
            return;
        };
        let file = std::fs::File::open(&path).expect("TESSERA_BIG_TEXT names a readable file");
        let bytes = file.metadata().expect("metadata").len();
        let start = std::time::Instant::now();
        let set = super::read(file, &path).expect("the big file parses");
        let secs = start.elapsed().as_secs_f64();
        eprintln!(
            "read {} points, {:.1} MB in {secs:.2} s: {:.0} MB/s",
            set.coords.len(),
            bytes as f64 / 1e6,
            bytes as f64 / 1e6 / secs
        );
    }
}
