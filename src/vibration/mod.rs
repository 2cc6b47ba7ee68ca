//! Vibration: the periodic rotor forcing felt at a point of the airframe, per harmonic of the
//! rotor speed.
//!
//! The RTVIB method (ARL-TR-75 §3-§4): every blade's flap (and torsion) response is solved as
//! harmonics of its own azimuth, its root loads are summed in the fixed frame at the blades'
//! actual azimuths ([`crate::rotor::Rotor::hub_load_at`]), and the fixed-system hub loads
//! shake the rigid fuselage. Identical blades pass only the N/rev family; a damaged blade
//! passes every harmonic. The vibration at a station (RTVIB's cockpit point XX, YY, ZZ) is
//! the acceleration an accelerometer there reads ([`station`]), analysed per n/rev into
//! cosine and sine components in g along body x, y, z and their resultant ([`VibrationTable`]).
//!
//! Two routes to the same table, which agree (`tests/integration/damage_vibration.rs`):
//! * from a time history: the run applies the instantaneous hub load at the current azimuth
//!   every step and logs the station's specific force (`/vibration`); [`fit`] takes whole
//!   revolutions after the transients ([`VibrationRecorder`] in memory, [`from_log`] from an
//!   MCAP file, `helidyn vibration`);
//! * from the harmonic solution directly ([`harmonic_vibration`]): the fixed-frame harmonics
//!   of the hub loads at one flight state through the linear rigid-body transfer
//!   ([`station::station_response`]).
//!
//! The scenario's `[vibration]` table, which switches the forcing on, is
//! [`crate::scenario::VibrationSpec`].

mod fit;
mod harmonic;
mod log;
mod station;
mod table;

pub use fit::{AnalysisWindow, VibrationPoint, VibrationRecorder, fit};
pub use harmonic::{harmonic_vibration, hub_load_harmonics, scenario_start_vibration};
pub use log::{VIBRATION_FIELDS, VIBRATION_TOPIC, from_log};
pub use station::station_response;
pub use table::{Axis, HARMONICS, HarmonicComponents, VibrationTable};

use std::fmt;

/// Why a vibration table cannot be made.
#[derive(Debug, Clone, PartialEq)]
pub enum VibrationError {
    /// Too little of a time history to analyse (fewer samples or revolutions than needed).
    TooShort(String),
    /// The log cannot be read or lacks the vibration channel.
    Log(String),
    /// The model has no main rotor whose harmonics could be taken.
    NoRotor,
}

impl fmt::Display for VibrationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VibrationError::TooShort(m) | VibrationError::Log(m) => write!(f, "{m}"),
            VibrationError::NoRotor => write!(f, "the aircraft has no main rotor"),
        }
    }
}

impl std::error::Error for VibrationError {}
