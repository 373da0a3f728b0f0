//! The INTERFACE.md `json` output, streamed: objects are written field by field and big
//! arrays (10^6 cells, triangles, edges) element by element straight from the library's
//! result, never built as a `serde_json::Value` tree or a string first.
//!
//! Numbers are formatted as serde_json formats them (the same crates: `zmij` for the shortest
//! decimal that reads back to the same f64, `itoa` for integers), so the output is the same
//! compact json; a non-finite f64 is written `null`.

use serde::Serialize;
use std::io::{self, Write};

/// A JSON object being written: `{"k": v, ...}`.
pub struct Object<'w, W: Write + ?Sized> {
    w: &'w mut W,
    first: bool,
}

impl<'w, W: Write + ?Sized> Object<'w, W> {
    /// Starts an object.
    ///
    /// # Errors
    /// I/O errors of `w` (so do the other methods).
    pub fn begin(w: &'w mut W) -> io::Result<Self> {
        w.write_all(b"{")?;
        Ok(Object { w, first: true })
    }

    fn key(&mut self, key: &str) -> io::Result<()> {
        let lead: &[u8] = if self.first { b"\"" } else { b", \"" };
        self.first = false;
        // tessera's own keys need no escaping; a copied property's might.
        if key
            .bytes()
            .all(|b| b >= 0x20 && b != b'"' && b != b'\\' && b < 0x7f)
        {
            self.w.write_all(lead)?;
            self.w.write_all(key.as_bytes())?;
            self.w.write_all(b"\": ")
        } else {
            self.w.write_all(&lead[..lead.len() - 1])?;
            serde_json::to_writer(&mut *self.w, key)?;
            self.w.write_all(b": ")
        }
    }

    /// Writes `"key": value` (small values: a count, a name, a short list).
    pub fn field<T: Serialize + ?Sized>(&mut self, key: &str, value: &T) -> io::Result<()> {
        self.key(key)?;
        serde_json::to_writer(&mut *self.w, value)?;
        Ok(())
    }

    /// Writes `"key": ` and lets `value` stream the value (big arrays).
    pub fn field_with(
        &mut self,
        key: &str,
        value: impl FnOnce(&mut W) -> io::Result<()>,
    ) -> io::Result<()> {
        self.key(key)?;
        value(self.w)
    }

    /// Copies the entries of `map` (GeoJSON properties) as fields, except `skip` keys.
    pub fn fields_from(
        &mut self,
        map: &serde_json::Map<String, serde_json::Value>,
        skip: &[&str],
    ) -> io::Result<()> {
        for (k, v) in map {
            if !skip.contains(&k.as_str()) {
                self.field(k, v)?;
            }
        }
        Ok(())
    }

    /// Writes already formatted `, "k": v` text (see [`fields_text`]) into the object.
    pub fn raw_fields(&mut self, text: &str) -> io::Result<()> {
        if text.is_empty() {
            return Ok(());
        }
        let text = if self.first {
            text.strip_prefix(", ").unwrap_or(text)
        } else {
            text
        };
        self.first = false;
        self.w.write_all(text.as_bytes())
    }

    /// Closes the object.
    pub fn close(self) -> io::Result<()> {
        self.w.write_all(b"}")
    }

    /// Closes the object and ends the line (the top level of a json output).
    pub fn end(self) -> io::Result<()> {
        self.w.write_all(b"}\n")
    }
}

/// `map`'s entries (but `skip`) formatted once as `, "k": v, ...`, to be copied into many
/// objects with [`Object::raw_fields`] (a feature's properties on each of its triangles).
pub fn fields_text(map: &serde_json::Map<String, serde_json::Value>, skip: &[&str]) -> String {
    let mut out = Vec::new();
    for (k, v) in map {
        if skip.contains(&k.as_str()) {
            continue;
        }
        out.extend_from_slice(b", ");
        // Writing into a Vec cannot fail, and a Value always serializes.
        let _ = serde_json::to_writer(&mut out, k);
        out.extend_from_slice(b": ");
        let _ = serde_json::to_writer(&mut out, v);
    }
    String::from_utf8(out).unwrap_or_default()
}

/// Writes `x`: the shortest decimal that reads back to it, `null` when not finite.
#[inline]
pub fn float<W: Write + ?Sized>(w: &mut W, x: f64) -> io::Result<()> {
    if x.is_finite() {
        w.write_all(zmij::Buffer::new().format_finite(x).as_bytes())
    } else {
        w.write_all(b"null")
    }
}

/// Writes an unsigned integer.
#[inline]
pub fn uint<W: Write + ?Sized>(w: &mut W, n: u64) -> io::Result<()> {
    w.write_all(itoa::Buffer::new().format(n).as_bytes())
}

/// Writes `[x,y]`.
#[inline]
pub fn point<W: Write + ?Sized>(w: &mut W, p: [f64; 2]) -> io::Result<()> {
    w.write_all(b"[")?;
    float(w, p[0])?;
    w.write_all(b",")?;
    float(w, p[1])?;
    w.write_all(b"]")
}

/// Every point's `[x,y]` formatted once, for outputs that write each point many times (a
/// vertex in six triangles, a Voronoi vertex in three cells): formatting a float costs far
/// more than copying its text. About 40 bytes per point.
pub struct Formatted {
    text: Vec<u8>,
    /// Point `i` is `text[end[i - 1]..end[i]]` (`end[-1]` = 0).
    end: Vec<usize>,
}

impl Formatted {
    /// Formats `points`.
    pub fn new(points: &[[f64; 2]]) -> Self {
        let mut text = Vec::with_capacity(points.len() * 40);
        let mut end = Vec::with_capacity(points.len());
        for &p in points {
            // Writing into a Vec cannot fail.
            let _ = point(&mut text, p);
            end.push(text.len());
        }
        Formatted { text, end }
    }

    /// The text of point `i`, `[x,y]`.
    #[inline]
    pub fn get(&self, i: usize) -> &[u8] {
        let start = if i == 0 { 0 } else { self.end[i - 1] };
        &self.text[start..self.end[i]]
    }

    /// Writes `[p,q,...]` of the points `ids`; with `close`, the first again at the end.
    pub fn ring<W: Write + ?Sized>(&self, w: &mut W, ids: &[u32], close: bool) -> io::Result<()> {
        w.write_all(b"[")?;
        for (k, &i) in ids.iter().enumerate() {
            if k > 0 {
                w.write_all(b",")?;
            }
            w.write_all(self.get(i as usize))?;
        }
        if let (true, Some(&i)) = (close, ids.first()) {
            w.write_all(b",")?;
            w.write_all(self.get(i as usize))?;
        }
        w.write_all(b"]")
    }
}

/// Writes `[a,b,...]`, each item by `each`.
pub fn seq<W: Write + ?Sized, T>(
    w: &mut W,
    items: impl IntoIterator<Item = T>,
    mut each: impl FnMut(&mut W, T) -> io::Result<()>,
) -> io::Result<()> {
    w.write_all(b"[")?;
    for (k, item) in items.into_iter().enumerate() {
        if k > 0 {
            w.write_all(b",")?;
        }
        each(w, item)?;
    }
    w.write_all(b"]")
}

/// Writes `[[x,y],...]`; with `close`, the first point again at the end (a GeoJSON ring).
pub fn points<W: Write + ?Sized>(
    w: &mut W,
    pts: impl IntoIterator<Item = [f64; 2]>,
    close: bool,
) -> io::Result<()> {
    w.write_all(b"[")?;
    let mut first = None;
    for p in pts {
        if first.is_some() {
            w.write_all(b",")?;
        }
        first.get_or_insert(p);
        point(w, p)?;
    }
    if let (true, Some(p)) = (close, first) {
        w.write_all(b",")?;
        point(w, p)?;
    }
    w.write_all(b"]")
}

/// Writes `[i,j,...]`.
pub fn indices<W: Write + ?Sized>(w: &mut W, ids: &[u32]) -> io::Result<()> {
    seq(w, ids, |w, &i| uint(w, u64::from(i)))
}

/// Writes `[[a,b,c],...]`: triangles, edges.
pub fn index_rows<W: Write + ?Sized, const N: usize>(
    w: &mut W,
    rows: &[[u32; N]],
) -> io::Result<()> {
    seq(w, rows, |w, r| indices(w, r))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_valid_json() {
        let mut out = Vec::new();
        let mut o = Object::begin(&mut out).unwrap();
        o.field("type", "hull").unwrap();
        o.field("vertices", &[4u32, 0, 7]).unwrap();
        o.field("faces", &vec![[0u32, 1, 2]]).unwrap();
        o.field("x", &0.1f64).unwrap();
        o.field_with("rows", |w| index_rows(w, &[[1u32, 2], [3, 4]]))
            .unwrap();
        o.field_with("ring", |w| points(w, [[0.5, -1.0], [2.0, 1e300]], true))
            .unwrap();
        o.end().unwrap();
        let s = String::from_utf8(out).unwrap();
        assert_eq!(
            s,
            "{\"type\": \"hull\", \"vertices\": [4,0,7], \"faces\": [[0,1,2]], \"x\": 0.1, \
             \"rows\": [[1,2],[3,4]], \"ring\": [[0.5,-1.0],[2.0,1e+300],[0.5,-1.0]]}\n"
        );
        let v: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert_eq!(v["vertices"][2], 7);
    }

    /// The streamed numbers are exactly serde_json's, and read back to the same bits.
    #[test]
    fn numbers_match_serde_json_and_round_trip() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let f = f64::from_bits(x);
            let mut ours = Vec::new();
            float(&mut ours, f).unwrap();
            assert_eq!(ours, serde_json::to_vec(&f).unwrap(), "{f:e}");
            if f.is_finite() {
                let back: f64 = std::str::from_utf8(&ours).unwrap().parse().unwrap();
                assert_eq!(back.to_bits(), f.to_bits());
            }
            let mut n = Vec::new();
            uint(&mut n, x).unwrap();
            assert_eq!(n, x.to_string().into_bytes());
        }
        let mut out = Vec::new();
        float(&mut out, f64::NAN).unwrap();
        assert_eq!(out, b"null");
    }

    #[test]
    fn keys_are_escaped_when_needed() {
        let mut out = Vec::new();
        let mut o = Object::begin(&mut out).unwrap();
        o.field("plain", &1).unwrap();
        o.field("quo\"te\\é\n", &2).unwrap();
        o.close().unwrap();
        assert_eq!(out, b"{\"plain\": 1, \"quo\\\"te\\\\\xc3\xa9\\n\": 2}");
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["quo\"te\\é\n"], 2);
    }

    #[test]
    fn formatted_points_are_the_same_text() {
        let pts = [[0.5, -1.0], [1e-300, 3.0], [2.0, 1e300]];
        let f = Formatted::new(&pts);
        for (i, &p) in pts.iter().enumerate() {
            let mut one = Vec::new();
            point(&mut one, p).unwrap();
            assert_eq!(f.get(i), one);
        }
        let (mut a, mut b) = (Vec::new(), Vec::new());
        f.ring(&mut a, &[2, 0, 1], true).unwrap();
        points(&mut b, [pts[2], pts[0], pts[1]], true).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn copied_properties() {
        let map: serde_json::Map<String, serde_json::Value> =
            serde_json::from_str(r#"{"name": "Lesotho", "site": 5, "pop": 2e6}"#).unwrap();
        let text = fields_text(&map, &["site"]);
        assert_eq!(text, ", \"name\": \"Lesotho\", \"pop\": 2000000.0");
        let mut out = Vec::new();
        let mut o = Object::begin(&mut out).unwrap();
        o.raw_fields(&text).unwrap();
        o.field("site", &1).unwrap();
        o.close().unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(
            (v["name"].as_str(), v["site"].as_u64()),
            (Some("Lesotho"), Some(1))
        );
    }
}
