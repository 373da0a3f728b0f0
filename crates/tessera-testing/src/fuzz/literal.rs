//! Inputs as paste-ready Rust literals, for panic messages and regression tests.

use std::fmt::Write as _;

/// A coordinate as a Rust expression that reproduces it exactly (`{:?}` of a finite `f64` is
/// the shortest round-trip literal).
///
/// ```
/// use tessera_testing::fuzz::coordinate_literal;
/// assert_eq!(coordinate_literal(0.1), "0.1");
/// assert_eq!(coordinate_literal(-0.0), "-0.0");
/// assert_eq!(coordinate_literal(f64::NAN), "f64::NAN");
/// assert_eq!(coordinate_literal(f64::NEG_INFINITY), "f64::NEG_INFINITY");
/// ```
pub fn coordinate_literal(x: f64) -> String {
    if x.is_nan() {
        "f64::NAN".into()
    } else if x == f64::INFINITY {
        "f64::INFINITY".into()
    } else if x == f64::NEG_INFINITY {
        "f64::NEG_INFINITY".into()
    } else {
        format!("{x:?}")
    }
}

/// Points as a paste-ready Rust array literal, `[[x, y], ...]`.
///
/// ```
/// let s = tessera_testing::fuzz::points_literal(&[[1.0, 2.5], [0.0, -1e-300]]);
/// assert_eq!(s, "[[1.0, 2.5], [0.0, -1e-300]]");
/// ```
pub fn points_literal<const D: usize>(points: &[[f64; D]]) -> String {
    let mut s = String::from("[");
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            s.push_str(", ");
        }
        s.push('[');
        for (k, &c) in p.iter().enumerate() {
            if k > 0 {
                s.push_str(", ");
            }
            s.push_str(&coordinate_literal(c));
        }
        s.push(']');
    }
    s.push(']');
    s
}

/// A hex dump of `data` as a Rust byte-string literal, for regression tests.
///
/// ```
/// assert_eq!(tessera_testing::fuzz::bytes_literal(&[0, 65, 255]), "b\"\\x00\\x41\\xff\"");
/// ```
pub fn bytes_literal(data: &[u8]) -> String {
    let mut s = String::from("b\"");
    for b in data {
        let _ = write!(s, "\\x{b:02x}");
    }
    s.push('"');
    s
}

/// Rings as a paste-ready Rust literal of a `&[Vec<[f64; 2]>]`, `&[vec![[x, y], ...], ...]`.
///
/// ```
/// let s = tessera_testing::fuzz::rings_literal(&[vec![[0.0, 0.0], [1.0, 0.5]]]);
/// assert_eq!(s, "&[vec![[0.0, 0.0], [1.0, 0.5]]]");
/// ```
pub fn rings_literal(rings: &[Vec<[f64; 2]>]) -> String {
    let parts: Vec<String> = rings
        .iter()
        .map(|r| format!("vec!{}", points_literal(r)))
        .collect();
    format!("&[{}]", parts.join(", "))
}
