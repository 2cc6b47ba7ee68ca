//! The aircraft's stability augmentation as a linear compensator of the linearized aircraft,
//! and the augmented system it closes (issue: "with SAS engaged, the augmented system
//! including the SAS states").
//!
//! Each `[sas]` channel is the continuous law ẋ_k = A_k x_k + B_k y_k, c_k = C_k x_k + D_k y_k
//! of [`crate::sas::SasChannel::law`]; stacked block-diagonally they are one
//! [`Compensator`] whose measurements are the union of the channels' fed-back quantities
//! (`q`, `theta`, … are linearizer states; `q_dot`, `u_dot`, … their rates) and whose outputs
//! add to θ₀, B₁, A₁, θ₀TR. [`LinearSystem::augment`] then closes the loop.
//!
//! What the linear model leaves out, and why that is right for small perturbations:
//! * authority and rate limits (inactive for perturbations inside them; see [`crate::sas`]);
//! * the simulation's discrete step: the SAS states advance by the exact zero-order hold and
//!   accelerations are measured one step late, both O(dt) from the continuous law used here;
//! * references: attitudes and velocities are fed back from their value at engagement, which
//!   for a SAS engaged at the trim makes y the linearizer's perturbation. A quantity fed back
//!   from zero is y = x₀ + δx; it is zero at a level trim (the rates), but in a steady turn a
//!   rate damper without washout commands a constant δu and so moves the equilibrium.
//!   [`SasAnalysis::trim_commands_rad`] reports that command; the augmented A is still the
//!   perturbation dynamics about the (unaugmented) trim.

use super::jacobian::CONTROLS;
use super::modes::{Mode, name_modes};
use super::system::{Compensator, LinearSystem};
use super::{CharacteristicEquation, Linearization, LinearizeError};
use crate::inputs::Channel;
use crate::sas::{Measurements, Sas};
use nalgebra::{DMatrix, Vector3};

/// The linearizer's name of the control a SAS channel moves.
pub fn control_name(channel: Channel) -> &'static str {
    match channel {
        Channel::Collective => CONTROLS[0],
        Channel::LonCyclic => CONTROLS[1],
        Channel::LatCyclic => CONTROLS[2],
        Channel::Pedal => CONTROLS[3],
    }
}

/// Every channel of `sas` (engaged or not: the simulation engages them all when a scenario
/// turns the SAS on) as one compensator. Its states are named `sas.<channel>.<state>`, as the
/// log names them.
pub fn sas_compensator(sas: &Sas) -> Compensator {
    let channels = sas.channels();
    let mut measured: Vec<String> = Vec::new();
    let mut commanded: Vec<String> = Vec::new();
    let mut state_names: Vec<String> = Vec::new();
    for ch in channels {
        let law = ch.law();
        for f in &law.inputs {
            let name = f.quantity.name().to_string();
            if !measured.contains(&name) {
                measured.push(name);
            }
        }
        let control = control_name(law.output).to_string();
        if !commanded.contains(&control) {
            commanded.push(control);
        }
        state_names.extend(
            law.state_names
                .iter()
                .map(|s| format!("sas.{}.{s}", ch.name())),
        );
    }
    let (nc, ny, nu) = (state_names.len(), measured.len(), commanded.len());
    let (mut a, mut b) = (DMatrix::zeros(nc, nc), DMatrix::zeros(nc, ny));
    let (mut c, mut d) = (DMatrix::zeros(nu, nc), DMatrix::zeros(nu, ny));
    let mut offset = 0;
    for ch in channels {
        let law = ch.law();
        let k = law.states();
        let row = commanded
            .iter()
            .position(|n| n == control_name(law.output))
            .expect("every output was added above");
        let columns: Vec<usize> = law
            .inputs
            .iter()
            .map(|f| {
                measured
                    .iter()
                    .position(|n| n == f.quantity.name())
                    .expect("every input was added above")
            })
            .collect();
        for i in 0..k {
            for j in 0..k {
                a[(offset + i, offset + j)] = law.a[i][j];
            }
            for (j, &col) in columns.iter().enumerate() {
                b[(offset + i, col)] += law.b[i][j];
            }
            c[(row, offset + i)] = law.c[i];
        }
        // Channels on the same control add (Sas::step sums them).
        for (j, &col) in columns.iter().enumerate() {
            d[(row, col)] += law.d[j];
        }
        offset += k;
    }
    Compensator {
        a,
        b,
        c,
        d,
        state_names,
        measured_states: measured,
        commanded_controls: commanded,
    }
}

/// The aircraft with its SAS closed: the augmented system, its characteristic equation and
/// modes.
#[derive(Debug, Clone, PartialEq)]
pub struct SasAnalysis {
    /// The channels closed, in file order.
    pub channels: Vec<String>,
    /// Plant states (rigid body, component states) then the SAS states; the pilot's controls.
    pub system: LinearSystem,
    pub equation: CharacteristicEquation,
    pub modes: Vec<Mode>,
    /// What the continuous law commands at the trim state itself, θ₀, B₁, A₁, θ₀TR in rad:
    /// zero in level flight; non-zero when a quantity fed back from zero (a rate, in a turn)
    /// is not zero at the trim, in which case the SAS-on aircraft's equilibrium is elsewhere.
    pub trim_commands_rad: [f64; 4],
}

/// Why a linearization cannot be augmented: the aircraft has no SAS.
pub(crate) fn require_channels(sas: &Sas) -> Result<(), LinearizeError> {
    if sas.channels().is_empty() {
        Err(LinearizeError::NoSas)
    } else {
        Ok(())
    }
}

impl Linearization {
    /// The linearization with every channel of `sas` closed ([`sas_compensator`],
    /// [`LinearSystem::augment`]).
    pub fn with_sas(&self, sas: &Sas) -> Result<LinearSystem, LinearizeError> {
        require_channels(sas)?;
        Ok(self.system.augment(&sas_compensator(sas))?)
    }

    /// The augmented system's characteristic equation and modes.
    pub fn analyse_with_sas(&self, sas: &Sas) -> Result<SasAnalysis, LinearizeError> {
        let system = self.with_sas(sas)?;
        let equation = CharacteristicEquation::of(&system)?;
        let modes = name_modes(
            &system.a,
            &system.state_names,
            &equation.roots,
            self.mode_reference_speed_m_s(),
        )?;
        // The law at the trim: references captured there, as for a SAS engaged at the trim.
        let at_trim =
            Measurements::from_rigid_body(&self.trim.state, Vector3::zeros(), Vector3::zeros());
        let mut engaged = sas.clone();
        for name in sas.channel_names() {
            engaged
                .engage(name)
                .expect("the name is one of its channels");
        }
        engaged.capture_references(&at_trim);
        let c = engaged.commands(&vec![0.0; engaged.state_len()], &at_trim);
        Ok(SasAnalysis {
            channels: sas.channel_names().iter().map(|s| s.to_string()).collect(),
            system,
            equation,
            modes,
            trim_commands_rad: [
                c.collective_rad,
                c.lon_cyclic_rad,
                c.lat_cyclic_rad,
                c.tail_collective_rad,
            ],
        })
    }
}
