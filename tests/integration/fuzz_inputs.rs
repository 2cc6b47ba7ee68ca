//! Property-based fuzzing of the input layer (issue 18, item 6), with proptest.
//!
//! Scenario, aircraft and sweep files are generated from the shipped ones with random edits:
//! a key deleted, a value replaced by one of another type, a unit swapped, a number taken out of
//! its range. Each generated file either loads, or fails with one line that names a file of the
//! case and a key whose table exists in that file (the key itself, or its parent for a key
//! that is missing); nothing panics. Random byte mutations of a real MCAP log (flipped bytes,
//! a cut, a zeroed or a repeated stretch) are read by what `inspect`, `export`, `plot` and
//! `vibration` call, and nothing panics.
//!
//! The case counts keep the module to a few seconds on two cores; `HELIDYN_FUZZ_CASES=n` runs n
//! cases of each property instead (each property prints its count and time with
//! `--nocapture`). The cases are drawn from a fixed seed, so the module repeats run to run;
//! `HELIDYN_FUZZ_SEED=n` draws another set. Failures are not persisted to files: proptest
//! prints the shrunk case.

use crate::common::{aircraft_path, repo_path};
use helidyn::aircraft::Model;
use helidyn::input::InputError;
use helidyn::scenario::Scenario;
use helidyn::sweep::SweepPlan;
use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::cell::Cell;
use std::path::{Path, PathBuf};
use std::time::Instant;
use toml::{Table, Value};

const SCENARIOS: [&str; 5] = [
    "scenarios/handbook-b1c-pulse.toml",
    "scenarios/handbook-tandem-pulse.toml",
    "scenarios/handbook-a1c-pulse.toml",
    "scenarios/uh60a-tip-loss-48.toml",
    "scenarios/uh60a-rtvib-tip-loss-48.toml",
];
const AIRCRAFT: [&str; 6] = [
    "handbook-sample.toml",
    "handbook-tandem.toml",
    "uh60a.toml",
    "uh60a-rtvib.toml",
    "bo105.toml",
    "rigid-body.toml",
];
const SWEEPS: [&str; 3] = [
    "scenarios/sweeps/uh60a-tip-loss.toml",
    "scenarios/sweeps/uh60a-tip-loss-rtvib.toml",
    "scenarios/sweeps/uh60a-tip-loss-flapping.toml",
];

/// Cases per property: `HELIDYN_FUZZ_CASES`, else `default`.
fn cases(default: u32) -> u32 {
    std::env::var("HELIDYN_FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(default)
}

/// A runner with proptest's fixed seed, so every run (and CI) draws the same cases;
/// `HELIDYN_FUZZ_SEED=n` draws another set, to search further.
fn runner(cases: u32) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = match std::env::var("HELIDYN_FUZZ_SEED")
        .ok()
        .and_then(|n| n.parse::<u64>().ok())
    {
        Some(seed) => {
            let mut bytes = [0u8; 32];
            bytes[..8].copy_from_slice(&seed.to_le_bytes());
            TestRng::from_seed(RngAlgorithm::ChaCha, &bytes)
        }
        None => TestRng::deterministic_rng(config.rng_algorithm),
    };
    TestRunner::new_with_rng(config, rng)
}

/// One step of a key path: a table key or an array index.
#[derive(Debug, Clone, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
}

/// Every leaf of `value` (a scalar, an empty array or table), by its path.
fn leaves(value: &Value, path: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match value {
        Value::Table(t) if !t.is_empty() => {
            for (k, v) in t {
                path.push(Step::Key(k.clone()));
                leaves(v, path, out);
                path.pop();
            }
        }
        Value::Array(a) if !a.is_empty() => {
            for (i, v) in a.iter().enumerate() {
                path.push(Step::Index(i));
                leaves(v, path, out);
                path.pop();
            }
        }
        _ => out.push(path.clone()),
    }
}

/// The value at `path`, if it is there.
fn at<'a>(mut value: &'a Value, path: &[Step]) -> Option<&'a Value> {
    for step in path {
        value = match (step, value) {
            (Step::Key(k), Value::Table(t)) => t.get(k)?,
            (Step::Index(i), Value::Array(a)) => a.get(*i)?,
            _ => return None,
        };
    }
    Some(value)
}

/// An edit of one leaf.
#[derive(Debug, Clone)]
enum Edit {
    Delete,
    /// Replace by this value (of any type).
    Replace(Value),
    /// Put this unit after the leaf's number (`"22 ft"` → `"22 kg"`).
    Unit(&'static str),
    /// Multiply the leaf's number (or its string's number) by this.
    Scale(f64),
}

const UNITS: [&str; 14] = [
    "",
    "kg",
    "ft",
    "m/s",
    "deg",
    "s",
    "Hz",
    "K",
    "degF",
    "furlong",
    "lb",
    "slug*ft^2",
    "ft*lbf",
    "1/s^",
];

fn edit() -> impl Strategy<Value = Edit> {
    let values = prop_oneof![
        Just(Value::Integer(0)),
        Just(Value::Integer(-1)),
        Just(Value::Integer(i64::MAX)),
        Just(Value::Float(f64::NAN)),
        Just(Value::Float(f64::INFINITY)),
        Just(Value::Float(-1e300)),
        Just(Value::Float(1e-300)),
        Just(Value::Boolean(true)),
        Just(Value::String(String::new())),
        Just(Value::String("x".into())),
        Just(Value::String("1e400 m".into())),
        Just(Value::String("-0 K".into())),
        Just(Value::String("nan ft".into())),
        Just(Value::Array(Vec::new())),
        Just(Value::Array(vec![
            Value::Integer(1),
            Value::String("a".into())
        ])),
        Just(Value::Table(Table::new())),
    ];
    prop_oneof![
        2 => Just(Edit::Delete),
        3 => values.prop_map(Edit::Replace),
        2 => proptest::sample::select(UNITS.to_vec()).prop_map(Edit::Unit),
        2 => proptest::sample::select(vec![-1.0, 0.0, 1e6, -1e6, 0.5]).prop_map(Edit::Scale),
    ]
}

/// Applies `edit` to the leaf at `path` of `root`.
fn apply(root: &mut Value, path: &[Step], edit: &Edit) {
    let Some((last, parent_path)) = path.split_last() else {
        return;
    };
    let mut parent = root;
    for step in parent_path {
        parent = match (step, parent) {
            (Step::Key(k), Value::Table(t)) => t.get_mut(k).expect("a leaf's path"),
            (Step::Index(i), Value::Array(a)) => &mut a[*i],
            _ => unreachable!("a leaf's path"),
        };
    }
    let slot = match (last, &mut *parent) {
        (Step::Key(k), Value::Table(t)) => {
            if matches!(edit, Edit::Delete) {
                t.remove(k);
                return;
            }
            t.get_mut(k).expect("a leaf's path")
        }
        (Step::Index(i), Value::Array(a)) => {
            if matches!(edit, Edit::Delete) {
                a.remove(*i);
                return;
            }
            &mut a[*i]
        }
        _ => unreachable!("a leaf's path"),
    };
    let number = |v: &Value| match v {
        Value::Integer(i) => Some((*i as f64, String::new())),
        Value::Float(x) => Some((*x, String::new())),
        Value::String(s) => {
            let (n, unit) = s.split_once(' ').unwrap_or((s, ""));
            n.parse::<f64>().ok().map(|n| (n, unit.to_string()))
        }
        _ => None,
    };
    *slot = match edit {
        Edit::Delete => unreachable!("handled above"),
        Edit::Replace(v) => v.clone(),
        Edit::Unit(u) => match number(slot) {
            Some((n, _)) => Value::String(format!("{n} {u}")),
            None => Value::String(format!("1 {u}")),
        },
        Edit::Scale(f) => match number(slot) {
            Some((n, unit)) if unit.is_empty() => Value::Float(n * f),
            Some((n, unit)) => Value::String(format!("{} {unit}", n * f)),
            None => slot.clone(),
        },
    };
}

/// The key path of an error (`components[0].blade.chord`) as steps.
fn steps(key: &str) -> Vec<Step> {
    let mut out = Vec::new();
    for part in key.split('.') {
        let (name, mut rest) = part.split_once('[').map_or((part, ""), |(n, r)| (n, r));
        if !name.is_empty() {
            out.push(Step::Key(name.to_string()));
        }
        while let Some((index, tail)) = rest.split_once(']') {
            out.push(Step::Index(index.parse().unwrap_or(usize::MAX)));
            rest = tail.trim_start_matches('[');
        }
    }
    out
}

/// The error is one line naming one of `documents`' files and a key whose table is in it.
fn names_a_key_of_the_file(e: &InputError, documents: &[(PathBuf, Value)]) -> Result<(), String> {
    let line = e.to_string();
    if line.contains('\n') {
        return Err(format!("more than one line: {line}"));
    }
    let Some((_, document)) = documents.iter().find(|(p, _)| *p == e.file) else {
        return Err(format!("names a file not of the case: {line}"));
    };
    let path = steps(&e.key);
    let parent = &path[..path.len().saturating_sub(1)];
    if at(document, &path).is_none() && at(document, parent).is_none() {
        return Err(format!("names a key not in {}: {line}", e.file.display()));
    }
    Ok(())
}

/// The shipped file `relative` as a TOML document.
fn document(path: &Path) -> Value {
    Value::Table(toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap())
}

/// Edits of a shipped file: which file, and up to three (leaf, edit) pairs.
fn edits(files: usize) -> impl Strategy<Value = (usize, Vec<(Index, Edit)>)> {
    (
        0..files,
        proptest::collection::vec((any::<Index>(), edit()), 1..4),
    )
}

/// `document` with `edits` applied, as TOML text.
fn edited(document: &Value, edits: &[(Index, Edit)]) -> (Value, String) {
    let mut doc = document.clone();
    for (index, edit) in edits {
        let mut all = Vec::new();
        leaves(&doc, &mut Vec::new(), &mut all);
        if all.is_empty() {
            break;
        }
        apply(&mut doc, &all[index.index(all.len())], edit);
    }
    let text = toml::to_string(&doc).expect("a TOML document serializes");
    (doc, text)
}

/// Prints a property's count and time: `refused` of the cases were refused (or, for a log,
/// read incomplete).
fn report(what: &str, cases: u32, refused: &Cell<u32>, started: Instant) {
    eprintln!(
        "fuzz {what}: {cases} cases, {} refused or incomplete, in {:.2} s",
        refused.get(),
        started.elapsed().as_secs_f64()
    );
}

#[test]
fn edited_aircraft_files_load_or_name_a_key_of_the_file() {
    let originals: Vec<(PathBuf, Value)> = AIRCRAFT
        .iter()
        .map(|f| {
            let p = aircraft_path(f);
            let d = document(&p);
            (p, d)
        })
        .collect();
    let refused = Cell::new(0);
    let n = cases(1000);
    let started = Instant::now();
    runner(n)
        .run(&edits(AIRCRAFT.len()), |(file, edits)| {
            let (path, original) = &originals[file];
            let (doc, text) = edited(original, &edits);
            if let Err(e) = Model::from_text(path, text) {
                refused.set(refused.get() + 1);
                let documents = [(path.clone(), doc)];
                names_a_key_of_the_file(&e, &documents).map_err(TestCaseError::fail)?;
            }
            Ok(())
        })
        .unwrap();
    report("aircraft files", n, &refused, started);
}

#[test]
fn edited_scenario_files_load_or_name_a_key_of_the_file() {
    let originals: Vec<(PathBuf, Value, PathBuf, Value)> = SCENARIOS
        .iter()
        .map(|f| {
            let p = repo_path(f);
            let d = document(&p);
            let aircraft = p.parent().unwrap().join(d["aircraft"].as_str().unwrap());
            let a = document(&aircraft);
            (p, d, aircraft, a)
        })
        .collect();
    let refused = Cell::new(0);
    let n = cases(1000);
    let started = Instant::now();
    runner(n)
        .run(&edits(SCENARIOS.len()), |(file, edits)| {
            let (path, original, aircraft_path, aircraft) = &originals[file];
            let (doc, text) = edited(original, &edits);
            // The aircraft file the edited scenario names may be another one, or none.
            if let Err(e) = Scenario::from_text(path, text, None) {
                refused.set(refused.get() + 1);
                let documents = [
                    (path.clone(), doc),
                    (aircraft_path.clone(), aircraft.clone()),
                ];
                if e.file != *aircraft_path
                    || !e.key.is_empty()
                    || !e.message.contains("cannot read")
                {
                    names_a_key_of_the_file(&e, &documents).map_err(TestCaseError::fail)?;
                }
            }
            Ok(())
        })
        .unwrap();
    report("scenario files", n, &refused, started);
}

#[test]
fn edited_sweep_files_load_or_name_a_key_of_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let originals: Vec<(Value, PathBuf, Value, PathBuf, Value)> = SWEEPS
        .iter()
        .map(|f| {
            let p = repo_path(f);
            let mut d = document(&p);
            // The copy lives elsewhere: its scenario by its full path.
            let scenario = p.parent().unwrap().join(d["scenario"].as_str().unwrap());
            let scenario = scenario.canonicalize().unwrap();
            d["scenario"] = Value::String(scenario.display().to_string());
            let s = document(&scenario);
            let aircraft = scenario
                .parent()
                .unwrap()
                .join(s["aircraft"].as_str().unwrap());
            let a = document(&aircraft);
            (d, scenario, s, aircraft, a)
        })
        .collect();
    let sweep_path = dir.path().join("sweep.toml");
    let refused = Cell::new(0);
    let n = cases(300);
    let started = Instant::now();
    runner(n)
        .run(&edits(SWEEPS.len()), |(file, edits)| {
            let (original, scenario, s, aircraft, a) = &originals[file];
            let (doc, text) = edited(original, &edits);
            std::fs::write(&sweep_path, text).unwrap();
            if let Err(e) = SweepPlan::load(&sweep_path) {
                refused.set(refused.get() + 1);
                let documents = [
                    (sweep_path.clone(), doc),
                    (scenario.clone(), s.clone()),
                    (aircraft.clone(), a.clone()),
                ];
                let unreadable = e.key.is_empty() && e.message.contains("cannot read");
                if !unreadable {
                    names_a_key_of_the_file(&e, &documents).map_err(TestCaseError::fail)?;
                }
            }
            Ok(())
        })
        .unwrap();
    report("sweep files", n, &refused, started);
}

/// A byte-level damage of a file.
#[derive(Debug, Clone)]
enum Mutation {
    /// XOR these bytes at these places.
    Flip(Vec<(Index, u8)>),
    /// Cut the file here.
    Cut(Index),
    /// Overwrite a stretch from here with this byte.
    Fill(Index, usize, u8),
    /// Repeat a stretch from here.
    Repeat(Index, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        3 => proptest::collection::vec((any::<Index>(), 1u8..=255), 1..16).prop_map(Mutation::Flip),
        2 => any::<Index>().prop_map(Mutation::Cut),
        2 => (any::<Index>(), 1usize..4096, any::<u8>()).prop_map(|(i, n, b)| Mutation::Fill(i, n, b)),
        1 => (any::<Index>(), 1usize..4096).prop_map(|(i, n)| Mutation::Repeat(i, n)),
    ]
}

fn mutate(bytes: &[u8], mutation: &Mutation) -> Vec<u8> {
    let mut out = bytes.to_vec();
    match mutation {
        Mutation::Flip(flips) => {
            for (i, x) in flips {
                let i = i.index(out.len());
                out[i] ^= x;
            }
        }
        Mutation::Cut(i) => out.truncate(i.index(out.len())),
        Mutation::Fill(i, n, b) => {
            let i = i.index(out.len());
            let end = (i + n).min(out.len());
            out[i..end].fill(*b);
        }
        Mutation::Repeat(i, n) => {
            let i = i.index(out.len());
            let end = (i + n).min(out.len());
            let stretch = out[i..end].to_vec();
            out.splice(end..end, stretch);
        }
    }
    out
}

#[test]
fn mutated_logs_are_read_by_every_log_command_without_a_panic() {
    use helidyn::vibration::{AnalysisWindow, from_log};
    let dir = tempfile::tempdir().unwrap();
    // A real log with every channel, /vibration included: the default scenario, 0.45 s (two
    // revolutions of its rotor) with periodic forcing, logged at 500 Hz.
    let path = repo_path("scenarios/handbook-b1c-pulse.toml");
    let log = dir.path().join("run.mcap");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("duration = \"15 s\"", "duration = \"0.45 s\"")
        .replace("[log]", "[vibration]\n\n[log]\nrate = \"500 Hz\"")
        + "";
    let scenario = Scenario::from_text(&path, text, None).unwrap();
    let start = crate::common::start_of(&scenario);
    helidyn::record::record_run(&scenario, &start, &log, &mut |_| {}).unwrap();
    let bytes = std::fs::read(&log).unwrap();
    let window = AnalysisWindow {
        revolutions: 2,
        start_s: None,
    };
    // The unmutated log reads everywhere, so the mutations reach the decoding paths.
    helidyn::log::summarize(&log).unwrap();
    from_log(&log, None, window).unwrap();
    let damaged = dir.path().join("damaged.mcap");
    let (csv, svg) = (dir.path().join("out.csv"), dir.path().join("out.svg"));
    let refused = Cell::new(0);
    let n = cases(200);
    let started = Instant::now();
    runner(n)
        .run(&mutation(), |m| {
            std::fs::write(&damaged, mutate(&bytes, &m)).unwrap();
            // Results either way; a panic fails the case.
            if !helidyn::log::summarize(&damaged).is_ok_and(|s| s.is_complete()) {
                refused.set(refused.get() + 1);
            }
            let _ = helidyn::export::export_csv(&damaged, &[], &csv);
            let _ = helidyn::plot::plot_log(&damaged, &[], &svg);
            let _ = from_log(&damaged, None, window);
            Ok(())
        })
        .unwrap();
    report(
        &format!("MCAP mutations ({} bytes)", bytes.len()),
        n,
        &refused,
        started,
    );
}
