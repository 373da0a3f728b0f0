//! Exact validation of triangulations (being written, issue 3).
