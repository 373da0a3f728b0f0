//! The production Delaunay triangulation (being written, issue 3).
