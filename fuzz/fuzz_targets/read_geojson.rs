//! Fuzz target `read_geojson`: GeoJSON. The assertions live in
//! `tessera_cli::io::fuzz::check_geojson` (no panic, one-line errors naming a place, finite points, the
//! reader's round-trip oracle), shared with the CLI's seeded mutation test.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    tessera_cli::io::fuzz::check_geojson(data);
});
