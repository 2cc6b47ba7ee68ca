//! One sweep case: build its scenario, fly it, summarize it as a CSV row.

use super::plan::{Case, SweepPlan};
use crate::inputs::Actuators;
use crate::scenario::Scenario;
use crate::sim::{self, StepRecord};
use std::path::Path;

/// Vibration harmonics in the row: n = 1 … 8 per rev.
pub const HARMONICS: usize = 8;
/// Axes of the vibration columns: body x, y, z and the resultant.
pub const VIBRATION_AXES: [&str; 4] = ["x", "y", "z", "res"];

/// The result columns after the parameters, in order.
pub fn metric_columns() -> Vec<String> {
    let mut c: Vec<String> = [
        "trim_collective_deg",
        "trim_lon_cyclic_deg",
        "trim_lat_cyclic_deg",
        "trim_pedal_deg",
        "trim_pitch_deg",
        "trim_roll_deg",
        "peak_roll_change_deg",
        "peak_pitch_change_deg",
        "peak_yaw_change_deg",
        "peak_p_deg_s",
        "peak_q_deg_s",
        "peak_r_deg_s",
        "controllable",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for n in 1..=HARMONICS {
        for axis in VIBRATION_AXES {
            c.push(format!("vib_{n}p_{axis}_g"));
        }
    }
    c
}

/// One CSV row: `case`, `status`, the parameter values as written, then [`metric_columns`]
/// (empty when the case failed or the quantity does not apply).
#[derive(Debug, Clone, PartialEq)]
pub struct CaseRow {
    pub case: usize,
    pub status: String,
    pub parameters: Vec<String>,
    pub metrics: Vec<String>,
}

/// A parameter value as its CSV cell: strings without quotes, numbers as TOML writes them.
pub(super) fn cell(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Peak excursions from the state at the start, and whether any control reached its travel.
struct Excursions {
    start: Option<[f64; 6]>,
    peak: [f64; 6],
    saturated: bool,
}

/// Indices of the `position_saturated` flags in the actuator telemetry.
fn saturation_flags() -> Vec<usize> {
    Actuators::telemetry_fields()
        .iter()
        .enumerate()
        .filter(|(_, name)| name.ends_with(".position_saturated"))
        .map(|(i, _)| i)
        .collect()
}

impl Excursions {
    fn observe(&mut self, r: &StepRecord, flags: &[usize]) {
        let e = r.state.euler();
        let w = r.state.omega_body_rad_s;
        let now = [e.roll_rad, e.pitch_rad, e.yaw_rad, w.x, w.y, w.z];
        let start = *self.start.get_or_insert(now);
        for i in 0..6 {
            let mut change = now[i] - if i < 3 { start[i] } else { 0.0 };
            if i == 2 {
                // Heading change the short way round.
                change = (change + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
            }
            self.peak[i] = self.peak[i].max(change.abs());
        }
        self.saturated |= flags.iter().any(|&i| r.actuators.get(i) == Some(&1.0));
    }
}

fn number(x: f64) -> String {
    format!("{x:.6}")
}

/// Builds, flies and summarizes one case. Never fails: a case that cannot be built, does not
/// trim or diverges is a row whose status says why.
pub fn run_case(plan: &SweepPlan, case: &Case, log_dir: Option<&Path>) -> CaseRow {
    let parameters = case.values.iter().map(cell).collect();
    let failed = |why: String| CaseRow {
        case: case.index,
        status: format!("failed: {}", why.replace(['\n', '\r'], " ")),
        parameters: case.values.iter().map(cell).collect(),
        metrics: vec![String::new(); metric_columns().len()],
    };
    let scenario = match plan
        .texts(case)
        .and_then(|(s, a)| Scenario::from_text(&plan.scenario_path, s, Some(a)))
    {
        Ok(s) => s,
        Err(e) => return failed(e.to_string()),
    };
    let flags = saturation_flags();
    let mut excursions = Excursions {
        start: None,
        peak: [0.0; 6],
        saturated: false,
    };
    let mut observe = |r: &StepRecord| excursions.observe(r, &flags);
    let outcome = match log_dir {
        Some(dir) => crate::record::record_run_observed(
            &scenario,
            &dir.join(format!("case-{:05}.mcap", case.index)),
            &mut |_| {},
            &mut observe,
        ),
        None => sim::run(
            &scenario,
            &mut |r| {
                observe(r);
                Ok(())
            },
            &mut |_| {},
        ),
    };
    if let Err((stats, e)) = outcome {
        return failed(format!("{e} (after {:.3} s)", stats.simulated_s));
    }
    let c = &scenario.controls;
    let attitude = scenario.initial_state.euler();
    let mut metrics: Vec<String> = [
        c.collective_rad,
        c.lon_cyclic_rad,
        c.lat_cyclic_rad,
        c.tail_collective_rad,
        attitude.pitch_rad,
        attitude.roll_rad,
    ]
    .iter()
    .chain(excursions.peak.iter())
    .map(|x| number(x.to_degrees()))
    .collect();
    metrics.push((!excursions.saturated).to_string());
    metrics.resize(metric_columns().len(), String::new());
    CaseRow {
        case: case.index,
        status: "ok".into(),
        parameters,
        metrics,
    }
}
