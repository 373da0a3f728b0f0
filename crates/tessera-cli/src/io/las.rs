//! ASPRS LAS 1.0–1.4 and LAZ point clouds (every point format 0–10), read through the `las`
//! crate (LAZ through laz-rs): x y z of every point record, optionally only some
//! classifications (`--class`) or returns (`--returns`).
//!
//! **Coordinates.** A record stores integers X Y Z; the header's scale and offset give the
//! coordinate `X·scale + offset`. Scales are nearly always decimal (0.01, 0.001), and then the
//! file means the decimal number `(X + offset/scale)·10⁻ᵏ`: when the scale is the double
//! nearest 10⁻ᵏ (k ≤ 9) and the offset a multiple of it, the coordinate is computed as
//! `(X + offset·10ᵏ) / 10ᵏ` — an exact integer divided by an exact power of ten, one correct
//! rounding — which is the double nearest that decimal: the same bits as reading the cloud's
//! CSV export (`637012.24`), where `X·0.01 + offset` can be one unit in the last place off.
//! Other scales use `X·scale + offset` as the specification writes it.
//!
//! **Filters.** `--class 2,9` keeps the points of those classifications (the low 5 bits of
//! the classification byte in formats 0–5, the whole byte in 6–10); `--returns first` keeps
//! return number 1, `last` the return whose number equals the pulse's number of returns, `N`
//! return number N. A note says how many points were kept; a filter that keeps nothing is an
//! error listing what the file has.

use super::{Coords, Origin, PointSet, ReadOptions, Returns};
use crate::error::{CliError, Result};
use crate::progress::Progress;
use las::{PointDataBuilder, Transform};
use std::io::{Read, Seek};

/// A header transform, applied so that decimal scales give the nearest double to the decimal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scaled {
    /// `(raw + shift) / div`: `scale` is the double nearest `1/div`, `offset` the one nearest
    /// `shift/div`, with `div = 10^k` and `shift` an integer below 2⁵².
    Decimal {
        /// The integer offset in units of the scale.
        shift: f64,
        /// `10^k`.
        div: f64,
    },
    /// `raw·scale + offset`.
    Affine {
        /// The scale.
        scale: f64,
        /// The offset.
        offset: f64,
    },
}

impl Scaled {
    /// The conversion for a header transform (whose numbers the caller checked finite).
    pub fn new(t: Transform) -> Scaled {
        let mut div = 1.0f64;
        for _ in 0..=9 {
            if t.scale == 1.0 / div {
                let shift = (t.offset * div).round();
                if shift.abs() < (1u64 << 52) as f64 && shift / div == t.offset {
                    return Scaled::Decimal { shift, div };
                }
            }
            div *= 10.0;
        }
        Scaled::Affine {
            scale: t.scale,
            offset: t.offset,
        }
    }

    /// The coordinate of a record's integer.
    #[inline]
    pub fn apply(self, raw: i32) -> f64 {
        match self {
            // |raw| < 2³¹ and |shift| < 2⁵²: the sum is exact.
            Scaled::Decimal { shift, div } => (f64::from(raw) + shift) / div,
            Scaled::Affine { scale, offset } => f64::from(raw) * scale + offset,
        }
    }
}

fn las_error(name: &str, e: las::Error) -> CliError {
    let text = e.to_string();
    let hint = if text.to_ascii_lowercase().contains("laszip") || text.contains("laz") {
        "the LAZ data may be corrupt or use an unsupported compressor"
    } else {
        "check that the file is a complete LAS/LAZ file"
    };
    CliError::input(
        name,
        format!("cannot read the LAS file: {}", lower_first(&text)),
        hint,
    )
}

fn lower_first(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_lowercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// Which records to keep.
struct Filter<'a> {
    classes: Option<&'a [u8]>,
    returns: Option<Returns>,
}

impl Filter<'_> {
    #[inline]
    fn keeps(&self, class: u8, ret: u8, of: u8) -> bool {
        if let Some(c) = self.classes {
            if !c.contains(&class) {
                return false;
            }
        }
        match self.returns {
            None => true,
            Some(Returns::First) => ret == 1,
            Some(Returns::Last) => of > 0 && ret == of,
            Some(Returns::Number(n)) => ret == n,
        }
    }

    fn describe(&self) -> String {
        let mut parts = Vec::new();
        if let Some(c) = self.classes {
            let list: Vec<String> = c.iter().map(u8::to_string).collect();
            parts.push(format!("--class {}", list.join(",")));
        }
        match self.returns {
            Some(Returns::First) => parts.push("--returns first".into()),
            Some(Returns::Last) => parts.push("--returns last".into()),
            Some(Returns::Number(n)) => parts.push(format!("--returns {n}")),
            None => {}
        }
        parts.join(" ")
    }
}

/// `class 1 (789 points), class 2 (276 points)` from a histogram.
fn histogram(h: &[u64], what: &str) -> String {
    h.iter()
        .enumerate()
        .filter(|(_, &c)| c > 0)
        .map(|(k, &c)| format!("{what} {k} ({c} point{})", if c == 1 { "" } else { "s" }))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A LAZ file's chunk table that claims more chunks than its bytes can hold, described; `None`
/// for anything else (plain LAS, a sane table, or a file the las crate will refuse itself).
/// laz-rs reserves 16 bytes per claimed chunk before decoding any, so a corrupt count (up to
/// 2³² − 1) would abort the process on the allocation before an error could be returned.
/// The table is found as laz-rs finds it: the offset stored at the start of the point data,
/// else the one in the file's last 8 bytes. Leaves the reader where it was.
fn corrupt_chunk_table<R: Read + Seek>(r: &mut R) -> std::io::Result<Option<String>> {
    use std::io::SeekFrom;
    let start = r.stream_position()?;
    let len = r.seek(SeekFrom::End(0))?.saturating_sub(start);
    let at = |r: &mut R, pos: u64, buf: &mut [u8]| -> std::io::Result<bool> {
        if pos.saturating_add(buf.len() as u64) > len {
            return Ok(false);
        }
        r.seek(SeekFrom::Start(start + pos))?;
        r.read_exact(buf)?;
        Ok(true)
    };
    let found = (|| -> std::io::Result<Option<String>> {
        let mut head = [0u8; 105];
        // Too short or not LAS, or uncompressed (point format without bit 6 or 7): the las
        // crate decides.
        if !at(r, 0, &mut head)? || &head[..4] != b"LASF" || head[104] & 0xC0 == 0 {
            return Ok(None);
        }
        let data = u64::from(u32::from_le_bytes([head[96], head[97], head[98], head[99]]));
        let mut word = [0u8; 8];
        let mut table = if at(r, data, &mut word)? {
            i64::from_le_bytes(word)
        } else {
            -1
        };
        if table <= data as i64 {
            table = if at(r, len.saturating_sub(8), &mut word)? {
                i64::from_le_bytes(word)
            } else {
                -1
            };
        }
        let mut entry = [0u8; 8];
        if table <= data as i64 || !at(r, table as u64, &mut entry)? {
            return Ok(None); // no chunk table: laz-rs says so
        }
        let chunks = u64::from(u32::from_le_bytes([entry[4], entry[5], entry[6], entry[7]]));
        // Each entry takes at least one bit of the arithmetic-coded table.
        let room = len - (table as u64 + 8);
        Ok((chunks > room.saturating_mul(8) + 64).then(|| {
            format!("the LAZ chunk table claims {chunks} chunks in the {room} bytes after it")
        }))
    })();
    r.seek(SeekFrom::Start(start))?;
    found
}

/// Reads a LAS or LAZ file (seekable, as the las crate needs); `options` gives the filters.
///
/// # Errors
/// A header or body the las crate refuses (truncated, not LAS, LAZ it cannot decode), an
/// unusable scale or offset, a coordinate too large for a double, or filters that keep no
/// point (listing the classes and returns present).
pub fn read<R: Read + Seek + Send + Sync + 'static>(
    reader: R,
    name: &str,
    options: &ReadOptions,
    progress: &Progress,
) -> Result<PointSet> {
    let mut reader = reader;
    if let Some(what) = corrupt_chunk_table(&mut reader)
        .map_err(|e| CliError::io(name, "cannot read the LAS header", &e))?
    {
        return Err(CliError::input(
            name,
            what,
            "the file is corrupt or truncated: compress it again (laszip) or use the .las",
        ));
    }
    let mut reader = las::Reader::new(reader).map_err(|e| las_error(name, e))?;
    let header = reader.header().clone();
    let t = *header.transforms();
    for (axis, tr) in [("x", t.x), ("y", t.y), ("z", t.z)] {
        if !(tr.scale.is_finite() && tr.offset.is_finite() && tr.scale != 0.0) {
            return Err(CliError::input(
                name,
                format!(
                    "the LAS header's {axis} scale {} / offset {} cannot place points",
                    tr.scale, tr.offset
                ),
                "the header is corrupt",
            ));
        }
    }
    let conv = [Scaled::new(t.x), Scaled::new(t.y), Scaled::new(t.z)];
    let total = header.number_of_points();
    let format = *header.point_format();
    let record_len = u64::from(format.len());
    let start = if format.is_compressed {
        None
    } else {
        header
            .clone()
            .into_raw()
            .ok()
            .map(|raw| u64::from(raw.offset_to_point_data))
    };
    let mut origin = Origin::Records {
        runs: Vec::new(),
        bytes: start.map(|s| (s, record_len)),
    };
    let filter = Filter {
        classes: options.classes.as_deref(),
        returns: options.returns,
    };
    let mut points: Vec<[f64; 3]> = Vec::with_capacity(total.min(1 << 20) as usize);
    let mut classes = [0u64; 256];
    let mut returns = [0u64; 16];
    let mut pd = PointDataBuilder::new().for_header(&header).build();
    let mut record = 0u64;
    loop {
        let got = reader
            .fill_points(1 << 16, &mut pd)
            .map_err(|e| las_error(&format!("{name}: record {record}"), e))?;
        if got == 0 {
            break;
        }
        let xyz = pd.x_raw().zip(pd.y_raw()).zip(pd.z_raw());
        let flags = pd
            .classification()
            .zip(pd.return_number().zip(pd.number_of_returns()));
        for (((x, y), z), (class, (ret, of))) in xyz.zip(flags) {
            classes[class as usize] += 1;
            returns[(ret & 15) as usize] += 1;
            if filter.keeps(class, ret, of) {
                let p = [conv[0].apply(x), conv[1].apply(y), conv[2].apply(z)];
                if p.iter().any(|c| !c.is_finite()) {
                    let at = match start {
                        Some(s) => format!("{name}: byte {}", s + record * record_len),
                        None => format!("{name}: record {record}"),
                    };
                    return Err(CliError::input(
                        at,
                        format!(
                            "point {} (record {record}) has an infinite coordinate: the header's scale is too large",
                            points.len()
                        ),
                        "the header is corrupt",
                    ));
                }
                origin.push_line(points.len(), record);
                points.push(p);
            }
            record += 1;
        }
        progress.set(start.unwrap_or(0) + record * record_len);
    }
    let mut notes = Vec::new();
    if filter.classes.is_some() || filter.returns.is_some() {
        if points.is_empty() && record > 0 {
            return Err(CliError::input(
                name,
                format!(
                    "{} keeps none of the {record} points: the file has {}; returns {}",
                    filter.describe(),
                    histogram(&classes, "class"),
                    histogram(&returns, "number")
                ),
                "choose classes and returns the file has",
            ));
        }
        notes.push(format!(
            "{name}: {} kept {} of {record} points",
            filter.describe(),
            points.len()
        ));
    }
    if record < total {
        notes.push(format!(
            "{name}: the header says {total} points but {record} were read"
        ));
    }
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
    use std::io::Cursor;

    /// A LAS (or LAZ) file in memory with the given points (x, y, z, class, return, of).
    pub(crate) fn las_bytes(
        points: &[([f64; 3], u8, u8, u8)],
        scale: f64,
        offset: f64,
        laz: bool,
    ) -> Vec<u8> {
        let mut builder = las::Builder::from((1, 2));
        builder.point_format = las::point::Format::new(1).expect("format 1 exists");
        builder.point_format.is_compressed = laz;
        builder.transforms = las::Vector {
            x: Transform { scale, offset },
            y: Transform { scale, offset },
            z: Transform { scale, offset: 0.0 },
        };
        let header = builder.into_header().expect("a valid test header");
        let mut writer =
            las::Writer::new(Cursor::new(Vec::new()), header).expect("the writer starts");
        for &(p, class, ret, of) in points {
            writer
                .write_point(las::Point {
                    x: p[0],
                    y: p[1],
                    z: p[2],
                    classification: las::point::Classification::new(class).expect("a legacy class"),
                    return_number: ret,
                    number_of_returns: of,
                    gps_time: Some(0.0),
                    ..Default::default()
                })
                .expect("the point is written");
        }
        writer
            .into_inner()
            .expect("the writer finishes")
            .into_inner()
    }

    fn read_bytes(b: Vec<u8>, options: &ReadOptions) -> Result<PointSet> {
        read(Cursor::new(b), "t.las", options, &Progress::hidden())
    }

    const PTS: [([f64; 3], u8, u8, u8); 4] = [
        ([637012.24, 849028.31, 431.66], 1, 1, 1),
        ([636896.33, 849087.70, 446.39], 2, 1, 2),
        ([636784.74, 849106.66, 426.71], 2, 2, 2),
        ([600000.01, 800000.02, 0.03], 1, 1, 3),
    ];

    #[test]
    fn decimal_scales_give_the_nearest_double_to_the_decimal() {
        for offset in [0.0, 600000.0, -0.0, 12.34] {
            let s = read_bytes(
                las_bytes(&PTS, 0.01, offset, false),
                &ReadOptions::default(),
            )
            .unwrap();
            let want: Vec<[f64; 3]> = PTS.iter().map(|p| p.0).collect();
            assert_eq!(s.coords, Coords::D3(want), "offset {offset}");
        }
        assert_eq!(
            Scaled::new(Transform {
                scale: 0.001,
                offset: 500.0
            }),
            Scaled::Decimal {
                shift: 500000.0,
                div: 1000.0
            }
        );
        assert!(matches!(
            Scaled::new(Transform {
                scale: 0.25,
                offset: 0.1
            }),
            Scaled::Affine { .. }
        ));
        // (X + shift) / div versus X·scale + offset: 1 ulp apart here.
        let d = Scaled::new(Transform {
            scale: 0.01,
            offset: 600000.0,
        });
        assert_eq!(d.apply(1), 600000.01);
    }

    #[test]
    fn class_and_return_filters() {
        let opts = |classes: Option<Vec<u8>>, returns| ReadOptions {
            classes,
            returns,
            ..ReadOptions::default()
        };
        let s = read_bytes(
            las_bytes(&PTS, 0.01, 0.0, false),
            &opts(Some(vec![2]), None),
        )
        .unwrap();
        assert_eq!(s.coords.len(), 2);
        assert!(
            s.notes[0].contains("--class 2 kept 2 of 4 points"),
            "{:?}",
            s.notes
        );
        // Point 1 is record 2: its place is record 2's byte offset.
        let Some(Loc::Byte(b1)) = s.origin.locate(0) else {
            panic!("{:?}", s.origin)
        };
        assert_eq!(s.origin.locate(1), Some(Loc::Byte(b1 + 28)));
        let first = read_bytes(
            las_bytes(&PTS, 0.01, 0.0, false),
            &opts(None, Some(Returns::First)),
        )
        .unwrap();
        assert_eq!(first.coords.len(), 3);
        let last = read_bytes(
            las_bytes(&PTS, 0.01, 0.0, false),
            &opts(None, Some(Returns::Last)),
        )
        .unwrap();
        assert_eq!(last.coords.len(), 2);
        let e = read_bytes(
            las_bytes(&PTS, 0.01, 0.0, false),
            &opts(Some(vec![9]), None),
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("--class 9 keeps none of the 4 points: the file has class 1 (2 points), class 2 (2 points); returns number 1 (3 points), number 2 (1 point)"),
            "{e}"
        );
    }

    #[test]
    fn laz_reads_like_las() {
        let las = read_bytes(las_bytes(&PTS, 0.01, 0.0, false), &ReadOptions::default()).unwrap();
        let laz = read_bytes(las_bytes(&PTS, 0.01, 0.0, true), &ReadOptions::default()).unwrap();
        assert_eq!(las.coords, laz.coords);
        assert_eq!(laz.origin.locate(3), Some(Loc::Record(3)));
    }

    /// See: ../shared/data/lidar (laspy's simple.las and its CSV export with 2 decimals).
    #[test]
    fn simple_las_is_its_csv_bit_for_bit() {
        let dir =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/lidar");
        let (Ok(las), Ok(csv)) = (
            std::fs::read(dir.join("simple.las")),
            std::fs::read_to_string(dir.join("simple_las_points.csv")),
        ) else {
            // Under CI the data must be there (see .ci/run): a skip would pass untested.
            assert!(
                std::env::var_os("CI").is_none(),
                "../shared/data/lidar is missing under CI"
            );
            println!("note: ../shared/data/lidar is missing; skipping (under CI this fails)");
            return;
        };
        let s = read_bytes(las, &ReadOptions::default()).unwrap();
        let want: Vec<[f64; 3]> = csv
            .lines()
            .skip(1)
            .map(|l| {
                let v: Vec<f64> = l.split(',').take(3).map(|t| t.parse().unwrap()).collect();
                [v[0], v[1], v[2]]
            })
            .collect();
        assert_eq!(want.len(), 1065);
        let Coords::D3(got) = &s.coords else {
            panic!("LAS is 3D")
        };
        // Every coordinate is the double nearest the printed decimal ...
        assert_eq!(got, &want);
        // ... where the specification's X·scale + offset misses many of them.
        let affine = got
            .iter()
            .flatten()
            .filter(|c| {
                let raw = (**c * 100.0).round() as i32;
                f64::from(raw) * 0.01 + -0.0 != **c
            })
            .count();
        assert_eq!(affine, 427);
        assert_eq!(s.origin.locate(1), Some(Loc::Byte(227 + 34)));
    }

    #[test]
    fn broken_files_are_errors() {
        let full = las_bytes(&PTS, 0.01, 0.0, false);
        let e = read_bytes(full[..100].to_vec(), &ReadOptions::default()).unwrap_err();
        assert!(
            e.to_string().starts_with("t.las: cannot read the LAS file"),
            "{e}"
        );
        let e = read_bytes(full[..full.len() - 5].to_vec(), &ReadOptions::default());
        // A cut-off last record: an error or one point fewer, never a panic.
        if let Ok(s) = e {
            assert_eq!(s.coords.len(), 3);
        }
        let e = read_bytes(b"LASF".to_vec(), &ReadOptions::default()).unwrap_err();
        assert!(e.to_string().contains("cannot read the LAS file"), "{e}");
    }

    /// See: FUZZING.md, Readers (the LAS mutation run aborted on "memory allocation of
    /// 36507222032 bytes failed"): a LAZ chunk table claiming 2³² − 1 chunks is an error,
    /// not an allocation of 16 bytes per claimed chunk.
    #[test]
    fn a_chunk_count_beyond_the_file_is_an_error_not_an_abort() {
        let mut laz = las_bytes(&PTS, 0.01, 0.0, true);
        let word =
            |b: &[u8], at: usize| i64::from_le_bytes(b[at..at + 8].try_into().expect("8 bytes"));
        let data = u32::from_le_bytes(laz[96..100].try_into().expect("4 bytes")) as usize;
        let mut table = word(&laz, data);
        if table <= data as i64 {
            table = word(&laz, laz.len() - 8);
        }
        let count = table as usize + 4;
        assert_ne!(&laz[count..count + 4], &[0xff; 4]);
        // The file reads before the edit ...
        assert!(read_bytes(laz.clone(), &ReadOptions::default()).is_ok());
        laz[count..count + 4].copy_from_slice(&[0xff; 4]);
        // ... and is refused after it, naming the claim.
        let e = read_bytes(laz, &ReadOptions::default()).unwrap_err();
        assert!(e.to_string().contains("claims 4294967295 chunks"), "{e}");
    }
}
