//! GeoJSON input: Point/MultiPoint give points, LineString/MultiLineString their vertices,
//! Polygon/MultiPolygon rings (the repeated closing vertex dropped), inside a FeatureCollection,
//! a Feature, a bare Geometry or a GeometryCollection. A bare JSON array of `[x, y]` positions
//! (the delaunator fixture format) gives points, and an array of such arrays gives rings (the
//! earcut fixture format).
//!
//! Positions with three or more numbers give 3D points when every position has them; extra
//! numbers (measures) are ignored. GeoJSON is parsed as a whole value (serde_json), so unlike
//! the text reader it holds the document in memory while reading.

use super::{Coords, Origin, PointSet};
use crate::error::{CliError, Result};
use serde_json::{json, Value};
use std::io::{self, BufReader, Read, Write};

struct Collector<'a> {
    name: &'a str,
    points: Vec<[f64; 3]>,
    all_3d: bool,
    rings: Vec<Vec<u32>>,
    polygons: Vec<usize>,
}

impl Collector<'_> {
    fn err(&self, path: &str, what: &str) -> CliError {
        CliError::input(
            self.name,
            format!("{path}: {what}"),
            "fix the GeoJSON (see RFC 7946) or convert it to `x y` text",
        )
    }

    fn position(&mut self, v: &Value, path: &str) -> Result<u32> {
        let arr = v
            .as_array()
            .ok_or_else(|| self.err(path, "a position must be an array of numbers"))?;
        if arr.len() < 2 {
            return Err(self.err(path, "a position needs at least 2 numbers"));
        }
        let mut c = [0.0; 3];
        for (k, item) in arr.iter().take(3).enumerate() {
            c[k] = item
                .as_f64()
                .ok_or_else(|| self.err(path, &format!("coordinate {k} is not a number")))?;
        }
        if arr.len() < 3 {
            self.all_3d = false;
        }
        let index = self.points.len();
        if !c.iter().all(|x| x.is_finite()) {
            return Err(self.err(path, &format!("point {index} has a non-finite coordinate")));
        }
        self.points.push(c);
        u32::try_from(index).map_err(|_| self.err(path, "more than 2^32 points"))
    }

    fn positions(&mut self, v: &Value, path: &str) -> Result<Vec<u32>> {
        let arr = v
            .as_array()
            .ok_or_else(|| self.err(path, "expected an array of positions"))?;
        arr.iter()
            .enumerate()
            .map(|(k, p)| self.position(p, &format!("{path}[{k}]")))
            .collect()
    }

    fn ring(&mut self, v: &Value, path: &str) -> Result<()> {
        let mut ring = self.positions(v, path)?;
        if ring.len() >= 2 {
            let (first, last) = (ring[0] as usize, ring[ring.len() - 1] as usize);
            if self.points[first] == self.points[last] {
                // The closing vertex repeats the first: keep the point (it is still input)
                // out of the ring only.
                ring.pop();
            }
        }
        self.rings.push(ring);
        Ok(())
    }

    fn polygon(&mut self, v: &Value, path: &str) -> Result<()> {
        let arr = v
            .as_array()
            .ok_or_else(|| self.err(path, "Polygon coordinates must be an array of rings"))?;
        self.polygons.push(self.rings.len());
        for (k, r) in arr.iter().enumerate() {
            self.ring(r, &format!("{path}[{k}]"))?;
        }
        Ok(())
    }

    fn list<'v>(&self, v: &'v Value, path: &str) -> Result<&'v Vec<Value>> {
        v.as_array()
            .ok_or_else(|| self.err(path, "expected an array"))
    }

    fn geometry(&mut self, g: &Value, path: &str) -> Result<()> {
        if g.is_null() {
            return Ok(());
        }
        let kind = g
            .get("type")
            .and_then(Value::as_str)
            .ok_or_else(|| self.err(path, "missing \"type\""))?;
        let cpath = format!("{path}.coordinates");
        let coords = || {
            g.get("coordinates")
                .ok_or_else(|| self.err(path, "missing \"coordinates\""))
        };
        match kind {
            "FeatureCollection" => {
                let features = g
                    .get("features")
                    .ok_or_else(|| self.err(path, "missing \"features\""))?;
                for (k, f) in self.list(features, path)?.iter().enumerate() {
                    self.geometry(f, &format!("{path}.features[{k}]"))?;
                }
            }
            "Feature" => {
                if let Some(geom) = g.get("geometry") {
                    self.geometry(geom, &format!("{path}.geometry"))?;
                }
            }
            "GeometryCollection" => {
                let gs = g
                    .get("geometries")
                    .ok_or_else(|| self.err(path, "missing \"geometries\""))?;
                for (k, f) in self.list(gs, path)?.iter().enumerate() {
                    self.geometry(f, &format!("{path}.geometries[{k}]"))?;
                }
            }
            "Point" => {
                self.position(coords()?, &cpath)?;
            }
            "MultiPoint" | "LineString" => {
                self.positions(coords()?, &cpath)?;
            }
            "MultiLineString" => {
                for (k, l) in self.list(coords()?, &cpath)?.iter().enumerate() {
                    self.positions(l, &format!("{cpath}[{k}]"))?;
                }
            }
            "Polygon" => self.polygon(coords()?, &cpath)?,
            "MultiPolygon" => {
                for (k, p) in self.list(coords()?, &cpath)?.iter().enumerate() {
                    self.polygon(p, &format!("{cpath}[{k}]"))?;
                }
            }
            other => return Err(self.err(path, &format!("unknown GeoJSON type \"{other}\""))),
        }
        Ok(())
    }

    fn bare_array(&mut self, arr: &[Value]) -> Result<()> {
        let is_position = |v: &Value| {
            v.as_array()
                .is_some_and(|a| a.first().is_some_and(Value::is_number))
        };
        for (k, item) in arr.iter().enumerate() {
            if is_position(item) {
                self.position(item, &format!("[{k}]"))?;
            } else {
                self.ring(item, &format!("[{k}]"))?;
            }
        }
        Ok(())
    }
}

/// Reads GeoJSON (or a bare JSON array of positions / rings).
///
/// # Errors
/// Invalid JSON (with its line and column), a structure that is not GeoJSON (with the JSON path
/// of the offending value), a number out of the f64 range.
pub fn read(reader: impl Read, name: &str) -> Result<PointSet> {
    let value: Value =
        serde_json::from_reader(BufReader::with_capacity(1 << 16, reader)).map_err(|e| {
            let place = if e.line() > 0 {
                format!("{name}:{}", e.line())
            } else {
                name.to_string()
            };
            let what = match e.classify() {
                serde_json::error::Category::Eof if e.line() <= 1 && e.column() == 0 => {
                    "the file is empty".to_string()
                }
                _ => format!("invalid JSON: {e}"),
            };
            CliError::input(place, what, "fix the JSON or convert it to `x y` text")
        })?;
    let mut c = Collector {
        name,
        points: Vec::new(),
        all_3d: true,
        rings: Vec::new(),
        polygons: Vec::new(),
    };
    match &value {
        Value::Array(arr) => c.bare_array(arr)?,
        Value::Object(_) => c.geometry(&value, "$")?,
        _ => {
            return Err(c.err(
                "$",
                "expected a GeoJSON object or an array of [x, y] positions",
            ))
        }
    }
    let coords = if c.all_3d && !c.points.is_empty() {
        Coords::D3(c.points)
    } else {
        Coords::D2(c.points.into_iter().map(|[x, y, _]| [x, y]).collect())
    };
    Ok(PointSet {
        name: name.to_string(),
        coords,
        origin: Origin::Index,
        faces: Vec::new(),
        polygons: if c.polygons.is_empty() && !c.rings.is_empty() {
            vec![0] // a bare array of rings: one polygon, as earcut's fixtures
        } else {
            c.polygons
        },
        rings: c.rings,
        notes: Vec::new(),
    })
}

/// Writes a FeatureCollection: the polygon `hull` (a Polygon with its closing vertex; a
/// LineString for two points, a Point for one) with `properties`, then `extra` features, then
/// all `points` as one MultiPoint feature. The points are streamed, not built as a tree.
///
/// # Errors
/// I/O errors of `w`.
pub fn write_hull(
    w: &mut dyn Write,
    points: &[[f64; 2]],
    hull: &[u32],
    properties: Value,
    extra: &[Value],
) -> io::Result<()> {
    let ring: Vec<[f64; 2]> = hull.iter().map(|&i| points[i as usize]).collect();
    let geometry = match ring.len() {
        0 => Value::Null,
        1 => json!({"type": "Point", "coordinates": ring[0]}),
        2 => json!({"type": "LineString", "coordinates": ring}),
        _ => {
            let mut closed = ring.clone();
            closed.push(ring[0]);
            json!({"type": "Polygon", "coordinates": [closed]})
        }
    };
    let hull_feature = json!({"type": "Feature", "properties": properties, "geometry": geometry});
    w.write_all(b"{\"type\": \"FeatureCollection\", \"features\": [\n")?;
    serde_json::to_writer(&mut *w, &hull_feature)?;
    for f in extra {
        w.write_all(b",\n")?;
        serde_json::to_writer(&mut *w, f)?;
    }
    write!(
        w,
        ",\n{{\"type\": \"Feature\", \"properties\": {{\"type\": \"points\", \"count\": {}}}, \"geometry\": {{\"type\": \"MultiPoint\", \"coordinates\": [",
        points.len()
    )?;
    for (k, p) in points.iter().enumerate() {
        if k > 0 {
            w.write_all(b",")?;
        }
        serde_json::to_writer(&mut *w, p)?;
    }
    w.write_all(b"]}}\n]}\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_str(s: &str) -> Result<PointSet> {
        read(s.as_bytes(), "t.geojson")
    }

    #[test]
    fn feature_collection_points_and_polygons() {
        let s = read_str(
            r#"{"type":"FeatureCollection","features":[
            {"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[5,5]}},
            {"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":
               [[[0,0],[1,0],[1,1],[0,0]],[[0.2,0.2],[0.3,0.2],[0.3,0.3]]]}},
            {"type":"Feature","properties":{},"geometry":null},
            {"type":"Feature","geometry":{"type":"GeometryCollection","geometries":[
               {"type":"MultiPoint","coordinates":[[7,7],[8,8]]},
               {"type":"MultiPolygon","coordinates":[[[[9,9],[10,9],[10,10],[9,9]]]]}]}}]}"#,
        )
        .unwrap();
        let Coords::D2(p) = &s.coords else {
            panic!("2d expected")
        };
        assert_eq!(p.len(), 1 + 4 + 3 + 2 + 4);
        assert_eq!(
            s.rings,
            vec![vec![1, 2, 3], vec![5, 6, 7], vec![10, 11, 12]]
        );
    }

    /// Coordinates must be the correctly rounded doubles of their decimal text (exact
    /// predicates are only as good as the numbers they get); serde_json's default fast path
    /// is sometimes one ulp off, hence its `float_roundtrip` feature.
    #[test]
    fn numbers_are_correctly_rounded() {
        let mut x: u64 = 0x2545_f491_4f6c_dd1d;
        let mut texts = Vec::new();
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let mantissa = x % 100_000_000_000_000_000;
            let exp = (x >> 57) as i32 - 64;
            texts.push(format!("{mantissa}e{exp}"));
        }
        let json = format!(
            "[{}]",
            texts
                .chunks(2)
                .map(|c| format!("[{},{}]", c[0], c[1]))
                .collect::<Vec<_>>()
                .join(",")
        );
        let s = read_str(&json).unwrap();
        let Coords::D2(p) = &s.coords else {
            panic!("2d expected")
        };
        for (k, t) in texts.iter().enumerate() {
            let want: f64 = t.parse().unwrap();
            assert_eq!(p[k / 2][k % 2].to_bits(), want.to_bits(), "{t}");
        }
    }

    #[test]
    fn bare_arrays_and_3d() {
        let s = read_str("[[1,2],[3,4]]").unwrap();
        assert_eq!(s.coords, Coords::D2(vec![[1.0, 2.0], [3.0, 4.0]]));
        let s = read_str("[[[0,0],[1,0],[0,1]]]").unwrap();
        assert_eq!(s.rings, vec![vec![0, 1, 2]]);
        let s = read_str(r#"{"type":"MultiPoint","coordinates":[[1,2,3],[4,5,6,7]]}"#).unwrap();
        assert_eq!(s.coords, Coords::D3(vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]));
    }

    #[test]
    fn errors() {
        let e = read_str("").unwrap_err();
        assert!(e.to_string().contains("the file is empty"), "{e}");
        let e = read_str("{\"type\":\"Point\",\n\"coordinates\":[1,]}").unwrap_err();
        assert!(
            e.to_string().starts_with("t.geojson:2: invalid JSON"),
            "{e}"
        );
        let e = read_str(r#"{"type":"Point","coordinates":[1]}"#).unwrap_err();
        assert!(
            e.to_string()
                .contains("$.coordinates: a position needs at least 2 numbers"),
            "{e}"
        );
        let e = read_str(r#"{"type":"Blob"}"#).unwrap_err();
        assert!(
            e.to_string().contains("unknown GeoJSON type \"Blob\""),
            "{e}"
        );
        let e = read_str("[[1, 1e999]]").unwrap_err();
        assert!(e.to_string().contains("invalid JSON"), "{e}");
    }

    #[test]
    fn written_hull_reads_back() {
        let pts = [[0.0, 0.0], [2.0, 0.0], [1.0, 1.0], [1.0, 0.5]];
        let mut out = Vec::new();
        write_hull(&mut out, &pts, &[0, 1, 2], json!({"type": "hull"}), &[]).unwrap();
        let v: Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(
            v["features"][0]["geometry"]["coordinates"][0]
                .as_array()
                .unwrap()
                .len(),
            4
        );
        let back = read(&out[..], "o.geojson").unwrap();
        // The ring's 3 corners (closing vertex dropped from the ring) plus the 4 points.
        assert_eq!(back.coords.len(), 4 + 4);
        assert_eq!(back.rings, vec![vec![0, 1, 2]]);
    }
}
