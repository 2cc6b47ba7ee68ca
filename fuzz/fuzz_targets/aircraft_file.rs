//! Any bytes as an aircraft file: loading either gives a model or an input error, never a
//! panic. Seed with the shipped aircraft: `cargo +nightly fuzz run aircraft_file
//! fuzz/corpus/aircraft_file scenarios/aircraft`.
#![no_main]

use helidyn::aircraft::Model;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data).into_owned();
    let _ = Model::from_text(Path::new("fuzzed-aircraft.toml"), text);
});
