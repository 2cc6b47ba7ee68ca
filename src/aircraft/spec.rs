//! The aircraft file: its serde data model, and validation into a [`Model`].
//!
//! ```toml
//! name = "test body"
//! [mass]
//! mass = "5300 lb"
//! ixx = "2000 slug*ft^2"   # products of inertia ixy, ixz, iyz default to 0
//! iyy = "8400 slug*ft^2"
//! izz = "7000 slug*ft^2"
//! ixz = "1000 slug*ft^2"   # ∫xz dm: positive with mass aft-and-up (aerodynamic convention)
//! [[components]]
//! type = "constant_load"
//! name = "lift"
//! force = [0, 0, "-5300 lbf"]
//! ```
//!
//! Component types: `constant_load`, `tabulated_load`, `fuselage`
//! ([`crate::airframe::FuselageSpec`]), `lifting_surface`
//! ([`crate::airframe::LiftingSurfaceSpec`]), `main_rotor` and `tail_rotor`
//! ([`crate::rotor::RotorSpec`]). Positions are body coordinates relative to the c.g.
//! or, with the c.g. given in `[reference]`, fuselage station / butt line / water line
//! ([`crate::geometry`]):
//!
//! ```toml
//! [reference]
//! cg = { station = "360.4 in", butt_line = 0, water_line = "247.2 in" }
//! ```

use super::Model;
use super::interference::{InterferenceSpec, MAX_INTERFERENCE_ENTRIES, WakeInterference};
use crate::airframe::{AirframePart, ConstantLoad, Downwash, TabulatedLoad};
use crate::airframe::{FuselageSpec, LiftingSurfaceSpec};
use crate::component::Component;
use crate::dynamics::{MassProperties, Wrench};
use crate::geometry::{PositionSpec, ReferenceFrame, StationPoint};
use crate::input::KeyError;
use crate::inputs::{ActuatorLimits, Channel};
use crate::rotor::{RotorComponent, RotorKind, RotorRole, RotorSpec};
use crate::sas::SasSpec;
use crate::units::{Angle, AngularVelocity, Force, Mass, MomentOfInertia, Time, Torque};
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::PathBuf;

/// An aircraft file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AircraftSpec {
    pub name: String,
    pub mass: MassSpec,
    /// Where the c.g. is in the manufacturer's station/butt line/water line frame, for
    /// positions given that way (optional when every position is in body coordinates).
    #[serde(default)]
    pub reference: Option<ReferenceSpec>,
    /// Blade-pitch travel of each control (defaults: ±90°, i.e. unlimited).
    #[serde(default)]
    pub control_limits: ControlLimitsSpec,
    /// Actuator rate limit of each control (default: none).
    #[serde(default)]
    pub control_rates: ControlRatesSpec,
    /// Stability augmentation channels ([`crate::sas`]).
    #[serde(default)]
    pub sas: SasSpec,
    /// The pilot's seat, where vibration is reported by default ([`crate::vibration`]).
    #[serde(default)]
    pub cockpit: Option<PositionSpec>,
    #[serde(default)]
    pub components: Vec<ComponentSpec>,
    /// Wake interference between named parts ([`super::interference`]).
    #[serde(default)]
    pub interference: Vec<InterferenceSpec>,
}

/// The aircraft's reference frame ([`crate::geometry`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceSpec {
    /// c.g. station (aft positive), butt line (right positive), water line (up positive).
    pub cg: StationPoint,
}

/// Largest rate of each control, blade-pitch angle per second.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlRatesSpec {
    pub collective: Option<AngularVelocity>,
    pub lon_cyclic: Option<AngularVelocity>,
    pub lat_cyclic: Option<AngularVelocity>,
    pub pedal: Option<AngularVelocity>,
}

impl ControlRatesSpec {
    fn apply(&self, limits: &mut ActuatorLimits) -> Result<(), KeyError> {
        let given = [
            self.collective,
            self.lon_cyclic,
            self.lat_cyclic,
            self.pedal,
        ];
        for (i, rate) in given.iter().enumerate() {
            if let Some(rate) = rate {
                if rate.si().is_nan() || rate.si() <= 0.0 {
                    return Err(KeyError::new(
                        Channel::ALL[i].name(),
                        format!(
                            "a rate limit must be positive, got {:.3} deg/s",
                            rate.si().to_degrees()
                        ),
                    ));
                }
                limits.channels[i].rate_rad_s = rate.si();
            }
        }
        Ok(())
    }
}

/// Travel limits of the controls in blade-pitch angle, `[min, max]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlLimitsSpec {
    /// θ₀ at the shaft axis.
    pub collective: Option<[Angle; 2]>,
    /// B₁, positive forward.
    pub lon_cyclic: Option<[Angle; 2]>,
    /// A₁, positive right.
    pub lat_cyclic: Option<[Angle; 2]>,
    /// θ₀TR.
    pub pedal: Option<[Angle; 2]>,
}

impl ControlLimitsSpec {
    /// The travel of each channel (±90° where not given), no rate limits yet.
    fn validate(&self) -> Result<ActuatorLimits, KeyError> {
        let mut limits = ActuatorLimits::default();
        let given = [
            self.collective,
            self.lon_cyclic,
            self.lat_cyclic,
            self.pedal,
        ];
        for (i, range) in given.iter().enumerate() {
            if let Some([lo, hi]) = range {
                let name = Channel::ALL[i].name();
                if lo.si().partial_cmp(&hi.si()) != Some(std::cmp::Ordering::Less) {
                    return Err(KeyError::new(
                        name,
                        format!(
                            "the limits overlap: min {:.3} deg is not below max {:.3} deg",
                            lo.si().to_degrees(),
                            hi.si().to_degrees()
                        ),
                    ));
                }
                limits.channels[i].min_rad = lo.si();
                limits.channels[i].max_rad = hi.si();
            }
        }
        Ok(limits)
    }
}

/// Mass and inertia about the c.g., body axes (see [`MassProperties`] for the sign of the
/// products of inertia).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassSpec {
    pub mass: Mass,
    pub ixx: MomentOfInertia,
    pub iyy: MomentOfInertia,
    pub izz: MomentOfInertia,
    #[serde(default = "zero_inertia")]
    pub ixy: MomentOfInertia,
    #[serde(default = "zero_inertia")]
    pub ixz: MomentOfInertia,
    #[serde(default = "zero_inertia")]
    pub iyz: MomentOfInertia,
}

fn zero_inertia() -> MomentOfInertia {
    MomentOfInertia::from_si(0.0)
}

/// One force-producing model of the aircraft, selected by `type` ([`crate::input::Tagged`]: an error inside
/// the table names `components[0].blade.chord` and its line rather than just
/// `components[0]`).
#[derive(Debug, Clone, Deserialize)]
#[serde(remote = "Self", rename_all = "snake_case")]
pub enum ComponentSpec {
    /// A constant body-axis force and moment.
    ConstantLoad(ConstantLoadSpec),
    /// A body-axis force and moment tabulated against time.
    TabulatedLoad(TabulatedLoadSpec),
    /// Fuselage aerodynamics from coefficient tables or polynomials ([`crate::airframe`]).
    Fuselage(FuselageSpec),
    /// A wing, horizontal tail or fin.
    LiftingSurface(LiftingSurfaceSpec),
    /// A lifting rotor controlled by collective and cyclic.
    MainRotor(Box<RotorSpec>),
    /// An anti-torque rotor controlled by pedal (tail-rotor collective).
    TailRotor(Box<RotorSpec>),
}

crate::input::tagged!(ComponentSpec, "type");

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstantLoadSpec {
    pub name: String,
    #[serde(default)]
    pub force: Option<[Force; 3]>,
    #[serde(default)]
    pub moment: Option<[Torque; 3]>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TabulatedLoadSpec {
    pub name: String,
    pub time: Vec<Time>,
    pub force: Vec<[Force; 3]>,
    pub moment: Vec<[Torque; 3]>,
}

fn force_vector(v: &[Force; 3]) -> Vector3<f64> {
    Vector3::new(v[0].si(), v[1].si(), v[2].si())
}

fn moment_vector(v: &[Torque; 3]) -> Vector3<f64> {
    Vector3::new(v[0].si(), v[1].si(), v[2].si())
}

/// What one `[[components]]` table builds.
#[expect(
    clippy::large_enum_variant,
    reason = "built once per component at load and moved straight into the model's lists"
)]
enum Built {
    Rotor(RotorComponent),
    Airframe(AirframePart),
}

impl ComponentSpec {
    /// Builds the component; positions given by station/butt line/water line are converted
    /// with `frame`.
    fn build(&self, frame: &ReferenceFrame) -> Result<Built, KeyError> {
        let part = match self {
            ComponentSpec::ConstantLoad(s) => AirframePart::ConstantLoad(ConstantLoad {
                name: s.name.clone(),
                wrench: Wrench {
                    force_n: s.force.as_ref().map(force_vector).unwrap_or_default(),
                    moment_nm: s.moment.as_ref().map(moment_vector).unwrap_or_default(),
                },
            }),
            ComponentSpec::Fuselage(s) => AirframePart::Fuselage(Box::new(s.build_in(frame)?)),
            ComponentSpec::LiftingSurface(s) => AirframePart::LiftingSurface(s.build_in(frame)?),
            ComponentSpec::MainRotor(s) => {
                return Ok(Built::Rotor(s.build(RotorKind::Main, frame)?));
            }
            ComponentSpec::TailRotor(s) => {
                return Ok(Built::Rotor(s.build(RotorKind::Tail, frame)?));
            }
            ComponentSpec::TabulatedLoad(s) => AirframePart::TabulatedLoad(s.build()?),
        };
        Ok(Built::Airframe(part))
    }
}

impl TabulatedLoadSpec {
    fn build(&self) -> Result<TabulatedLoad, KeyError> {
        let s = self;
        let n = s.time.len();
        if n == 0 {
            return Err(KeyError::new("time", "the table is empty"));
        }
        if s.force.len() != n {
            return Err(KeyError::new(
                "force",
                format!("has {} rows, `time` has {n}", s.force.len()),
            ));
        }
        if s.moment.len() != n {
            return Err(KeyError::new(
                "moment",
                format!("has {} rows, `time` has {n}", s.moment.len()),
            ));
        }
        if let Some(i) = s.time.windows(2).position(|w| w[1].si() <= w[0].si()) {
            return Err(KeyError::new(
                format!("time[{}]", i + 1),
                format!(
                    "times must increase strictly, got {} s after {} s",
                    s.time[i + 1].si(),
                    s.time[i].si()
                ),
            ));
        }
        Ok(TabulatedLoad {
            name: s.name.clone(),
            times_s: s.time.iter().map(|t| t.si()).collect(),
            wrenches: s
                .force
                .iter()
                .zip(&s.moment)
                .map(|(f, m)| Wrench {
                    force_n: force_vector(f),
                    moment_nm: moment_vector(m),
                })
                .collect(),
        })
    }
}

impl AircraftSpec {
    /// Validates the spec into a [`Model`], which records where it came from.
    pub fn validate(self, source_path: PathBuf, source_text: String) -> Result<Model, KeyError> {
        let mut actuator_limits = self
            .control_limits
            .validate()
            .map_err(|e| e.within("control_limits"))?;
        let m = &self.mass;
        let mass = MassProperties::new(
            m.mass.si(),
            Vector3::new(m.ixx.si(), m.iyy.si(), m.izz.si()),
            Vector3::new(m.ixy.si(), m.ixz.si(), m.iyz.si()),
        )
        .map_err(|e| {
            let key = if m.mass.si() > 0.0 {
                "mass"
            } else {
                "mass.mass"
            };
            KeyError::new(key, e.to_string())
        })?;
        let frame = match &self.reference {
            Some(r) => ReferenceFrame::with_cg(r.cg),
            None => ReferenceFrame::body_axes_only(),
        };
        let mut names = std::collections::HashSet::new();
        let mut rotors = Vec::new();
        let mut airframe = Vec::new();
        for (i, c) in self.components.iter().enumerate() {
            let prefix = format!("components[{i}]");
            let built = c.build(&frame).map_err(|e| e.within(&prefix))?;
            let name = match &built {
                Built::Rotor(r) => r.name(),
                Built::Airframe(a) => a.name(),
            };
            if !names.insert(name.to_string()) {
                return Err(KeyError::new(
                    format!("{prefix}.name"),
                    format!("duplicate component name `{name}`"),
                ));
            }
            match built {
                Built::Rotor(r) => rotors.push(r),
                Built::Airframe(a) => airframe.push(a),
            }
        }
        // Lifting rotors first, their wake reaching everything after them (stable, so the
        // file's order is kept otherwise).
        rotors.sort_by_key(|r| r.role() != RotorRole::Lifting);
        self.check_mixing(&rotors)?;
        check_single_wake(&rotors, &airframe)?;
        let interference = self.interference(&rotors, &airframe)?;
        self.control_rates
            .apply(&mut actuator_limits)
            .map_err(|e| e.within("control_rates"))?;
        let sas = self
            .sas
            .build(&actuator_limits)
            .map_err(|e| e.within("sas"))?;
        let cockpit_body_m = match &self.cockpit {
            Some(p) => Some(frame.body_position_m("cockpit", p)?),
            None => None,
        };
        Ok(Model {
            name: self.name,
            mass,
            actuator_limits,
            sas,
            rotors,
            airframe,
            source_path,
            source_text,
            frame,
            cockpit_body_m,
            interference,
        })
    }

    /// With any rotor's `mixing` written out, every pilot control must reach some rotor (a
    /// control that moves nothing leaves the trim singular and the pilot without that axis).
    fn check_mixing(&self, rotors: &[RotorComponent]) -> Result<(), KeyError> {
        let Some(first) = self.components.iter().position(|c| match c {
            ComponentSpec::MainRotor(s) | ComponentSpec::TailRotor(s) => s.mixing.is_some(),
            _ => false,
        }) else {
            return Ok(());
        };
        for (column, channel) in Channel::ALL.iter().enumerate() {
            if !rotors.iter().any(|r| r.mixing().uses(column)) {
                return Err(KeyError::new(
                    format!("components[{first}].mixing.matrix"),
                    format!(
                        "the pilot's `{}` reaches no rotor: no rotor's mixing has a non-zero \
                         gain in its column ({}, counting from 0)",
                        channel.name(),
                        column
                    ),
                ));
            }
        }
        Ok(())
    }

    fn interference(
        &self,
        rotors: &[RotorComponent],
        airframe: &[AirframePart],
    ) -> Result<Vec<WakeInterference>, KeyError> {
        if self.interference.len() > MAX_INTERFERENCE_ENTRIES {
            return Err(KeyError::new(
                "interference",
                format!(
                    "has {} entries; at most {MAX_INTERFERENCE_ENTRIES} are allowed",
                    self.interference.len()
                ),
            ));
        }
        let rotor_names: Vec<(&str, bool)> = rotors
            .iter()
            .map(|r| (r.name(), r.role() == RotorRole::Lifting))
            .collect();
        let airframe_names: Vec<&str> = airframe.iter().map(|a| a.name()).collect();
        self.interference
            .iter()
            .enumerate()
            .map(|(i, e)| {
                e.build(&rotor_names, &airframe_names)
                    .map_err(|err| err.within(&format!("interference[{i}]")))
            })
            .collect()
    }
}

/// A part's own `downwash` factor is on "the" lifting rotor's wake: with several lifting rotors
/// that is ambiguous, and the wakes are named in `[[interference]]` instead.
fn check_single_wake(rotors: &[RotorComponent], airframe: &[AirframePart]) -> Result<(), KeyError> {
    let lifting = rotors
        .iter()
        .filter(|r| r.role() == RotorRole::Lifting)
        .count();
    if lifting < 2 {
        return Ok(());
    }
    let none = Downwash::none();
    let own = rotors
        .iter()
        .filter(|r| r.downwash() != &none)
        .map(|r| r.name())
        .chain(airframe.iter().filter_map(|a| match a {
            AirframePart::Fuselage(f) if f.downwash != none => Some(a.name()),
            AirframePart::LiftingSurface(s) if s.downwash != none => Some(a.name()),
            _ => None,
        }))
        .next();
    match own {
        Some(name) => Err(KeyError::new(
            "interference",
            format!(
                "the aircraft has {lifting} lifting rotors, so the `downwash` factor of \
                 `{name}` does not say whose wake it is in: set it to 0 and name each wake on \
                 it in `[[interference]]` (wake_of, on, factor)"
            ),
        )),
        None => Ok(()),
    }
}
