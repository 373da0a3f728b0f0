//! Choosing formats: from the file extension, or (for standard input and unknown extensions) by
//! looking at the first bytes.

use super::InputFormat;
use std::path::Path;

/// The input format named by a path's extension, if it is one we read.
pub fn input_from_extension(path: &Path) -> Option<InputFormat> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    Some(match ext.as_str() {
        "txt" | "xyz" | "csv" | "tsv" | "pts" => InputFormat::Text,
        "geojson" | "json" => InputFormat::GeoJson,
        "ply" => InputFormat::Ply,
        "obj" => InputFormat::Obj,
        "off" => InputFormat::Off,
        _ => return None,
    })
}

/// Guesses the format from the first bytes of the content: `{`/`[` is JSON, `ply` PLY, a
/// keyword ending in `OFF` is OFF, a line starting `v ` is OBJ, anything else text.
pub fn input_from_content(head: &[u8]) -> InputFormat {
    let text = String::from_utf8_lossy(&head[..head.len().min(4096)]);
    let trimmed = text.trim_start();
    if trimmed.starts_with('{') || trimmed.starts_with('[') {
        return InputFormat::GeoJson;
    }
    if trimmed.starts_with("ply") {
        return InputFormat::Ply;
    }
    let first_word = trimmed.split_ascii_whitespace().next().unwrap_or("");
    if first_word.ends_with("OFF") && first_word.len() <= 5 {
        return InputFormat::Off;
    }
    let obj = text.lines().any(|l| {
        let l = l.trim_start();
        l.starts_with("v ") || l.starts_with("vn ") || l.starts_with("f ")
    });
    if obj {
        return InputFormat::Obj;
    }
    InputFormat::Text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extensions_and_sniffing() {
        assert_eq!(
            input_from_extension(Path::new("a.CSV")),
            Some(InputFormat::Text)
        );
        assert_eq!(
            input_from_extension(Path::new("a.geojson")),
            Some(InputFormat::GeoJson)
        );
        assert_eq!(input_from_extension(Path::new("a.dat")), None);
        assert_eq!(input_from_content(b"  {\"type\""), InputFormat::GeoJson);
        assert_eq!(input_from_content(b"ply\nformat"), InputFormat::Ply);
        assert_eq!(input_from_content(b"OFF\n3 1 0"), InputFormat::Off);
        assert_eq!(input_from_content(b"# x\nv 1 2 3\n"), InputFormat::Obj);
        assert_eq!(input_from_content(b"1 2\n3 4\n"), InputFormat::Text);
        assert_eq!(input_from_content(b""), InputFormat::Text);
    }
}
