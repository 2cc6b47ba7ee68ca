//! The linear model against the nonlinear simulation it was taken from: the handbook sample
//! (`scenarios/aircraft/handbook-sample.toml`) trimmed at 207 ft/s, a small longitudinal-
//! cyclic pulse held 0.5 s, RK4 at dt = 1 ms for both, 3 s of response (issue #5 item 5, the
//! tie-in with the SAS issue's consistency test).
//!
//! What the difference should be. The nonlinear run differs from x' = A x + B u by the terms
//! the linearization drops, second order in the perturbation: its error, relative to the
//! response, grows in proportion to the pulse, and halving the pulse must quarter the error
//! itself. That ratio is the test that the difference is linearization error and not a bug (a
//! wrong A entry or a mismatched input would give an error proportional to the pulse, ratio
//! 2). Smaller floors: the central differences' truncation (≈ 1e-5 of a derivative, step-size
//! study in steps.rs) and the trim residual (≈ 1e-9 g here), removed by subtracting an
//! unpulsed run. With the SAS on, the simulation advances the SAS lag by its exact
//! zero-order hold while the linear model integrates the continuous law: an O(dt/τ) = 1 %
//! per-step difference that averages out to O(dt) in the response, which the SAS-on
//! comparison bounds separately.

use crate::common::linearize::perturbation;
use crate::common::load_aircraft;

use helidyn::aircraft::Model;
use helidyn::dynamics::{IntegratorKind, STANDARD_GRAVITY_M_S2 as G};
use helidyn::inputs::{Channel, ControlInput, InputSchedule, Multistep, Shape};
use helidyn::linearize::{LinearSystem, StepSizes, linearize};
use helidyn::scenario::{Initial, Scenario, StartPoint};
use helidyn::sim::Simulation;
use helidyn::trim::{TrimCondition, TrimPoint, trim};
use helidyn::units::FT_M;
use nalgebra::DVector;

const SPEED_M_S: f64 = 207.0 * FT_M;
const DT_S: f64 = 1e-3;
const DURATION_S: f64 = 3.0;
const WIDTH_S: f64 = 0.5;

fn model() -> Model {
    load_aircraft("handbook-sample.toml")
}

fn pulse(amplitude_rad: f64) -> InputSchedule {
    InputSchedule::new(vec![ControlInput {
        channel: Channel::LonCyclic,
        shape: Shape::Multistep {
            pattern: Multistep::Pulse,
            amplitude_rad,
            start_s: 0.0,
            width_s: WIDTH_S,
        },
    }])
}

/// The nonlinear run, sampled every step.
fn nonlinear(model: Model, point: &TrimPoint, amplitude_rad: f64, sas: bool) -> Vec<[f64; 9]> {
    let scenario = Scenario {
        integrator: IntegratorKind::Rk4,
        gravity_m_s2: G,
        initial: Initial::Given(StartPoint {
            state: point.state,
            controls: point.controls,
            component_states: point.component_states.clone(),
        }),
        inputs: pulse(amplitude_rad),
        sas_engaged: sas,
        ..Scenario::in_code(
            "pulse",
            model,
            DT_S,
            DURATION_S,
            point.state,
            point.controls,
        )
    };
    let mut sim = Simulation::new(&scenario, &crate::common::start_of(&scenario)).unwrap();
    let mut out = vec![perturbation(&sim.state, point)];
    for _ in 0..scenario.steps {
        sim.step(false, &mut |_| Ok(())).unwrap();
        out.push(perturbation(&sim.state, point));
    }
    out
}

/// x' = A x + B u from x = 0, classical RK4 with the same step and the input held over each
/// step as the simulation holds it.
fn linear(sys: &LinearSystem, amplitude_rad: f64) -> Vec<[f64; 9]> {
    let schedule = pulse(amplitude_rad);
    let b1 = sys.control_index("B1").unwrap();
    let mut x = DVector::zeros(sys.a.nrows());
    let mut out = vec![[0.0; 9]];
    let steps = (DURATION_S / DT_S).round() as usize;
    for k in 0..steps {
        let mut u = DVector::zeros(sys.b.ncols());
        u[b1] = schedule.offset_at(k as f64 * DT_S).lon_cyclic_rad;
        let f = |x: &DVector<f64>| &sys.a * x + &sys.b * &u;
        let k1 = f(&x);
        let k2 = f(&(&x + &k1 * (DT_S / 2.0)));
        let k3 = f(&(&x + &k2 * (DT_S / 2.0)));
        let k4 = f(&(&x + &k3 * DT_S));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (DT_S / 6.0);
        let mut row = [0.0; 9];
        row.copy_from_slice(&x.as_slice()[..9]);
        out.push(row);
    }
    out
}

/// Each state as an angle-like number: velocities per the airspeed (perturbation angles of
/// attack and sideslip, speed ratio), rates in rad/s, attitudes in rad.
fn weight(i: usize) -> f64 {
    if i < 3 { 1.0 / SPEED_M_S } else { 1.0 }
}

/// Largest weighted error of the linear response over the run and all states, and the
/// largest weighted response, and the per-state errors at the end.
struct Comparison {
    error: f64,
    peak: f64,
    worst_state: usize,
}

const NAMES: [&str; 9] = ["u", "v", "w", "p", "q", "r", "phi", "theta", "psi"];

fn compare(nl: &[[f64; 9]], base: &[[f64; 9]], lin: &[[f64; 9]]) -> Comparison {
    let mut c = Comparison {
        error: 0.0,
        peak: 0.0,
        worst_state: 0,
    };
    for k in 0..lin.len() {
        for i in 0..9 {
            let e = (nl[k][i] - base[k][i] - lin[k][i]).abs() * weight(i);
            if e > c.error {
                c.error = e;
                c.worst_state = i;
            }
            c.peak = c.peak.max(lin[k][i].abs() * weight(i));
        }
    }
    c
}

fn print_history(label: &str, nl: &[[f64; 9]], base: &[[f64; 9]], lin: &[[f64; 9]]) {
    println!(
        "{label}: t s, then (nonlinear − unpulsed, linear) for q deg/s, theta deg, w m/s, u m/s"
    );
    for k in (0..lin.len()).step_by(500) {
        let d = |i: usize| nl[k][i] - base[k][i];
        println!(
            "  {:>4.1}  q {:>+10.5} {:>+10.5}  theta {:>+10.5} {:>+10.5}  w {:>+10.5} {:>+10.5}  u {:>+10.5} {:>+10.5}",
            k as f64 * DT_S,
            d(4).to_degrees(),
            lin[k][4].to_degrees(),
            d(7).to_degrees(),
            lin[k][7].to_degrees(),
            d(2),
            lin[k][2],
            d(0),
            lin[k][0]
        );
    }
}

/// The two checks on a pulse (a) and twice that (b), the error relative to the response held
/// below `size` (10 δ for a pulse of δ rad, see below).
///
/// Second order: doubling the pulse quadruples the error. The next (third-order) terms raise
/// the ratio by about the response's own relative size and the first-order floors lower it;
/// 3.5–4.6 allows both (measured: 4.21 SAS off, 4.32 SAS on).
///
/// Size: relative to the response, the dropped terms are of the order of the perturbation
/// itself in rad (products such as q w and θ², the rotor's quadratic dependence on the
/// angles of attack and the flapping): error/peak below 10 δ, as in linearize_toy.rs
/// (measured 3.6 δ SAS off, 2.3 δ SAS on, δ = 0.05° = 8.7e-4 rad).
fn check(a: &Comparison, b: &Comparison, size: f64) {
    let ratio = b.error / a.error;
    assert!(
        (3.5..4.6).contains(&ratio),
        "error ratio {ratio}: not second order"
    );
    assert!(
        a.error / a.peak < size,
        "error/peak {} against {size}",
        a.error / a.peak
    );
}

/// The pulse of δ = 0.05° (a) and of 2δ (b) flown by `aircraft` (a fresh model per run) from
/// `point`, the SAS as `sas` says, each against `system` with the unpulsed run subtracted;
/// printed under `label`.
fn pulse_pair(
    aircraft: &dyn Fn() -> Model,
    point: &TrimPoint,
    system: &LinearSystem,
    sas: bool,
    label: &str,
) -> (Comparison, Comparison) {
    let base = nonlinear(aircraft(), point, 0.0, sas);
    let small = SMALL_DEG.to_radians();
    let mut results = Vec::new();
    for amplitude in [small, 2.0 * small] {
        let nl = nonlinear(aircraft(), point, amplitude, sas);
        let li = linear(system, amplitude);
        if amplitude == small {
            print_history(&format!("{label}, 0.05 deg"), &nl, &base, &li);
        }
        results.push(compare(&nl, &base, &li));
    }
    let b = results.pop().unwrap();
    let a = results.pop().unwrap();
    println!(
        "{label}: 0.05 deg: error {:.3e}, peak {:.3e}, error/peak {:.3e} (worst {}); 0.10 deg: error/peak {:.3e} (worst {}); error ratio {:.3}",
        a.error,
        a.peak,
        a.error / a.peak,
        NAMES[a.worst_state],
        b.error / b.peak,
        NAMES[b.worst_state],
        b.error / a.error
    );
    (a, b)
}

/// δ, the smaller pulse, deg.
const SMALL_DEG: f64 = 0.05;

#[test]
fn small_pulse_linear_response_matches_the_nonlinear_run() {
    let m = model();
    let point = trim(&m, &TrimCondition::level(SPEED_M_S, 0.0), G).unwrap();
    let lin = linearize(&m, &point, G, &StepSizes::default()).unwrap();
    let (a, b) = pulse_pair(&model, &point, &lin.system, false, "SAS off");
    check(&a, &b, 10.0 * SMALL_DEG.to_radians());
}

#[test]
fn small_pulse_with_the_sas_on_matches_the_augmented_linear_model() {
    let m = model();
    let point = trim(&m, &TrimCondition::level(SPEED_M_S, 0.0), G).unwrap();
    let lin = linearize(&m, &point, G, &StepSizes::default()).unwrap();
    let augmented = lin.with_sas(&m.sas).unwrap();
    assert_eq!(augmented.state_names.len(), 11);
    let (a, b) = pulse_pair(&model, &point, &augmented, true, "SAS on");
    let small = SMALL_DEG.to_radians();
    check(&a, &b, 10.0 * small);
    // The unaugmented model would be far off: the dampers matter at this size.
    let plain = compare(
        &nonlinear(model(), &point, small, true),
        &nonlinear(model(), &point, 0.0, true),
        &linear(&lin.system, small),
    );
    println!(
        "SAS on, compared with the unaugmented linear model: error/peak {:.3e}",
        plain.error / plain.peak
    );
    assert!(plain.error / plain.peak > 10.0 * a.error / a.peak);
}

/// The handbook tandem (scenarios/aircraft/handbook-tandem.toml) through the same two checks:
/// two lifting rotors, the rear in the front rotor's wake through the interference's lag state,
/// which the simulation integrates and the linearization differences. The second-order check
/// is the sample's (doubling the pulse quadruples the error). The size check differs: the
/// pitch divergence (+0.52 /s in the coupled system) grows the response to some fifty times
/// the pulse (peak 0.045 in the weighted units, 2.6° of θ at 3 s), and the dropped terms,
/// products of the perturbation, are of the order of the response itself relative to it, so
/// error/peak is held below the peak rather than below 10 δ.
#[test]
fn tandem_small_pulse_linear_response_matches_the_nonlinear_run() {
    let tandem = || load_aircraft("handbook-tandem.toml");
    let m = tandem();
    let point = trim(&m, &TrimCondition::level(SPEED_M_S, 0.0), G).unwrap();
    let lin = linearize(&m, &point, G, &StepSizes::default()).unwrap();
    assert_eq!(
        lin.system.state_names.len(),
        10,
        "9 rigid-body states and the lag"
    );
    let (a, b) = pulse_pair(&tandem, &point, &lin.system, false, "tandem");
    check(&a, &b, a.peak);
}
