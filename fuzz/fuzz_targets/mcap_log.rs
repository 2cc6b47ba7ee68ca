//! Any bytes as an MCAP log, read as `inspect`, `export`, `plot` and `vibration` read it:
//! results or errors, never a panic. Seed with a real log: `cargo run --release` writes
//! `logs/handbook-b1c-pulse.mcap`; then `cargo +nightly fuzz run mcap_log fuzz/corpus/mcap_log
//! logs -- -max_len=1000000`.
#![no_main]

use helidyn::vibration::{AnalysisWindow, from_log};
use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

/// A temporary folder of this process for the log and the outputs.
fn folder() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("helidyn-fuzz-log-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a temporary folder");
        dir
    })
}

fuzz_target!(|data: &[u8]| {
    let dir = folder();
    let log = dir.join("fuzzed.mcap");
    std::fs::write(&log, data).expect("the fuzzed log");
    let _ = helidyn::log::summarize(&log);
    let _ = helidyn::export::export_csv(&log, &[], &dir.join("out.csv"));
    let _ = helidyn::plot::plot_log(&log, &[], &dir.join("out.svg"));
    let _ = from_log(&log, None, AnalysisWindow::default());
});
