//! Wake interference between the aircraft's parts named in the aircraft file: one lifting
//! rotor's wake on another rotor or on a part of the airframe, with its own factor and, where
//! the wake needs time to get there, a transport lag (TR 67-63 §7.6; §10.2.1 step (i) and
//! §10.2.2.4, the tandem's K_FR, K_FFUS, K_RFUS and the rear rotor's downwash lag).
//!
//! ```toml
//! [[interference]]
//! wake_of = "front"
//! on = "rear"
//! factor = 1.5                 # K_FR
//! lag_distance = "38.92 ft"    # x_F − x_R: the wake reaches the rear hub after x/V
//! ```
//!
//! Each entry adds the handbook's downwash K λ_i ΩR (λ_i = μ tan α_c − λ of the source rotor,
//! [`crate::airframe::induced_inflow_ratio`]) along body +z to the air the target sees, as the
//! single-rotor parts' own `downwash` factor does ([`crate::airframe::Downwash`]); to first
//! order that lowers the target's angle of attack by ε = K (tan α_c − λ/μ). Several entries on
//! one target add (the tandem fuselage sees both wakes, K_FFUS = K_RFUS = 1).
//!
//! # The lag
//!
//! An entry with `lag_distance` d carries the downwash as a state w_lag that follows the
//! source's with the transport time τ = d/V: ẇ_lag = (w_source − w_lag)/τ, a first-order
//! approximation of the delay e^(−τs) with the same first term (1 − τs) of its expansion, which
//! is the handbook's whole lag, ∂α_R/∂ẇ (TR 67-63 §10.2.2.4, p. 10.2-39). V is the speed at
//! which the wake is carried, √(V∞² + v_i²) with v_i the source's induced velocity (ASSUMED:
//! the handbook carries it at V₀; the induced part keeps τ finite in hover, where the wake
//! goes down, not aft).

use crate::airframe::downwash_velocity_m_s;
use crate::component::{ComponentInput, RotorWake};
use crate::input::KeyError;
use crate::units::Length;
use serde::Deserialize;

/// One `[[interference]]` table as written.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InterferenceSpec {
    /// The lifting rotor whose wake it is.
    pub wake_of: String,
    /// The rotor or airframe part in the wake.
    pub on: String,
    /// The interference factor K (TR 67-63 §7.6).
    pub factor: f64,
    /// The distance the wake travels from the source to the target, for the transport lag;
    /// no lag when left out.
    #[serde(default)]
    pub lag_distance: Option<Length>,
}

/// What an entry's wake acts on: a rotor or an airframe part, by index in the model's lists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InterferenceTarget {
    Rotor(usize),
    Airframe(usize),
}

/// One validated interference: the wake of rotor `source` on `target`.
#[derive(Debug, Clone, PartialEq)]
pub struct WakeInterference {
    /// Index of the source rotor in [`crate::aircraft::Model::rotors`].
    pub source: usize,
    pub target: InterferenceTarget,
    pub factor: f64,
    /// d of the transport lag, m; `None` for an instantaneous wake.
    pub lag_distance_m: Option<f64>,
}

/// Upper bound on the number of `[[interference]]` entries (every ordered pair of a dozen
/// parts; the bound keeps a mistyped file from building a state vector without limit).
pub const MAX_INTERFERENCE_ENTRIES: usize = 144;

impl InterferenceSpec {
    /// Validates the entry against the model's names: `rotors` and `airframe` in model order,
    /// each with whether it is a lifting rotor. Errors keyed relative to the entry.
    pub fn build(
        &self,
        rotors: &[(&str, bool)],
        airframe: &[&str],
    ) -> Result<WakeInterference, KeyError> {
        let source = match rotors.iter().position(|(n, _)| *n == self.wake_of) {
            Some(i) => i,
            None => {
                return Err(KeyError::new(
                    "wake_of",
                    format!(
                        "names no rotor of the aircraft: `{}` (rotors: {})",
                        self.wake_of,
                        list(rotors.iter().map(|(n, _)| *n))
                    ),
                ));
            }
        };
        if !rotors[source].1 {
            return Err(KeyError::new(
                "wake_of",
                format!(
                    "`{}` is not a lifting rotor: only a lifting rotor's wake is modelled",
                    self.wake_of
                ),
            ));
        }
        let target = if let Some(i) = rotors.iter().position(|(n, _)| *n == self.on) {
            if i <= source {
                return Err(KeyError::new(
                    "on",
                    format!(
                        "`{}` is solved before (or is) `{}`, whose wake cannot reach it: the \
                         rotors are solved lifting rotors first, each in file order, and a wake \
                         acts only on the rotors after its own",
                        self.on, self.wake_of
                    ),
                ));
            }
            InterferenceTarget::Rotor(i)
        } else if let Some(i) = airframe.iter().position(|n| *n == self.on) {
            InterferenceTarget::Airframe(i)
        } else {
            return Err(KeyError::new(
                "on",
                format!(
                    "names no part of the aircraft: `{}` (parts: {})",
                    self.on,
                    list(
                        rotors
                            .iter()
                            .map(|(n, _)| *n)
                            .chain(airframe.iter().copied())
                    )
                ),
            ));
        };
        if !self.factor.is_finite() {
            return Err(KeyError::new("factor", "must be a finite number"));
        }
        let lag_distance_m = match self.lag_distance {
            Some(d) if !(d.si().is_finite() && d.si() > 0.0) => {
                return Err(KeyError::new(
                    "lag_distance",
                    format!("must be positive, got {} m", d.si()),
                ));
            }
            Some(d) => Some(d.si()),
            None => None,
        };
        Ok(WakeInterference {
            source,
            target,
            factor: self.factor,
            lag_distance_m,
        })
    }
}

fn list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    names
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

impl WakeInterference {
    /// The downwash this entry delivers from the source's `wake`, m/s, positive down along
    /// body z, without lag: K λ_i ΩR.
    pub fn downwash_m_s(&self, wake: &RotorWake) -> f64 {
        downwash_velocity_m_s(self.factor, wake)
    }

    /// d(w_lag)/dt for a lagged entry whose state is `lagged_m_s`, the source's present wake
    /// `wake` and the aircraft's `input` (see the module notes), m/s².
    pub fn lag_derivative(&self, input: &ComponentInput, wake: &RotorWake, lagged_m_s: f64) -> f64 {
        let Some(d) = self.lag_distance_m else {
            return 0.0;
        };
        let v = input.relative_wind_at(nalgebra::Vector3::zeros()).norm();
        let carried = v.hypot(wake.induced_velocity_m_s);
        if carried <= 0.0 {
            return 0.0;
        }
        (self.downwash_m_s(wake) - lagged_m_s) * carried / d
    }
}
