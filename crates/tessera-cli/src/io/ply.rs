//! PLY input: `ascii`, `binary_little_endian` and `binary_big_endian`; every property type
//! (`char uchar short ushort int uint float double` and their `int8 ... float64` names). The
//! `vertex` element gives the points (`x y` and `z` when present; `nx ny nz` normals when all
//! three are present); the `face` element's `vertex_indices` (or `vertex_index`) list gives
//! faces; every other element and property is read past. Errors name the header line, the body
//! line (ascii) or the byte offset (binary).

use super::{Coords, Origin, PointSet};
use crate::error::{CliError, Result};
use std::io::{BufRead, BufReader, ErrorKind, Read};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(s: &str) -> Option<Scalar> {
        Some(match s {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn decode(self, b: &[u8], big: bool) -> f64 {
        macro_rules! num {
            ($t:ty, $n:expr) => {{
                let mut a = [0u8; $n];
                a.copy_from_slice(&b[..$n]);
                (if big {
                    <$t>::from_be_bytes(a)
                } else {
                    <$t>::from_le_bytes(a)
                }) as f64
            }};
        }
        match self {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => num!(i16, 2),
            Scalar::U16 => num!(u16, 2),
            Scalar::I32 => num!(i32, 4),
            Scalar::U32 => num!(u32, 4),
            Scalar::F32 => num!(f32, 4),
            Scalar::F64 => num!(f64, 8),
        }
    }
}

#[derive(Clone, Debug)]
enum Prop {
    Scalar {
        name: String,
        ty: Scalar,
    },
    List {
        name: String,
        count: Scalar,
        item: Scalar,
    },
}

impl Prop {
    fn name(&self) -> &str {
        match self {
            Prop::Scalar { name, .. } | Prop::List { name, .. } => name,
        }
    }
}

#[derive(Clone, Debug)]
struct Element {
    name: String,
    count: u64,
    props: Vec<Prop>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Ascii,
    Binary { big: bool },
}

/// The value source of the body: ascii tokens or binary scalars.
trait Body {
    /// The next scalar, or `None` at the end of the file.
    fn next(&mut self, ty: Scalar) -> Result<Option<f64>>;
    /// A place for messages: `file:line` or `file: byte N`.
    fn place(&self) -> String;
    /// The current line (ascii only).
    fn line(&self) -> Option<u64>;
}

struct Binary<R> {
    reader: R,
    offset: u64,
    big: bool,
    name: String,
}

impl<R: BufRead> Body for Binary<R> {
    fn next(&mut self, ty: Scalar) -> Result<Option<f64>> {
        let mut b = [0u8; 8];
        let n = ty.size();
        match self.reader.read_exact(&mut b[..n]) {
            Ok(()) => {
                self.offset += n as u64;
                Ok(Some(ty.decode(&b, self.big)))
            }
            Err(e) if e.kind() == ErrorKind::UnexpectedEof => Ok(None),
            Err(e) => Err(CliError::io(&self.place(), "cannot read", &e)),
        }
    }
    fn place(&self) -> String {
        format!("{}: byte {}", self.name, self.offset)
    }
    fn line(&self) -> Option<u64> {
        None
    }
}

struct Ascii<R> {
    reader: R,
    buf: Vec<u8>,
    pos: usize,
    line: u64,
    name: String,
}

impl<R: BufRead> Body for Ascii<R> {
    fn next(&mut self, _ty: Scalar) -> Result<Option<f64>> {
        loop {
            while self.pos < self.buf.len() && self.buf[self.pos].is_ascii_whitespace() {
                self.pos += 1;
            }
            if self.pos < self.buf.len() {
                break;
            }
            self.buf.clear();
            self.pos = 0;
            let got = self
                .reader
                .read_until(b'\n', &mut self.buf)
                .map_err(|e| CliError::io(&self.place(), "cannot read", &e))?;
            if got == 0 {
                return Ok(None);
            }
            self.line += 1;
        }
        let start = self.pos;
        while self.pos < self.buf.len() && !self.buf[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        let tok = &self.buf[start..self.pos];
        match std::str::from_utf8(tok)
            .ok()
            .and_then(|s| s.parse::<f64>().ok())
        {
            Some(v) => Ok(Some(v)),
            None => Err(CliError::input(
                self.place(),
                format!(
                    "cannot parse \"{}\" as a number",
                    String::from_utf8_lossy(tok)
                ),
                "fix the line or remove it",
            )),
        }
    }
    fn place(&self) -> String {
        format!("{}:{}", self.name, self.line)
    }
    fn line(&self) -> Option<u64> {
        Some(self.line)
    }
}

fn header_err(name: &str, line: u64, what: String) -> CliError {
    CliError::input(
        format!("{name}:{line}"),
        what,
        "fix the PLY header (see paulbourke.net/dataformats/ply)",
    )
}

/// Reads a PLY file.
///
/// # Errors
/// A malformed header, a truncated binary body (with the byte offset), an unparsable ascii
/// value (with the line), a NaN/infinite coordinate, a face index out of range.
pub fn read(reader: impl Read, name: &str) -> Result<PointSet> {
    let mut reader = BufReader::with_capacity(1 << 16, reader);
    let mut line = Vec::new();
    let mut line_no = 0u64;
    let mut offset = 0u64;
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        line.clear();
        let got = reader
            .read_until(b'\n', &mut line)
            .map_err(|e| CliError::io(name, "cannot read", &e))?;
        if got == 0 {
            if line_no == 0 {
                return Err(CliError::input(
                    name,
                    "the file is empty",
                    "give a PLY file",
                ));
            }
            return Err(header_err(
                name,
                line_no,
                "the header has no end_header line".into(),
            ));
        }
        line_no += 1;
        offset += got as u64;
        let text = String::from_utf8_lossy(&line);
        let words: Vec<&str> = text.split_ascii_whitespace().collect();
        if line_no == 1 {
            if words.first() != Some(&"ply") {
                return Err(header_err(
                    name,
                    1,
                    "not a PLY file: the first line is not \"ply\"".into(),
                ));
            }
            continue;
        }
        match words.as_slice() {
            [] => {}
            ["comment", ..] | ["obj_info", ..] => {}
            ["format", f, _version] => {
                format = Some(match *f {
                    "ascii" => Format::Ascii,
                    "binary_little_endian" => Format::Binary { big: false },
                    "binary_big_endian" => Format::Binary { big: true },
                    other => {
                        return Err(header_err(
                            name,
                            line_no,
                            format!("unknown PLY format \"{other}\""),
                        ))
                    }
                })
            }
            ["element", ename, count] => {
                let count = count.parse::<u64>().map_err(|_| {
                    header_err(name, line_no, format!("bad element count \"{count}\""))
                })?;
                elements.push(Element {
                    name: ename.to_string(),
                    count,
                    props: Vec::new(),
                });
            }
            ["property", "list", ct, it, pname] => {
                let (Some(count), Some(item)) = (Scalar::parse(ct), Scalar::parse(it)) else {
                    return Err(header_err(
                        name,
                        line_no,
                        format!("unknown list property type in \"{}\"", super::quote(&line)),
                    ));
                };
                elements
                    .last_mut()
                    .ok_or_else(|| {
                        header_err(name, line_no, "a property before any element".into())
                    })?
                    .props
                    .push(Prop::List {
                        name: pname.to_string(),
                        count,
                        item,
                    });
            }
            ["property", ty, pname] => {
                let ty = Scalar::parse(ty).ok_or_else(|| {
                    header_err(name, line_no, format!("unknown property type \"{ty}\""))
                })?;
                elements
                    .last_mut()
                    .ok_or_else(|| {
                        header_err(name, line_no, "a property before any element".into())
                    })?
                    .props
                    .push(Prop::Scalar {
                        name: pname.to_string(),
                        ty,
                    });
            }
            ["end_header"] => break,
            _ => {
                return Err(header_err(
                    name,
                    line_no,
                    format!("unexpected header line \"{}\"", super::quote(&line)),
                ))
            }
        }
    }
    let format =
        format.ok_or_else(|| header_err(name, line_no, "the header has no format line".into()))?;
    match format {
        Format::Ascii => {
            let mut body = Ascii {
                reader,
                buf: Vec::new(),
                pos: 0,
                line: line_no,
                name: name.to_string(),
            };
            read_body(&mut body, &elements, name, Origin::Lines(Vec::new()))
        }
        Format::Binary { big } => {
            // Binary vertex records have fixed offsets when the vertex element comes first and
            // has no list property.
            let origin = match elements.first() {
                Some(e)
                    if e.name == "vertex"
                        && e.props.iter().all(|p| matches!(p, Prop::Scalar { .. })) =>
                {
                    let stride = e
                        .props
                        .iter()
                        .map(|p| match p {
                            Prop::Scalar { ty, .. } => ty.size() as u64,
                            Prop::List { .. } => 0,
                        })
                        .sum();
                    Origin::Bytes {
                        start: offset,
                        stride,
                    }
                }
                _ => Origin::Index,
            };
            let mut body = Binary {
                reader,
                offset,
                big,
                name: name.to_string(),
            };
            read_body(&mut body, &elements, name, origin)
        }
    }
}

fn truncated(body: &dyn Body, element: &Element, record: u64) -> CliError {
    let kind = if body.line().is_some() {
        "the PLY file ends early"
    } else {
        "truncated binary PLY"
    };
    CliError::input(
        body.place(),
        format!(
            "{kind}: {} {record} of {} is cut off",
            element.name, element.count
        ),
        "the file is incomplete: export or copy it again",
    )
}

fn read_body(
    body: &mut dyn Body,
    elements: &[Element],
    name: &str,
    mut origin: Origin,
) -> Result<PointSet> {
    let vertex_count = elements
        .iter()
        .find(|e| e.name == "vertex")
        .map_or(0, |e| e.count);
    let mut xyz: Vec<[f64; 3]> = Vec::new();
    let mut has_z = false;
    let mut normals: Vec<[f64; 3]> = Vec::new();
    let mut faces: Vec<Vec<u32>> = Vec::new();
    for element in elements {
        let is_vertex = element.name == "vertex";
        let is_face = element.name == "face";
        let find = |n: &str| element.props.iter().position(|p| p.name() == n);
        let (ix, iy, iz) = (find("x"), find("y"), find("z"));
        let (inx, iny, inz) = (find("nx"), find("ny"), find("nz"));
        let with_normals = inx.is_some() && iny.is_some() && inz.is_some();
        if is_vertex {
            if ix.is_none() || iy.is_none() {
                return Err(CliError::input(
                    name,
                    "the vertex element has no x and y properties",
                    "give the vertices x y (z) properties",
                ));
            }
            has_z = iz.is_some();
            xyz.reserve(element.count.min(1 << 20) as usize);
        }
        let face_list = element.props.iter().position(|p| {
            matches!(p, Prop::List { name, .. } if name == "vertex_indices" || name == "vertex_index")
        });
        // Records without properties hold no bytes: there is nothing to read, however many the
        // header announces (`element face 4000000000` alone must not spin or fill memory).
        if element.props.is_empty() {
            continue;
        }
        let mut values = vec![0.0; element.props.len()];
        for record in 0..element.count {
            let mut line = None;
            let mut face = Vec::new();
            for (k, prop) in element.props.iter().enumerate() {
                match prop {
                    Prop::Scalar { ty, .. } => {
                        values[k] = body
                            .next(*ty)?
                            .ok_or_else(|| truncated(body, element, record))?;
                        // The line of a record is the line of its first value.
                        line = line.or(body.line());
                    }
                    Prop::List { count, item, .. } => {
                        let n = body
                            .next(*count)?
                            .ok_or_else(|| truncated(body, element, record))?;
                        if !(n >= 0.0 && n.fract() == 0.0 && n < 1e9) {
                            return Err(CliError::input(
                                body.place(),
                                format!("bad list length {n} in {} {record}", element.name),
                                "the file is corrupt",
                            ));
                        }
                        for _ in 0..n as u64 {
                            let v = body
                                .next(*item)?
                                .ok_or_else(|| truncated(body, element, record))?;
                            if is_face && Some(k) == face_list {
                                if !(v >= 0.0 && v.fract() == 0.0 && v < vertex_count as f64) {
                                    return Err(CliError::input(
                                        body.place(),
                                        format!(
                                            "face {record} refers to vertex {v}, but the file has {vertex_count} vertices"
                                        ),
                                        "fix the face list",
                                    ));
                                }
                                face.push(v as u32);
                            }
                        }
                    }
                }
            }
            if is_vertex {
                let get = |i: Option<usize>| i.map_or(0.0, |i| values[i]);
                let p = [get(ix), get(iy), get(iz)];
                let index = xyz.len();
                if let Some(bad) = p.iter().find(|c| !c.is_finite()) {
                    let kind = if bad.is_nan() { "a NaN" } else { "an infinite" };
                    let at = match (line, origin.locate(index)) {
                        (Some(l), _) => format!(" at line {l}"),
                        (None, Some(super::Loc::Byte(b))) => format!(" at byte {b}"),
                        _ => String::new(),
                    };
                    return Err(CliError::input(
                        body.place(),
                        format!("point {index}{at} has {kind} coordinate"),
                        "fix or remove that point",
                    ));
                }
                if let Some(l) = line {
                    origin.push_line(index, l);
                }
                xyz.push(p);
                if with_normals {
                    normals.push([get(inx), get(iny), get(inz)]);
                }
            } else if is_face && face_list.is_some() {
                faces.push(face);
            }
        }
    }
    let coords = if has_z {
        Coords::D3(xyz)
    } else {
        Coords::D2(xyz.into_iter().map(|[x, y, _]| [x, y]).collect())
    };
    let mut notes = Vec::new();
    if !normals.is_empty() {
        notes.push(format!(
            "{name}: has vertex normals (nx ny nz); this command does not use them"
        ));
    }
    Ok(PointSet::read(name, coords, origin, faces, notes))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::io::Loc;

    /// A binary PLY with float x y z, a double `quality`, and a face list; used by the CLI
    /// integration tests too (they write the same bytes themselves).
    pub(crate) fn binary_ply(points: &[[f32; 3]], faces: &[[i32; 3]], big: bool) -> Vec<u8> {
        let mut out = format!(
            "ply\nformat binary_{}_endian 1.0\ncomment made by a test\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty double quality\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
            if big { "big" } else { "little" },
            points.len(),
            faces.len()
        )
        .into_bytes();
        for p in points {
            for c in p {
                out.extend(if big {
                    c.to_be_bytes()
                } else {
                    c.to_le_bytes()
                });
            }
            let q = 0.5f64;
            out.extend(if big {
                q.to_be_bytes()
            } else {
                q.to_le_bytes()
            });
        }
        for f in faces {
            out.push(3);
            for i in f {
                out.extend(if big {
                    i.to_be_bytes()
                } else {
                    i.to_le_bytes()
                });
            }
        }
        out
    }

    const PTS: [[f32; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.5, 0.0],
        [0.0, 0.0, -2.25],
    ];

    #[test]
    fn binary_both_endiannesses() {
        for big in [false, true] {
            let bytes = binary_ply(&PTS, &[[0, 2, 1], [0, 1, 3]], big);
            let s = read(&bytes[..], "b.ply").unwrap();
            let want: Vec<[f64; 3]> = PTS.iter().map(|p| p.map(f64::from)).collect();
            assert_eq!(s.coords, Coords::D3(want));
            assert_eq!(s.faces, vec![vec![0, 2, 1], vec![0, 1, 3]]);
            let header_len = bytes.len() - 4 * 20 - 2 * 13;
            assert_eq!(s.origin.locate(1), Some(Loc::Byte(header_len as u64 + 20)));
        }
    }

    // See: the PLY mutation/fuzz runs (FUZZING.md): a huge count on an element without
    // properties made the reader push 4·10⁸ empty faces (out of memory) or spin 4·10⁹ times.
    #[test]
    fn regression_fuzz_empty_elements_with_huge_counts() {
        let s = read(
            "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nelement face 4000000000\nelement foo 4294967295\nend_header\n\0\0\0\0\0\0\0\0"
                .as_bytes(),
            "e.ply",
        )
        .unwrap();
        assert_eq!(s.coords.len(), 1);
        assert!(s.faces.is_empty());
    }

    #[test]
    fn truncated_binary_names_the_byte() {
        let bytes = binary_ply(&PTS, &[[0, 2, 1]], false);
        let header_len = bytes.len() - 4 * 20 - 13;
        let cut = &bytes[..header_len + 2 * 20 + 7];
        let e = read(cut, "b.ply").unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "b.ply: byte {}: truncated binary PLY: vertex 2 of 4 is cut off — the file is incomplete: export or copy it again",
                header_len + 2 * 20 + 4
            )
        );
        let cut = &bytes[..bytes.len() - 1];
        let e = read(cut, "b.ply").unwrap_err();
        assert!(e.to_string().contains("face 0 of 1 is cut off"), "{e}");
    }

    #[test]
    fn ascii_with_other_elements_and_types() {
        let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty uchar y\nproperty float nx\nproperty float ny\nproperty float nz\nelement edge 1\nproperty int a\nproperty int b\nelement face 1\nproperty list uchar uint vertex_index\nend_header\n1 2 0 0 1\n3 4 0 0 1\n\n5 6 0 0 1\n0 1\n3 0 1 2\n";
        let s = read(text.as_bytes(), "a.ply").unwrap();
        assert_eq!(
            s.coords,
            Coords::D2(vec![[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]])
        );
        assert_eq!(s.faces, vec![vec![0, 1, 2]]);
        assert_eq!(s.notes.len(), 1);
        assert_eq!(s.origin.locate(0), Some(Loc::Line(15)));
        assert_eq!(s.origin.locate(2), Some(Loc::Line(18)));
    }

    #[test]
    fn errors() {
        let e = read(&b""[..], "e.ply").unwrap_err();
        assert_eq!(e.to_string(), "e.ply: the file is empty — give a PLY file");
        let e = read(&b"plx\n"[..], "e.ply").unwrap_err();
        assert!(e.to_string().starts_with("e.ply:1: not a PLY file"), "{e}");
        let e = read(
            &b"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"[..],
            "e.ply",
        )
        .unwrap_err();
        assert!(
            e.to_string().starts_with("e.ply:4: unknown property type"),
            "{e}"
        );
        let head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
        let e = read(format!("{head}0 0\n1 nan\n").as_bytes(), "e.ply").unwrap_err();
        assert!(
            e.to_string()
                .contains("point 1 at line 10 has a NaN coordinate"),
            "{e}"
        );
        let e = read(format!("{head}0 0\n1 x\n").as_bytes(), "e.ply").unwrap_err();
        assert!(
            e.to_string().starts_with("e.ply:10: cannot parse \"x\""),
            "{e}"
        );
        let e = read(format!("{head}0 0\n1 1\n3 0 1 2\n").as_bytes(), "e.ply").unwrap_err();
        assert!(
            e.to_string()
                .contains("face 0 refers to vertex 2, but the file has 2 vertices"),
            "{e}"
        );
        let e = read(format!("{head}0 0\n").as_bytes(), "e.ply").unwrap_err();
        assert!(e.to_string().contains("the PLY file ends early"), "{e}");
    }
}
