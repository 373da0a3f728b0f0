//! The library's one integration-test binary (link once, run everything).

mod constructions;
mod delaunay;
mod emst;
mod fracture;
mod fuzz_replay;
mod hull;
mod hull3d;
mod input;
mod lines;
mod medial;
mod nearest;
mod parallel;
mod polygon;
mod predicates;
mod proximity;
mod quality;
mod triangulation;
mod voronoi;

/// A fixture under `../shared/data` (CI has it there too), or `None` with a note when the
/// data is missing.
fn data_path(rel: &str) -> Option<String> {
    let p = format!("{}/../../../shared/data/{rel}", env!("CARGO_MANIFEST_DIR"));
    if std::path::Path::new(&p).exists() {
        Some(p)
    } else {
        println!("note: {p} is missing, skipping");
        None
    }
}
