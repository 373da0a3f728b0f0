//! The INTERFACE.md `json` output, written field by field so that big arrays (10^6 faces)
//! stream through serde_json without building a `Value` tree.

use serde::Serialize;
use std::io::{self, Write};

/// A JSON object being written: `{"k": v, ...}` on one line.
pub struct Object<'w> {
    w: &'w mut dyn Write,
    first: bool,
}

impl<'w> Object<'w> {
    /// Starts an object.
    pub fn begin(w: &'w mut dyn Write) -> io::Result<Self> {
        w.write_all(b"{")?;
        Ok(Object { w, first: true })
    }

    /// Writes `"key": value`.
    pub fn field<T: Serialize + ?Sized>(&mut self, key: &str, value: &T) -> io::Result<()> {
        if !self.first {
            self.w.write_all(b", ")?;
        }
        self.first = false;
        serde_json::to_writer(&mut *self.w, key)?;
        self.w.write_all(b": ")?;
        serde_json::to_writer(&mut *self.w, value)?;
        Ok(())
    }

    /// Closes the object and ends the line.
    pub fn end(self) -> io::Result<()> {
        self.w.write_all(b"}\n")
    }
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
        o.end().unwrap();
        let s = String::from_utf8(out).unwrap();
        assert_eq!(
            s,
            "{\"type\": \"hull\", \"vertices\": [4,0,7], \"faces\": [[0,1,2]], \"x\": 0.1}\n"
        );
        let v: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert_eq!(v["vertices"][2], 7);
    }
}
