//! PCL point cloud data (`.pcd`, format versions .5 to 0.7): `DATA ascii`, `binary` and
//! `binary_compressed` (LZF).
//!
//! * The header: `#` comments, then `VERSION`, `FIELDS`, `SIZE`, `TYPE` (`F` float, `I`
//!   signed, `U` unsigned; sizes 1, 2, 4, 8), `COUNT` (1 each when absent), `WIDTH`, `HEIGHT`,
//!   `VIEWPOINT`, `POINTS` (WIDTH × HEIGHT when absent) and `DATA`, one per line.
//! * x, y (and z when present) are read wherever they are among the FIELDS; the other fields
//!   (normals, rgb, intensity, ...) are read past. Values have the precision of their field:
//!   the text of a `F` field of `SIZE 4` is read as a 32-bit float (as PCL reads it), so an
//!   ascii cloud and its binary twin give the same points.
//! * `binary` records are little-endian and packed (as PCL writes them on every machine it
//!   runs on); `binary_compressed` is a 4-byte compressed size, a 4-byte uncompressed size and
//!   LZF data holding the fields one after the other (all x, then all y, ...).
//! * PCL marks "no measurement" with NaN coordinates (organised clouds, `is_dense` false):
//!   such points are skipped and a note says how many. An infinite coordinate is an error.
//! * The VIEWPOINT (the sensor pose) is not applied, as PCL's own readers do not apply it; a
//!   note says so when it is not the identity.

use super::{Coords, Origin, PointSet};
use crate::error::{CliError, Result};
use std::io::{BufRead, BufReader, Read};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    F,
    I,
    U,
}

#[derive(Clone, Debug)]
struct Field {
    name: String,
    size: usize,
    kind: Kind,
    count: usize,
}

impl Field {
    fn bytes(&self) -> usize {
        self.size * self.count
    }

    /// The first element of this field in `b` (little-endian).
    fn decode(&self, b: &[u8]) -> f64 {
        let mut a = [0u8; 8];
        a[..self.size].copy_from_slice(&b[..self.size]);
        match (self.kind, self.size) {
            (Kind::F, 4) => f32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            (Kind::F, _) => f64::from_le_bytes(a),
            (Kind::I, 1) => a[0] as i8 as f64,
            (Kind::I, 2) => i16::from_le_bytes([a[0], a[1]]) as f64,
            (Kind::I, 4) => i32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            (Kind::I, _) => i64::from_le_bytes(a) as f64,
            (Kind::U, 1) => a[0] as f64,
            (Kind::U, 2) => u16::from_le_bytes([a[0], a[1]]) as f64,
            (Kind::U, 4) => u32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            (Kind::U, _) => u64::from_le_bytes(a) as f64,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Data {
    Ascii,
    Binary,
    Compressed,
}

fn header_err(name: &str, line: u64, what: String) -> CliError {
    CliError::input(
        format!("{name}:{line}"),
        what,
        "fix the PCD header (see pointclouds.org: the PCD file format)",
    )
}

/// Decompresses LZF (liblzf's format, as PCL writes it) into exactly `out_len` bytes.
///
/// # Errors
/// A description of the first inconsistency: a run past the input, a back-reference before
/// the start, more or fewer bytes than `out_len`.
pub fn lzf_decompress(input: &[u8], out_len: usize) -> std::result::Result<Vec<u8>, String> {
    let mut out: Vec<u8> = Vec::with_capacity(out_len.min(1 << 26));
    let mut i = 0;
    while i < input.len() {
        let ctrl = input[i] as usize;
        i += 1;
        if ctrl < 32 {
            let len = ctrl + 1;
            let Some(lit) = input.get(i..i + len) else {
                return Err(format!(
                    "a literal run of {len} bytes passes the end of the data"
                ));
            };
            if out.len() + len > out_len {
                return Err(format!(
                    "the data decompresses to more than {out_len} bytes"
                ));
            }
            out.extend_from_slice(lit);
            i += len;
        } else {
            let mut len = ctrl >> 5;
            if len == 7 {
                len += *input
                    .get(i)
                    .ok_or("the data ends inside a back-reference")?
                    as usize;
                i += 1;
            }
            len += 2;
            let low = *input
                .get(i)
                .ok_or("the data ends inside a back-reference")? as usize;
            i += 1;
            let back = ((ctrl & 0x1f) << 8) + low + 1;
            if back > out.len() {
                return Err(format!(
                    "a back-reference {back} bytes back, with {} bytes written",
                    out.len()
                ));
            }
            if out.len() + len > out_len {
                return Err(format!(
                    "the data decompresses to more than {out_len} bytes"
                ));
            }
            let start = out.len() - back;
            // The source may overlap what is being written (runs): copy byte by byte.
            for k in 0..len {
                let b = out[start + k];
                out.push(b);
            }
        }
    }
    if out.len() != out_len {
        return Err(format!(
            "the data decompresses to {} bytes, the header says {out_len}",
            out.len()
        ));
    }
    Ok(out)
}

/// Reads a PCD file.
///
/// # Errors
/// A malformed header (with its line), x or y missing among the FIELDS, an ascii line of the
/// wrong length or with an unparsable value (with its line), a truncated binary body (with the
/// byte offset), corrupt compressed data, an infinite coordinate.
pub fn read(reader: impl Read, name: &str) -> Result<PointSet> {
    let mut reader = BufReader::with_capacity(1 << 16, reader);
    let mut buf = Vec::new();
    let mut line_no = 0u64;
    let mut offset = 0u64;
    let mut fields: Vec<String> = Vec::new();
    let mut sizes: Vec<usize> = Vec::new();
    let mut kinds: Vec<Kind> = Vec::new();
    let mut counts: Option<Vec<usize>> = None;
    let mut width: Option<u64> = None;
    let mut height: Option<u64> = None;
    let mut points: Option<u64> = None;
    let mut viewpoint: Option<Vec<f64>> = None;
    let data = loop {
        buf.clear();
        let got = reader
            .read_until(b'\n', &mut buf)
            .map_err(|e| CliError::io(name, "cannot read", &e))?;
        if got == 0 {
            return Err(if line_no == 0 {
                CliError::input(name, "the file is empty", "give a PCD file")
            } else {
                header_err(name, line_no, "the header has no DATA line".into())
            });
        }
        line_no += 1;
        offset += got as u64;
        let text = String::from_utf8_lossy(&buf);
        let content = text.split('#').next().unwrap_or("").trim();
        let words: Vec<&str> = content.split_ascii_whitespace().collect();
        let Some((&key, rest)) = words.split_first() else {
            continue;
        };
        let key = key.to_ascii_uppercase();
        let bad = |what: &str| {
            header_err(
                name,
                line_no,
                format!("{key}: {what} in \"{}\"", super::quote(content.as_bytes())),
            )
        };
        let numbers = |what: &str| -> Result<Vec<u64>> {
            rest.iter()
                .map(|w| w.parse::<u64>().map_err(|_| bad(what)))
                .collect()
        };
        let one = |what: &str| -> Result<u64> {
            match numbers(what)?.as_slice() {
                [v] => Ok(*v),
                _ => Err(bad(what)),
            }
        };
        match key.as_str() {
            "VERSION" => {}
            "FIELDS" => fields = rest.iter().map(|s| s.to_string()).collect(),
            "SIZE" => {
                sizes = numbers("sizes must be 1, 2, 4 or 8")?
                    .into_iter()
                    .map(|v| match v {
                        1 | 2 | 4 | 8 => Ok(v as usize),
                        _ => Err(bad("sizes must be 1, 2, 4 or 8")),
                    })
                    .collect::<Result<_>>()?
            }
            "TYPE" => {
                kinds = rest
                    .iter()
                    .map(|t| match *t {
                        "F" | "f" => Ok(Kind::F),
                        "I" | "i" => Ok(Kind::I),
                        "U" | "u" => Ok(Kind::U),
                        _ => Err(bad("types must be F, I or U")),
                    })
                    .collect::<Result<_>>()?
            }
            "COUNT" => {
                let c = numbers("counts must be whole numbers from 1")?;
                if c.iter().any(|&v| v == 0 || v > 1 << 16) {
                    return Err(bad("counts must be whole numbers from 1"));
                }
                counts = Some(c.into_iter().map(|v| v as usize).collect());
            }
            "WIDTH" => width = Some(one("a whole number")?),
            "HEIGHT" => height = Some(one("a whole number")?),
            "POINTS" => points = Some(one("a whole number")?),
            "VIEWPOINT" => {
                let v: Option<Vec<f64>> = rest.iter().map(|w| w.parse().ok()).collect();
                match v {
                    Some(v) if v.len() == 7 => viewpoint = Some(v),
                    _ => return Err(bad("seven numbers (tx ty tz qw qx qy qz)")),
                }
            }
            "DATA" => {
                break match rest.first().map(|s| s.to_ascii_lowercase()).as_deref() {
                    Some("ascii") => Data::Ascii,
                    Some("binary") => Data::Binary,
                    Some("binary_compressed") => Data::Compressed,
                    _ => return Err(bad("ascii, binary or binary_compressed")),
                };
            }
            _ => {
                return Err(header_err(
                    name,
                    line_no,
                    format!(
                        "unknown header line \"{}\"",
                        super::quote(content.as_bytes())
                    ),
                ))
            }
        }
    };
    let n_fields = fields.len();
    let counts = counts.unwrap_or_else(|| vec![1; n_fields]);
    if n_fields == 0
        || sizes.len() != n_fields
        || kinds.len() != n_fields
        || counts.len() != n_fields
    {
        return Err(header_err(
            name,
            line_no,
            format!(
                "FIELDS, SIZE, TYPE and COUNT must list one entry per field (found {}, {}, {}, {})",
                n_fields,
                sizes.len(),
                kinds.len(),
                counts.len()
            ),
        ));
    }
    let fields: Vec<Field> = (0..n_fields)
        .map(|k| Field {
            name: fields[k].clone(),
            size: sizes[k],
            kind: kinds[k],
            count: counts[k],
        })
        .collect();
    if let Some(f) = fields.iter().find(|f| f.kind == Kind::F && f.size < 4) {
        return Err(header_err(
            name,
            line_no,
            format!(
                "field \"{}\" is a float of {} bytes (floats have 4 or 8)",
                f.name, f.size
            ),
        ));
    }
    let rec: usize = fields.iter().map(Field::bytes).sum();
    if rec > 1 << 20 {
        return Err(header_err(
            name,
            line_no,
            format!("a point record of {rec} bytes (more than 1 MiB): the header is corrupt"),
        ));
    }
    let find = |n: &str| fields.iter().position(|f| f.name == n);
    let (Some(ix), Some(iy)) = (find("x"), find("y")) else {
        return Err(CliError::input(
            name,
            format!(
                "the PCD fields have no x and y (fields seen: {})",
                fields
                    .iter()
                    .map(|f| f.name.as_str())
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
            "give a cloud with x y (z) fields",
        ));
    };
    let iz = find("z");
    let n = match (points, width, height) {
        (Some(p), _, _) => p,
        (None, Some(w), h) => w.saturating_mul(h.unwrap_or(1)),
        (None, None, _) => {
            return Err(header_err(
                name,
                line_no,
                "the header has neither POINTS nor WIDTH".into(),
            ))
        }
    };
    if n > u32::MAX as u64 {
        return Err(header_err(
            name,
            line_no,
            format!("POINTS {n} is more than 2³² − 1"),
        ));
    }
    let mut notes = Vec::new();
    if let Some(v) = viewpoint {
        if v != [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0] {
            notes.push(format!(
                "{name}: the VIEWPOINT (sensor pose) is not applied: points are read as stored"
            ));
        }
    }
    let mut cloud = Cloud {
        name,
        xyz: Vec::with_capacity(n.min(1 << 20) as usize),
        has_z: iz.is_some(),
        skipped: 0,
        origin: Origin::Lines(Vec::new()),
    };
    let roles = [Some(ix), Some(iy), iz];
    match data {
        Data::Ascii => read_ascii(&mut reader, &fields, roles, n, line_no, &mut cloud)?,
        Data::Binary => read_binary(&mut reader, &fields, roles, n, offset, &mut cloud)?,
        Data::Compressed => read_compressed(&mut reader, &fields, roles, n, offset, &mut cloud)?,
    }
    if cloud.skipped > 0 {
        notes.push(format!(
            "{name}: {} of {n} points have NaN coordinates (PCL's mark for no measurement) and were skipped",
            cloud.skipped
        ));
    }
    let coords = if cloud.has_z {
        Coords::D3(cloud.xyz)
    } else {
        Coords::D2(cloud.xyz.into_iter().map(|[x, y, _]| [x, y]).collect())
    };
    Ok(PointSet::read(
        name,
        coords,
        cloud.origin,
        Vec::new(),
        notes,
    ))
}

/// The points being read.
struct Cloud<'a> {
    name: &'a str,
    xyz: Vec<[f64; 3]>,
    has_z: bool,
    skipped: u64,
    origin: Origin,
}

impl Cloud<'_> {
    /// Adds record `record` (found at `place`), skipping NaN points.
    fn push(
        &mut self,
        p: [f64; 3],
        record: u64,
        at: u64,
        place: impl Fn() -> String,
    ) -> Result<()> {
        if p.iter().any(|c| c.is_nan()) {
            self.skipped += 1;
            return Ok(());
        }
        if p.iter().any(|c| c.is_infinite()) {
            return Err(CliError::input(
                place(),
                format!(
                    "point {} (record {record}) has an infinite coordinate",
                    self.xyz.len()
                ),
                "fix or remove that point",
            ));
        }
        self.origin.push_line(self.xyz.len(), at);
        self.xyz.push(p);
        Ok(())
    }
}

/// Element offsets of the fields inside one packed record.
fn offsets(fields: &[Field]) -> Vec<usize> {
    let mut at = 0;
    fields
        .iter()
        .map(|f| {
            let o = at;
            at += f.bytes();
            o
        })
        .collect()
}

fn read_ascii(
    reader: &mut impl BufRead,
    fields: &[Field],
    roles: [Option<usize>; 3],
    n: u64,
    mut line_no: u64,
    cloud: &mut Cloud,
) -> Result<()> {
    let name = cloud.name;
    // Token index of the first element of each field on a line.
    let starts: Vec<usize> = {
        let mut at = 0;
        fields
            .iter()
            .map(|f| {
                let s = at;
                at += f.count;
                s
            })
            .collect()
    };
    let per_line: usize = fields.iter().map(|f| f.count).sum();
    let mut buf = Vec::new();
    let mut record = 0u64;
    loop {
        buf.clear();
        let got = reader
            .read_until(b'\n', &mut buf)
            .map_err(|e| CliError::io(&format!("{name}:{}", line_no + 1), "cannot read", &e))?;
        if got == 0 {
            break;
        }
        line_no += 1;
        let text = String::from_utf8_lossy(&buf);
        let toks: Vec<&str> = text.split_ascii_whitespace().collect();
        if toks.is_empty() {
            continue;
        }
        if record == n {
            return Err(CliError::input(
                format!("{name}:{line_no}"),
                format!("more point lines than POINTS {n}"),
                "fix POINTS in the header or remove the extra lines",
            ));
        }
        if toks.len() != per_line {
            return Err(CliError::input(
                format!("{name}:{line_no}"),
                format!(
                    "found {} values, but the FIELDS/COUNT header gives {per_line} per point",
                    toks.len()
                ),
                "give every point line one value per field element",
            ));
        }
        let mut p = [0.0; 3];
        for (c, role) in p.iter_mut().zip(roles) {
            let Some(f) = role else { continue };
            let tok = toks[starts[f]];
            // A 4-byte float field holds floats: read the text as PCL does (strtof), so that
            // an ascii cloud and its binary twin give the same points.
            let parsed = if fields[f].kind == Kind::F && fields[f].size == 4 {
                tok.parse::<f32>().map(f64::from)
            } else {
                tok.parse::<f64>()
            };
            *c = parsed.map_err(|_| {
                CliError::input(
                    format!("{name}:{line_no}"),
                    format!("cannot parse \"{tok}\" ({}) as a number", fields[f].name),
                    "fix the line or remove it",
                )
            })?;
        }
        cloud.push(p, record, line_no, || format!("{name}:{line_no}"))?;
        record += 1;
    }
    if record < n {
        return Err(CliError::input(
            format!("{name}:{line_no}"),
            format!("the PCD file ends after {record} of {n} points"),
            "the file is incomplete, or POINTS is wrong",
        ));
    }
    Ok(())
}

fn read_binary(
    reader: &mut impl Read,
    fields: &[Field],
    roles: [Option<usize>; 3],
    n: u64,
    start: u64,
    cloud: &mut Cloud,
) -> Result<()> {
    let name = cloud.name;
    let offs = offsets(fields);
    let rec: usize = fields.iter().map(Field::bytes).sum();
    cloud.origin = Origin::Records {
        runs: Vec::new(),
        bytes: Some((start, rec as u64)),
    };
    let mut record_buf = vec![0u8; rec];
    for record in 0..n {
        let at = start + record * rec as u64;
        if let Err(e) = reader.read_exact(&mut record_buf) {
            return Err(if e.kind() == std::io::ErrorKind::UnexpectedEof {
                CliError::input(
                    format!("{name}: byte {at}"),
                    format!("truncated binary PCD: point {record} of {n} is cut off"),
                    "the file is incomplete: export or copy it again",
                )
            } else {
                CliError::io(&format!("{name}: byte {at}"), "cannot read", &e)
            });
        }
        let mut p = [0.0; 3];
        for (c, role) in p.iter_mut().zip(roles) {
            if let Some(f) = role {
                *c = fields[f].decode(&record_buf[offs[f]..]);
            }
        }
        cloud.push(p, record, record, || format!("{name}: byte {at}"))?;
    }
    Ok(())
}

fn read_compressed(
    reader: &mut impl Read,
    fields: &[Field],
    roles: [Option<usize>; 3],
    n: u64,
    start: u64,
    cloud: &mut Cloud,
) -> Result<()> {
    let name = cloud.name;
    let place = format!("{name}: byte {start}");
    let mut sizes = [0u8; 8];
    reader.read_exact(&mut sizes).map_err(|_| {
        CliError::input(
            place.clone(),
            "truncated binary_compressed PCD: the compressed sizes are missing",
            "the file is incomplete: export or copy it again",
        )
    })?;
    let packed = u32::from_le_bytes([sizes[0], sizes[1], sizes[2], sizes[3]]) as usize;
    let unpacked = u32::from_le_bytes([sizes[4], sizes[5], sizes[6], sizes[7]]) as usize;
    let rec: usize = fields.iter().map(Field::bytes).sum();
    if unpacked as u64 != n * rec as u64 {
        return Err(CliError::input(
            place,
            format!(
                "binary_compressed PCD: the data unpacks to {unpacked} bytes, but {n} points of {rec} bytes need {}",
                n * rec as u64
            ),
            "the file is corrupt",
        ));
    }
    let mut data = Vec::with_capacity(packed.min(1 << 26));
    reader
        .take(packed as u64)
        .read_to_end(&mut data)
        .map_err(|e| CliError::io(&place, "cannot read", &e))?;
    if data.len() < packed {
        return Err(CliError::input(
            format!("{name}: byte {}", start + 8 + data.len() as u64),
            format!(
                "truncated binary_compressed PCD: {} of {packed} compressed bytes",
                data.len()
            ),
            "the file is incomplete: export or copy it again",
        ));
    }
    let raw = lzf_decompress(&data, unpacked).map_err(|why| {
        CliError::input(
            format!("{name}: byte {}", start + 8),
            format!("corrupt binary_compressed PCD data: {why}"),
            "the file is corrupt: export or copy it again",
        )
    })?;
    cloud.origin = Origin::Records {
        runs: Vec::new(),
        bytes: None,
    };
    // Field f's elements for every point lie together, after those of the fields before it.
    let mut base = Vec::with_capacity(fields.len());
    let mut at = 0usize;
    for f in fields {
        base.push(at);
        at += f.bytes() * n as usize;
    }
    for record in 0..n {
        let mut p = [0.0; 3];
        for (c, role) in p.iter_mut().zip(roles) {
            if let Some(f) = role {
                let o = base[f] + record as usize * fields[f].bytes();
                *c = fields[f].decode(&raw[o..]);
            }
        }
        cloud.push(p, record, record, || format!("{name}: record {record}"))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::Loc;

    const HEAD: &str = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n";

    fn binary(points: &[[f32; 3]]) -> Vec<u8> {
        let mut out = HEAD
            .replace("POINTS 3", &format!("POINTS {}", points.len()))
            .into_bytes();
        out.extend(b"DATA binary\n");
        for p in points {
            for c in p {
                out.extend(c.to_le_bytes());
            }
            out.extend(7u32.to_le_bytes());
        }
        out
    }

    /// LZF with literal runs only (valid LZF: what a compressor may emit for random data).
    pub(crate) fn lzf_literal(data: &[u8]) -> Vec<u8> {
        let mut out = Vec::new();
        for chunk in data.chunks(32) {
            out.push((chunk.len() - 1) as u8);
            out.extend_from_slice(chunk);
        }
        out
    }

    #[test]
    fn ascii_fields_anywhere_and_nan_points_skipped() {
        let s = read(
            "VERSION .7\nFIELDS rgb z x y\nSIZE 4 4 4 4\nTYPE U F F F\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n7 3 1 2\n7 nan nan nan\n7 6 4 5\n"
                .as_bytes(),
            "a.pcd",
        )
        .unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]));
        assert_eq!(s.origin.locate(1), Some(Loc::Line(11)));
        assert!(
            s.notes[0].contains("1 of 3 points have NaN"),
            "{:?}",
            s.notes
        );
    }

    #[test]
    fn binary_and_compressed_give_the_same_points() {
        let pts = [[1.5f32, -2.0, 3.25], [f32::NAN, 0.0, 0.0], [4.0, 5.0, 6.0]];
        let s = read(&binary(&pts)[..], "b.pcd").unwrap();
        let want = Coords::D3(vec![[1.5, -2.0, 3.25], [4.0, 5.0, 6.0]]);
        assert_eq!(s.coords, want);
        let header_len = (HEAD.len() + "DATA binary\n".len()) as u64;
        // Point 1 is record 2 (record 1 was NaN).
        assert_eq!(s.origin.locate(1), Some(Loc::Byte(header_len + 2 * 16)));
        // The same cloud, column by column, LZF-compressed.
        let mut soa = Vec::new();
        for k in 0..3 {
            for p in &pts {
                soa.extend(p[k].to_le_bytes());
            }
        }
        for _ in &pts {
            soa.extend(7u32.to_le_bytes());
        }
        let packed = lzf_literal(&soa);
        let mut file = HEAD.as_bytes().to_vec();
        file.extend(b"DATA binary_compressed\n");
        file.extend((packed.len() as u32).to_le_bytes());
        file.extend((soa.len() as u32).to_le_bytes());
        file.extend(&packed);
        let s = read(&file[..], "c.pcd").unwrap();
        assert_eq!(s.coords, want);
        assert_eq!(s.origin.locate(1), Some(Loc::Record(2)));
    }

    // See: io::fuzz::check_pcd_generated (found by its generator): a float field's text is a
    // float, so "8.9372e-41" in an F4 field is the float 8.9372e-41, as in the binary twin.
    #[test]
    fn float_fields_read_at_their_precision() {
        let s = read(
            "FIELDS x y z\nSIZE 4 8 4\nTYPE F F I\nPOINTS 1\nDATA ascii\n8.9372e-41 0.1 7\n"
                .as_bytes(),
            "f.pcd",
        )
        .unwrap();
        assert_eq!(
            s.coords,
            Coords::D3(vec![[f64::from(8.9372e-41f32), 0.1, 7.0]])
        );
    }

    #[test]
    fn lzf_back_references() {
        // "abcabcabcd": literal "abc", then a back-reference of 6 bytes 3 back, then "d".
        let packed = [2, b'a', b'b', b'c', (4 << 5) as u8, 2, 0, b'd'];
        assert_eq!(lzf_decompress(&packed, 10).unwrap(), b"abcabcabcd");
        assert!(lzf_decompress(&packed, 9).is_err());
        assert!(lzf_decompress(&[0x20, 5], 4)
            .unwrap_err()
            .contains("back-reference"));
        assert!(lzf_decompress(&[5, 1], 6)
            .unwrap_err()
            .contains("passes the end"));
    }

    #[test]
    fn errors_name_the_place() {
        let e = read(HEAD.as_bytes(), "b.pcd").unwrap_err();
        assert!(e.to_string().contains("the header has no DATA line"), "{e}");
        let e = read(
            "FIELDS x y z\nSIZE 4 4\nTYPE F F\nDATA ascii\n".as_bytes(),
            "b.pcd",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains(
                "FIELDS, SIZE, TYPE and COUNT must list one entry per field (found 3, 2, 2, 3)"
            ),
            "{e}"
        );
        let full = binary(&[[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        let e = read(&full[..full.len() - 3], "b.pcd").unwrap_err();
        assert!(
            e.to_string().contains("truncated binary PCD: point 1 of 2"),
            "{e}"
        );
        let e = read(
            "FIELDS a b\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n1 2\n".as_bytes(),
            "n.pcd",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("no x and y (fields seen: a b)"),
            "{e}"
        );
        let e = read(
            "FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 2\nDATA ascii\n1 2\n3\n".as_bytes(),
            "n.pcd",
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("n.pcd:7: found 1 values"), "{e}");
        let e = read(
            "FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 2\nDATA ascii\n1 2\n".as_bytes(),
            "n.pcd",
        )
        .unwrap_err();
        assert!(e.to_string().contains("ends after 1 of 2 points"), "{e}");
        let e = read(
            "FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n1 inf\n".as_bytes(),
            "n.pcd",
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .contains("n.pcd:6: point 0 (record 0) has an infinite"),
            "{e}"
        );
        let e = read("FIELDS x y\nSIZE 3 4\n".as_bytes(), "n.pcd").unwrap_err();
        assert!(
            e.to_string().starts_with("n.pcd:2: SIZE: sizes must be"),
            "{e}"
        );
        let e = read("FIELDS x y\nDATA lzma\n".as_bytes(), "n.pcd").unwrap_err();
        assert!(
            e.to_string().contains("ascii, binary or binary_compressed"),
            "{e}"
        );
    }
}
