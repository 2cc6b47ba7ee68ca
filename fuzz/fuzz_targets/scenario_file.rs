//! Any bytes as a scenario file flying the shipped handbook sample: loading and validation
//! give a scenario or an input error, never a panic. Seed with the shipped scenarios:
//! `cargo +nightly fuzz run scenario_file fuzz/corpus/scenario_file scenarios`.
#![no_main]

use helidyn::scenario::Scenario;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

const AIRCRAFT: &str = include_str!("../../scenarios/aircraft/handbook-sample.toml");

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data).into_owned();
    let _ = Scenario::from_text(
        Path::new("fuzzed-scenario.toml"),
        text,
        Some(AIRCRAFT.to_string()),
    );
});
