//! Brute-force triangulation oracles (being written, issue 3).
