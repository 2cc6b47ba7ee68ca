//! The scenario's `[vibration]` table: periodic rotor forcing in the run, and where and how the
//! vibration is taken.
//!
//! ```toml
//! [vibration]
//! station = { station = "207.2 in", butt_line = "-20 in", water_line = "215.0 in" }
//! harmonics = 6             # flap (and torsion) harmonics K of every main-rotor blade
//! mass_imbalance = true     # centrifugal force of blades of unequal mass (false: RTVIB's model)
//! ```
//!
//! A scenario with damage flies with periodic forcing whether or not it has the table (then
//! with the defaults). With forcing every lifting rotor applies its instantaneous hub load; the
//! vibration channel records the azimuth of one of them, `rotor` (default: the first).
//! The analysis of the recorded vibration is [`crate::vibration`].

use crate::aircraft::Model;
use crate::geometry::PositionSpec;
use crate::input::KeyError;
use crate::rotor::{MAX_FLAP_HARMONICS, RotorRole};
use nalgebra::Vector3;
use serde::Deserialize;

/// RTVIB's harmonic loops run I = 1 … 6 (ARL-TR-75 §A-4).
pub const DEFAULT_HARMONICS: usize = 6;

/// Azimuth points of the main rotor's harmonic balance with forcing: 8 per harmonic kept
/// (K = 6: 56). With 56 … 240 points the UH-60A's 4/rev vertical shear and hub moment at
/// 160 kt scatter within 1 % (reverse flow puts kinks in the integrands), and 56 are within
/// that of 240 (`tests/integration/damage_forcing.rs`).
pub const AZIMUTH_POINTS_PER_HARMONIC: usize = 8;

/// The `[vibration]` table as written.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VibrationSpec {
    /// Where vibration is logged: default the aircraft's `cockpit`, else the c.g.
    #[serde(default)]
    pub station: Option<PositionSpec>,
    /// Flap (and torsion) harmonics K, 1 … 6 (default 6).
    #[serde(default)]
    pub harmonics: Option<usize>,
    /// Whether blades of unequal mass shake the hub centrifugally (default true).
    #[serde(default)]
    pub mass_imbalance: Option<bool>,
    /// The lifting rotor whose blade-0 azimuth the vibration channel records and whose
    /// speed defines n/rev (default: the aircraft's first lifting rotor).
    #[serde(default)]
    pub rotor: Option<String>,
}

/// Validated vibration settings.
#[derive(Debug, Clone, PartialEq)]
pub struct VibrationSettings {
    /// The station, body axes relative to the c.g., m.
    pub station_body_m: Vector3<f64>,
    pub harmonics: usize,
    pub mass_imbalance: bool,
    /// The lifting rotor whose azimuth and speed the vibration channel refers to.
    pub rotor: String,
}

impl VibrationSpec {
    /// Validates against the aircraft (its frame for a station given by station/butt
    /// line/water line, its cockpit as the default); keys relative to the table.
    pub fn build(&self, model: &Model) -> Result<VibrationSettings, KeyError> {
        let station_body_m = match &self.station {
            Some(p) => model.frame.body_position_m("station", p)?,
            None => model.cockpit_body_m.unwrap_or_else(Vector3::zeros),
        };
        let harmonics = self.harmonics.unwrap_or(DEFAULT_HARMONICS);
        if !(1..=MAX_FLAP_HARMONICS).contains(&harmonics) {
            return Err(KeyError::new(
                "harmonics",
                format!("must lie in 1 … {MAX_FLAP_HARMONICS}, got {harmonics}"),
            ));
        }
        let lifting: Vec<&str> = model
            .rotors_with(RotorRole::Lifting)
            .map(|r| r.name())
            .collect();
        let rotor = match &self.rotor {
            Some(name) if lifting.contains(&name.as_str()) => name.clone(),
            Some(name) => {
                return Err(KeyError::new(
                    "rotor",
                    format!(
                        "`{name}` is not a lifting rotor of the aircraft; its lifting rotors: {}",
                        if lifting.is_empty() {
                            "none".to_string()
                        } else {
                            lifting.join(", ")
                        }
                    ),
                ));
            }
            None => lifting.first().map_or_else(String::new, |n| n.to_string()),
        };
        Ok(VibrationSettings {
            station_body_m,
            harmonics,
            mass_imbalance: self.mass_imbalance.unwrap_or(true),
            rotor,
        })
    }
}

impl VibrationSettings {
    /// Rebuilds every lifting rotor of `model` with [`VibrationSettings::harmonics`] harmonics
    /// (and at least [`AZIMUTH_POINTS_PER_HARMONIC`] azimuth points per harmonic) and the
    /// mass-imbalance switch.
    pub fn prepare(&self, model: &mut Model) -> Result<(), KeyError> {
        for rotor in model.rotors.iter_mut() {
            if rotor.role() != RotorRole::Lifting {
                continue;
            }
            let mut data = rotor.rotor().data().clone();
            data.solver.flap_harmonics = self.harmonics;
            data.quadrature.azimuth_points = data
                .quadrature
                .azimuth_points
                .max(AZIMUTH_POINTS_PER_HARMONIC * (self.harmonics + 1));
            data.mass_imbalance = self.mass_imbalance;
            *rotor = rotor.with_data(data)?;
        }
        Ok(())
    }
}
