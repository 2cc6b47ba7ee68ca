//! Any bytes as a sweep file next to copies of the shipped scenarios and aircraft (in a
//! temporary folder, so `scenario = "../…"` finds them): loading the plan gives a plan or an
//! input error, never a panic, and a plan's first cases build. Seed with the shipped sweeps:
//! `cargo +nightly fuzz run sweep_file fuzz/corpus/sweep_file scenarios/sweeps`.
#![no_main]

use helidyn::sweep::SweepPlan;
use libfuzzer_sys::fuzz_target;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// `<tmp>/scenarios/sweeps/fuzzed.toml`, with the shipped scenario files copied beside.
fn sweep_path() -> &'static PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
        let tmp = std::env::temp_dir().join(format!("helidyn-fuzz-{}", std::process::id()));
        for dir in ["", "aircraft", "sweeps"] {
            let to = tmp.join("scenarios").join(dir);
            std::fs::create_dir_all(&to).expect("a temporary folder");
            for entry in std::fs::read_dir(root.join(dir)).expect("the shipped scenarios") {
                let from = entry.expect("a folder entry").path();
                if from.extension().is_some_and(|e| e == "toml") {
                    std::fs::copy(&from, to.join(from.file_name().unwrap())).expect("a copy");
                }
            }
        }
        tmp.join("scenarios/sweeps/fuzzed.toml")
    })
}

fuzz_target!(|data: &[u8]| {
    let path = sweep_path();
    std::fs::write(path, data).expect("the fuzzed sweep file");
    if let Ok(plan) = SweepPlan::load(path) {
        for case in plan.cases().take(2) {
            let _ = plan.texts(&case);
        }
    }
});
