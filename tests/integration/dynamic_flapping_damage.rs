//! Damage in time with dynamic flapping: RTVIB's 48 % tip loss of the UH-60A at 160 kt
//! (ARL-TR-75 §4, Table 1; the shipped `scenarios/uh60a-tip-loss-48.toml`) flown with each
//! blade's flap integrated in time against the quasi-static harmonic method: the damaged
//! blade's flap is continuous through the damage (the transient) where the harmonic
//! solution jumps to the new periodic response, the cockpit vibration per n/rev before and
//! after, and the first-revolution peak cockpit acceleration, which a periodic method
//! cannot give.

use crate::common::with_main_rotor_keys;
use helidyn::scenario::Scenario;
use helidyn::vibration::{AnalysisWindow, VibrationRecorder};

const SCENARIO: &str = "scenarios/uh60a-tip-loss-48.toml";
const DAMAGE_AT_S: f64 = 1.0;

fn scenario(aircraft_text: String) -> Scenario {
    let path = crate::common::repo_path(SCENARIO);
    let text = std::fs::read_to_string(&path).unwrap();
    Scenario::from_text(&path, text, Some(aircraft_text)).unwrap_or_else(|e| panic!("{e}"))
}

/// A flown run: the vibration samples and blade 0's flap angle (deg) at every step.
struct Run {
    vibration: VibrationRecorder,
    flap_deg: Vec<(f64, f64)>,
}

fn fly(s: &Scenario) -> Run {
    let fields = s.model.rotors[0].telemetry_fields();
    let flap = fields.iter().position(|f| f == "blade0_flap_deg").unwrap();
    let mut run = Run {
        vibration: VibrationRecorder::new(),
        flap_deg: Vec::new(),
    };
    helidyn::sim::run(
        s,
        &crate::common::start_of(s),
        &mut |r| {
            run.vibration.push(r);
            run.flap_deg.push((r.time_s, r.telemetry[0][flap]));
            Ok(())
        },
        &mut |_| {},
    )
    .unwrap_or_else(|(_, e)| panic!("{e}"));
    run
}

/// The largest step-to-step change of blade 0's flap in (from, to], deg.
fn largest_step_deg(run: &Run, from_s: f64, to_s: f64) -> f64 {
    run.flap_deg
        .windows(2)
        .filter(|w| w[1].0 > from_s && w[1].0 <= to_s)
        .map(|w| (w[1].1 - w[0].1).abs())
        .fold(0.0, f64::max)
}

/// The largest |specific force − its value at the damage| at the cockpit over the first
/// revolution after the damage, g.
fn first_revolution_peak_g(run: &Run, revolution_s: f64) -> f64 {
    let points = run.vibration.points();
    let at_damage = points
        .iter()
        .find(|p| p.time_s >= DAMAGE_AT_S)
        .unwrap()
        .specific_force_m_s2;
    points
        .iter()
        .filter(|p| p.time_s >= DAMAGE_AT_S && p.time_s <= DAMAGE_AT_S + revolution_s)
        .map(|p| (p.specific_force_m_s2 - at_damage).norm() / 9.80665)
        .fold(0.0, f64::max)
}

#[test]
fn tip_loss_48_in_time_dynamic_against_quasi_static_flapping() {
    let quasi = fly(&scenario(with_main_rotor_keys("uh60a.toml", "")));
    let dynamic = fly(&scenario(with_main_rotor_keys(
        "uh60a.toml",
        "flapping = \"dynamic\"",
    )));
    let omega = crate::common::load_aircraft("uh60a.toml").rotors[0]
        .rotor()
        .data()
        .rotor_speed_rad_s;
    let revolution_s = std::f64::consts::TAU / omega;

    // The transient: the dynamic blade's flap moves through the damage as through any other
    // step (its angle is a state; only its acceleration changes), the harmonic solution jumps
    // to the damaged blade's periodic response at once.
    let window = |run: &Run| {
        (
            largest_step_deg(run, DAMAGE_AT_S - revolution_s, DAMAGE_AT_S - 0.0015),
            largest_step_deg(run, DAMAGE_AT_S - 0.0015, DAMAGE_AT_S + 0.0015),
        )
    };
    let (quasi_before, quasi_at) = window(&quasi);
    let (dynamic_before, dynamic_at) = window(&dynamic);
    println!(
        "blade 0 flap, largest step change in the revolution before the damage / at it: \
         quasi-static {quasi_before:.3} / {quasi_at:.3} deg, dynamic {dynamic_before:.3} / \
         {dynamic_at:.3} deg"
    );
    // A flap state changes by at most |β̇| dt a step; at the damage instant β̇ is the intact
    // blade's, so the step is no larger than those of the revolution before (bound: 1.5×,
    // for the acceleration change acting over the one step).
    assert!(
        dynamic_at <= 1.5 * dynamic_before,
        "{dynamic_at} vs {dynamic_before}"
    );
    assert!(quasi_at > 1.5 * quasi_before, "the harmonic solution jumps");

    let table = |run: &Run, start_s: Option<f64>| {
        run.vibration
            .table(AnalysisWindow {
                revolutions: 4,
                start_s,
            })
            .unwrap()
    };
    let (quasi_intact, dynamic_intact) = (table(&quasi, Some(0.0)), table(&dynamic, Some(0.0)));
    let (quasi_damaged, dynamic_damaged) = (table(&quasi, None), table(&dynamic, None));
    println!(
        "cockpit vibration, resultant g: intact (first 4 revs) quasi-static / dynamic; damaged (last 4 revs) quasi-static / dynamic"
    );
    for n in 1..=8 {
        println!(
            "{n}/rev: {:.5} / {:.5}; {:.5} / {:.5}",
            quasi_intact.resultant_g(n),
            dynamic_intact.resultant_g(n),
            quasi_damaged.resultant_g(n),
            dynamic_damaged.resultant_g(n)
        );
    }
    // Intact rotor: the 4/rev, the only family four identical blades pass, agrees. The
    // methods differ in the inflow (instantaneous thrust against the mean) and in the blades'
    // response to the airframe's own 4/rev motion (dynamic against instantaneous); tolerance
    // 5 % of the quasi-static value.
    let (q4, d4) = (quasi_intact.resultant_g(4), dynamic_intact.resultant_g(4));
    assert!(
        (d4 - q4).abs() < 0.05 * q4,
        "intact 4/rev: {q4} g vs {d4} g"
    );
    // Damaged rotor: the 1/rev, the unbalanced rotor's centrifugal and aerodynamic
    // imbalance, agrees to 10 % (the short blade's ±50° flapping, which the harmonic
    // balance truncates at K harmonics and the blade states do not, moves its share).
    let (q1, d1) = (quasi_damaged.resultant_g(1), dynamic_damaged.resultant_g(1));
    assert!(
        (d1 - q1).abs() < 0.1 * q1,
        "damaged 1/rev: {q1} g vs {d1} g"
    );

    let (peak_quasi, peak_dynamic) = (
        first_revolution_peak_g(&quasi, revolution_s),
        first_revolution_peak_g(&dynamic, revolution_s),
    );
    println!(
        "first-revolution peak cockpit acceleration change after the damage: quasi-static \
         {peak_quasi:.3} g, dynamic {peak_dynamic:.3} g"
    );
    assert!(peak_dynamic.is_finite() && peak_dynamic > 0.1 * d1);
}
