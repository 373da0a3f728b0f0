//! The lecture's triangulation constructions (being written, issue 3).
