//! The actuator stage: control travel (position) and rate limits, stepped with dt.
//!
//! Per channel and step: the demand is clamped into travel, then approached at most at the
//! rate limit (a discrete rate limiter):
//! target = clamp(demand, min, max), x_{k+1} = x_k + clamp(target − x_k, −ṙ_max·dt, +ṙ_max·dt).
//! (The same positions as rate-limiting first and clamping after, since x_k is within travel.)
//! The position flag is set while the demand lies beyond travel, the rate flag while the
//! rate limit holds the actuator back from the (clamped) target; an actuator resting at a
//! stop with the demand beyond it is position-saturated only. Both are for logging
//! (`actuator.<channel>.position_saturated`, `…rate_saturated`).
//!
//! ```toml
//! # aircraft file (the integrator chooses the table name)
//! [actuators.lon_cyclic]
//! min = "-12 deg"
//! max = "10 deg"
//! rate = "40 deg/s"        # optional: no rate limit when absent
//! ```

use super::{Channel, from_array, to_array};
use crate::component::BladePitch;
use crate::input::KeyError;
use crate::units::{Angle, AngularVelocity};
use serde::Deserialize;
use std::f64::consts::FRAC_PI_2;

/// `x` limited to [lo, hi]; unlike `f64::clamp` it never panics (lo > hi gives hi).
fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// Travel and rate limit of one channel, rad and rad/s (rate +∞ when unlimited).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChannelLimits {
    pub min_rad: f64,
    pub max_rad: f64,
    pub rate_rad_s: f64,
}

impl ChannelLimits {
    /// ±90° of travel and no rate limit: the default where an aircraft file gives none.
    pub const UNLIMITED: ChannelLimits = ChannelLimits {
        min_rad: -FRAC_PI_2,
        max_rad: FRAC_PI_2,
        rate_rad_s: f64::INFINITY,
    };

    /// Full travel max − min, rad (what a SAS authority fraction is a fraction of).
    pub fn travel_rad(&self) -> f64 {
        self.max_rad - self.min_rad
    }
}

/// Limits of the four channels, in [`Channel::ALL`] order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorLimits {
    pub channels: [ChannelLimits; 4],
}

impl Default for ActuatorLimits {
    fn default() -> Self {
        Self {
            channels: [ChannelLimits::UNLIMITED; 4],
        }
    }
}

impl ActuatorLimits {
    pub fn channel(&self, channel: Channel) -> &ChannelLimits {
        &self.channels[channel.index()]
    }
}

/// Which limits acted in the last step, per channel in [`Channel::ALL`] order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Saturation {
    pub position: [bool; 4],
    pub rate: [bool; 4],
}

/// The actuators' positions and limits.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuators {
    limits: ActuatorLimits,
    position_rad: [f64; 4],
    saturation: Saturation,
}

impl Actuators {
    /// Actuators resting at `initial` (the trim controls), clamped into travel; the position
    /// flag of a clamped channel is set so that a trim outside travel shows in the log.
    pub fn new(limits: ActuatorLimits, initial: &BladePitch) -> Self {
        let mut saturation = Saturation::default();
        let mut position_rad = to_array(initial);
        for (i, x) in position_rad.iter_mut().enumerate() {
            let c = limits.channels[i];
            let clamped = clamp(*x, c.min_rad, c.max_rad);
            saturation.position[i] = clamped != *x;
            *x = clamped;
        }
        Self {
            limits,
            position_rad,
            saturation,
        }
    }

    pub fn limits(&self) -> &ActuatorLimits {
        &self.limits
    }

    /// The current positions: the blade pitch the rotors see.
    pub fn position(&self) -> BladePitch {
        from_array(self.position_rad)
    }

    pub fn saturation(&self) -> Saturation {
        self.saturation
    }

    /// Moves toward `demand` for one step of `dt_s` and returns the new positions.
    pub fn step(&mut self, demand: &BladePitch, dt_s: f64) -> BladePitch {
        let demand = to_array(demand);
        let channels = self.limits.channels.iter().zip(demand);
        for (i, (c, demand)) in channels.enumerate() {
            let x = self.position_rad[i];
            let target = clamp(demand, c.min_rad, c.max_rad);
            self.saturation.position[i] = target != demand;
            let max_move = if c.rate_rad_s.is_infinite() {
                f64::INFINITY
            } else {
                c.rate_rad_s * dt_s.max(0.0)
            };
            let wanted = target - x;
            let moved = clamp(wanted, -max_move, max_move);
            self.saturation.rate[i] = moved != wanted;
            // Clamped again so that round-off in x + moved can never leave travel.
            self.position_rad[i] = clamp(x + moved, c.min_rad, c.max_rad);
        }
        self.position()
    }

    /// Log field names, units in each, matching [`Actuators::telemetry`].
    pub fn telemetry_fields() -> Vec<String> {
        let mut names = Vec::new();
        for c in Channel::ALL {
            names.push(format!("actuator.{}.position_deg", c.name()));
            names.push(format!("actuator.{}.position_saturated", c.name()));
            names.push(format!("actuator.{}.rate_saturated", c.name()));
        }
        names
    }

    /// One value per [`Actuators::telemetry_fields`] entry (flags as 0 or 1).
    pub fn telemetry(&self, out: &mut Vec<f64>) {
        for i in 0..4 {
            out.push(self.position_rad[i].to_degrees());
            out.push(f64::from(u8::from(self.saturation.position[i])));
            out.push(f64::from(u8::from(self.saturation.rate[i])));
        }
    }
}

/// One channel's limits as written. Missing `min`/`max` mean ±90°, a missing rate no limit.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChannelLimitsSpec {
    pub min: Option<Angle>,
    pub max: Option<Angle>,
    pub rate: Option<AngularVelocity>,
}

/// The actuator limits of the four channels as written.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorSpec {
    pub collective: Option<ChannelLimitsSpec>,
    pub lon_cyclic: Option<ChannelLimitsSpec>,
    pub lat_cyclic: Option<ChannelLimitsSpec>,
    pub pedal: Option<ChannelLimitsSpec>,
}

impl ActuatorSpec {
    /// Validates; error keys are `<channel>.min` / `<channel>.rate`, relative to the table.
    pub fn build(&self) -> Result<ActuatorLimits, KeyError> {
        let mut limits = ActuatorLimits::default();
        let given = [
            &self.collective,
            &self.lon_cyclic,
            &self.lat_cyclic,
            &self.pedal,
        ];
        for (channel, spec) in Channel::ALL.into_iter().zip(given) {
            let Some(spec) = spec else { continue };
            let c = &mut limits.channels[channel.index()];
            if let Some(min) = spec.min {
                c.min_rad = min.si();
            }
            if let Some(max) = spec.max {
                c.max_rad = max.si();
            }
            let name = channel.name();
            if c.min_rad.partial_cmp(&c.max_rad) != Some(std::cmp::Ordering::Less) {
                return Err(KeyError::new(
                    format!("{name}.min"),
                    format!(
                        "the limits overlap: min {:.4} deg is not below max {:.4} deg",
                        c.min_rad.to_degrees(),
                        c.max_rad.to_degrees()
                    ),
                ));
            }
            if let Some(rate) = spec.rate {
                let r = rate.si();
                if r.is_nan() || r <= 0.0 {
                    return Err(KeyError::new(
                        format!("{name}.rate"),
                        format!("must be positive, got {:.4} deg/s", r.to_degrees()),
                    ));
                }
                c.rate_rad_s = r;
            }
        }
        Ok(limits)
    }
}
