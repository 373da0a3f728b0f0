//! Text point files (`.txt .xyz .csv .tsv`): one point per line, `x y [z]`, or any columns of
//! a CSV/TSV whose header (or `--columns`) says which are x, y and z.
//!
//! * Separators: without a header, or with a header that has no comma, semicolon or tab, any
//!   mix of spaces, tabs, commas and semicolons (runs count as one, so `1, 2` and `1 ,2` both
//!   work); double quotes around fields are ignored. A header that has commas, semicolons or
//!   tabs fixes the delimiter (the most frequent of the three): rows are then split on it
//!   exactly, spaces around fields and quotes (with delimiters inside) are removed, so an empty
//!   field is a field and a text column `"Mount Eden, Auckland"` is one column. A decimal
//!   comma is not supported.
//! * `#` starts a comment that runs to the end of the line; blank lines are skipped; a UTF-8
//!   byte-order mark (spreadsheets write one) is ignored.
//! * The first line that is not a point is a header when its first unparsable field starts like
//!   a word (`x,y,z`, `lon;lat`); a first line whose field starts like a number but does not
//!   parse (`1.2.3 4`) is an error instead, since it is more likely a broken point. A first line
//!   whose first field is a number and which has words after it (qhull's `3 rbox 100 D3`) is a
//!   title, not a header, and is skipped.
//! * Before the first point, lines holding one non-negative integer are count lines and are
//!   skipped: qhull's input format and qhull's `rbox` write `dim` (or `dim rbox ...`) on line 1
//!   and the number of points on line 2. When the number of points read differs from the last
//!   count line, a note says so.
//!
//! Which columns are x, y and z:
//!
//! 1. `--columns 2,3,4` (1-based numbers) or `--columns lon,lat,elev` (header names, matched
//!    case-insensitively; names need a header). Other columns may hold anything, text included.
//! 2. Otherwise a header chooses by name. Names are compared lowercased, without quotes and
//!    without a trailing unit in brackets (`Easting (m)`, `z[ft]`). x and y come as a pair of
//!    one family: `x`/`y` (also `point_x`, `pos_x`, `xcoord`, `x_coord`), `lon`/`lat`
//!    (`long`, `lng`, `longitude`, `latitude`) or `easting`/`northing` (`east`, `north`, `e`,
//!    `n`), whatever their order in the file: a `lat,lon` header gives x = lon, y = lat, and a
//!    note says so. z is `z`, `elev`, `elevation`, `height`, `alt`, `altitude` or `h`. When
//!    several families are complete (`x,y,lon,lat`) the first of x/y, easting/northing,
//!    lon/lat is used and the note says which. Two columns of one role (`lon` and `longitude`)
//!    are an error, as is a header naming only one of x and y (`lat,elev`).
//! 3. A header that names no coordinate keeps the positional reading (x, y, z = columns 1, 2,
//!    3) only when it has as many columns as the rows, 2 or 3, and every name looks unnamed
//!    (`a`, `b`, `c`, `u`, `v`, `w`, or `col1`, `column 2`, `field3`, `var1`, `v1`, `c1`,
//!    `Unnamed: 0`): such names cannot be meant as other coordinates. Any other header (`r,
//!    theta`, `row,col`, `id,value`, `lat1,lon1`) is an error naming the columns it saw and
//!    suggesting `--columns`.
//! 4. Without a header, rows must have 2 or 3 values (x y [z]); more is an error unless
//!    `--columns` says which.
//!
//! Every row must have as many fields as the header (or, without one, as the first point):
//! a short row usually means an empty or missing value, which would shift the columns.
//!
//! The reader streams: it holds one line and the points, never the file. The plain `x y [z]`
//! path costs what it did before columns were chosen (measured on 10⁶ lines).

use super::{at_line, check_finite, Columns, Coords, Origin, PointSet};
use crate::error::{CliError, Result};
use std::io::{BufRead, BufReader, Read};

/// Bytes that separate fields in the lenient (header-less) split. Double quotes count as
/// separators so that quoted CSV fields (`"1.5","2"`, as spreadsheets export them) read like
/// plain ones.
#[inline]
fn is_sep(b: u8) -> bool {
    matches!(
        b,
        b' ' | b'\t' | b',' | b';' | b'"' | b'\r' | b'\x0c' | b'\x0b'
    )
}

/// Splits `line` leniently (runs of separators are one) into `out` as byte ranges.
#[inline]
pub(crate) fn split_lenient(line: &[u8], out: &mut Vec<(usize, usize)>) {
    out.clear();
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
        out.push((start, i));
    }
}

/// Splits `line` on `delim` exactly (outside double quotes) into `out`, each field trimmed of
/// spaces and its surrounding quotes; returns whether the line held the delimiter (without
/// it, `out` holds the whole line as one field).
#[inline]
fn split_delimited(line: &[u8], delim: u8, out: &mut Vec<(usize, usize)>) -> bool {
    out.clear();
    let mut start = 0;
    let mut quoted = false;
    for (i, &b) in line.iter().enumerate() {
        if b == delim && !quoted {
            out.push(trim_field(line, start, i));
            start = i + 1;
        } else if b == b'"' {
            quoted = !quoted;
        }
    }
    out.push(trim_field(line, start, line.len()));
    out.len() > 1
}

fn trim_field(line: &[u8], mut a: usize, mut b: usize) -> (usize, usize) {
    let blank = |c: u8| matches!(c, b' ' | b'\t' | b'\r' | b'\x0c' | b'\x0b');
    while a < b && blank(line[a]) {
        a += 1;
    }
    while b > a && blank(line[b - 1]) {
        b -= 1;
    }
    if b - a >= 2 && line[a] == b'"' && line[b - 1] == b'"' {
        a += 1;
        b -= 1;
    }
    (a, b)
}

/// Splits a row: exactly on the header's delimiter when the row has it, else leniently (so a
/// CSV keeps empty and quoted fields, and a file mixing `1 2` and `3,4` rows still reads).
#[inline]
fn split_row(line: &[u8], delim: Option<u8>, out: &mut Vec<(usize, usize)>) {
    match delim {
        Some(d) => {
            if !split_delimited(line, d, out) {
                split_lenient(line, out);
            }
        }
        None => split_lenient(line, out),
    }
}

/// Whether a first line is a header for `--columns` numbers: a selected field is missing or
/// does not parse.
fn selected_fails(line: &[u8], sel: &[usize]) -> bool {
    let mut ranges = Vec::new();
    split_row(line, header_delimiter(line), &mut ranges);
    sel.iter().any(|&c| {
        ranges
            .get(c)
            .is_none_or(|&(a, b)| parse_f64(&line[a..b]).is_none())
    })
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

/// A header line: its column names as written, normalised for matching, and its delimiter.
struct Header {
    line: u64,
    names: Vec<String>,
    norm: Vec<String>,
    delim: Option<u8>,
}

/// The delimiter of a header line: the most frequent of tab, semicolon and comma outside
/// quotes (ties: comma, then semicolon), or `None` for a whitespace-separated header.
fn header_delimiter(line: &[u8]) -> Option<u8> {
    let mut counts = [0usize; 3];
    let mut quoted = false;
    for &b in line {
        match b {
            b'"' => quoted = !quoted,
            b',' if !quoted => counts[0] += 1,
            b';' if !quoted => counts[1] += 1,
            b'\t' if !quoted => counts[2] += 1,
            _ => {}
        }
    }
    let (best, &n) = counts
        .iter()
        .enumerate()
        .max_by_key(|&(k, &c)| (c, std::cmp::Reverse(k)))?;
    (n > 0).then_some([b',', b';', b'\t'][best])
}

/// Lowercase, without quotes, a byte-order mark or a trailing unit in brackets.
fn normalise(name: &str) -> String {
    let mut s = name
        .trim()
        .trim_start_matches('\u{feff}')
        .trim_matches(|c| c == '"' || c == '\'')
        .trim()
        .to_lowercase();
    for (open, close) in [('(', ')'), ('[', ']')] {
        if s.ends_with(close) {
            if let Some(k) = s.rfind(open) {
                if k > 0 {
                    s.truncate(k);
                    s = s.trim().to_string();
                }
            }
        }
    }
    s
}

fn parse_header(line: &[u8], line_no: u64) -> Header {
    let delim = header_delimiter(line);
    let mut ranges = Vec::new();
    match delim {
        Some(d) => {
            let _ = split_delimited(line, d, &mut ranges);
            // `x,y,z,`: a trailing delimiter names no column.
            while ranges.len() > 1 && ranges.last().is_some_and(|&(a, b)| a == b) {
                ranges.pop();
            }
        }
        None => split_lenient(line, &mut ranges),
    }
    let names: Vec<String> = ranges
        .iter()
        .map(|&(a, b)| {
            String::from_utf8_lossy(&line[a..b])
                .trim_start_matches('\u{feff}')
                .to_string()
        })
        .collect();
    let norm = names.iter().map(|n| normalise(n)).collect();
    Header {
        line: line_no,
        names,
        norm,
        delim,
    }
}

/// Names of x, y and z, by family; the order of `FAMILIES` is the preference when several
/// are complete.
const FAMILIES: [(&str, &[&str], &[&str]); 3] = [
    (
        "x/y",
        &["x", "point_x", "pos_x", "xcoord", "x_coord"],
        &["y", "point_y", "pos_y", "ycoord", "y_coord"],
    ),
    (
        "easting/northing",
        &["easting", "east", "e"],
        &["northing", "north", "n"],
    ),
    (
        "lon/lat",
        &["lon", "long", "longitude", "lng"],
        &["lat", "latitude"],
    ),
];
const Z_NAMES: &[&str] = &[
    "z",
    "point_z",
    "pos_z",
    "zcoord",
    "z_coord",
    "elev",
    "elevation",
    "height",
    "alt",
    "altitude",
    "h",
];

/// A header name that cannot be meant as a coordinate of another kind: a generic label.
fn looks_unnamed(name: &str) -> bool {
    if matches!(name, "a" | "b" | "c" | "u" | "v" | "w") {
        return true;
    }
    for stem in ["column", "col", "field", "var", "unnamed", "v", "c"] {
        if let Some(rest) = name.strip_prefix(stem) {
            let rest = rest.trim_start_matches([' ', '_', ':', '-']);
            if !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()) {
                return true;
            }
        }
    }
    false
}

/// The column layout of the rows, fixed at the first point line.
struct Layout {
    /// Strict delimiter (from a delimited header) or the lenient split.
    delim: Option<u8>,
    /// Columns of x, y, z (the first `dim` are used).
    sel: [usize; 3],
    dim: usize,
    /// Every row has exactly this many fields.
    fields: usize,
    /// Says where `fields` comes from, for messages: "the header (line 1) has".
    fields_from: String,
    /// Column labels for messages ("column 3" or "column z (3)").
    labels: [String; 3],
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

fn seen_columns(h: &Header) -> String {
    h.names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Chooses x, y (z) from the header names; `Ok(None)` keeps the positional reading.
fn match_header(h: &Header, name: &str, row_fields: usize) -> Result<Option<(Vec<usize>, String)>> {
    let here = format!("{name}:{}", h.line);
    let find = |names: &[&str]| -> Vec<usize> {
        (0..h.norm.len())
            .filter(|&k| names.contains(&h.norm[k].as_str()))
            .collect()
    };
    let ambiguous = |role: &str, cols: &[usize]| {
        CliError::input(
            here.clone(),
            format!(
                "the header has {} columns that could be {role}: {}",
                cols.len(),
                cols.iter()
                    .map(|&k| format!("\"{}\" ({})", h.names[k], k + 1))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            "say which with --columns (numbers from 1, or names), e.g. --columns 1,2,3",
        )
    };
    let mut chosen: Option<(&str, usize, usize)> = None;
    let mut other_complete: Vec<&str> = Vec::new();
    let mut partial: Vec<usize> = Vec::new();
    for (family, xs, ys) in FAMILIES {
        let (cx, cy) = (find(xs), find(ys));
        if cx.len() > 1 {
            return Err(ambiguous("x", &cx));
        }
        if cy.len() > 1 {
            return Err(ambiguous("y", &cy));
        }
        match (cx.first(), cy.first()) {
            (Some(&x), Some(&y)) => {
                if chosen.is_none() {
                    chosen = Some((family, x, y));
                } else {
                    other_complete.push(family);
                }
            }
            (Some(&k), None) | (None, Some(&k)) => partial.push(k),
            (None, None) => {}
        }
    }
    let cz = find(Z_NAMES);
    if cz.len() > 1 {
        return Err(ambiguous("z", &cz));
    }
    let Some((family, x, y)) = chosen else {
        if !partial.is_empty() || !cz.is_empty() {
            let named: Vec<String> = partial
                .iter()
                .chain(&cz)
                .map(|&k| format!("\"{}\"", h.names[k]))
                .collect();
            return Err(CliError::input(
                here,
                format!(
                    "the header names {} but not both x and y (columns seen: {})",
                    named.join(", "),
                    seen_columns(h)
                ),
                "say which columns are x y [z] with --columns, e.g. --columns 2,3",
            ));
        }
        let unnamed = (2..=3).contains(&h.names.len())
            && h.names.len() == row_fields
            && h.norm.iter().all(|n| looks_unnamed(n));
        if unnamed {
            return Ok(None);
        }
        return Err(CliError::input(
            here,
            format!(
                "the header names no x y columns (columns seen: {})",
                seen_columns(h)
            ),
            "name them x,y[,z] (or lon,lat / easting,northing) or choose them with --columns, e.g. --columns 1,2",
        ));
    };
    let mut sel = vec![x, y];
    sel.extend(cz.first());
    let trivial = family == "x/y"
        && sel.iter().enumerate().all(|(k, &c)| k == c)
        && h.names.len() == sel.len()
        && sel
            .iter()
            .all(|&c| ["x", "y", "z"].contains(&h.norm[c].as_str()));
    let mut note = String::new();
    if !trivial {
        let roles = ["x", "y", "z"];
        let used: Vec<String> = sel
            .iter()
            .enumerate()
            .map(|(k, &c)| format!("{} = \"{}\" (column {})", roles[k], h.names[c], c + 1))
            .collect();
        note = format!("{here}: the header gives {}", used.join(", "));
        if h.names.len() > sel.len() {
            note += &format!(
                "; {} ignored",
                plural(h.names.len() - sel.len(), "other column", "other columns")
            );
        }
        if !other_complete.is_empty() {
            note += &format!(
                "; the header also has {} columns: choose them with --columns",
                other_complete.join(" and ")
            );
        }
    }
    Ok(Some((sel, note)))
}

/// Finds `--columns` names in the header.
fn match_names(h: &Header, name: &str, wanted: &[String]) -> Result<Vec<usize>> {
    let mut sel = Vec::new();
    for w in wanted {
        let target = normalise(w);
        let hits: Vec<usize> = (0..h.norm.len())
            .filter(|&k| h.norm[k] == target || h.names[k].trim().eq_ignore_ascii_case(w.trim()))
            .collect();
        match hits.as_slice() {
            [k] => sel.push(*k),
            [] => {
                return Err(CliError::input(
                    format!("{name}:{}", h.line),
                    format!(
                    "--columns names \"{w}\", but the header has no such column (columns seen: {})",
                    seen_columns(h)
                ),
                    "use one of the names seen, or column numbers from 1",
                ))
            }
            _ => {
                return Err(CliError::input(
                    format!("{name}:{}", h.line),
                    format!(
                        "--columns names \"{w}\", and the header has {} such columns",
                        hits.len()
                    ),
                    "use column numbers from 1 instead",
                ))
            }
        }
    }
    Ok(sel)
}

/// Fixes the layout at the first point line (`fields` fields, on `line_no`).
fn resolve_layout(
    header: Option<&Header>,
    columns: Option<&Columns>,
    name: &str,
    line_no: u64,
    fields: usize,
    notes: &mut Vec<String>,
) -> Result<Layout> {
    let (fields_expected, fields_from) = match header {
        Some(h) => (h.names.len(), format!("the header (line {}) has", h.line)),
        None => (fields, format!("the first point (line {line_no}) has")),
    };
    let sel: Vec<usize> = match (columns, header) {
        (Some(Columns::Numbers(n)), _) => {
            if let Some(&bad) = n.iter().find(|&&c| c >= fields_expected) {
                let place = header.map_or(line_no, |h| h.line);
                return Err(at_line(
                    name,
                    place,
                    format!(
                        "--columns asks for column {}, but {fields_from} {}",
                        bad + 1,
                        plural(fields_expected, "column", "columns")
                    ),
                    "column numbers start at 1",
                ));
            }
            n.clone()
        }
        (Some(Columns::Names(wanted)), Some(h)) => match_names(h, name, wanted)?,
        (Some(Columns::Names(wanted)), None) => {
            return Err(at_line(
                name,
                line_no,
                format!(
                    "--columns {} names columns, but the file has no header line",
                    wanted.join(",")
                ),
                "give column numbers instead, from 1: e.g. --columns 1,2,3",
            ))
        }
        (None, Some(h)) => match match_header(h, name, fields)? {
            Some((sel, note)) => {
                if !note.is_empty() {
                    notes.push(note);
                }
                sel
            }
            None => {
                // Unnamed-looking header: positional, the header's width.
                (0..h.names.len()).collect()
            }
        },
        (None, None) => {
            if !(2..=3).contains(&fields) {
                let hint = if fields > 3 {
                    "say which columns are x y [z] with --columns, e.g. --columns 1,2,3"
                } else {
                    "write one point per line as `x y` or `x y z`"
                };
                return Err(at_line(
                    name,
                    line_no,
                    format!(
                        "found {} on the first point line, expected 2 or 3 (x y [z])",
                        plural(fields, "value", "values")
                    ),
                    hint,
                ));
            }
            (0..fields).collect()
        }
    };
    let mut arr = [0usize; 3];
    arr[..sel.len()].copy_from_slice(&sel);
    let roles = ["x", "y", "z"];
    let labels = std::array::from_fn(|k| match (header, sel.get(k)) {
        (Some(h), Some(&c)) => format!("column {} \"{}\"", c + 1, h.names[c]),
        (None, Some(&c)) if columns.is_some() => format!("column {}", c + 1),
        (_, Some(_)) => roles[k].to_string(),
        _ => String::new(),
    });
    Ok(Layout {
        delim: header.and_then(|h| h.delim),
        sel: arr,
        dim: sel.len(),
        fields: fields_expected,
        fields_from,
        labels,
    })
}

/// Reads a text point file with the positional or header-chosen columns. `name` is used in
/// error messages.
///
/// # Errors
/// As [`read_with`].
pub fn read(reader: impl Read, name: &str) -> Result<PointSet> {
    read_with(reader, name, None)
}

/// Reads a text point file; `columns` (`--columns`) chooses x, y (z). `name` is used in error
/// messages.
///
/// # Errors
/// Names the file and line for an unparsable number, a NaN or infinite coordinate, a wrong
/// field count, a header whose columns cannot be matched (listing the columns it saw), and an
/// I/O failure.
pub fn read_with(reader: impl Read, name: &str, columns: Option<&Columns>) -> Result<PointSet> {
    let mut reader = BufReader::with_capacity(1 << 16, reader);
    let mut buf = Vec::with_capacity(256);
    let mut ranges: Vec<(usize, usize)> = Vec::with_capacity(8);
    let mut line_no: u64 = 0;
    let mut coords: Option<Coords> = None;
    let mut layout: Option<Layout> = None;
    let mut header: Option<Header> = None;
    let mut origin = Origin::Lines(Vec::new());
    let mut notes = Vec::new();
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
        if line_no == 1 {
            line = line.strip_prefix(b"\xef\xbb\xbf").unwrap_or(line);
        }
        if let Some(hash) = line.iter().position(|&b| b == b'#') {
            line = &line[..hash];
        }
        if line.last() == Some(&b'\n') {
            line = &line[..line.len() - 1];
        }
        let Some(lay) = &layout else {
            // Before the first point: headers, titles and count lines.
            split_lenient(line, &mut ranges);
            if ranges.is_empty() {
                continue;
            }
            let first_content = !seen_content;
            seen_content = true;
            let field = |k: usize| &line[ranges[k].0..ranges[k].1];
            let bad = (0..ranges.len()).find(|&k| parse_f64(field(k)).is_none());
            match bad {
                Some(k) if first_content && looks_like_word(field(k)) => {
                    let is_header = match columns {
                        Some(Columns::Numbers(sel)) => selected_fails(line, sel),
                        Some(Columns::Names(_)) => true,
                        // `3 rbox 100 D3`: a number, then words: a title, not column names.
                        None => k == 0,
                    };
                    if is_header {
                        header = Some(parse_header(line, line_no));
                        continue;
                    }
                    if columns.is_none() {
                        continue;
                    }
                }
                None if ranges.len() == 1 && count_lines_left > 0 => {
                    let v = parse_f64(field(0)).unwrap_or(-1.0);
                    if v >= 0.0 && v.fract() == 0.0 && v < 1e18 {
                        count_lines_left -= 1;
                        count_line = Some((v as u64, line_no));
                        continue;
                    }
                }
                _ => {}
            }
            let delim = header.as_ref().and_then(|h| h.delim);
            split_row(line, delim, &mut ranges);
            let lay = resolve_layout(
                header.as_ref(),
                columns,
                name,
                line_no,
                ranges.len(),
                &mut notes,
            )?;
            let mut first = if lay.dim == 2 {
                Coords::D2(Vec::new())
            } else {
                Coords::D3(Vec::new())
            };
            push_point(line, &lay, &mut ranges, name, line_no, n, &mut first)?;
            coords = Some(first);
            layout = Some(lay);
            origin.push_line(n, line_no);
            n += 1;
            continue;
        };
        split_row(line, lay.delim, &mut ranges);
        if ranges.is_empty() {
            continue;
        }
        if let Some(c) = &mut coords {
            push_point(line, lay, &mut ranges, name, line_no, n, c)?;
        }
        origin.push_line(n, line_no);
        n += 1;
    }
    if let Some((count, line)) = count_line {
        if count != n as u64 {
            notes.push(format!(
                "{name}:{line}: the count line says {count} points but {n} were read"
            ));
        }
    }
    Ok(PointSet::read(
        name,
        coords.unwrap_or(Coords::D2(Vec::new())),
        origin,
        Vec::new(),
        notes,
    ))
}

/// Parses the selected fields of one split line and appends the point.
#[inline]
fn push_point(
    line: &[u8],
    lay: &Layout,
    ranges: &mut Vec<(usize, usize)>,
    name: &str,
    line_no: u64,
    n: usize,
    coords: &mut Coords,
) -> Result<()> {
    // `1,2,3,` under a three-column header: trailing empty fields name no column.
    while ranges.len() > lay.fields && ranges.last().is_some_and(|&(a, b)| a == b) {
        ranges.pop();
    }
    if ranges.len() != lay.fields {
        let hint = if lay.delim.is_some() && ranges.len() < lay.fields {
            "give every row a value in every column (is a field missing?)"
        } else {
            "give every point the same number of coordinates"
        };
        return Err(at_line(
            name,
            line_no,
            format!(
                "found {}, but {} {}",
                plural(ranges.len(), "value", "values"),
                lay.fields_from,
                if lay.fields_from.starts_with("the header") {
                    plural(lay.fields, "column", "columns")
                } else {
                    lay.fields.to_string()
                }
            ),
            hint,
        ));
    }
    let mut values = [0.0; 3];
    for k in 0..lay.dim {
        let (a, b) = ranges[lay.sel[k]];
        let f = &line[a..b];
        values[k] = match parse_f64(f) {
            Some(v) => v,
            None => return Err(unparsable(f, lay, k, name, line_no)),
        };
    }
    check_finite(name, line_no, n, &values[..lay.dim])?;
    match coords {
        Coords::D2(p) => p.push([values[0], values[1]]),
        Coords::D3(p) => p.push(values),
    }
    Ok(())
}

#[cold]
fn unparsable(f: &[u8], lay: &Layout, k: usize, name: &str, line_no: u64) -> CliError {
    let what = if f.is_empty() {
        format!("empty value in {}", lay.labels[k])
    } else if lay.labels[k].starts_with("column") {
        format!(
            "cannot parse \"{}\" ({}) as a number",
            show(f),
            lay.labels[k]
        )
    } else {
        format!("cannot parse \"{}\" as a number", show(f))
    };
    let hint = if lay.delim == Some(b';') && f.contains(&b',') {
        "decimal commas are not supported: write 1.5, not 1,5"
    } else {
        "fix the line or remove it"
    };
    at_line(name, line_no, what, hint)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{Columns, Loc};

    fn read_str(s: &str) -> Result<PointSet> {
        read(s.as_bytes(), "t.txt")
    }

    fn read_cols(s: &str, cols: &str) -> Result<PointSet> {
        let parts: Vec<&str> = cols.split(',').collect();
        let columns = match parts
            .iter()
            .map(|p| p.parse::<usize>())
            .collect::<std::result::Result<Vec<usize>, _>>()
        {
            Ok(numbers) => Columns::Numbers(numbers.into_iter().map(|n: usize| n - 1).collect()),
            Err(_) => Columns::Names(parts.iter().map(|p| p.to_string()).collect()),
        };
        read_with(s.as_bytes(), "t.csv", Some(&columns))
    }

    fn err(s: &str) -> String {
        read_str(s).unwrap_err().to_string()
    }

    #[test]
    fn header_names_choose_the_columns() {
        // lat before lon: x is still the longitude, and a note says so.
        let s = read_str("lat,lon,elev\n-36.87,174.76,196\n").unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[174.76, -36.87, 196.0]]));
        assert_eq!(s.notes.len(), 1, "{:?}", s.notes);
        assert!(
            s.notes[0].contains(
                "x = \"lon\" (column 2), y = \"lat\" (column 1), z = \"elev\" (column 3)"
            ),
            "{:?}",
            s.notes
        );
        // Extra columns are fine; the note counts them.
        let s = read_str("x,y,z,intensity,return_number\n1,2,3,40,1\n4,5,6,7,2\n").unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]));
        assert!(
            s.notes[0].contains("2 other columns ignored"),
            "{:?}",
            s.notes
        );
        // Plain x,y[,z] headers say nothing.
        assert!(read_str("X,Y\n1,2\n").unwrap().notes.is_empty());
        assert!(read_str("x y z\n1 2 3\n").unwrap().notes.is_empty());
        // Units, quotes, a byte-order mark, case.
        let s = read_str("\u{feff}\"Easting (m)\",\"Northing (m)\",\"Height [m]\"\n10,20,30\n")
            .unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[10.0, 20.0, 30.0]]));
        let s = read_str("id\tNORTHING\tEASTING\n7\t20\t10\n").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[10.0, 20.0]]));
        let s = read_str("name;longitude;latitude\nAkl;174.7;-36.8\n").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[174.7, -36.8]]));
        // x/y wins over lon/lat, and the note says the others are there.
        let s = read_str("lon,lat,x,y\n1,2,3,4\n").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[3.0, 4.0]]));
        assert!(s.notes[0].contains("also has lon/lat"), "{:?}", s.notes);
    }

    #[test]
    fn csv_fields_are_exact_under_a_delimited_header() {
        // A quoted text column holding the delimiter and spaces is one column.
        let s = read_str("id,name,lon,lat\n1,\"Mount Eden, Auckland\",174.76,-36.87\n2,Rangitoto,174.86,-36.79\n").unwrap();
        assert_eq!(
            s.coords,
            Coords::D2(vec![[174.76, -36.87], [174.86, -36.79]])
        );
        // An empty value is named, not shifted into the next column.
        let e = err("x,y,z\n1,2,3\n1,,3\n");
        assert!(
            e.starts_with("t.txt:3: empty value in column 2 \"y\""),
            "{e}"
        );
        // An empty field that is not used is fine.
        let s = read_str("x,y,note\n1,2,\n3,4,ok\n").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[1.0, 2.0], [3.0, 4.0]]));
        // A short row.
        let e = err("x,y,z\n1,2\n");
        assert!(
            e.starts_with("t.txt:2: found 2 values, but the header (line 1) has 3 columns"),
            "{e}"
        );
        // A trailing delimiter names no column.
        let s = read_str("x,y,z,\n1,2,3,\n").unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[1.0, 2.0, 3.0]]));
        // Decimal commas get a hint.
        let e = err("x;y\n1,5;2,5\n");
        assert!(e.contains("decimal commas are not supported"), "{e}");
        let e = err("x,y\n1,abc\n");
        assert!(
            e.contains("cannot parse \"abc\" (column 2 \"y\") as a number"),
            "{e}"
        );
    }

    #[test]
    fn headers_that_cannot_be_matched_are_errors_naming_the_columns() {
        let e = err("r,theta\n1,2\n");
        assert!(
            e.starts_with(
                "t.txt:1: the header names no x y columns (columns seen: \"r\", \"theta\")"
            ),
            "{e}"
        );
        assert!(e.contains("--columns"), "{e}");
        for h in ["row,col", "id,value", "lat1,lon1", "time,height2"] {
            let e = err(&format!("{h}\n1,2\n"));
            assert!(e.contains("names no x y columns"), "{h}: {e}");
        }
        let e = err("lat,elev\n1,2\n");
        assert!(
            e.contains("the header names \"lat\", \"elev\" but not both x and y"),
            "{e}"
        );
        let e = err("lon,longitude,lat\n1,2,3\n");
        assert!(
            e.contains("2 columns that could be x: \"lon\" (1), \"longitude\" (2)"),
            "{e}"
        );
        let e = err("x,y,elevation,height\n1,2,3,4\n");
        assert!(e.contains("could be z"), "{e}");
        // Unnamed-looking headers of the rows' width keep the positional reading.
        for h in [
            "a,b",
            "col1,col2,col3",
            "Unnamed: 0,Unnamed: 1",
            "u v",
            "field1;field2",
        ] {
            let body = if h.starts_with("col") {
                "1,2,3\n"
            } else {
                "1,2\n"
            };
            let s = read_str(&format!("{h}\n{body}")).unwrap_or_else(|e| panic!("{h}: {e}"));
            assert_eq!(s.coords.len(), 1, "{h}");
        }
        // ... but not of another width.
        assert!(read_str("a,b\n1,2,3\n").is_err());
    }

    #[test]
    fn columns_by_number_and_name() {
        let s = read_cols("1 10 20 30\n2 11 21 31\n", "2,3,4").unwrap();
        assert_eq!(
            s.coords,
            Coords::D3(vec![[10.0, 20.0, 30.0], [11.0, 21.0, 31.0]])
        );
        let s = read_cols("id,name,lon,lat,elev\n1,x y,174,-36,196\n", "lon,lat").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[174.0, -36.0]]));
        let s = read_cols("id,name,lon,lat,elev\n1,x y,174,-36,196\n", "LON,Lat,elev").unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[174.0, -36.0, 196.0]]));
        // Numbers choose past a header, and reorder.
        let s = read_cols("a,b,c\n1,2,3\n", "3,1").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[3.0, 1.0]]));
        // A text column in a header-less file is fine when not chosen.
        let s = read_cols("7,Mount,174,-36\n", "3,4").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[174.0, -36.0]]));
        let e = read_cols("1,2\n", "lon,lat").unwrap_err().to_string();
        assert!(
            e.contains("names columns, but the file has no header line"),
            "{e}"
        );
        let e = read_cols("x,y\n1,2\n", "x,elev").unwrap_err().to_string();
        assert!(
            e.contains("--columns names \"elev\", but the header has no such column (columns seen: \"x\", \"y\")"),
            "{e}"
        );
        let e = read_cols("1 2\n", "1,3").unwrap_err().to_string();
        assert!(
            e.contains("--columns asks for column 3, but the first point (line 1) has 2 columns"),
            "{e}"
        );
    }

    #[test]
    fn wide_rows_without_a_header_need_columns() {
        let e = err("1 2 3 4\n");
        assert!(e.contains("found 4 values on the first point line"), "{e}");
        assert!(e.contains("--columns"), "{e}");
        let e = err("1 2 3 4 5 6 7\n");
        assert!(e.contains("found 7 values"), "{e}");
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
/// -p tessera-cli --lib -- --ignored --nocapture read_speed` prints MB/s.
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
