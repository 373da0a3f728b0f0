//! SVG pictures that read at a glance at any data scale and point count.
//!
//! Data coordinates are mapped to a fixed pixel canvas (about 1000 px across, y up, equal
//! scale on both axes), so stroke widths and point radii are in pixels, never in data units:
//! the same picture comes out for coordinates around 1e-300 or 1e300. At most [`MAX_POINTS`]
//! input points are drawn (a seeded sample, said in the caption); hull vertices are always
//! drawn. The mapping works on half-coordinates so that spans up to 2·f64::MAX stay finite.

use std::fmt::{self, Write as _};
use std::io;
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
#[derive(Clone, Copy)]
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

fn header(out: &mut impl fmt::Write, f: &Frame) {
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

fn dots(
    out: &mut impl fmt::Write,
    f: &Frame,
    points: impl Iterator<Item = [f64; 2]>,
    r: f64,
    style: &str,
) {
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

/// Appends the path data of `pts` (`M x y L x y ... Z `) to `out`, as [`path_d`] formats
/// it, without a string per path: big pictures stream their paths.
fn path_into(out: &mut impl fmt::Write, f: &Frame, pts: &[[f64; 2]], closed: bool) {
    for (k, p) in pts.iter().enumerate() {
        let (x, y) = f.map(*p);
        let _ = write!(out, "{}{x:.1} {y:.1} ", if k == 0 { "M" } else { "L" });
    }
    let _ = out.write_str(if closed { "Z " } else { " " });
}

/// Formatted text streamed into an `io::Write`, keeping the first I/O error (`fmt::Write` can
/// only say that something failed). The drawing code writes through `fmt::Write`, so the same
/// code fills a `String` (the tests' `render*` functions) or streams to the output (the
/// `write*` functions); after an error the remaining writes do nothing.
struct Stream<'w, W: io::Write + ?Sized> {
    w: &'w mut W,
    err: Option<io::Error>,
}

impl<W: io::Write + ?Sized> fmt::Write for Stream<'_, W> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        if self.err.is_some() {
            return Err(fmt::Error);
        }
        self.w.write_all(s.as_bytes()).map_err(|e| {
            self.err = Some(e);
            fmt::Error
        })
    }
}

/// Runs `draw` into `w`; the first I/O error, if any.
fn stream<W: io::Write + ?Sized>(
    w: &mut W,
    draw: impl FnOnce(&mut Stream<'_, W>),
) -> io::Result<()> {
    let mut s = Stream { w, err: None };
    draw(&mut s);
    s.err.map_or(Ok(()), Err)
}

/// Runs `draw` into a new string.
#[cfg(test)]
fn to_string(draw: impl FnOnce(&mut String)) -> String {
    let mut s = String::new();
    draw(&mut s);
    s
}

/// A 2D scene (points, hull, overlays) as an SVG string; [`write`] streams it.
#[cfg(test)]
pub fn render(scene: &Scene<'_>) -> String {
    to_string(|out| draw(out, scene))
}

/// Streams the SVG of a 2D scene into `w`.
///
/// # Errors
/// I/O errors of `w` (so do the other `write*` functions).
pub fn write<W: io::Write + ?Sized>(w: &mut W, scene: &Scene<'_>) -> io::Result<()> {
    stream(w, |out| draw(out, scene))
}

/// A 3D hull seen from +z as an SVG string; [`write3`] streams it.
#[cfg(test)]
pub fn render3(
    points: &[[f64; 3]],
    faces: &[[u32; 3]],
    hull_vertices: &[u32],
    caption_lines: Vec<String>,
) -> String {
    to_string(|out| draw3(out, points, faces, hull_vertices, caption_lines))
}

/// Streams the SVG of a 3D hull seen from +z into `w`.
pub fn write3<W: io::Write + ?Sized>(
    w: &mut W,
    points: &[[f64; 3]],
    faces: &[[u32; 3]],
    hull_vertices: &[u32],
    caption_lines: Vec<String>,
) -> io::Result<()> {
    stream(w, |out| {
        draw3(out, points, faces, hull_vertices, caption_lines)
    })
}

/// A triangulation as an SVG string; [`write_triangulation`] streams it.
#[cfg(test)]
pub fn render_triangulation(scene: &TriangleScene<'_>) -> String {
    to_string(|out| draw_triangulation(out, scene))
}

/// Streams the SVG of a triangulation into `w`.
pub fn write_triangulation<W: io::Write + ?Sized>(
    w: &mut W,
    scene: &TriangleScene<'_>,
) -> io::Result<()> {
    stream(w, |out| draw_triangulation(out, scene))
}

/// A triangulated polygon as an SVG string; [`write_polygon`] streams it.
#[cfg(test)]
pub fn render_polygon(scene: &PolygonScene<'_>) -> String {
    to_string(|out| draw_polygon(out, scene))
}

/// Streams the SVG of a triangulated polygon into `w`: its rings drawn as the boundary.
pub fn write_polygon<W: io::Write + ?Sized>(w: &mut W, scene: &PolygonScene<'_>) -> io::Result<()> {
    stream(w, |out| draw_polygon(out, scene))
}

/// A constrained Delaunay triangulation as an SVG string; [`write_cdt`] streams it.
#[cfg(test)]
pub fn render_cdt(scene: &CdtScene<'_>) -> String {
    to_string(|out| draw_cdt(out, scene))
}

/// Streams the SVG of a constrained Delaunay triangulation into `w`.
pub fn write_cdt<W: io::Write + ?Sized>(w: &mut W, scene: &CdtScene<'_>) -> io::Result<()> {
    stream(w, |out| draw_cdt(out, scene))
}

/// A graph as an SVG string; [`write_graph`] streams it.
#[cfg(test)]
pub fn render_graph(scene: &GraphScene<'_>) -> String {
    to_string(|out| draw_graph(out, scene))
}

/// Streams the SVG of a graph into `w`.
pub fn write_graph<W: io::Write + ?Sized>(w: &mut W, scene: &GraphScene<'_>) -> io::Result<()> {
    stream(w, |out| draw_graph(out, scene))
}

/// Cells as an SVG string; [`write_cells`] streams them.
#[cfg(test)]
pub fn render_cells(scene: &CellScene<'_>) -> String {
    to_string(|out| draw_cells(out, scene))
}

/// Streams the SVG of cells into `w`.
pub fn write_cells<W: io::Write + ?Sized>(w: &mut W, scene: &CellScene<'_>) -> io::Result<()> {
    stream(w, |out| draw_cells(out, scene))
}

/// Streams the SVG of a medial axis into `w`.
pub fn write_medial<W: io::Write + ?Sized>(w: &mut W, scene: &MedialScene<'_>) -> io::Result<()> {
    stream(w, |out| draw_medial(out, scene))
}

fn caption(out: &mut impl fmt::Write, f: &Frame, lines: &[String]) {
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
fn draw(out: &mut impl fmt::Write, scene: &Scene<'_>) {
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
    header(out, &f);
    dots(
        out,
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
            dots(out, &f, o.path.iter().copied(), 4.5, &style);
        }
    }
    dots(
        out,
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
    caption(out, &f, &lines);
    let _ = out.write_str("</svg>\n");
}

/// Renders a 3D hull as an orthographic view from above (+z, x right, y up): faces facing the
/// viewer drawn bold and lightly filled, the back faces thin and light underneath. Facing is
/// decided exactly, by the orientation of the projected triangle. Past [`MAX_TRIANGLES`]
/// faces only the vertices are drawn (and the caption says so).
fn draw3(
    out: &mut impl fmt::Write,
    points: &[[f64; 3]],
    faces: &[[u32; 3]],
    hull_vertices: &[u32],
    caption_lines: Vec<String>,
) {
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
    let drawn = faces.len() <= MAX_TRIANGLES;
    if !drawn {
        let _ = write!(info, " (faces not drawn: more than {MAX_TRIANGLES})");
    }
    lines.push(info);
    let f = Frame::new(b, lines.len());
    header(out, &f);
    dots(
        out,
        &f,
        chosen.iter().map(|&i| [points[i][0], points[i][1]]),
        point_radius(chosen.len()),
        r##"fill="#5b6f95" fill-opacity="0.35""##,
    );
    let faces = if drawn { faces } else { &[] };
    let facing = |t: &[u32; 3]| {
        let [a, b2, c] = t.map(xy);
        orient2d(a, b2, c) == Orientation::Ccw
    };
    let mut on_front = vec![false; points.len()];
    for t in faces.iter().filter(|t| facing(t)) {
        for &i in t {
            on_front[i as usize] = true;
        }
    }
    // Each set of faces is one path, streamed: back faces first, then the front on top.
    let _ = out.write_str(r#"<path class="back-faces" d=""#);
    for t in faces.iter().filter(|t| !facing(t)) {
        path_into(out, &f, &t.map(xy), true);
    }
    let _ = writeln!(
        out,
        r##"" fill="none" stroke="#9aa5b1" stroke-width="0.8" stroke-opacity="0.7" stroke-dasharray="3 3"/>"##
    );
    let (seen, hidden): (Vec<u32>, Vec<u32>) = hull_vertices
        .iter()
        .partition(|&&i| on_front[i as usize] || !drawn);
    dots(
        out,
        &f,
        hidden.iter().map(|&i| xy(i)),
        2.0,
        r##"class="hidden-vertices" fill="#9aa5b1""##,
    );
    let _ = out.write_str(r#"<path class="front-faces" d=""#);
    for t in faces.iter().filter(|t| facing(t)) {
        path_into(out, &f, &t.map(xy), true);
    }
    let _ = writeln!(
        out,
        r##"" fill="#f4a261" fill-opacity="0.12" stroke="#d1495b" stroke-width="1.3" stroke-linejoin="round"/>"##
    );
    dots(
        out,
        &f,
        seen.iter().map(|&i| xy(i)),
        2.5,
        r##"class="hull-vertices" fill="#d1495b""##,
    );
    caption(out, &f, &lines);
    let _ = out.write_str("</svg>\n");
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

/// The smallest angle (degrees) of each triangle, in triangle order, from the library's
/// per-triangle quality: what [`angle_color`] colours.
pub fn min_angles(points: &[[f64; 2]], triangles: &[[u32; 3]]) -> Vec<f64> {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| points[i as usize]);
            tessera::quality::triangle(a, b, c).min_angle().to_degrees()
        })
        .collect()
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
    /// The Steiner points (where crossing edges were split) as indices into `points`: marked.
    pub steiner: &'a [u32],
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// A constrained Delaunay triangulation picture: the triangles, the constrained edges (the
/// input segments' pieces) bold, the points, and the Steiner points marked.
pub struct CdtScene<'a> {
    /// Every vertex: the input points, then the Steiner points.
    pub points: &'a [[f64; 2]],
    /// The triangles as indices into `points`.
    pub triangles: &'a [[u32; 3]],
    /// The constrained edges as index pairs into `points`.
    pub constrained: &'a [[u32; 2]],
    /// The Steiner points (where segments cross) as indices into `points`.
    pub steiner: &'a [u32],
    /// The smallest angle of each triangle in degrees (a quality mesh): triangles filled on
    /// the angle ramp, with its legend.
    pub min_angles: Option<&'a [f64]>,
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
    /// Points marked on top of the others (Steiner points), as indices into the points; with a
    /// legend entry when there are any.
    marked: &'a [u32],
}

/// Renders a triangulation: thin triangle edges (or angle-coloured fills with a legend), the
/// hull bold, the points on top.
fn draw_triangulation(out: &mut impl fmt::Write, scene: &TriangleScene<'_>) {
    let boundary = Boundary {
        rings: vec![scene.hull],
        count: format!("{} hull vertices", scene.hull.len()),
        label: "convex hull",
        class: "hull",
        marked: &[],
    };
    draw_triangles(out, scene, &boundary)
}

/// Renders a triangulated polygon: the triangles, every ring bold (labelled as the polygon's
/// boundary, not a hull), the points on top.
fn draw_polygon(out: &mut impl fmt::Write, scene: &PolygonScene<'_>) {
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
        marked: scene.steiner,
    };
    let tri = TriangleScene {
        points: scene.points,
        triangles: scene.triangles,
        hull: &[],
        min_angles: None,
        caption: scene.caption.clone(),
    };
    draw_triangles(out, &tri, &boundary)
}

/// Renders a constrained Delaunay triangulation: the triangles, the constrained edges bold,
/// the points, the Steiner points marked.
fn draw_cdt(out: &mut impl fmt::Write, scene: &CdtScene<'_>) {
    let s = |k: usize| if k == 1 { "" } else { "s" };
    let (c, st) = (scene.constrained.len(), scene.steiner.len());
    let boundary = Boundary {
        rings: scene.constrained.iter().map(|e| e.as_slice()).collect(),
        count: format!("{c} constrained edge{}, {st} Steiner point{}", s(c), s(st)),
        label: "constrained edges (the input segments)",
        class: "constrained",
        marked: scene.steiner,
    };
    let tri = TriangleScene {
        points: scene.points,
        triangles: scene.triangles,
        hull: &[],
        min_angles: scene.min_angles,
        caption: scene.caption.clone(),
    };
    draw_triangles(out, &tri, &boundary)
}

fn draw_triangles(out: &mut impl fmt::Write, scene: &TriangleScene<'_>, boundary: &Boundary<'_>) {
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
    header(out, &f);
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
            let _ = out.write_str(r#"<path class="triangles" d=""#);
            for t in scene.triangles {
                path_into(out, &f, &corners(t), true);
            }
            let _ = writeln!(
                out,
                r##"" fill="#f4a261" fill-opacity="0.10" stroke="#2b4162" stroke-width="{stroke_w:.2}" stroke-linejoin="round"/>"##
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
        out,
        &f,
        chosen.iter().map(|&i| pts[i]),
        point_radius(chosen.len()).min(2.5),
        r##"class="points" fill="#1d2d44""##,
    );
    let marked_r = (1.6 * point_radius(chosen.len())).clamp(2.5, 4.0);
    if !boundary.marked.is_empty() {
        dots(
            out,
            &f,
            boundary.marked.iter().map(|&i| pts[i as usize]),
            marked_r,
            r##"class="steiner" fill="#ffffff" stroke="#2a9d8f" stroke-width="1.5""##,
        );
    }
    let y = MARGIN * 0.5 + 4.0;
    let _ = writeln!(
        out,
        r##"<line x1="8" y1="{y:.0}" x2="26" y2="{y:.0}" stroke="#d1495b" stroke-width="3"/><text x="30" y="{:.0}" font-size="12" fill="#333333">{}</text>"##,
        y + 4.0,
        boundary.label
    );
    if !boundary.marked.is_empty() {
        let x0 = (40.0 + 7.0 * boundary.label.len() as f64).max(150.0);
        let _ = writeln!(
            out,
            r##"<circle cx="{:.0}" cy="{y:.0}" r="{marked_r:.2}" fill="#ffffff" stroke="#2a9d8f" stroke-width="1.5"/><text x="{:.0}" y="{:.0}" font-size="12" fill="#333333">Steiner points (where edges cross)</text>"##,
            x0 + 6.0,
            x0 + 14.0,
            y + 4.0
        );
    }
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
    caption(out, &f, &lines);
    let _ = out.write_str("</svg>\n");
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
fn draw_graph(out: &mut impl fmt::Write, scene: &GraphScene<'_>) {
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
    header(out, &f);
    if drawn {
        let stroke_w = (1.5 * (2000.0 / scene.edges.len().max(1) as f64).sqrt()).clamp(0.4, 2.0);
        let _ = out.write_str(r#"<path class="edges" d=""#);
        for e in scene.edges {
            path_into(out, &f, &[pts[e[0] as usize], pts[e[1] as usize]], false);
        }
        let _ = writeln!(
            out,
            r##"" fill="none" stroke="#2a9d8f" stroke-width="{stroke_w:.2}" stroke-linecap="round"/>"##
        );
    }
    dots(
        out,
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
    caption(out, &f, &lines);
    let _ = out.write_str("</svg>\n");
}

/// Yields every cell of a [`CellScene`]: called once with a sink, it calls the sink once per
/// cell with the cell's number (which picks its colour: the site, the piece) and its rings
/// (parts counter-clockwise, holes clockwise). Cells are produced while the picture is
/// written, so no copy of all of them is ever held.
pub type EachCell<'a> = &'a dyn Fn(&mut CellSink<'_>);

/// What an [`EachCell`] calls per cell: the cell's number and its rings.
pub type CellSink<'s> = dyn FnMut(u32, &[Vec<[f64; 2]>]) + 's;

/// A picture of polygonal cells (Voronoi cells, fracture pieces): each cell filled in its own
/// light colour, the region's outline, the sites on top. Past [`MAX_CELLS`] cells (a blot at
/// 1000 px) the whole region shows the outline and the sites, and the cells are drawn in a
/// window of about [`DETAIL_CELLS`] of them, marked on the region and magnified beside it.
pub struct CellScene<'a> {
    /// The sites (drawn as dots; a seeded sample when many).
    pub sites: &'a [[f64; 2]],
    /// How many cells `cells` yields (the caption's count).
    pub count: usize,
    /// The cells.
    pub cells: EachCell<'a>,
    /// The region's rings, drawn as a bold outline; with the sites they set the frame (the
    /// cells lie inside the region).
    pub outline: &'a [Vec<[f64; 2]>],
    /// Legend text ("1000 cells clipped to the box").
    pub label: String,
    /// Caption lines (the first one is the command).
    pub caption: Vec<String>,
}

/// At most this many cells are filled over the whole region.
pub const MAX_CELLS: usize = 100_000;

/// About this many cells are drawn in the magnified window of a picture with more than
/// [`MAX_CELLS`].
pub const DETAIL_CELLS: usize = 2_000;

/// The side of the magnified window, in pixels.
const DETAIL_PX: f64 = 560.0;

/// A light colour for cell `k`: hues spread by the golden angle, so neighbours differ.
pub fn cell_color(k: u32) -> String {
    let hue = (f64::from(k) * 137.507_764) % 360.0;
    format!("hsl({hue:.0},62%,82%)")
}

/// The detail view of a big cell picture: a square window of the data, magnified into a
/// panel right of the whole region.
struct Detail {
    /// The window, in data coordinates.
    window: [[f64; 2]; 2],
    /// Maps the window onto the panel.
    frame: Frame,
    /// Pixels per data unit, relative to the whole region's frame.
    magnification: f64,
}

impl Detail {
    /// A square window at the centre of `b` holding about [`DETAIL_CELLS`] of `count` cells
    /// (as if they were spread evenly), placed right of `main`.
    fn new(b: [[f64; 2]; 2], count: usize, main: &Frame) -> Detail {
        let [[x0, y0], [x1, y1]] = b;
        // Half-coordinates, as in `Frame`, so that spans up to 2·f64::MAX stay finite.
        let half = (x1 * 0.5 - x0 * 0.5).max(y1 * 0.5 - y0 * 0.5);
        let fraction = (DETAIL_CELLS as f64 / count.max(1) as f64).sqrt().min(1.0);
        let h = half * fraction;
        let (cx, cy) = (x0 * 0.5 + x1 * 0.5, y0 * 0.5 + y1 * 0.5);
        let window = [[cx - h, cy - h], [cx + h, cy + h]];
        let scale = if h > 0.0 { DETAIL_PX / h } else { 1.0 };
        Detail {
            window,
            frame: Frame {
                x0: window[0][0],
                y1: window[1][1],
                scale,
                off_x: main.width,
                off_y: MARGIN,
                width: DETAIL_PX,
                height: DETAIL_PX,
            },
            magnification: scale / main.scale,
        }
    }

    /// Does any ring's bounding box meet the window?
    fn meets(&self, rings: &[Vec<[f64; 2]>]) -> bool {
        let [lo, hi] = self.window;
        bbox(rings.iter().flatten().copied())
            .is_some_and(|[a, b]| a[0] <= hi[0] && b[0] >= lo[0] && a[1] <= hi[1] && b[1] >= lo[1])
    }

    fn contains(&self, p: [f64; 2]) -> bool {
        let [lo, hi] = self.window;
        (lo[0]..=hi[0]).contains(&p[0]) && (lo[1]..=hi[1]).contains(&p[1])
    }
}

/// Opens the group of cell paths.
fn cells_group(out: &mut impl fmt::Write, extra: &str, w: f64) {
    let _ = writeln!(
        out,
        r##"<g class="cells"{extra} stroke="#3d405b" stroke-width="{w:.2}" stroke-linejoin="round" fill-rule="evenodd">"##
    );
}

/// One `<path>` per cell, filled in its colour (even-odd, so holes show).
fn cell_path(out: &mut impl fmt::Write, f: &Frame, k: u32, rings: &[Vec<[f64; 2]>]) {
    let _ = out.write_str(r#"<path d=""#);
    for r in rings {
        path_into(out, f, r, true);
    }
    let _ = writeln!(
        out,
        r#"" fill="{}"><title>site {k}</title></path>"#,
        cell_color(k)
    );
}

/// Renders cells: the fills, the outline, the sites, a legend; past [`MAX_CELLS`] the
/// magnified window instead of the fills.
fn draw_cells(out: &mut impl fmt::Write, scene: &CellScene<'_>) {
    let all = scene
        .outline
        .iter()
        .flatten()
        .copied()
        .chain(scene.sites.iter().copied());
    let b = bbox(all).unwrap_or([[0.0, 0.0], [1.0, 1.0]]);
    let mut lines = scene.caption.clone();
    let chosen = sample(scene.sites.len(), MAX_POINTS, SAMPLE_SEED);
    let mut info = format!("{} sites", scene.sites.len());
    if chosen.len() < scene.sites.len() {
        let _ = write!(info, " ({} drawn: a seeded sample)", chosen.len());
    }
    let _ = write!(info, ", {} cells", scene.count);
    let filled = scene.count <= MAX_CELLS;
    if !filled {
        let _ = write!(
            info,
            " (more than {MAX_CELLS}: drawn in the marked window only, magnified on the right)"
        );
    }
    lines.push(info);
    let f = Frame::new(b, lines.len());
    let detail = (!filled).then(|| Detail::new(b, scene.count, &f));
    // The page: the region's frame, widened for the detail panel.
    let mut page = f;
    if detail.is_some() {
        page.width += DETAIL_PX + MARGIN;
        page.height = page
            .height
            .max(DETAIL_PX + 2.0 * MARGIN + CAPTION_LINE * lines.len() as f64);
    }
    header(out, &page);
    let stroke_w = (1.2 * (2000.0 / scene.count.clamp(1, MAX_CELLS) as f64).sqrt()).clamp(0.3, 1.5);
    match &detail {
        None => {
            cells_group(out, "", stroke_w);
            (scene.cells)(&mut |k, rings| cell_path(out, &f, k, rings));
            let _ = writeln!(out, "</g>");
        }
        Some(d) => {
            let p = &d.frame;
            let _ = writeln!(
                out,
                r##"<defs><clipPath id="detail-window"><rect x="{:.1}" y="{:.1}" width="{DETAIL_PX}" height="{DETAIL_PX}"/></clipPath></defs>"##,
                p.off_x, p.off_y
            );
            let _ = writeln!(out, r#"<g clip-path="url(#detail-window)">"#);
            cells_group(out, r#" id="detail""#, 0.8);
            (scene.cells)(&mut |k, rings| {
                if d.meets(rings) {
                    cell_path(out, p, k, rings);
                }
            });
            let _ = writeln!(out, "</g>");
            let outline: Vec<String> = scene.outline.iter().map(|r| path_d(p, r, true)).collect();
            let _ = writeln!(
                out,
                r##"<path d="{}" fill="none" stroke="#1d2d44" stroke-width="2.2"/>"##,
                outline.join(" ")
            );
            dots(
                out,
                p,
                scene.sites.iter().copied().filter(|&q| d.contains(q)),
                2.0,
                r##"class="detail-sites" fill="#1d2d44""##,
            );
            let _ = writeln!(out, "</g>");
            let _ = writeln!(
                out,
                r##"<rect class="detail-panel" x="{:.1}" y="{:.1}" width="{DETAIL_PX}" height="{DETAIL_PX}" fill="none" stroke="#1d2d44" stroke-width="1.2"/>"##,
                p.off_x, p.off_y
            );
            let _ = writeln!(
                out,
                r##"<text x="{:.1}" y="{:.1}" font-size="12" fill="#333333">the marked window, magnified {:.0}×</text>"##,
                p.off_x,
                p.off_y - 6.0,
                d.magnification
            );
        }
    }
    let outline: Vec<String> = scene.outline.iter().map(|r| path_d(&f, r, true)).collect();
    let _ = writeln!(
        out,
        r##"<path class="outline" d="{}" fill="none" stroke="#1d2d44" stroke-width="2.2" stroke-linejoin="round"/>"##,
        outline.join(" ")
    );
    dots(
        out,
        &f,
        chosen.iter().map(|&i| scene.sites[i]),
        point_radius(chosen.len()).min(2.5),
        r##"class="sites" fill="#1d2d44""##,
    );
    if let Some(d) = &detail {
        let [lo, hi] = d.window;
        let (x0, y0) = f.map([lo[0], hi[1]]);
        let (x1, y1) = f.map([hi[0], lo[1]]);
        let _ = writeln!(
            out,
            r##"<rect class="window" x="{x0:.1}" y="{y0:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#d1495b" stroke-width="2"/>"##,
            (x1 - x0).max(1.0),
            (y1 - y0).max(1.0)
        );
    }
    let y = MARGIN * 0.5 + 4.0;
    let _ = writeln!(
        out,
        r##"<rect x="8" y="{:.0}" width="18" height="10" fill="{}" stroke="#3d405b"/><text x="30" y="{:.0}" font-size="12" fill="#333333">{}</text>"##,
        y - 5.0,
        cell_color(1),
        y + 4.0,
        escape(&scene.label)
    );
    caption(out, &page, &lines);
    let _ = out.write_str("</svg>\n");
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
fn draw_medial(out: &mut impl fmt::Write, scene: &MedialScene<'_>) {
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
    header(out, &f);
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
        out,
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
        out,
        &f,
        single,
        4.0,
        r##"class="axis-points" fill="#d1495b""##,
    );
    caption(out, &f, &lines);
    let _ = out.write_str("</svg>\n");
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
            steiner: &[],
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
    fn cdt_picture_draws_constrained_edges_and_marks_steiner_points() {
        // Two crossing diagonals of a square, split at the Steiner point 4 in the middle.
        let pts = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0]];
        let tris = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]];
        let constrained = [[0, 4], [1, 4], [2, 4], [3, 4]];
        let svg = render_cdt(&CdtScene {
            points: &pts,
            triangles: &tris,
            constrained: &constrained,
            steiner: &[4],
            min_angles: None,
            caption: vec!["c".into()],
        });
        assert!(
            svg.contains("5 points, 4 triangles, 4 constrained edges, 1 Steiner point"),
            "{svg}"
        );
        let d = svg
            .lines()
            .find(|l| l.contains("class=\"constrained\""))
            .unwrap_or("");
        // One open path per constrained edge.
        assert_eq!(
            (d.matches('M').count(), d.matches('Z').count()),
            (4, 0),
            "{d}"
        );
        let marks = svg
            .split("<g class=\"steiner\"")
            .nth(1)
            .and_then(|g| g.split("</g>").next())
            .unwrap_or("");
        assert_eq!(marks.matches("<circle").count(), 1, "{svg}");
        assert!(svg.contains("Steiner points"), "{svg}");
        assert!(!svg.contains("hull"), "{svg}");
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

    /// A grid of `k` × `k` unit squares with a site at each centre.
    fn squares(k: u32) -> (Vec<[f64; 2]>, Vec<Vec<[f64; 2]>>) {
        let (mut sites, mut outline) = (Vec::new(), Vec::new());
        for i in 0..k {
            for j in 0..k {
                sites.push([f64::from(i) + 0.5, f64::from(j) + 0.5]);
            }
        }
        let n = f64::from(k);
        outline.push(vec![[0.0, 0.0], [n, 0.0], [n, n], [0.0, n]]);
        (sites, outline)
    }

    fn square_cells(k: u32) -> impl Fn(&mut CellSink<'_>) {
        move |sink| {
            for i in 0..k {
                for j in 0..k {
                    let (x, y) = (f64::from(i), f64::from(j));
                    let ring = vec![[x, y], [x + 1.0, y], [x + 1.0, y + 1.0], [x, y + 1.0]];
                    sink(i * k + j, &[ring]);
                }
            }
        }
    }

    #[test]
    fn cells_are_filled_and_counted() {
        let (sites, outline) = squares(10);
        let each = square_cells(10);
        let svg = render_cells(&CellScene {
            sites: &sites,
            count: 100,
            cells: &each,
            outline: &outline,
            label: "100 squares".into(),
            caption: vec!["t".into()],
        });
        assert!(svg.contains("100 sites, 100 cells"), "{svg}");
        assert_eq!(svg.matches("<title>site ").count(), 100);
        assert!(!svg.contains("detail-window") && svg.ends_with("</svg>\n"));
    }

    /// See: issue 12, defect 4 — the Voronoi SVG of 10^6 sites said "0 cells" (the cells
    /// were not drawn past MAX_CELLS, and the caption counted the drawn ones).
    #[test]
    fn too_many_cells_are_counted_and_magnified_in_a_window() {
        let k = 400; // 160 000 cells, more than MAX_CELLS
        let (sites, outline) = squares(k);
        let each = square_cells(k);
        let scene = CellScene {
            sites: &sites,
            count: (k * k) as usize,
            cells: &each,
            outline: &outline,
            label: "squares".into(),
            caption: vec![],
        };
        let svg = render_cells(&scene);
        assert!(svg.contains(
            "160000 sites (20000 drawn: a seeded sample), 160000 cells (more than 100000"
        ));
        assert!(
            svg.contains("clip-path=\"url(#detail-window)\"") && svg.contains("class=\"window\"")
        );
        // About DETAIL_CELLS cells fall in the window (the squares' boxes touching it count).
        let drawn = svg.matches("<title>site ").count();
        assert!((DETAIL_CELLS..2 * DETAIL_CELLS).contains(&drawn), "{drawn}");
        assert!(svg.len() < 3_000_000, "{}", svg.len());
        // Streamed into a writer, the same bytes.
        let mut out = Vec::new();
        write_cells(&mut out, &scene).unwrap();
        assert_eq!(out, svg.as_bytes());
    }

    #[test]
    fn streaming_stops_at_the_first_write_error() {
        struct Full(usize);
        impl io::Write for Full {
            fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
                if self.0 < buf.len() {
                    return Err(io::Error::other("disk full"));
                }
                self.0 -= buf.len();
                Ok(buf.len())
            }
            fn flush(&mut self) -> io::Result<()> {
                Ok(())
            }
        }
        let pts: Vec<[f64; 2]> = (0..100).map(|i| [f64::from(i), f64::from(i % 7)]).collect();
        let edges: Vec<[u32; 2]> = (0..99).map(|i| [i, i + 1]).collect();
        let scene = GraphScene {
            points: &pts,
            edges: &edges,
            label: "path".into(),
            caption: vec![],
        };
        let whole = render_graph(&scene);
        assert!(whole.contains("100 points, 99 edges") && whole.contains("class=\"edges\""));
        let err = write_graph(&mut Full(1000), &scene).unwrap_err();
        assert_eq!(err.to_string(), "disk full");
        let mut out = Vec::new();
        write_graph(&mut out, &scene).unwrap();
        assert_eq!(out, whole.as_bytes());
    }
}
