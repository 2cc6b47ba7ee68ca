//! Cost of dynamic flapping (each blade's flap integrated in time) against the quasi-static
//! harmonic balance, measured in the same run:
//!
//! * one executive step of the UH-60A trimmed at RTVIB's condition (160 kt, 4000 ft, 95 °F)
//!   with the instantaneous hub load applied every step (`[vibration]`): quasi-static
//!   flapping (the baseline) and `flapping = "dynamic"`;
//! * the real-time factor of the shipped 48 % tip-loss run (`scenarios/uh60a-tip-loss-48.toml`,
//!   3 s, damage at 1 s) with each flapping model.
//!
//! The ratios are printed first (`cargo bench --bench dynamic_flapping`), from interleaved
//! timings of the same closures; criterion then reports each time.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use helidyn::scenario::{Scenario, StartPoint};
use helidyn::sim::{RunError, Simulation, StepRecord};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Steps per timed batch: 0.25 s of flight at dt = 1 ms.
const STEPS: usize = 250;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// The UH-60A's aircraft file, with dynamic flapping on its main rotor when `dynamic`.
fn aircraft(dynamic: bool) -> String {
    let text = std::fs::read_to_string(root().join("scenarios/aircraft/uh60a.toml")).unwrap();
    if dynamic {
        let marker = "type = \"main_rotor\"\n";
        text.replacen(marker, &format!("{marker}flapping = \"dynamic\"\n"), 1)
    } else {
        text
    }
}

/// The shipped scenario `file` (its text edited by `edit`) flying the UH-60A as `aircraft`.
fn scenario(file: &str, edit: impl Fn(String) -> String, dynamic: bool) -> Scenario {
    let path = root().join(file);
    let text = edit(std::fs::read_to_string(&path).unwrap());
    Scenario::from_text(&path, text, Some(aircraft(dynamic))).unwrap_or_else(|e| panic!("{e}"))
}

/// The tip-loss scenario without its damage event: the trimmed aircraft with forcing.
fn undamaged(text: String) -> String {
    let at = text.find("[[damage_cases").unwrap();
    let log = text.find("[log]").unwrap();
    format!("{}{}", &text[..at], &text[log..])
}

/// `STEPS` steps of `sim`, or the whole run of `s` from `start` when `sim` is `None`, each
/// record handed to a sink that only reads its time.
fn fly(sim: Option<&mut Simulation>, s: &Scenario, start: &StartPoint) {
    let mut sink = |r: &StepRecord| -> Result<(), RunError> {
        black_box(r.time_s);
        Ok(())
    };
    match sim {
        Some(sim) => (0..STEPS).for_each(|_| sim.step(false, &mut sink).unwrap()),
        None => {
            helidyn::sim::run(s, start, &mut sink, &mut |_| {}).unwrap();
        }
    }
}

/// Wall time of `f`, s.
fn time(f: impl FnOnce()) -> f64 {
    let t = Instant::now();
    f();
    t.elapsed().as_secs_f64()
}

fn bench(c: &mut Criterion) {
    const FILE: &str = "scenarios/uh60a-tip-loss-48.toml";
    let [step_quasi, step_dynamic] = [false, true].map(|d| scenario(FILE, undamaged, d));
    let [run_quasi, run_dynamic] = [false, true].map(|d| scenario(FILE, |t| t, d));
    let step_starts = [&step_quasi, &step_dynamic].map(|s| s.start().unwrap());
    let run_starts = [&run_quasi, &run_dynamic].map(|s| s.start().unwrap());

    // Interleaved timings for the ratios (three rounds, the best of each).
    let (mut step_best, mut run_best) = ([f64::INFINITY; 2], [f64::INFINITY; 2]);
    for _ in 0..3 {
        for (i, s) in [&step_quasi, &step_dynamic].into_iter().enumerate() {
            let mut sim = Simulation::new(s, &step_starts[i]).unwrap();
            step_best[i] =
                step_best[i].min(time(|| fly(Some(&mut sim), s, &step_starts[i])) / STEPS as f64);
        }
        for (i, s) in [&run_quasi, &run_dynamic].into_iter().enumerate() {
            run_best[i] = run_best[i].min(time(|| fly(None, s, &run_starts[i])));
        }
    }
    eprintln!(
        "step with forcing: quasi-static {:.1} µs, dynamic flapping {:.1} µs ({:.2}× the \
         quasi-static step)",
        step_best[0] * 1e6,
        step_best[1] * 1e6,
        step_best[1] / step_best[0]
    );
    let duration_s = run_quasi.dt_s * run_quasi.steps as f64;
    eprintln!(
        "48 % tip-loss run of {duration_s} s: quasi-static real-time factor {:.2}, dynamic \
         flapping {:.2} (wall-time ratio {:.2})",
        duration_s / run_best[0],
        duration_s / run_best[1],
        run_best[1] / run_best[0]
    );

    let mut group = c.benchmark_group("dynamic_flapping_step");
    group.sample_size(20);
    for (label, (s, start)) in ["quasi_static_250_steps", "dynamic_250_steps"]
        .into_iter()
        .zip([&step_quasi, &step_dynamic].into_iter().zip(&step_starts))
    {
        group.bench_function(label, |b| {
            b.iter_batched_ref(
                || Simulation::new(s, start).unwrap(),
                |sim| fly(Some(sim), s, start),
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
