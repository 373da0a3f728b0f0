//! SVG pictures that read at a glance at any data scale and point count.
//!
//! Data coordinates are mapped to a fixed pixel canvas (about 1000 px across, y up, equal
//! scale on both axes), so stroke widths and point radii are in pixels, never in data units:
//! the same picture comes out for coordinates around 1e-300 or 1e300. At most [`MAX_POINTS`]
//! input points are drawn (a seeded sample, said in the caption); hull vertices are always
//! drawn. The mapping works on half-coordinates so that spans up to 2·f64::MAX stay finite.

use std::fmt::Write as _;
use tessera::predicates::{orient2d, Orientation};

/// At most this many input points are drawn as dots.
pub const MAX_POINTS: usize = 20_000;

const CANVAS: f64 = 1000.0;
const MARGIN: f64 = 40.0;
const CAPTION_LINE: f64 = 20.0;

/// Something drawn on top of the hull, with a legend entry.
pub struct Overlay {
    /// Legend text ("diameter 12.5").
    pub label: String,
    /// Stroke colour (CSS).
    pub color: &'static str,
    /// The polyline or polygon, in data coordinates.
    pub path: Vec<[f64; 2]>,
    /// Closed polygon (true) or open polyline.
    pub closed: bool,
}

/// A 2D picture: points, their hull (indices, counter-clockwise) and overlays.
pub struct Scene<'a> {
    /// All input points.
    pub points: &'a [[f64; 2]],
    /// The hull polygon as indices into `points`.
    pub hull: &'a [u32],
    /// Extra shapes (diameter, rectangle, ...).
    pub overlays: Vec<Overlay>,
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// Maps data coordinates to canvas pixels.
struct Frame {
    x0: f64,
    y1: f64,
    scale: f64,
    off_x: f64,
    off_y: f64,
    width: f64,
    height: f64,
}

impl Frame {
    fn new(bbox: [[f64; 2]; 2], caption_lines: usize) -> Frame {
        let [[x0, y0], [x1, y1]] = bbox;
        let hw = x1 * 0.5 - x0 * 0.5;
        let hh = y1 * 0.5 - y0 * 0.5;
        let span = hw.max(hh);
        let scale = if span > 0.0 { CANVAS / span } else { 1.0 };
        let inner_w = hw * scale;
        let inner_h = hh * scale;
        // Flat data (one row of points) still gets a visible band.
        let band = 120.0;
        let width = inner_w.max(band) + 2.0 * MARGIN;
        let height = inner_h.max(band) + 2.0 * MARGIN + CAPTION_LINE * caption_lines as f64;
        Frame {
            x0,
            y1,
            scale,
            off_x: MARGIN + (inner_w.max(band) - inner_w) * 0.5,
            off_y: MARGIN + (inner_h.max(band) - inner_h) * 0.5,
            width,
            height,
        }
    }

    fn map(&self, p: [f64; 2]) -> (f64, f64) {
        (
            self.off_x + (p[0] * 0.5 - self.x0 * 0.5) * self.scale,
            self.off_y + (self.y1 * 0.5 - p[1] * 0.5) * self.scale,
        )
    }
}

fn bbox(points: impl Iterator<Item = [f64; 2]>) -> Option<[[f64; 2]; 2]> {
    let mut b: Option<[[f64; 2]; 2]> = None;
    for p in points {
        let e = b.get_or_insert([p, p]);
        for k in 0..2 {
            e[0][k] = e[0][k].min(p[k]);
            e[1][k] = e[1][k].max(p[k]);
        }
    }
    b
}

/// XML-escapes text content and attribute values.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Knuth's selection sampling (Algorithm S): `k` of `n` indices, ascending, each subset equally
/// likely, one pass and no memory beyond the output. Seeded, so pictures are reproducible.
pub fn sample(n: usize, k: usize, seed: u64) -> Vec<usize> {
    if k >= n {
        return (0..n).collect();
    }
    let mut state = seed;
    let mut next = move || {
        // splitmix64
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = Vec::with_capacity(k);
    for i in 0..n {
        let left = (n - i) as f64;
        let need = (k - out.len()) as f64;
        if left * next() < need {
            out.push(i);
            if out.len() == k {
                break;
            }
        }
    }
    out
}

const SAMPLE_SEED: u64 = 0x7e55_e7a0;

fn header(out: &mut String, f: &Frame) {
    let _ = writeln!(
        out,
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {w:.0} {h:.0}" width="{w:.0}" height="{h:.0}" font-family="Helvetica, Arial, sans-serif">"##,
        w = f.width.ceil(),
        h = f.height.ceil()
    );
    let _ = writeln!(
        out,
        r##"<rect width="100%" height="100%" fill="#ffffff"/>"##
    );
}

fn dots(out: &mut String, f: &Frame, points: impl Iterator<Item = [f64; 2]>, r: f64, style: &str) {
    let _ = writeln!(out, "<g {style}>");
    for p in points {
        let (x, y) = f.map(p);
        let _ = writeln!(out, r#"<circle cx="{x:.1}" cy="{y:.1}" r="{r:.2}"/>"#);
    }
    let _ = writeln!(out, "</g>");
}

fn path_d(f: &Frame, pts: &[[f64; 2]], closed: bool) -> String {
    let mut d = String::new();
    for (k, p) in pts.iter().enumerate() {
        let (x, y) = f.map(*p);
        let _ = write!(d, "{}{x:.1} {y:.1} ", if k == 0 { "M" } else { "L" });
    }
    if closed {
        d.push('Z');
    }
    d
}

fn caption(out: &mut String, f: &Frame, lines: &[String]) {
    let base = f.height - CAPTION_LINE * lines.len() as f64 - 6.0;
    for (k, line) in lines.iter().enumerate() {
        let (size, fill) = if k == 0 {
            (14, "#222222")
        } else {
            (13, "#555555")
        };
        let _ = writeln!(
            out,
            r##"<text x="{MARGIN}" y="{:.0}" font-size="{size}" fill="{fill}">{}</text>"##,
            base + CAPTION_LINE * (k as f64 + 1.0),
            escape(line)
        );
    }
}

fn point_radius(drawn: usize) -> f64 {
    (3.0 * (2000.0 / drawn.max(1) as f64).sqrt()).clamp(0.8, 3.5)
}

/// Renders a 2D scene.
pub fn render(scene: &Scene<'_>) -> String {
    let pts = scene.points;
    let all = pts
        .iter()
        .copied()
        .chain(scene.overlays.iter().flat_map(|o| o.path.iter().copied()));
    let b = bbox(all).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
    let mut lines = scene.caption.clone();
    let chosen = sample(pts.len(), MAX_POINTS, SAMPLE_SEED);
    let mut info = format!("{} points", pts.len());
    if chosen.len() < pts.len() {
        let _ = write!(info, " ({} drawn: a seeded sample)", chosen.len());
    }
    let _ = write!(info, ", {} hull vertices", scene.hull.len());
    for o in &scene.overlays {
        let _ = write!(info, "; {}", o.label);
    }
    lines.push(info);
    let f = Frame::new(b, lines.len());
    let mut out = String::with_capacity(64 * chosen.len() + 4096);
    header(&mut out, &f);
    dots(
        &mut out,
        &f,
        chosen.iter().map(|&i| pts[i]),
        point_radius(chosen.len()),
        r##"fill="#5b6f95" fill-opacity="0.55""##,
    );
    let ring: Vec<[f64; 2]> = scene.hull.iter().map(|&i| pts[i as usize]).collect();
    if ring.len() >= 2 {
        let _ = writeln!(
            out,
            r##"<path class="hull" d="{}" fill="#f4a261" fill-opacity="0.22" stroke="#d1495b" stroke-width="2.5" stroke-linejoin="round"/>"##,
            path_d(&f, &ring, ring.len() >= 3)
        );
    }
    for o in &scene.overlays {
        // Closed shapes (rectangles) dashed, open ones (segments) solid with end marks.
        let dash = if o.closed {
            r#" stroke-dasharray="8 5""#
        } else {
            ""
        };
        let _ = writeln!(
            out,
            r##"<path class="overlay" d="{}" fill="none" stroke="{}" stroke-width="2.2"{dash}/>"##,
            path_d(&f, &o.path, o.closed),
            o.color
        );
        if !o.closed {
            let style = format!(r#"fill="{}""#, o.color);
            dots(&mut out, &f, o.path.iter().copied(), 4.5, &style);
        }
    }
    dots(
        &mut out,
        &f,
        ring.iter().copied(),
        3.5,
        r##"class="hull-vertices" fill="#d1495b""##,
    );
    // A small legend, top left.
    let mut y = MARGIN * 0.5 + 4.0;
    let mut legend = vec![("convex hull", "#d1495b")];
    legend.extend(scene.overlays.iter().map(|o| (o.label.as_str(), o.color)));
    for (label, color) in legend {
        let _ = writeln!(
            out,
            r##"<line x1="8" y1="{y:.0}" x2="26" y2="{y:.0}" stroke="{color}" stroke-width="3"/><text x="30" y="{:.0}" font-size="12" fill="#333333">{}</text>"##,
            y + 4.0,
            escape(label)
        );
        y += 16.0;
    }
    caption(&mut out, &f, &lines);
    out.push_str("</svg>\n");
    out
}

/// Renders a 3D hull as an orthographic view from above (+z, x right, y up): faces facing the
/// viewer drawn bold and lightly filled, the back faces thin and light underneath. Facing is
/// decided exactly, by the orientation of the projected triangle.
pub fn render3(
    points: &[[f64; 3]],
    faces: &[[u32; 3]],
    hull_vertices: &[u32],
    caption_lines: Vec<String>,
) -> String {
    let xy = |i: u32| {
        let p = points[i as usize];
        [p[0], p[1]]
    };
    let b = bbox(points.iter().map(|p| [p[0], p[1]])).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
    let mut lines = caption_lines;
    let chosen = sample(points.len(), MAX_POINTS, SAMPLE_SEED);
    let mut info = format!("{} points", points.len());
    if chosen.len() < points.len() {
        let _ = write!(info, " ({} drawn: a seeded sample)", chosen.len());
    }
    let _ = write!(
        info,
        ", {} hull vertices, {} faces; view from +z (x right, y up), back faces light",
        hull_vertices.len(),
        faces.len()
    );
    lines.push(info);
    let f = Frame::new(b, lines.len());
    let mut out = String::new();
    header(&mut out, &f);
    dots(
        &mut out,
        &f,
        chosen.iter().map(|&i| [points[i][0], points[i][1]]),
        point_radius(chosen.len()),
        r##"fill="#5b6f95" fill-opacity="0.35""##,
    );
    let (mut front, mut back) = (String::new(), String::new());
    let mut on_front = vec![false; points.len()];
    for t in faces {
        let [a, b2, c] = t.map(xy);
        let d = path_d(&f, &[a, b2, c], true);
        let target = if orient2d(a, b2, c) == Orientation::Ccw {
            for &i in t {
                on_front[i as usize] = true;
            }
            &mut front
        } else {
            &mut back
        };
        let _ = write!(target, "{d} ");
    }
    let _ = writeln!(
        out,
        r##"<path class="back-faces" d="{back}" fill="none" stroke="#9aa5b1" stroke-width="0.8" stroke-opacity="0.7" stroke-dasharray="3 3"/>"##
    );
    let (seen, hidden): (Vec<u32>, Vec<u32>) =
        hull_vertices.iter().partition(|&&i| on_front[i as usize]);
    dots(
        &mut out,
        &f,
        hidden.iter().map(|&i| xy(i)),
        2.0,
        r##"class="hidden-vertices" fill="#9aa5b1""##,
    );
    let _ = writeln!(
        out,
        r##"<path class="front-faces" d="{front}" fill="#f4a261" fill-opacity="0.12" stroke="#d1495b" stroke-width="1.3" stroke-linejoin="round"/>"##
    );
    dots(
        &mut out,
        &f,
        seen.iter().map(|&i| xy(i)),
        2.5,
        r##"class="hull-vertices" fill="#d1495b""##,
    );
    caption(&mut out, &f, &lines);
    out.push_str("</svg>\n");
    out
}

/// At most this many triangles are drawn (about 40 bytes each); past it the picture shows the
/// points and the hull and says why, since a million triangles at 1000 px is a solid blot.
pub const MAX_TRIANGLES: usize = 200_000;

/// A 2D triangulation picture: triangles (indices, counter-clockwise), the boundary and the
/// points; optionally each triangle filled by its smallest angle.
pub struct TriangleScene<'a> {
    /// All input points.
    pub points: &'a [[f64; 2]],
    /// The triangles as indices into `points`.
    pub triangles: &'a [[u32; 3]],
    /// The boundary (all hull vertices, counter-clockwise) as indices into `points`.
    pub hull: &'a [u32],
    /// The smallest angle of each triangle in degrees, to fill triangles on a colour ramp.
    pub min_angles: Option<&'a [f64]>,
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// The fill for a smallest angle: red (0°) through yellow (30°) to green (60°, equilateral).
pub fn angle_color(deg: f64) -> String {
    let t = (deg / 60.0).clamp(0.0, 1.0);
    let stops = [
        (0.0, [215, 48, 39]),
        (0.5, [254, 224, 139]),
        (1.0, [26, 152, 80]),
    ];
    let (lo, hi) = if t <= 0.5 {
        (stops[0], stops[1])
    } else {
        (stops[1], stops[2])
    };
    let u = (t - lo.0) / (hi.0 - lo.0);
    let c: Vec<u8> = (0..3)
        .map(|k| (f64::from(lo.1[k]) + u * (f64::from(hi.1[k]) - f64::from(lo.1[k]))).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// A triangulated polygon picture: the triangles, the polygons' rings (outer boundaries and
/// holes) and the points.
pub struct PolygonScene<'a> {
    /// All input points.
    pub points: &'a [[f64; 2]],
    /// The triangles as indices into `points`.
    pub triangles: &'a [[u32; 3]],
    /// Every ring of every polygon (outer boundaries and holes) as indices into `points`.
    pub rings: &'a [Vec<u32>],
    /// How many polygons the rings make (for the caption).
    pub polygons: usize,
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// What a triangle picture draws bold and how the legend and caption name it.
struct Boundary<'a> {
    /// Closed rings (or one open path of fewer than 3 points) as indices into the points.
    rings: Vec<&'a [u32]>,
    /// The caption's count ("4 hull vertices").
    count: String,
    /// The legend entry ("convex hull").
    label: &'static str,
    /// The path's class attribute.
    class: &'static str,
}

/// Renders a triangulation: thin triangle edges (or angle-coloured fills with a legend), the
/// hull bold, the points on top.
pub fn render_triangulation(scene: &TriangleScene<'_>) -> String {
    let boundary = Boundary {
        rings: vec![scene.hull],
        count: format!("{} hull vertices", scene.hull.len()),
        label: "convex hull",
        class: "hull",
    };
    render_triangles(scene, &boundary)
}

/// Renders a triangulated polygon: the triangles, every ring bold (labelled as the polygon's
/// boundary, not a hull), the points on top.
pub fn render_polygon(scene: &PolygonScene<'_>) -> String {
    let s = |k: usize| if k == 1 { "" } else { "s" };
    let holes = scene.rings.len().saturating_sub(scene.polygons);
    let boundary = Boundary {
        rings: scene.rings.iter().map(Vec::as_slice).collect(),
        count: format!(
            "{} polygon{}, {} hole{}",
            scene.polygons,
            s(scene.polygons),
            holes,
            s(holes)
        ),
        label: "polygon boundary (outer rings and holes)",
        class: "boundary",
    };
    let tri = TriangleScene {
        points: scene.points,
        triangles: scene.triangles,
        hull: &[],
        min_angles: None,
        caption: scene.caption.clone(),
    };
    render_triangles(&tri, &boundary)
}

fn render_triangles(scene: &TriangleScene<'_>, boundary: &Boundary<'_>) -> String {
    let pts = scene.points;
    let b = bbox(pts.iter().copied()).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
    let mut lines = scene.caption.clone();
    let chosen = sample(pts.len(), MAX_POINTS, SAMPLE_SEED);
    let mut info = format!("{} points", pts.len());
    if chosen.len() < pts.len() {
        let _ = write!(info, " ({} drawn: a seeded sample)", chosen.len());
    }
    let _ = write!(
        info,
        ", {} triangles, {}",
        scene.triangles.len(),
        boundary.count
    );
    let drawn = scene.triangles.len() <= MAX_TRIANGLES;
    if !drawn {
        let _ = write!(
            info,
            " (triangles not drawn: more than {MAX_TRIANGLES}; points and {} shown)",
            boundary.label
        );
    }
    lines.push(info);
    let f = Frame::new(b, lines.len());
    let mut out = String::with_capacity(
        if drawn { 48 * scene.triangles.len() } else { 0 } + 64 * chosen.len() + 4096,
    );
    header(&mut out, &f);
    let corners = |t: &[u32; 3]| t.map(|i| pts[i as usize]);
    let stroke_w = (1.2 * (2000.0 / scene.triangles.len().max(1) as f64).sqrt()).clamp(0.25, 1.0);
    match scene.min_angles.filter(|_| drawn) {
        _ if !drawn => {}
        Some(angles) => {
            let _ = writeln!(
                out,
                r##"<g class="triangles" stroke="#ffffff" stroke-width="{stroke_w:.2}" stroke-linejoin="round">"##
            );
            for (t, a) in scene.triangles.iter().zip(angles) {
                let _ = writeln!(
                    out,
                    r#"<path d="{}" fill="{}"/>"#,
                    path_d(&f, &corners(t), true),
                    angle_color(*a)
                );
            }
            let _ = writeln!(out, "</g>");
        }
        None => {
            let mut d = String::with_capacity(48 * scene.triangles.len());
            for t in scene.triangles {
                d.push_str(&path_d(&f, &corners(t), true));
                d.push(' ');
            }
            let _ = writeln!(
                out,
                r##"<path class="triangles" d="{d}" fill="#f4a261" fill-opacity="0.10" stroke="#2b4162" stroke-width="{stroke_w:.2}" stroke-linejoin="round"/>"##
            );
        }
    }
    let d: Vec<String> = boundary
        .rings
        .iter()
        .filter(|r| r.len() >= 2)
        .map(|r| {
            let ring: Vec<[f64; 2]> = r.iter().map(|&i| pts[i as usize]).collect();
            path_d(&f, &ring, ring.len() >= 3 && !scene.triangles.is_empty())
        })
        .collect();
    if !d.is_empty() {
        let _ = writeln!(
            out,
            r##"<path class="{}" d="{}" fill="none" stroke="#d1495b" stroke-width="2.5" stroke-linejoin="round"/>"##,
            boundary.class,
            d.join(" ")
        );
    }
    dots(
        &mut out,
        &f,
        chosen.iter().map(|&i| pts[i]),
        point_radius(chosen.len()).min(2.5),
        r##"class="points" fill="#1d2d44""##,
    );
    let y = MARGIN * 0.5 + 4.0;
    let _ = writeln!(
        out,
        r##"<line x1="8" y1="{y:.0}" x2="26" y2="{y:.0}" stroke="#d1495b" stroke-width="3"/><text x="30" y="{:.0}" font-size="12" fill="#333333">{}</text>"##,
        y + 4.0,
        boundary.label
    );
    if scene.min_angles.is_some() && drawn {
        // A colour bar: smallest angle of the triangle, 0° to 60°.
        let x0 = (40.0 + 7.0 * boundary.label.len() as f64).max(150.0);
        let (y0, w, h) = (y - 6.0, 180.0, 12.0);
        let _ = writeln!(
            out,
            r##"<defs><linearGradient id="angle-ramp" x1="0" x2="1" y1="0" y2="0"><stop offset="0" stop-color="{}"/><stop offset="0.5" stop-color="{}"/><stop offset="1" stop-color="{}"/></linearGradient></defs>"##,
            angle_color(0.0),
            angle_color(30.0),
            angle_color(60.0)
        );
        let _ = writeln!(
            out,
            r##"<g class="legend"><rect x="{x0}" y="{y0:.0}" width="{w}" height="{h}" fill="url(#angle-ramp)" stroke="#555555" stroke-width="0.5"/><text x="{x0}" y="{:.0}" font-size="11" fill="#333333">0°</text><text x="{:.0}" y="{:.0}" font-size="11" fill="#333333" text-anchor="middle">30°</text><text x="{:.0}" y="{:.0}" font-size="11" fill="#333333" text-anchor="end">60°</text><text x="{:.0}" y="{:.0}" font-size="12" fill="#333333">smallest angle of the triangle</text></g>"##,
            y0 + h + 12.0,
            x0 + w / 2.0,
            y0 + h + 12.0,
            x0 + w,
            y0 + h + 12.0,
            x0 + w + 8.0,
            y + 4.0
        );
    }
    caption(&mut out, &f, &lines);
    out.push_str("</svg>\n");
    out
}

/// A graph picture: straight edges between points (a spanning tree, a proximity graph).
pub struct GraphScene<'a> {
    /// All input points.
    pub points: &'a [[f64; 2]],
    /// The edges as index pairs into `points`.
    pub edges: &'a [[u32; 2]],
    /// Legend text for the edges ("minimum spanning tree, length 12.5").
    pub label: String,
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// At most this many edges are drawn.
pub const MAX_EDGES: usize = 300_000;

/// Renders a graph: the edges, then the points on top, a legend and the caption.
pub fn render_graph(scene: &GraphScene<'_>) -> String {
    let pts = scene.points;
    let b = bbox(pts.iter().copied()).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
    let mut lines = scene.caption.clone();
    let chosen = sample(pts.len(), MAX_POINTS, SAMPLE_SEED);
    let mut info = format!("{} points", pts.len());
    if chosen.len() < pts.len() {
        let _ = write!(info, " ({} drawn: a seeded sample)", chosen.len());
    }
    let _ = write!(info, ", {} edges", scene.edges.len());
    let drawn = scene.edges.len() <= MAX_EDGES;
    if !drawn {
        let _ = write!(info, " (edges not drawn: more than {MAX_EDGES})");
    }
    lines.push(info);
    let f = Frame::new(b, lines.len());
    let mut out = String::with_capacity(
        if drawn { 40 * scene.edges.len() } else { 0 } + 64 * chosen.len() + 4096,
    );
    header(&mut out, &f);
    if drawn {
        let stroke_w = (1.5 * (2000.0 / scene.edges.len().max(1) as f64).sqrt()).clamp(0.4, 2.0);
        let mut d = String::with_capacity(40 * scene.edges.len());
        for e in scene.edges {
            d.push_str(&path_d(
                &f,
                &[pts[e[0] as usize], pts[e[1] as usize]],
                false,
            ));
            d.push(' ');
        }
        let _ = writeln!(
            out,
            r##"<path class="edges" d="{d}" fill="none" stroke="#2a9d8f" stroke-width="{stroke_w:.2}" stroke-linecap="round"/>"##
        );
    }
    dots(
        &mut out,
        &f,
        chosen.iter().map(|&i| pts[i]),
        point_radius(chosen.len()).min(2.5),
        r##"class="points" fill="#1d2d44""##,
    );
    let y = MARGIN * 0.5 + 4.0;
    let _ = writeln!(
        out,
        r##"<line x1="8" y1="{y:.0}" x2="26" y2="{y:.0}" stroke="#2a9d8f" stroke-width="3"/><text x="30" y="{:.0}" font-size="12" fill="#333333">{}</text>"##,
        y + 4.0,
        escape(&scene.label)
    );
    caption(&mut out, &f, &lines);
    out.push_str("</svg>\n");
    out
}

/// A picture of polygonal cells (Voronoi cells, fracture pieces): each cell filled in its own
/// light colour, the region's outline, the sites on top.
pub struct CellScene<'a> {
    /// The sites (drawn as dots; a seeded sample when many).
    pub sites: &'a [[f64; 2]],
    /// Each cell: its site and its rings (parts counter-clockwise, holes clockwise).
    pub cells: Vec<(u32, Vec<Vec<[f64; 2]>>)>,
    /// The region's rings, drawn as a bold outline.
    pub outline: &'a [Vec<[f64; 2]>],
    /// Legend text ("1000 cells clipped to the box").
    pub label: String,
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// At most this many cells are filled.
pub const MAX_CELLS: usize = 100_000;

/// A light colour for cell `k`: hues spread by the golden angle, so neighbours differ.
pub fn cell_color(k: u32) -> String {
    let hue = (f64::from(k) * 137.507_764) % 360.0;
    format!("hsl({hue:.0},62%,82%)")
}

/// Renders cells: the fills (even-odd, so holes show), the outline, the sites, a legend.
pub fn render_cells(scene: &CellScene<'_>) -> String {
    let all = scene
        .outline
        .iter()
        .flatten()
        .copied()
        .chain(
            scene
                .cells
                .iter()
                .flat_map(|c| c.1.iter().flatten().copied()),
        )
        .chain(scene.sites.iter().copied());
    let b = bbox(all).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
    let mut lines = scene.caption.clone();
    let chosen = sample(scene.sites.len(), MAX_POINTS, SAMPLE_SEED);
    let mut info = format!("{} sites", scene.sites.len());
    if chosen.len() < scene.sites.len() {
        let _ = write!(info, " ({} drawn: a seeded sample)", chosen.len());
    }
    let _ = write!(info, ", {} cells", scene.cells.len());
    let drawn = scene.cells.len() <= MAX_CELLS;
    if !drawn {
        let _ = write!(info, " (not filled: more than {MAX_CELLS})");
    }
    lines.push(info);
    let f = Frame::new(b, lines.len());
    let mut out = String::with_capacity(if drawn { 200 * scene.cells.len() } else { 0 } + 4096);
    header(&mut out, &f);
    if drawn {
        let stroke_w = (1.2 * (2000.0 / scene.cells.len().max(1) as f64).sqrt()).clamp(0.3, 1.5);
        let _ = writeln!(
            out,
            r##"<g class="cells" stroke="#3d405b" stroke-width="{stroke_w:.2}" stroke-linejoin="round" fill-rule="evenodd">"##
        );
        for (site, rings) in &scene.cells {
            let d: Vec<String> = rings.iter().map(|r| path_d(&f, r, true)).collect();
            let _ = writeln!(
                out,
                r#"<path d="{}" fill="{}"><title>site {site}</title></path>"#,
                d.join(" "),
                cell_color(*site)
            );
        }
        let _ = writeln!(out, "</g>");
    }
    let outline: Vec<String> = scene.outline.iter().map(|r| path_d(&f, r, true)).collect();
    let _ = writeln!(
        out,
        r##"<path class="outline" d="{}" fill="none" stroke="#1d2d44" stroke-width="2.2" stroke-linejoin="round"/>"##,
        outline.join(" ")
    );
    dots(
        &mut out,
        &f,
        chosen.iter().map(|&i| scene.sites[i]),
        point_radius(chosen.len()).min(2.5),
        r##"class="sites" fill="#1d2d44""##,
    );
    let y = MARGIN * 0.5 + 4.0;
    let _ = writeln!(
        out,
        r##"<rect x="8" y="{:.0}" width="18" height="10" fill="{}" stroke="#3d405b"/><text x="30" y="{:.0}" font-size="12" fill="#333333">{}</text>"##,
        y - 5.0,
        cell_color(1),
        y + 4.0,
        escape(&scene.label)
    );
    caption(&mut out, &f, &lines);
    out.push_str("</svg>\n");
    out
}

/// A medial-axis picture: the shape (filled, holes even-odd), its boundary samples, the axis
/// polylines and the largest inscribed circle.
pub struct MedialScene<'a> {
    /// The shape's rings (outer and holes of every polygon), in data coordinates.
    pub rings: &'a [Vec<[f64; 2]>],
    /// The boundary samples.
    pub samples: &'a [[f64; 2]],
    /// The axis polylines.
    pub polylines: &'a [Vec<[f64; 2]>],
    /// The radius at each polyline vertex (same shape as `polylines`).
    pub radii: &'a [Vec<f64>],
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// Renders a medial axis: the shape lightly filled with its outline, the samples as small
/// dots, the axis bold on top, and the largest inscribed circle dashed around its centre.
pub fn render_medial(scene: &MedialScene<'_>) -> String {
    let outline = scene.rings.iter().flatten().copied();
    let b = bbox(outline.chain(scene.samples.iter().copied())).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
    let mut lines = scene.caption.clone();
    let widest = scene
        .polylines
        .iter()
        .zip(scene.radii)
        .flat_map(|(l, r)| l.iter().copied().zip(r.iter().copied()))
        .filter(|(_, r)| r.is_finite())
        .max_by(|a, b| a.1.total_cmp(&b.1));
    // The legend goes under the picture, where it cannot cover the shape.
    let mut legend = "red: medial axis; blue: the shape and its boundary samples".to_string();
    if let Some((_, r)) = widest {
        let _ = write!(
            legend,
            "; dashed green: largest inscribed circle, radius {r:.6}"
        );
    }
    lines.push(legend);
    let chosen = sample(scene.samples.len(), MAX_POINTS, SAMPLE_SEED);
    if chosen.len() < scene.samples.len() {
        lines.push(format!(
            "{} of {} samples drawn (a seeded sample)",
            chosen.len(),
            scene.samples.len()
        ));
    }
    let f = Frame::new(b, lines.len());
    let mut out = String::with_capacity(64 * chosen.len() + 4096);
    header(&mut out, &f);
    let mut d = String::new();
    for r in scene.rings {
        d.push_str(&path_d(&f, r, true));
        d.push(' ');
    }
    let _ = writeln!(
        out,
        r##"<path class="shape" d="{d}" fill="#8ab6d6" fill-opacity="0.25" fill-rule="evenodd" stroke="#2b4162" stroke-width="1.6" stroke-linejoin="round"/>"##
    );
    dots(
        &mut out,
        &f,
        chosen.iter().map(|&i| scene.samples[i]),
        point_radius(chosen.len()).min(1.8),
        r##"class="samples" fill="#2b4162" fill-opacity="0.7""##,
    );
    // The largest inscribed circle: where the axis is widest.
    if let Some((c, r)) = widest {
        let (x, y) = f.map(c);
        let _ = writeln!(
            out,
            r##"<circle class="inscribed" cx="{x:.1}" cy="{y:.1}" r="{:.1}" fill="none" stroke="#2a9d8f" stroke-width="1.4" stroke-dasharray="6 4"/>"##,
            r * 0.5 * f.scale
        );
    }
    let mut axis = String::new();
    for l in scene.polylines {
        if l.len() == 1 {
            continue;
        }
        axis.push_str(&path_d(&f, l, false));
        axis.push(' ');
    }
    let _ = writeln!(
        out,
        r##"<path class="axis" d="{axis}" fill="none" stroke="#d1495b" stroke-width="2.4" stroke-linecap="round" stroke-linejoin="round"/>"##
    );
    // One-point axes (a disk) as a dot.
    let single = scene
        .polylines
        .iter()
        .filter(|l| l.len() == 1)
        .map(|l| l[0]);
    dots(
        &mut out,
        &f,
        single,
        4.0,
        r##"class="axis-points" fill="#d1495b""##,
    );
    caption(&mut out, &f, &lines);
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_is_exact_sized_sorted_and_seeded() {
        let s = sample(100_000, 20_000, 1);
        assert_eq!(s.len(), 20_000);
        assert!(s.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(s, sample(100_000, 20_000, 1));
        assert_eq!(sample(5, 10, 1), vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn same_picture_at_every_scale() {
        let base = [[0.0, 0.0], [2.0, 0.0], [1.0, 1.0], [1.0, 0.3]];
        let draw = |s: f64| {
            let pts: Vec<[f64; 2]> = base.iter().map(|p| [p[0] * s, p[1] * s]).collect();
            render(&Scene {
                points: &pts,
                hull: &[0, 1, 2],
                overlays: vec![],
                caption: vec!["t".into()],
            })
        };
        let reference = draw(1.0);
        assert!(reference.starts_with("<svg"));
        assert!(reference.contains("class=\"hull\""));
        for s in [1e-300, 1e-9, 1e9, 1e300, 8e307] {
            assert_eq!(draw(s), reference, "scale {s}");
        }
    }

    #[test]
    fn flat_and_single_point_inputs_draw() {
        for pts in [vec![[0.0, 5.0], [3.0, 5.0]], vec![[1.0, 1.0]]] {
            let hull: Vec<u32> = (0..pts.len() as u32).collect();
            let svg = render(&Scene {
                points: &pts,
                hull: &hull,
                overlays: vec![],
                caption: vec![],
            });
            assert!(svg.contains("hull-vertices") && !svg.contains("NaN") && !svg.contains("inf"));
        }
    }

    #[test]
    fn big_inputs_are_sampled_and_said() {
        let pts: Vec<[f64; 2]> = (0..50_000)
            .map(|i| [i as f64, (i * 7 % 1000) as f64])
            .collect();
        let svg = render(&Scene {
            points: &pts,
            hull: &[0],
            overlays: vec![],
            caption: vec![],
        });
        assert!(svg.contains("50000 points (20000 drawn: a seeded sample)"));
        assert!(svg.len() < 2_000_000);
    }

    #[test]
    fn three_d_front_and_back_faces() {
        let pts = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let svg = render3(&pts, &faces, &[0, 1, 2, 3], vec!["t".into()]);
        let path_of = |class: &str| {
            let start = svg.find(&format!("class=\"{class}\" d=\"")).unwrap();
            let rest = &svg[start..];
            rest[..rest.find("\" fill").unwrap()].matches('M').count()
        };
        // Seen from +z only the slanted face [1, 2, 3] faces the viewer; two are edge-on.
        assert_eq!(path_of("front-faces"), 1);
        assert_eq!(path_of("back-faces"), 3);
        assert!(svg.contains("4 points, 4 hull vertices, 4 faces"));
        // Vertex 0 (the origin) is only on faces turned away from the viewer.
        let hidden = &svg[svg.find("hidden-vertices").unwrap()..];
        assert_eq!(
            hidden[..hidden.find("</g>").unwrap()]
                .matches("<circle")
                .count(),
            1
        );
    }

    #[test]
    fn overlays_are_drawn_with_a_legend() {
        let pts = [[0.0, 0.0], [2.0, 0.0], [1.0, 1.0]];
        let svg = render(&Scene {
            points: &pts,
            hull: &[0, 1, 2],
            overlays: vec![Overlay {
                label: "diameter 2".into(),
                color: "#2a9d8f",
                path: vec![pts[0], pts[1]],
                closed: false,
            }],
            caption: vec![],
        });
        assert_eq!(svg.matches("class=\"overlay\"").count(), 1);
        assert!(svg.contains(">diameter 2</text>"));
    }

    #[test]
    fn escapes_caption() {
        assert_eq!(escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
    }
    #[test]
    fn triangulation_picture_and_angle_ramp() {
        let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let tris = [[0, 1, 2], [0, 2, 3]];
        let plain = render_triangulation(&TriangleScene {
            points: &pts,
            triangles: &tris,
            hull: &[0, 1, 2, 3],
            min_angles: None,
            caption: vec!["t".into()],
        });
        assert_eq!(plain.matches("class=\"triangles\"").count(), 1);
        assert!(plain.contains("4 points, 2 triangles, 4 hull vertices"));
        let coloured = render_triangulation(&TriangleScene {
            points: &pts,
            triangles: &tris,
            hull: &[0, 1, 2, 3],
            min_angles: Some(&[45.0, 45.0]),
            caption: vec![],
        });
        assert!(coloured.contains("angle-ramp") && coloured.contains("smallest angle"));
        assert_eq!(
            coloured
                .matches(&format!("fill=\"{}\"", angle_color(45.0)))
                .count(),
            2
        );
        assert_eq!(angle_color(0.0), "#d73027");
        assert_eq!(angle_color(60.0), "#1a9850");
        assert_eq!(angle_color(90.0), angle_color(60.0));
    }

    #[test]
    fn polygon_picture_names_its_boundary_not_a_hull() {
        // A square with a square hole, triangulated.
        let pts = [
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [0.0, 4.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [3.0, 3.0],
            [3.0, 1.0],
        ];
        let rings = [vec![0, 1, 2, 3], vec![4, 5, 6, 7]];
        let tris = [[0, 1, 7], [0, 7, 4], [1, 2, 6], [1, 6, 7]];
        let svg = render_polygon(&PolygonScene {
            points: &pts,
            triangles: &tris,
            rings: &rings,
            polygons: 1,
            caption: vec!["p".into()],
        });
        assert!(
            svg.contains("8 points, 4 triangles, 1 polygon, 1 hole"),
            "{svg}"
        );
        assert!(
            svg.contains("polygon boundary") && !svg.contains("hull"),
            "{svg}"
        );
        // Both rings are drawn, each closed.
        let d = svg
            .lines()
            .find(|l| l.contains("class=\"boundary\""))
            .unwrap_or("");
        assert_eq!(d.matches('M').count(), 2, "{d}");
        assert_eq!(d.matches('Z').count(), 2, "{d}");
    }

    #[test]
    fn too_many_triangles_are_said_not_drawn() {
        let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
        let tris = vec![[0u32, 1, 2]; MAX_TRIANGLES + 1];
        let svg = render_triangulation(&TriangleScene {
            points: &pts,
            triangles: &tris,
            hull: &[0, 1, 2],
            min_angles: None,
            caption: vec![],
        });
        assert!(svg.contains("triangles not drawn: more than 200000"));
        assert!(!svg.contains("class=\"triangles\"") && svg.contains("class=\"hull\""));
        assert!(svg.len() < 100_000);
    }
}
