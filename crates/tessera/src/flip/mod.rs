//! Edge flips and Lawson's algorithm (being written, issue 3).
