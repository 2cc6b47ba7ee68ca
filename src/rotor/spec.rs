//! The aircraft-file side of the rotors: one [`RotorSpec`] for main and tail rotors alike
//! (the blade-element rotor is the same code with different data, design.md "Rotor"), built
//! into a [`RotorComponent`] of the role the component `type` that holds it names.
//!
//! ```toml
//! [[components]]
//! type = "main_rotor"
//! name = "main_rotor"
//! hub = { station = "341.2 in", butt_line = 0, water_line = "315.0 in" }   # or [x, y, z]
//! blade_count = 4
//! rotor_speed = "258 rpm"              # or tip_speed = "725 ft/s"
//! rotation = "counter_clockwise"       # seen from the thrust side (from above); default
//! shaft_tilt = "3 deg"                 # forward; shaft_lateral_tilt (right) defaults to 0
//! [components.blade]                   # every blade (see `BladeSpec`)
//! radius = "26.83 ft"
//! # …
//! [[components.blades]]                # optional: one table per blade, only what differs
//! [[components.blades]]
//! radius = "24.14 ft"                  # blade 1 lost 10 % of its span (RTVIB Table 1)
//! # …
//! ```
//!
//! A tail rotor replaces the shaft tilt by `side = "right"` (the thrust direction) and
//! `cant = "20 deg"` (thrust tilted upward), and usually gives `delta3` (or
//! `pitch_flap_coupling = tan δ₃`). A main rotor may choose `inflow = "pitt_peters"` (dynamic
//! inflow) or `"hover_momentum"` (RTVIB's, for comparisons) instead of the default momentum
//! inflow. Optional for both: `solidity` instead of
//! the blade chord,
//! `section_model`, `flapping = "dynamic"` (each blade's flap integrated in time, with
//! `azimuth_step = "5 deg"` its largest step), `quadrature`, `solver` (defaults below, main and tail rotors apart) and
//! `ground_effect = { ground_elevation = "0 ft" }` (Cheeseman-Bennett on the momentum inflow).
//!
//! Errors name the key relative to the component (`blade.chord`, `blades[2].radius`); the
//! aircraft loader adds `components[i].` and the file.

mod airfoil;
mod blade;
mod quantities;

pub use airfoil::AirfoilSpec;
pub use blade::{BladeSpec, LOCK_NUMBER_REFERENCE_DENSITY_KG_M3};
pub use quantities::{RotationalDamping, RotationalStiffness};

use super::blade_states::{DEFAULT_AZIMUTH_STEP_DEG, Flapping};
use super::component::{ControlMixing, InflowModel, RotorComponent, RotorRole};
use super::data::{
    GroundEffect, HubLoads, Orientation, Quadrature, Rotation, RotorData, SectionModel,
    SolverSettings, ThrustSide, TorsionDynamics,
};
use crate::airframe::{Breakpoints, Downwash, DownwashSpec, Table1};
use crate::geometry::{PositionSpec, ReferenceFrame};
use crate::input::KeyError;
use crate::units::{Angle, AngularVelocity, Length, Velocity};
use blade::{RotorContext, resolve_blade};
use nalgebra::Matrix3x4;
use serde::Deserialize;

/// Quadrature point counts; any left out take the rotor kind's default.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuadratureSpec {
    #[serde(default)]
    pub lifting_points: Option<usize>,
    #[serde(default)]
    pub tip_points: Option<usize>,
    #[serde(default)]
    pub azimuth_points: Option<usize>,
}

/// Flapping/inflow Newton settings; any left out take the default.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSpec {
    #[serde(default)]
    pub flap_harmonics: Option<usize>,
    #[serde(default)]
    pub tolerance: Option<f64>,
    #[serde(default)]
    pub max_iterations: Option<usize>,
}

/// A flat ground plane at this elevation (the altitude datum of the flight condition).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroundEffectSpec {
    pub ground_elevation: Length,
}

/// Main or tail rotor as written. See the module documentation.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    pub name: String,
    /// Hub centre ([`crate::geometry`]).
    pub hub: PositionSpec,
    pub blade_count: usize,
    /// The blade every `blades[i]` starts from.
    pub blade: BladeSpec,
    /// Optional per-blade overrides, one per blade in the order they follow each other in
    /// the direction of rotation.
    #[serde(default)]
    pub blades: Option<Vec<BladeSpec>>,
    #[serde(default)]
    pub rotor_speed: Option<AngularVelocity>,
    /// Ω R with R the `blade` radius (the handbook gives ΩR, not Ω).
    #[serde(default)]
    pub tip_speed: Option<Velocity>,
    /// σ = N c/(π R), instead of `blade.chord`.
    #[serde(default)]
    pub solidity: Option<f64>,
    #[serde(default)]
    pub rotation: Option<Rotation>,
    /// Main rotor: forward tilt of the shaft top (handbook i, forward positive).
    #[serde(default)]
    pub shaft_tilt: Option<Angle>,
    /// Main rotor: tilt of the shaft top to the right.
    #[serde(default)]
    pub shaft_lateral_tilt: Option<Angle>,
    /// Tail rotor: the direction of its thrust.
    #[serde(default)]
    pub side: Option<ThrustSide>,
    /// Tail rotor: upward tilt of the thrust (UH-60A: 20°).
    #[serde(default)]
    pub cant: Option<Angle>,
    /// Pitch-flap coupling angle δ₃: Δθ = −tan δ₃ (β − β_p).
    #[serde(default)]
    pub delta3: Option<Angle>,
    /// K_P = tan δ₃, as some sources give it (Howlett: 0.70 for the UH-60A tail rotor).
    #[serde(default)]
    pub pitch_flap_coupling: Option<f64>,
    /// Main rotor: `"momentum"` (default) or `"pitt_peters"`.
    #[serde(default)]
    pub inflow: Option<InflowModel>,
    #[serde(default)]
    pub section_model: Option<SectionModel>,
    /// Main rotor: `false` drops the radial-flow term from U_P (RTVIB's eq. 6); default true.
    #[serde(default)]
    pub radial_flow: Option<bool>,
    /// Main rotor: `"aerodynamic"` for RTVIB's hub loads; default `"aerodynamic_and_inertial"`.
    #[serde(default)]
    pub hub_loads: Option<HubLoads>,
    /// Main rotor: `"quasi_static"` torsion for RTVIB comparisons; default `"dynamic"`.
    #[serde(default)]
    pub torsion_dynamics: Option<TorsionDynamics>,
    /// `"quasi_static"` (default, harmonic balance) or `"dynamic"` (each blade's flap
    /// integrated in time, [`super::Flapping::Dynamic`]).
    #[serde(default)]
    pub flapping: Option<FlappingKind>,
    /// With `flapping = "dynamic"`: the largest rotor azimuth of one blade-state step
    /// (default [`super::DEFAULT_AZIMUTH_STEP_DEG`]).
    #[serde(default)]
    pub azimuth_step: Option<Angle>,
    #[serde(default)]
    pub quadrature: Option<QuadratureSpec>,
    #[serde(default)]
    pub solver: Option<SolverSpec>,
    #[serde(default)]
    pub ground_effect: Option<GroundEffectSpec>,
    /// How the pilot's controls reach this rotor's blades ([`MixingSpec`]); default: a main
    /// rotor takes collective and cyclic as they are, a tail rotor the pedal as collective.
    #[serde(default)]
    pub mixing: Option<MixingSpec>,
    /// Tail rotor only: its exposure to the main-rotor wake, `{ factor = 1.0 }` (handbook
    /// §7.6 K_FTR) or a factor against wake skew; default outside the wake.
    #[serde(default)]
    pub downwash: Option<DownwashSpec>,
}

/// The `flapping` key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FlappingKind {
    QuasiStatic,
    Dynamic,
}

/// A rotor's control mixing as written: the rotor's (θ₀, B₁, A₁) = `matrix` × (collective,
/// lon_cyclic, lat_cyclic, pedal) + the `preset` angles against airspeed. For a tandem's front
/// rotor (TR 67-63 §10.2, p. 10.2-1: longitudinal control by differential collective, front
/// down for nose-down; directional control by differential lateral cyclic; B₁ preset):
///
/// ```toml
/// [components.mixing]
/// matrix = [[1, -1, 0, 0],    # θ₀ = collective − longitudinal
///           [0,  0, 0, 0],    # B₁ only preset
///           [0,  0, 1, 1]]    # A₁ = lateral + pedal
/// preset = { airspeed = ["0 ft/s", "300 ft/s"], lon_cyclic = ["3 deg", "3 deg"] }
/// ```
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MixingSpec {
    /// Three rows (θ₀, B₁, A₁) of four gains (collective, lon_cyclic, lat_cyclic, pedal),
    /// rotor angle per pilot angle.
    pub matrix: Vec<Vec<f64>>,
    #[serde(default)]
    pub preset: Option<PresetSpec>,
}

/// Rotor angles added against the aircraft's true airspeed, interpolated linearly and held at
/// the ends; each row optional, all of the airspeed table's length.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PresetSpec {
    pub airspeed: Vec<Velocity>,
    #[serde(default)]
    pub collective: Option<Vec<Angle>>,
    #[serde(default)]
    pub lon_cyclic: Option<Vec<Angle>>,
    #[serde(default)]
    pub lat_cyclic: Option<Vec<Angle>>,
}

/// The most breakpoints a preset table may have (a schedule over the flight envelope needs a
/// few dozen; the bound keeps a mistyped table from allocating without limit).
pub const MAX_PRESET_BREAKPOINTS: usize = 256;

impl MixingSpec {
    /// The validated mixing; errors keyed relative to `mixing`.
    pub fn build(&self) -> Result<ControlMixing, KeyError> {
        const ROWS: [&str; 3] = ["collective (theta0)", "lon_cyclic (B1)", "lat_cyclic (A1)"];
        if self.matrix.len() != 3 {
            return Err(KeyError::new(
                "matrix",
                format!(
                    "has {} rows; it needs 3 (theta0, B1, A1 of the rotor), each of 4 gains \
                     (collective, lon_cyclic, lat_cyclic, pedal)",
                    self.matrix.len()
                ),
            ));
        }
        let mut m = Matrix3x4::zeros();
        for (r, row) in self.matrix.iter().enumerate() {
            if row.len() != 4 {
                return Err(KeyError::new(
                    format!("matrix[{r}]"),
                    format!(
                        "the {} row has {} gains; it needs 4 (collective, lon_cyclic, \
                         lat_cyclic, pedal)",
                        ROWS[r],
                        row.len()
                    ),
                ));
            }
            for (c, gain) in row.iter().enumerate() {
                if !gain.is_finite() {
                    return Err(KeyError::new(
                        format!("matrix[{r}][{c}]"),
                        "must be a finite number",
                    ));
                }
                m[(r, c)] = *gain;
            }
        }
        let mut mixing = ControlMixing::from_matrix(m);
        if let Some(p) = &self.preset {
            mixing.preset = p.build().map_err(|e| e.within("preset"))?;
        }
        Ok(mixing)
    }
}

impl PresetSpec {
    fn build(&self) -> Result<[Option<Table1>; 3], KeyError> {
        if self.airspeed.len() > MAX_PRESET_BREAKPOINTS {
            return Err(KeyError::new(
                "airspeed",
                format!(
                    "has {} breakpoints; at most {MAX_PRESET_BREAKPOINTS} are allowed",
                    self.airspeed.len()
                ),
            ));
        }
        let x = Breakpoints::new(self.airspeed.iter().map(|v| v.si()).collect())
            .map_err(|e| e.within("airspeed"))?;
        let rows = [
            ("collective", &self.collective),
            ("lon_cyclic", &self.lon_cyclic),
            ("lat_cyclic", &self.lat_cyclic),
        ];
        if rows.iter().all(|(_, r)| r.is_none()) {
            return Err(KeyError::new(
                "",
                "presets nothing: give `collective`, `lon_cyclic` or `lat_cyclic` angles",
            ));
        }
        let mut tables = [None, None, None];
        for (i, (key, row)) in rows.iter().enumerate() {
            if let Some(angles) = row {
                if angles.len() != x.len() {
                    return Err(KeyError::new(
                        *key,
                        format!(
                            "has {} angles but `airspeed` has {} breakpoints",
                            angles.len(),
                            x.len()
                        ),
                    ));
                }
                let y = angles.iter().map(|a| a.si()).collect();
                tables[i] = Some(Table1::new(x.clone(), y).map_err(|e| e.within(key))?);
            }
        }
        Ok(tables)
    }
}

/// The two uses of a [`RotorSpec`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RotorKind {
    Main,
    Tail,
}

impl RotorKind {
    /// Default quadrature. Main rotor: 10 × 2 radial, 24 azimuthal, within 0.1 % of the
    /// converged thrust, flapping and torque for the UH-60A at 160 kt
    /// (`tests/integration/rotor_quadrature.rs`). Tail rotor: 6 × 1 radial, 12 azimuthal (the fewest
    /// azimuth points two flap harmonics allow): against a converged 16 × 4 × 48 solution with
    /// three harmonics on the three shipped tail rotors at their trims from hover to 160 kt,
    /// thrust within 0.02 % and torque within 0.15 % of its hover value
    /// (`tests/integration/aircraft_tail_rotor_quadrature.rs`), at about a third of the cost of the main
    /// rotor's 10 × 2 × 24 (`benches/model.rs`). One flap harmonic instead of two saves little
    /// more and moves the UH-60A tail rotor's torque by 1 % at 160 kt.
    pub fn default_quadrature(self) -> Quadrature {
        match self {
            RotorKind::Main => Quadrature::default(),
            RotorKind::Tail => Quadrature {
                lifting_points: 6,
                tip_points: 1,
                azimuth_points: 12,
            },
        }
    }

    /// Default solver settings, the rotor module's for both kinds: two flap harmonics,
    /// Newton corrections below 1e-6. Trim (central differences with a 1e-6 rad step) was
    /// measured to converge in the same number of iterations to the same controls (within
    /// 0.001°) with rotor tolerances from 1e-5 to 1e-10 on all three shipped aircraft; at
    /// 1e-4 the UH-60A's hover trim from the default start fails, the Jacobian being too noisy.
    pub fn default_solver(self) -> SolverSettings {
        SolverSettings::default()
    }
}

impl RotorSpec {
    /// Builds the rotor as a component of `kind` (positions converted with `frame`).
    pub fn build(
        &self,
        kind: RotorKind,
        frame: &ReferenceFrame,
    ) -> Result<RotorComponent, KeyError> {
        let data = self.data(kind, frame)?;
        let role = match kind {
            RotorKind::Main => RotorRole::Lifting,
            RotorKind::Tail => RotorRole::AntiTorque,
        };
        let downwash = match &self.downwash {
            Some(d) => d.build().map_err(|e| e.within("downwash"))?,
            None => Downwash::none(),
        };
        let mixing = match &self.mixing {
            Some(m) => m.build().map_err(|e| e.within("mixing"))?,
            None => ControlMixing::for_role(role),
        };
        let flapping = match (self.flapping, self.azimuth_step) {
            (Some(FlappingKind::Dynamic), step) => Flapping::Dynamic {
                azimuth_step_rad: step.map_or(DEFAULT_AZIMUTH_STEP_DEG.to_radians(), Angle::si),
            },
            (_, Some(_)) => {
                return Err(KeyError::new(
                    "azimuth_step",
                    "applies to `flapping = \"dynamic\"` only",
                ));
            }
            (_, None) => Flapping::QuasiStatic,
        };
        RotorComponent::new(self.name.clone(), role, data)
            .map_err(map_data_key)?
            .with_inflow(self.inflow.unwrap_or_default())
            .with_mixing(mixing)
            .with_downwash(downwash)
            .with_flapping(flapping)
    }

    /// The plain-SI rotor description. Blades are validated here with keys of this spec;
    /// what [`RotorData::validate`] checks besides is renamed to this spec's keys.
    pub fn data(&self, kind: RotorKind, frame: &ReferenceFrame) -> Result<RotorData, KeyError> {
        if self.name.trim().is_empty() {
            return Err(KeyError::new("name", "must not be empty"));
        }
        super::data::check_blade_count(self.blade_count)?;
        if let Some(list) = &self.blades
            && list.len() != self.blade_count
        {
            return Err(KeyError::new(
                "blades",
                format!(
                    "lists {} blades but blade_count is {}: give one table per blade (an \
                     empty `[[…blades]]` table for a blade like `blade`), or none",
                    list.len(),
                    self.blade_count
                ),
            ));
        }
        self.check_kind_keys(kind)?;

        let context = RotorContext {
            blade_count: self.blade_count,
            solidity: self.solidity,
            nominal_radius_m: self.blade.radius.map(Length::si),
        };
        let blades = (0..self.blade_count)
            .map(|i| {
                let over = self.blades.as_ref().map(|list| (&list[i], i));
                resolve_blade(&self.blade, over, context)
            })
            .collect::<Result<Vec<_>, _>>()?;

        let radius_m = blades[0].tip_radius_m;
        let rotor_speed_rad_s = match (self.rotor_speed, self.tip_speed) {
            (Some(_), Some(_)) => {
                return Err(KeyError::new(
                    "tip_speed",
                    "and `rotor_speed` both set the rotor speed; give one",
                ));
            }
            (Some(w), None) => w.si(),
            (None, Some(v)) => v.si() / self.blade.radius.map_or(radius_m, Length::si),
            (None, None) => {
                return Err(KeyError::new(
                    "rotor_speed",
                    "is missing: give `rotor_speed` (Ω) or `tip_speed` (ΩR)",
                ));
            }
        };
        if !(rotor_speed_rad_s.is_finite() && rotor_speed_rad_s > 0.0) {
            let key = if self.tip_speed.is_some() {
                "tip_speed"
            } else {
                "rotor_speed"
            };
            return Err(KeyError::new(
                key,
                format!("must be positive, got Ω = {rotor_speed_rad_s} rad/s"),
            ));
        }

        let orientation = match kind {
            RotorKind::Main => Orientation::Shaft {
                forward_tilt_rad: self.shaft_tilt.map_or(0.0, Angle::si),
                lateral_tilt_rad: self.shaft_lateral_tilt.map_or(0.0, Angle::si),
            },
            RotorKind::Tail => Orientation::Tail {
                side: match self.side {
                    Some(side) => side,
                    None => {
                        return Err(KeyError::new(
                            "side",
                            "is missing: a tail rotor needs the direction of its thrust, \
                             \"right\" or \"left\"",
                        ));
                    }
                },
                cant_rad: self.cant.map_or(0.0, Angle::si),
            },
        };

        let delta3_rad = match (self.delta3, self.pitch_flap_coupling) {
            (Some(_), Some(_)) => {
                return Err(KeyError::new(
                    "pitch_flap_coupling",
                    "and `delta3` both set δ₃ (pitch_flap_coupling = tan δ₃); give one",
                ));
            }
            (Some(d), None) => d.si(),
            (None, Some(k)) => {
                if !k.is_finite() {
                    return Err(KeyError::new(
                        "pitch_flap_coupling",
                        "must be a finite number",
                    ));
                }
                k.atan()
            }
            (None, None) => 0.0,
        };

        let mut quadrature = kind.default_quadrature();
        if let Some(q) = self.quadrature {
            quadrature.lifting_points = q.lifting_points.unwrap_or(quadrature.lifting_points);
            quadrature.tip_points = q.tip_points.unwrap_or(quadrature.tip_points);
            quadrature.azimuth_points = q.azimuth_points.unwrap_or(quadrature.azimuth_points);
        }
        let mut solver = kind.default_solver();
        if let Some(s) = self.solver {
            solver.flap_harmonics = s.flap_harmonics.unwrap_or(solver.flap_harmonics);
            solver.tolerance = s.tolerance.unwrap_or(solver.tolerance);
            solver.max_iterations = s.max_iterations.unwrap_or(solver.max_iterations);
        }

        Ok(RotorData {
            blade_count: self.blade_count,
            blades,
            rotor_speed_rad_s,
            rotation: self.rotation.unwrap_or_default(),
            hub_position_body_m: frame.body_position_m("hub", &self.hub)?,
            orientation,
            delta3_rad,
            section_model: self.section_model.unwrap_or_default(),
            quadrature,
            solver,
            ground_effect: self.ground_effect.map(|g| GroundEffect {
                // NED down coordinate of the plane: altitude h is at down = −h.
                ground_down_m: -g.ground_elevation.si(),
            }),
            mass_imbalance: true,
            radial_flow: self.radial_flow.unwrap_or(true),
            hub_loads: self.hub_loads.unwrap_or_default(),
            torsion_dynamics: self.torsion_dynamics.unwrap_or_default(),
        })
    }

    /// Keys that belong to the other kind of rotor are errors, not silently ignored.
    fn check_kind_keys(&self, kind: RotorKind) -> Result<(), KeyError> {
        let misplaced: &[(&str, bool)] = match kind {
            RotorKind::Main => &[
                ("side", self.side.is_some()),
                ("cant", self.cant.is_some()),
                ("downwash", self.downwash.is_some()),
            ],
            RotorKind::Tail => &[
                ("shaft_tilt", self.shaft_tilt.is_some()),
                ("shaft_lateral_tilt", self.shaft_lateral_tilt.is_some()),
                ("inflow", self.inflow.is_some()),
                ("radial_flow", self.radial_flow.is_some()),
                ("hub_loads", self.hub_loads.is_some()),
                ("torsion_dynamics", self.torsion_dynamics.is_some()),
            ],
        };
        if let Some((key, _)) = misplaced.iter().find(|(_, given)| *given) {
            let (this, other) = match kind {
                RotorKind::Main => ("a main rotor", "tail rotor"),
                RotorKind::Tail => ("a tail rotor", "main rotor"),
            };
            return Err(KeyError::new(
                *key,
                format!("is a {other} setting and does not apply to {this}"),
            ));
        }
        Ok(())
    }
}

/// Renames the keys [`RotorData::validate`] uses where this spec spells them differently.
fn map_data_key(e: KeyError) -> KeyError {
    let key = match e.key.as_str() {
        "hub_position" => "hub".to_string(),
        "ground_effect.ground_down" => "ground_effect.ground_elevation".to_string(),
        _ => e.key,
    };
    KeyError { key, ..e }
}
