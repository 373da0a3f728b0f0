//! Angles and mesh quality of triangulations (being written, issue 3).
