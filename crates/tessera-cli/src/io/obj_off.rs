//! Wavefront OBJ and OFF input.
//!
//! * OBJ: `v x y z [w]` vertices (w ignored), `f` faces whose corners are `i`, `i/t`, `i//n` or
//!   `i/t/n` with 1-based or negative (relative) indices; every other statement (`vt`, `vn`, `g`,
//!   `usemtl`, `l`, ...) is skipped. `#` starts a comment.
//! * OFF: a header keyword ending in `OFF` (`OFF`, `COFF`, `NOFF`, `CNOFF`, `STOFF`; the counts
//!   may follow on the same line), then `vertices faces edges`, then one vertex per line (the
//!   first three numbers; colours or normals after them are ignored), then faces `k i1 .. ik`
//!   (a colour after the indices is ignored). `#` starts a comment.

use super::{at_line, check_finite, Coords, Origin, PointSet};
use crate::error::{CliError, Result};
use std::io::{BufRead, BufReader, Read};

/// Content lines: comments stripped, blank lines skipped, numbered from 1.
struct Lines<R> {
    reader: R,
    buf: Vec<u8>,
    line: u64,
    name: String,
}

impl<R: BufRead> Lines<R> {
    fn next(&mut self) -> Result<Option<String>> {
        loop {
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
            let text = String::from_utf8_lossy(&self.buf);
            let content = text.split('#').next().unwrap_or("").trim();
            if !content.is_empty() {
                return Ok(Some(content.to_string()));
            }
        }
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

fn number(name: &str, line: u64, tok: &str) -> Result<f64> {
    tok.parse::<f64>().map_err(|_| {
        at_line(
            name,
            line,
            format!("cannot parse \"{tok}\" as a number"),
            "fix the line or remove it",
        )
    })
}

/// Parses x y z from the first three fields (the caller has checked there are enough), checks
/// they are finite and records the vertex with its line.
fn push_vertex(
    name: &str,
    line: u64,
    vals: &[&str],
    points: &mut Vec<[f64; 3]>,
    origin: &mut Origin,
) -> Result<()> {
    let mut p = [0.0; 3];
    for (c, tok) in p.iter_mut().zip(vals) {
        *c = number(name, line, tok)?;
    }
    check_finite(name, line, points.len(), &p)?;
    origin.push_line(points.len(), line);
    points.push(p);
    Ok(())
}

fn integer(name: &str, line: u64, tok: &str, what: &str) -> Result<i64> {
    tok.parse::<i64>().map_err(|_| {
        at_line(
            name,
            line,
            format!("cannot parse \"{tok}\" as {what}"),
            "fix the line",
        )
    })
}

/// Reads a Wavefront OBJ file.
///
/// # Errors
/// Names the line of an unparsable number, a vertex with too few coordinates, a NaN/infinite
/// coordinate, or a face index that is zero or out of range.
pub fn read_obj(reader: impl Read, name: &str) -> Result<PointSet> {
    let mut lines = lines(reader, name);
    let mut points: Vec<[f64; 3]> = Vec::new();
    let mut origin = Origin::Lines(Vec::new());
    let mut faces: Vec<Vec<u32>> = Vec::new();
    // Positive indices may refer to vertices defined later: check them at the end.
    let mut max_index: Option<(i64, u64)> = None;
    while let Some(content) = lines.next()? {
        let line = lines.line;
        let mut toks = content.split_ascii_whitespace();
        match toks.next() {
            Some("v") => {
                let vals: Vec<&str> = toks.collect();
                if !(3..=4).contains(&vals.len()) {
                    return Err(at_line(
                        name,
                        line,
                        format!("a vertex needs x y z, found {} values", vals.len()),
                        "write vertices as `v x y z`",
                    ));
                }
                push_vertex(name, line, &vals, &mut points, &mut origin)?;
            }
            Some("f") => {
                let mut face = Vec::new();
                for corner in toks {
                    let first = corner.split('/').next().unwrap_or("");
                    let i = integer(name, line, first, "a vertex index")?;
                    let resolved = if i > 0 {
                        if max_index.is_none_or(|(m, _)| i > m) {
                            max_index = Some((i, line));
                        }
                        i - 1
                    } else if i < 0 && -i <= points.len() as i64 {
                        points.len() as i64 + i
                    } else {
                        return Err(at_line(
                            name,
                            line,
                            format!(
                                "face index {i} does not name a vertex ({} defined so far)",
                                points.len()
                            ),
                            "OBJ indices start at 1; negative ones count back from the last vertex",
                        ));
                    };
                    face.push(u32::try_from(resolved).map_err(|_| {
                        at_line(name, line, format!("face index {i} is too large"), "")
                    })?);
                }
                if face.len() < 3 {
                    return Err(at_line(
                        name,
                        line,
                        format!("a face needs at least 3 corners, found {}", face.len()),
                        "fix the face",
                    ));
                }
                faces.push(face);
            }
            _ => {}
        }
    }
    if let Some((m, line)) = max_index {
        if m > points.len() as i64 {
            return Err(at_line(
                name,
                line,
                format!(
                    "face index {m} is past the last vertex ({} in the file)",
                    points.len()
                ),
                "fix the face list",
            ));
        }
    }
    Ok(PointSet::read(
        name,
        Coords::D3(points),
        origin,
        faces,
        Vec::new(),
    ))
}

/// Reads an OFF file.
///
/// # Errors
/// A missing or malformed header, too few vertex or face lines, an unparsable number, a
/// NaN/infinite coordinate, a face index out of range — each with its line.
pub fn read_off(reader: impl Read, name: &str) -> Result<PointSet> {
    let mut lines = lines(reader, name);
    let Some(first) = lines.next()? else {
        return Err(CliError::input(
            name,
            "the file is empty",
            "give an OFF file",
        ));
    };
    let mut toks: Vec<String> = first.split_ascii_whitespace().map(String::from).collect();
    let keyword = toks.first().cloned().unwrap_or_default();
    if !keyword.ends_with("OFF") || keyword.starts_with('4') || keyword.contains('n') {
        return Err(at_line(
            name,
            lines.line,
            format!("not an OFF file: the header is \"{keyword}\""),
            "the first line must be OFF (or COFF, NOFF, STOFF)",
        ));
    }
    toks.remove(0);
    if toks.is_empty() {
        let Some(counts) = lines.next()? else {
            return Err(at_line(
                name,
                lines.line,
                "the OFF file has no counts line".into(),
                "add `vertices faces edges`",
            ));
        };
        toks = counts.split_ascii_whitespace().map(String::from).collect();
    }
    let counts_line = lines.line;
    if toks.len() < 2 {
        return Err(at_line(
            name,
            counts_line,
            "expected `vertices faces edges`".into(),
            "fix the counts line",
        ));
    }
    let nv = integer(name, counts_line, &toks[0], "a vertex count")?;
    let nf = integer(name, counts_line, &toks[1], "a face count")?;
    if nv < 0 || nf < 0 || nv > u32::MAX as i64 {
        return Err(at_line(
            name,
            counts_line,
            format!("bad counts {nv} {nf}"),
            "fix the counts line",
        ));
    }
    let mut points: Vec<[f64; 3]> = Vec::with_capacity(nv.min(1 << 20) as usize);
    let mut origin = Origin::Lines(Vec::new());
    for k in 0..nv {
        let Some(content) = lines.next()? else {
            return Err(at_line(
                name,
                lines.line,
                format!("the OFF file ends after {k} of {nv} vertices"),
                "the file is incomplete",
            ));
        };
        let line = lines.line;
        let vals: Vec<&str> = content.split_ascii_whitespace().collect();
        if vals.len() < 3 {
            return Err(at_line(
                name,
                line,
                format!("a vertex needs x y z, found {} values", vals.len()),
                "write vertices as `x y z`",
            ));
        }
        push_vertex(name, line, &vals, &mut points, &mut origin)?;
    }
    let mut faces = Vec::with_capacity(nf.min(1 << 20) as usize);
    for k in 0..nf {
        let Some(content) = lines.next()? else {
            return Err(at_line(
                name,
                lines.line,
                format!("the OFF file ends after {k} of {nf} faces"),
                "the file is incomplete",
            ));
        };
        let line = lines.line;
        let vals: Vec<&str> = content.split_ascii_whitespace().collect();
        let n = integer(
            name,
            line,
            vals.first().copied().unwrap_or(""),
            "a corner count",
        )?;
        if n < 3 || vals.len() < 1 + n as usize {
            return Err(at_line(
                name,
                line,
                format!(
                    "a face needs a corner count >= 3 and that many indices, found \"{}\"",
                    super::quote(content.as_bytes())
                ),
                "write faces as `k i1 .. ik`",
            ));
        }
        let mut face = Vec::with_capacity(n as usize);
        for tok in &vals[1..=n as usize] {
            let i = integer(name, line, tok, "a vertex index")?;
            if i < 0 || i >= nv {
                return Err(at_line(
                    name,
                    line,
                    format!("face index {i} is out of range (the file has {nv} vertices)"),
                    "OFF indices start at 0",
                ));
            }
            face.push(i as u32);
        }
        faces.push(face);
    }
    Ok(PointSet::read(
        name,
        Coords::D3(points),
        origin,
        faces,
        Vec::new(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::Loc;

    #[test]
    fn obj_vertices_and_face_forms() {
        let s = read_obj(
            "# cube corner\nv 0 0 0\nv 1 0 0 1\nvt 0 0\nvn 0 0 1\nv 0 1 0\ng g1\nf 1 2 3\nf 1/1 2/1 3/1\nf 1//1 -2//1 -1//1\nf 1/1/1 2/1/1 3/1/1 4/1/1\nv 0 0 1\n".as_bytes(),
            "t.obj",
        )
        .unwrap();
        assert_eq!(s.coords.len(), 4);
        assert_eq!(s.faces[2], vec![0, 1, 2]);
        assert_eq!(s.faces[3], vec![0, 1, 2, 3]);
        assert_eq!(s.origin.locate(2), Some(Loc::Line(6)));
        assert_eq!(s.origin.locate(3), Some(Loc::Line(12)));
    }

    #[test]
    fn obj_errors() {
        let e = read_obj("v 0 0\n".as_bytes(), "t.obj").unwrap_err();
        assert!(
            e.to_string().starts_with("t.obj:1: a vertex needs x y z"),
            "{e}"
        );
        let e = read_obj("v 0 0 0\nv 1 1 x\n".as_bytes(), "t.obj").unwrap_err();
        assert!(
            e.to_string().starts_with("t.obj:2: cannot parse \"x\""),
            "{e}"
        );
        let e = read_obj("v 0 0 0\nf 0 1 1\n".as_bytes(), "t.obj").unwrap_err();
        assert!(e.to_string().contains("face index 0 does not name"), "{e}");
        let e = read_obj("v 0 0 0\nf 1 1 9\n".as_bytes(), "t.obj").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("t.obj:2: face index 9 is past the last vertex"),
            "{e}"
        );
        let e = read_obj("v 0 inf 0\n".as_bytes(), "t.obj").unwrap_err();
        assert!(
            e.to_string().contains("point 0 at line 1 has an infinite"),
            "{e}"
        );
    }

    #[test]
    fn off_variants() {
        let s = read_off(
            "OFF\n# c\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3 255 0 0\n".as_bytes(),
            "t.off",
        )
        .unwrap();
        assert_eq!(s.coords.len(), 4);
        assert_eq!(s.faces, vec![vec![0, 2, 1], vec![0, 1, 3]]);
        let s = read_off(
            "COFF 2 0 0\n0 0 0 1 1 1 1\n1 2 3 0 0 0 1\n".as_bytes(),
            "t.off",
        )
        .unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]]));
        assert_eq!(s.origin.locate(1), Some(Loc::Line(3)));
    }

    #[test]
    fn off_errors() {
        let e = read_off("".as_bytes(), "t.off").unwrap_err();
        assert_eq!(e.to_string(), "t.off: the file is empty — give an OFF file");
        let e = read_off("PLY\n".as_bytes(), "t.off").unwrap_err();
        assert!(e.to_string().contains("not an OFF file"), "{e}");
        let e = read_off("OFF\n3 0 0\n0 0 0\n".as_bytes(), "t.off").unwrap_err();
        assert!(e.to_string().contains("ends after 1 of 3 vertices"), "{e}");
        let e = read_off(
            "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n".as_bytes(),
            "t.off",
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("t.off:6: face index 3 is out of range"),
            "{e}"
        );
    }
}
