//! Vibration from the harmonic solution directly: the fixed-frame harmonics of the main
//! rotors' hub loads at one flight state, through the linear rigid-body transfer.

use super::VibrationError;
use super::station::station_response;
use super::table::{HARMONICS, HarmonicComponents, VibrationTable};
use crate::aircraft::Model;
use crate::component::ComponentInput;
use crate::dynamics::Wrench;
use crate::rotor::RotorRole;
use crate::scenario::{Scenario, StartPoint};
use crate::units::G0_M_S2;
use nalgebra::Vector3;
use std::f64::consts::TAU;

/// Azimuth samples per revolution for the discrete Fourier transform of the hub loads. The
/// fixed-frame load of blades solved with K ≤ 6 harmonics carries products of them up to a
/// few tens per rev; n/rev (n ≤ 8) is aliased only by 120 ± n, far above anything the
/// blade-element products hold with weight.
const AZIMUTH_SAMPLES: usize = 120;

/// Harmonics n = 1 … 8 of the main rotors' instantaneous load about the c.g. in body axes
/// (blade-0 azimuth ψ: load ∋ cos nψ · `.0` + sin nψ · `.1`), at the flight state of `input`
/// (whose `states` are the whole model's component states, or empty).
pub fn hub_load_harmonics(
    model: &Model,
    input: &ComponentInput,
) -> Result<[(Wrench, Wrench); HARMONICS], VibrationError> {
    let mut out = [(Wrench::ZERO, Wrench::ZERO); HARMONICS];
    let mut solutions = Vec::with_capacity(model.rotors.len());
    model.solve_rotors(input, &mut solutions);
    let mut found = false;
    for (r, solution) in model.rotors.iter().zip(&solutions) {
        if r.role() != RotorRole::Lifting {
            continue;
        }
        found = true;
        let rotor = r.rotor();
        for k in 0..AZIMUTH_SAMPLES {
            let psi = TAU * k as f64 / AZIMUTH_SAMPLES as f64;
            let w = rotor.hub_wrench_at_cg(&rotor.hub_load_at(solution, psi));
            for (n, (cos, sin)) in out.iter_mut().enumerate() {
                let (s, c) = ((n + 1) as f64 * psi).sin_cos();
                let weight = 2.0 / AZIMUTH_SAMPLES as f64;
                cos.force_n += w.force_n * (weight * c);
                cos.moment_nm += w.moment_nm * (weight * c);
                sin.force_n += w.force_n * (weight * s);
                sin.moment_nm += w.moment_nm * (weight * s);
            }
        }
    }
    if found {
        Ok(out)
    } else {
        Err(VibrationError::NoRotor)
    }
}

/// The vibration table at `station_body_m` from the harmonic solution at the flight state of
/// `input`: each harmonic of [`hub_load_harmonics`] through [`station_response`] with the
/// model's mass and inertia. No airframe motion feeds back into the loads; the time-domain run
/// has it (`tests/integration/damage_vibration.rs` compares the two).
pub fn harmonic_vibration(
    model: &Model,
    input: &ComponentInput,
    station_body_m: Vector3<f64>,
) -> Result<VibrationTable, VibrationError> {
    let loads = hub_load_harmonics(model, input)?;
    let mut harmonics = [HarmonicComponents::default(); HARMONICS];
    for (h, (cos, sin)) in harmonics.iter_mut().zip(&loads) {
        h.cos_g = station_response(&model.mass, cos, &station_body_m) / G0_M_S2;
        h.sin_g = station_response(&model.mass, sin, &station_body_m) / G0_M_S2;
    }
    Ok(VibrationTable {
        station_body_m,
        harmonics,
        source: "harmonic solution: the hub-load harmonics through the linear rigid-body transfer"
            .into(),
    })
}

/// [`harmonic_vibration`] at the start of a scenario: its initial (trimmed) state, controls
/// and component states `start` ([`Scenario::start`]), with its `[[damage]]` applied, at its vibration station (the c.g.
/// without one): RTVIB's result, the revolution after the damage before the aircraft responds
/// (ARL-TR-75 §5: "of just one rotor revolution duration after the damage").
pub fn scenario_start_vibration(
    scenario: &Scenario,
    start: &StartPoint,
) -> Result<VibrationTable, VibrationError> {
    let damaged;
    let model = if scenario.damage_at_start.is_empty() {
        &scenario.model
    } else {
        damaged = crate::damage::damaged_copy(&scenario.model, &scenario.damage_at_start)
            .map_err(|e| VibrationError::Log(format!("damage: {}: {}", e.key, e.message)))?;
        &damaged
    };
    let air = scenario
        .initial_air()
        .map_err(|e| VibrationError::Log(e.to_string()))?;
    let input = start.input(&air);
    let station = scenario
        .vibration
        .as_ref()
        .map_or_else(Vector3::zeros, |v| v.station_body_m);
    harmonic_vibration(model, &input, station)
}
