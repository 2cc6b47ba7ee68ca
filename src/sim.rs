//! The executive: the fixed, visible order of one step (after JSBSim's FGFDMExec `Run()`).
//!
//! [`Simulation::step`] calls these stages, each a named method, in this order:
//!
//! 1. [`pilot demand`](Simulation::pilot_demand): the trim (or fixed) controls plus the
//!    scripted inputs at t;
//! 2. [`SAS`](Simulation::augment): the engaged channels advance one step on the
//!    measurements at t (their accelerations are those of the previous step's loads, which
//!    breaks the algebraic loop) and add their commands;
//! 3. [`actuators`](Simulation::actuate): the blade-pitch controls follow demand + SAS within
//!    travel and rate;
//! 4. [`loads`](Simulation::evaluate_now) at t: wind (turbulence and gusts), atmosphere, the
//!    rotors solved ([`Model::solve_rotors`], the solutions held as the executive's state),
//!    then the loads of everything ([`Model::loads_from`]); the record of t goes to the sink at
//!    the log rate. **Periodic rotor forcing sits here**: in a run with damage or a
//!    `[vibration]` table each lifting rotor applies its instantaneous hub load with blade 0
//!    at azimuth Ω t (every blade's root loads at its own azimuth,
//!    [`crate::rotor::Rotor::hub_load_at`]) instead of its revolution mean, so the 1/rev …
//!    N/rev forcing reaches the rigid body every step; the station's specific force is
//!    recorded with it ([`crate::vibration`]);
//! 5. [`events`](Simulation::fire_events) are tested on the quantities of t and their actions
//!    (SAS engage/disengage, inputs, damage, stop) act from the next step (damage replaces the
//!    aircraft by its damaged copy, which the SAS and the pilot's inputs then fly);
//! 6. [`rigid body`](Simulation::propagate): the summed wrench advances the 6-DOF state
//!    (rapier or RK4); the dynamic states (Pitt-Peters inflow) and the turbulence filters
//!    advance.
//!
//! The simulation knows nothing about files: it hands each [`StepRecord`] to a sink, and the
//! CLI connects the sink to the MCAP writer.

use crate::aircraft::Model;
use crate::atmosphere::{AirState, TemperatureSpec, isa};
use crate::component::{BladePitch, ComponentInput};
use crate::dynamics::{
    Integrator, MassProperties, RigidBodyState, Wrench, derivative, station_specific_force,
};
use crate::events::{Action, EventSet};
use crate::inputs::{Actuators, InputSchedule};
use crate::quantities::{FlightQuantities, QuantityContext};
use crate::rotor::{RotorSolution, SolutionTrack};
use crate::sas::{Measurements, Sas};
use crate::scenario::{Scenario, StartPoint, VibrationSettings};
use crate::turbulence::{FlightConditions, WindModel};
use crate::units::TemperatureDelta;
use nalgebra::Vector3;

/// Everything recorded about one instant.
#[derive(Debug, Clone)]
pub struct StepRecord<'a> {
    pub time_s: f64,
    pub state: &'a RigidBodyState,
    pub controls: &'a BladePitch,
    pub air: &'a AirState,
    /// Sum of all component loads (gravity excluded), body axes about the c.g.
    pub wrench: &'a Wrench,
    /// Velocity of the air relative to the c.g., body axes, m/s (minus the airspeed vector).
    pub relative_wind_body_m_s: Vector3<f64>,
    /// The derived flight quantities of this instant (air data, attitude in degrees,
    /// accelerations, load factor).
    pub quantities: FlightQuantities,
    /// One slice per part of the model ([`Model::parts`]), matching its telemetry fields.
    pub telemetry: &'a [Vec<f64>],
    /// The dynamic states (Pitt-Peters inflow), named by [`Model::state_names`].
    pub component_states: &'a [f64],
    /// The pilot's demand (trim + scripted inputs) before SAS and actuators.
    pub pilot_demand: &'a BladePitch,
    /// SAS telemetry, named by [`crate::sas::Sas::telemetry_fields`].
    pub sas: &'a [f64],
    /// Actuator telemetry (positions and saturation flags), [`crate::inputs::Actuators::telemetry_fields`].
    pub actuators: &'a [f64],
    /// Wind telemetry, [`crate::turbulence::WindModel::telemetry_fields`].
    pub wind: &'a [f64],
    /// Names of the events that fired at this instant.
    pub events_fired: &'a [String],
    /// The rotor azimuth and the station's specific force, in runs with periodic rotor
    /// forcing ([`crate::vibration`]); `None` otherwise.
    pub vibration: Option<VibrationSample>,
}

/// What the executive records about vibration at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VibrationSample {
    /// Azimuth of the forcing rotor's blade 0 ([`VibrationSettings::rotor`]), Ω t, rad (not
    /// wrapped).
    pub rotor_azimuth_rad: f64,
    /// Body angular acceleration (ṗ, q̇, ṙ) from the loads of this instant, rad/s².
    pub omega_dot_body_rad_s2: Vector3<f64>,
    /// The station, body axes relative to the c.g., m.
    pub station_body_m: Vector3<f64>,
    /// [`station_specific_force`] at the station, body axes, m/s².
    pub station_specific_force_m_s2: Vector3<f64>,
}

/// Why a run stopped before its end.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The state became NaN/inf or left the atmosphere model's range.
    #[error("run diverged at t = {time_s:.4} s: {reason}")]
    Diverged { time_s: f64, reason: String },
    /// The scenario cannot be flown as built: bad input that loading could not catch (a
    /// scenario made in code, damage that leaves no valid blade).
    #[error("the scenario cannot be flown at t = {time_s:.4} s: {reason}")]
    Invalid { time_s: f64, reason: String },
    /// The sink (the logger) failed.
    #[error("{0}")]
    Sink(String),
}

/// Periodic rotor forcing as the executive runs it.
#[derive(Debug, Clone)]
struct Forcing {
    settings: VibrationSettings,
    /// Speed Ω of the forcing rotor, rad/s (its blade 0 at Ω t).
    rotor_speed_rad_s: f64,
}

/// Working memory of the step: written and read within one step, no state across steps.
#[derive(Debug, Default)]
struct Scratch {
    sas_telemetry: Vec<f64>,
    actuator_telemetry: Vec<f64>,
    wind_telemetry: Vec<f64>,
    quantities: Vec<f64>,
}

/// A running simulation.
pub struct Simulation<'m> {
    model: &'m Model,
    /// The aircraft as damage has left it, once a damage event fired (or damage at the start);
    /// it replaces `model` from then on.
    damaged: Option<Box<Model>>,
    forcing: Option<Forcing>,
    damage_cases: &'m std::collections::BTreeMap<String, Vec<crate::damage::BladeDamage>>,
    mass: MassProperties,
    gravity_m_s2: f64,
    temperature: TemperatureSpec,
    integrator: Integrator,
    pub state: RigidBodyState,
    pub controls: BladePitch,
    /// The model's dynamic states (Pitt-Peters inflow), in rotor order.
    pub component_states: Vec<f64>,
    /// Each rotor's solution at the last load evaluation, in [`Model::rotors`] order: solved
    /// at that step, or predicted by its track between solves.
    pub rotor_solutions: Vec<RotorSolution>,
    /// When the rotors are solved, and what the steps between solves predict them from.
    rotor_schedule: RotorSchedule,
    pub time_s: f64,
    pub step_index: u64,
    dt_s: f64,
    /// One slice per part of the flying model, the telemetry of the last evaluation.
    telemetry: Vec<Vec<f64>>,
    /// The controls the pilot holds (trim or fixed) and the scripted inputs on top.
    trim_controls: BladePitch,
    inputs: InputSchedule,
    pilot_demand: BladePitch,
    sas: Sas,
    actuators: Actuators,
    wind: WindModel,
    wind_ned_m_s: Vector3<f64>,
    events: EventSet,
    events_fired: Vec<String>,
    /// Body-axis state derivative of the last load evaluation, for the SAS measurements.
    last_velocity_dot_m_s2: Vector3<f64>,
    last_omega_dot_rad_s2: Vector3<f64>,
    /// Set by a `stop` event: the run ends after the current step.
    pub stop_requested: Option<String>,
    scratch: Scratch,
}

impl<'m> Simulation<'m> {
    /// A simulation of `scenario` starting at `start` ([`Scenario::start`]).
    pub fn new(scenario: &'m Scenario, start: &StartPoint) -> Result<Self, RunError> {
        let model = &scenario.model;
        let invalid = |reason: String| RunError::Invalid {
            time_s: 0.0,
            reason,
        };
        // An absolute temperature applies at the initial altitude; the ISA offset it implies is
        // held at other altitudes (the usual hot-day model).
        let initial_altitude_m = -start.state.position_ned_m.z;
        let temperature = match scenario.temperature {
            TemperatureSpec::Absolute(t) => {
                let standard = isa(initial_altitude_m, TemperatureSpec::Standard)
                    .map_err(|e| invalid(e.to_string()))?;
                TemperatureSpec::IsaOffset(TemperatureDelta::from_si(
                    t.si() - standard.temperature_k,
                ))
            }
            other => other,
        };
        let integrator = Integrator::new(
            scenario.integrator,
            &model.mass,
            scenario.gravity_m_s2,
            scenario.dt_s,
            scenario.substeps,
            &start.state,
        );
        let component_states = if start.component_states.len() == model.state_count() {
            start.component_states.clone()
        } else {
            // A trim's states (the quasi-static model's) with the blade states of a rotor
            // with dynamic flapping on the periodic orbit there; or all states afresh.
            let air = isa(initial_altitude_m, temperature).map_err(|e| invalid(e.to_string()))?;
            let input = start.input(&air);
            model
                .states_on_orbit(&input, &start.component_states)
                .unwrap_or_else(|| model.initial_states(&input))
        };
        let mut sas = model.sas.clone();
        for name in sas
            .channel_names()
            .iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
        {
            let engaged = if scenario.sas_engaged {
                sas.engage(&name)
            } else {
                sas.disengage(&name)
            };
            engaged.map_err(|e| invalid(e.to_string()))?;
        }
        let damaged = if scenario.damage_at_start.is_empty() {
            None
        } else {
            let m = crate::damage::damaged_copy(model, &scenario.damage_at_start)
                .map_err(|e| invalid(format!("damage at the start: {}: {}", e.key, e.message)))?;
            Some(Box::new(m))
        };
        let forcing = scenario.vibration.as_ref().map(|settings| Forcing {
            rotor_speed_rad_s: model
                .rotor(&settings.rotor)
                .map_or(0.0, |r| r.rotor().data().rotor_speed_rad_s),
            settings: settings.clone(),
        });
        Ok(Self {
            model,
            damaged,
            forcing,
            damage_cases: &scenario.damage_cases,
            trim_controls: start.controls,
            inputs: scenario.inputs.clone(),
            pilot_demand: start.controls,
            sas,
            actuators: Actuators::new(model.actuator_limits, &start.controls),
            wind: scenario.wind.clone(),
            wind_ned_m_s: Vector3::zeros(),
            events: scenario.events.clone(),
            events_fired: Vec::new(),
            last_velocity_dot_m_s2: Vector3::zeros(),
            last_omega_dot_rad_s2: Vector3::zeros(),
            stop_requested: None,
            scratch: Scratch::default(),
            component_states,
            rotor_solutions: Vec::with_capacity(model.rotors.len()),
            rotor_schedule: RotorSchedule {
                every_steps: scenario.rotor_solve_every_steps.max(1),
                last_solve_step: 0,
                tracks: Vec::with_capacity(model.rotors.len()),
                hints: Vec::with_capacity(model.rotors.len()),
                cost: RotorCost::default(),
            },
            mass: model.mass,
            gravity_m_s2: scenario.gravity_m_s2,
            temperature,
            integrator,
            state: start.state,
            controls: start.controls,
            time_s: 0.0,
            step_index: 0,
            dt_s: scenario.dt_s,
            telemetry: model
                .parts()
                .map(|p| Vec::with_capacity(p.telemetry_fields().len()))
                .collect(),
        })
    }

    /// The aircraft flying now: damaged, once damage has come.
    pub fn model(&self) -> &Model {
        self.damaged.as_deref().unwrap_or(self.model)
    }

    fn air_at(&self, state: &RigidBodyState, time_s: f64) -> Result<AirState, RunError> {
        isa(-state.position_ned_m.z, self.temperature).map_err(|e| RunError::Diverged {
            time_s,
            reason: e.to_string(),
        })
    }

    /// Advances one step, handing the record of the state at the step's start to `sink` when
    /// `record` is set. The stages of the module documentation, in order.
    pub fn step(
        &mut self,
        record: bool,
        sink: &mut dyn FnMut(&StepRecord) -> Result<(), RunError>,
    ) -> Result<(), RunError> {
        self.pilot_demand();
        let augmentation = self.augment();
        self.actuate(&augmentation);
        let conditions = self.update_wind();
        let wrench = self.evaluate_now(record, sink)?;
        self.fire_events()?;
        self.propagate(wrench, &conditions)
    }

    /// Stage 1: the pilot's demand, the trim controls plus the scripted inputs at t.
    fn pilot_demand(&mut self) {
        self.pilot_demand =
            crate::inputs::add(&self.trim_controls, &self.inputs.offset_at(self.time_s));
    }

    /// Stage 2: the SAS steps on the measurements at t; its commands.
    fn augment(&mut self) -> BladePitch {
        let measurements = Measurements::from_rigid_body(
            &self.state,
            self.last_velocity_dot_m_s2,
            self.last_omega_dot_rad_s2,
        );
        self.sas.step(self.dt_s, &measurements)
    }

    /// Stage 3: the actuators follow the pilot's demand plus the SAS commands.
    fn actuate(&mut self, augmentation: &BladePitch) {
        let demand = crate::inputs::add(&self.pilot_demand, augmentation);
        self.controls = self.actuators.step(&demand, self.dt_s);
    }

    /// Stage 4, first part: the wind at t (turbulence and gusts) on the flight conditions of
    /// the state at t, which the turbulence filters also advance on in stage 6.
    fn update_wind(&mut self) -> FlightConditions {
        let conditions = FlightConditions::from_state(&self.state, self.wind_ned_m_s, 0.0);
        self.wind_ned_m_s = self.wind.wind_ned(self.time_s, &conditions);
        conditions
    }

    /// Blade-0 azimuth of the forcing rotor at time `t_s` with periodic forcing, rad.
    fn rotor_azimuth_rad(&self, t_s: f64) -> Option<f64> {
        self.forcing.as_ref().map(|f| f.rotor_speed_rad_s * t_s)
    }

    /// Stage 4: the loads at the current state and controls, with telemetry; the record of
    /// this instant when asked; and the quantities the events test.
    fn evaluate_now(
        &mut self,
        record: bool,
        sink: &mut dyn FnMut(&StepRecord) -> Result<(), RunError>,
    ) -> Result<Wrench, RunError> {
        let air = self.air_at(&self.state, self.time_s)?;
        let input = ComponentInput {
            time_s: self.time_s,
            state: &self.state,
            controls: &self.controls,
            air: &air,
            wind_ned_m_s: self.wind_ned_m_s,
            rotor_wake: None,
            states: &self.component_states,
        };
        let model = self.damaged.as_deref().unwrap_or(self.model);
        self.rotor_schedule
            .rotors_at(model, &input, self.step_index, &mut self.rotor_solutions);
        let periodic = self.forcing.is_some();
        let wrench = model.loads_from(
            &input,
            &self.rotor_solutions,
            periodic,
            Some(&mut self.telemetry),
        );
        let d = derivative(&self.mass, &self.state, &wrench, self.gravity_m_s2);
        let specific_force_body_m_s2 = wrench.force_n / self.mass.mass_kg;
        let vibration = match (&self.forcing, self.rotor_azimuth_rad(self.time_s)) {
            (Some(forcing), Some(psi)) => {
                let station_body_m = forcing.settings.station_body_m;
                Some(VibrationSample {
                    rotor_azimuth_rad: psi,
                    omega_dot_body_rad_s2: d.omega_dot_body_rad_s2,
                    station_body_m,
                    station_specific_force_m_s2: station_specific_force(
                        &specific_force_body_m_s2,
                        &self.state.omega_body_rad_s,
                        &d.omega_dot_body_rad_s2,
                        &station_body_m,
                    ),
                })
            }
            _ => None,
        };
        self.last_velocity_dot_m_s2 = d.velocity_dot_body_m_s2;
        self.last_omega_dot_rad_s2 = d.omega_dot_body_rad_s2;
        let has_conditions = !self.events.events().is_empty();
        if !(record || has_conditions) {
            return Ok(wrench);
        }
        let scratch = &mut self.scratch;
        scratch.sas_telemetry.clear();
        self.sas.telemetry(&mut scratch.sas_telemetry);
        scratch.actuator_telemetry.clear();
        self.actuators.telemetry(&mut scratch.actuator_telemetry);
        scratch.wind_telemetry.clear();
        let conditions = FlightConditions::from_state(&self.state, self.wind_ned_m_s, 0.0);
        self.wind
            .telemetry(self.time_s, &conditions, &mut scratch.wind_telemetry);
        let relative_wind_body_m_s = input.relative_wind_at(Vector3::zeros());
        let quantities = FlightQuantities::new(
            self.time_s,
            &self.state,
            &relative_wind_body_m_s,
            d.velocity_dot_body_m_s2
                + self
                    .state
                    .omega_body_rad_s
                    .cross(&self.state.velocity_body_m_s),
            specific_force_body_m_s2,
        );
        if has_conditions {
            let context = QuantityContext {
                quantities: &quantities,
                state: &self.state,
                controls: &self.controls,
            };
            crate::quantities::values(&context, &self.telemetry, &mut scratch.quantities);
        }
        if record {
            sink(&StepRecord {
                time_s: self.time_s,
                state: &self.state,
                controls: &self.controls,
                air: &air,
                wrench: &wrench,
                relative_wind_body_m_s,
                quantities,
                telemetry: &self.telemetry,
                component_states: &self.component_states,
                pilot_demand: &self.pilot_demand,
                sas: &scratch.sas_telemetry,
                actuators: &scratch.actuator_telemetry,
                wind: &scratch.wind_telemetry,
                events_fired: &self.events_fired,
                vibration,
            })?;
            self.events_fired.clear();
        }
        Ok(wrench)
    }

    /// Stage 5: carries out the events due on the quantities of the last evaluation; they act
    /// from the next step. Their names are reported with the next record.
    fn fire_events(&mut self) -> Result<(), RunError> {
        let mut actions = Vec::new();
        for due in self.events.due(self.time_s, &self.scratch.quantities) {
            actions.push((due.event.to_string(), due.action.clone(), due.input()));
        }
        for (event, action, input) in actions {
            self.events_fired.push(event);
            let unknown = |e: crate::sas::UnknownSasChannel| RunError::Invalid {
                time_s: self.time_s,
                reason: e.to_string(),
            };
            match action {
                Action::EngageSas(name) => self.sas.engage(&name).map_err(unknown)?,
                Action::DisengageSas(name) => self.sas.disengage(&name).map_err(unknown)?,
                Action::AddControl { .. } | Action::AddInput(_) => {
                    if let Some(input) = input {
                        self.inputs.push(input);
                    }
                }
                Action::Stop { reason } => {
                    self.stop_requested = Some(reason.unwrap_or_else(|| "stop event".into()));
                }
                Action::Damage(damage) => self.damage(&damage)?,
            }
        }
        Ok(())
    }

    /// Damages the aircraft flying now (a `damage` event): a named case or an event's data,
    /// checked when the scenario was loaded.
    fn damage(&mut self, damage: &crate::events::Damage) -> Result<(), RunError> {
        let failed = |e: crate::input::KeyError| RunError::Invalid {
            time_s: self.time_s,
            reason: format!("damage: {}: {}", e.key, e.message),
        };
        let current = self.model();
        let list = damage.blades(self.damage_cases, current).map_err(failed)?;
        let next = crate::damage::damaged_copy(current, &list).map_err(failed)?;
        self.damaged = Some(Box::new(next));
        // The damaged rotor's solution is not the intact one's moved a little: start afresh.
        self.rotor_schedule.tracks.clear();
        Ok(())
    }

    /// Stage 6: the rigid body advances on the loads. Both integrators ask first for the loads
    /// at the start state (offset 0), which are the ones of stage 4; RK4's later stages are
    /// evaluated at their own states. The dynamic states are held at their start values
    /// through the rigid-body step and advanced afterwards with the rigid body held at its
    /// start (Lie splitting): first order in the coupling, like rapier itself, and exact for
    /// models without states. Then the turbulence filters advance.
    fn propagate(&mut self, wrench: Wrench, conditions: &FlightConditions) -> Result<(), RunError> {
        let (t0, temperature, controls, wind) = (
            self.time_s,
            self.temperature,
            self.controls,
            self.wind_ned_m_s,
        );
        let model = self.damaged.as_deref().unwrap_or(self.model);
        let periodic = self.forcing.is_some();
        let component_states = &self.component_states;
        let mut air_error = None;
        // Blade states (dynamic flapping) are those of t0, and so are their azimuths.
        let blade_states = model
            .rotors
            .iter()
            .any(|r| r.flapping() != crate::rotor::Flapping::QuasiStatic);
        let mut loads = |s: &RigidBodyState, offset_s: f64| -> Wrench {
            if offset_s == 0.0 {
                return wrench;
            }
            let air = match isa(-s.position_ned_m.z, temperature) {
                Ok(a) => a,
                Err(e) => {
                    air_error = Some(e.to_string());
                    return Wrench::ZERO;
                }
            };
            let input = ComponentInput {
                time_s: if blade_states { t0 } else { t0 + offset_s },
                state: s,
                controls: &controls,
                air: &air,
                wind_ned_m_s: wind,
                rotor_wake: None,
                states: component_states,
            };
            model.loads_with(&input, periodic, None)
        };
        let mut next = self.state;
        let integrated = self.integrator.step(&mut next, &mut loads);
        if let Some(reason) = air_error.or(integrated.err().map(|e| e.to_string())) {
            return Err(RunError::Diverged { time_s: t0, reason });
        }
        if !self.component_states.is_empty() {
            self.advance_component_states()?;
        }
        self.wind.advance(t0, self.dt_s, conditions);
        self.step_index += 1;
        self.time_s = self.step_index as f64 * self.dt_s;
        if let Some(reason) = divergence(&next) {
            return Err(RunError::Diverged {
                time_s: self.time_s,
                reason,
            });
        }
        self.state = next;
        Ok(())
    }
    /// Classical RK4 on the component states over one step, rigid body and controls frozen at
    /// the step's start, in as many sub-steps as the rotors' azimuth steps ask
    /// ([`Model::state_substeps`]; one without dynamic flapping), each stage at its own time
    /// (the blades' azimuths move on with it). A blade flapped beyond ±90° or not finite
    /// stops the run as diverged, naming the blade ([`Model::blade_divergence`]).
    fn advance_component_states(&mut self) -> Result<(), RunError> {
        let substeps = self.model().state_substeps(self.dt_s);
        let h = self.dt_s / substeps as f64;
        for k in 0..substeps {
            let t = self.time_s + k as f64 * h;
            self.component_states = self.rk4_component_states(t, h)?;
        }
        Ok(())
    }

    /// One RK4 step of length `h` of the component states from time `t_s`.
    fn rk4_component_states(&self, t_s: f64, h: f64) -> Result<Vec<f64>, RunError> {
        let air = self.air_at(&self.state, self.time_s)?;
        let n = self.component_states.len();
        let x0 = self.component_states.clone();
        let derivative_at = |x: &[f64], offset_s: f64, out: &mut [f64]| {
            let input = ComponentInput {
                time_s: t_s + offset_s,
                state: &self.state,
                controls: &self.controls,
                air: &air,
                wind_ned_m_s: self.wind_ned_m_s,
                rotor_wake: None,
                states: x,
            };
            self.model().state_derivative(&input, out);
        };
        let (mut k1, mut k2, mut k3, mut k4) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let stage =
            |k: &[f64], f: f64| -> Vec<f64> { x0.iter().zip(k).map(|(x, k)| x + f * k).collect() };
        derivative_at(&x0, 0.0, &mut k1);
        derivative_at(&stage(&k1, h / 2.0), h / 2.0, &mut k2);
        derivative_at(&stage(&k2, h / 2.0), h / 2.0, &mut k3);
        derivative_at(&stage(&k3, h), h, &mut k4);
        let next: Vec<f64> = (0..n)
            .map(|i| x0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect();
        if let Some(reason) = self.model().blade_divergence(&next) {
            return Err(RunError::Diverged {
                time_s: t_s + h,
                reason,
            });
        }
        if next.iter().any(|x| !x.is_finite()) {
            return Err(RunError::Diverged {
                time_s: t_s,
                reason: "a component state (dynamic inflow) is not finite".into(),
            });
        }
        Ok(next)
    }

    /// What the run's rotor solves have cost so far.
    pub fn rotor_cost(&self) -> RotorCost {
        self.rotor_schedule.cost
    }

    /// Records the current state without advancing (the last record of a run).
    pub fn record_now(
        &mut self,
        sink: &mut dyn FnMut(&StepRecord) -> Result<(), RunError>,
    ) -> Result<(), RunError> {
        self.evaluate_now(true, sink).map(|_| ())
    }
}

/// Speeds and rates no flight reaches: past them the integration has blown up, even where the
/// numbers are still finite (a rotation of 1e300 rad per step is finite but meaningless).
pub const DIVERGED_SPEED_M_S: f64 = 1000.0;
pub const DIVERGED_RATE_RAD_S: f64 = 100.0;

/// Why `state` counts as diverged, if it does.
pub fn divergence(state: &RigidBodyState) -> Option<String> {
    if !state.is_finite() {
        return Some("state is not finite (NaN or inf)".into());
    }
    let speed = state.velocity_body_m_s.norm();
    if speed > DIVERGED_SPEED_M_S {
        return Some(format!(
            "speed {speed:.4e} m/s exceeds {DIVERGED_SPEED_M_S} m/s"
        ));
    }
    let rate = state.omega_body_rad_s.norm();
    if rate > DIVERGED_RATE_RAD_S {
        return Some(format!(
            "body rate {rate:.4e} rad/s exceeds {DIVERGED_RATE_RAD_S} rad/s"
        ));
    }
    None
}

/// The multi-rate rotor (stage 4): the rotors are solved afresh every `every_steps` steps,
/// and at the first two steps of a run and after damage (a track needs two solves to
/// extrapolate), each solve's iteration starting from its track's prediction; at the other
/// steps each rotor's [`SolutionTrack`] predicts its solution.
#[derive(Debug, Clone)]
struct RotorSchedule {
    /// [`Scenario::rotor_solve_every_steps`].
    every_steps: u64,
    /// Step index of the last solve.
    last_solve_step: u64,
    /// One per rotor of the flying model; empty until the first solve and again after damage.
    tracks: Vec<SolutionTrack>,
    /// The tracks' predictions at a solve: its iterations' start.
    hints: Vec<RotorSolution>,
    cost: RotorCost,
}

impl RotorSchedule {
    /// The rotors' solutions at `input`, step `step_index`, written to `solutions`.
    fn rotors_at(
        &mut self,
        model: &Model,
        input: &ComponentInput,
        step_index: u64,
        solutions: &mut Vec<RotorSolution>,
    ) {
        let due = self.tracks.is_empty()
            || !self.tracks.iter().all(SolutionTrack::extrapolates)
            || step_index >= self.last_solve_step + self.every_steps;
        let predict = |tracks: &[SolutionTrack], out: &mut Vec<RotorSolution>| {
            out.clear();
            out.extend(
                tracks
                    .iter()
                    .zip(&model.rotors)
                    .map(|(t, r)| t.predict(input.time_s, &r.controls(input))),
            );
        };
        if !due {
            predict(&self.tracks, solutions);
            model.rotors_at_input(input, solutions);
            return;
        }
        predict(&self.tracks, &mut self.hints);
        model.solve_rotors_from(input, &self.hints, solutions);
        self.last_solve_step = step_index;
        for s in solutions.iter() {
            self.cost.add(s);
        }
        if self.tracks.is_empty() {
            let sensitivities = model.control_sensitivities(input, solutions);
            for s in sensitivities.iter().flat_map(|s| &s.moved) {
                self.cost.add_sensitivity(s);
            }
            self.tracks.extend(
                model
                    .rotors
                    .iter()
                    .zip(solutions.iter())
                    .zip(sensitivities)
                    .map(|((r, s), sensitivity)| {
                        SolutionTrack::new(input.time_s, r.controls(input), *s, sensitivity)
                    }),
            );
        } else {
            for ((track, r), s) in self
                .tracks
                .iter_mut()
                .zip(&model.rotors)
                .zip(solutions.iter())
            {
                track.push(input.time_s, r.controls(input), *s);
            }
        }
    }
}

/// What a run's rotor solves cost: every rotor's, summed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotorCost {
    /// Rotor solves (one per rotor at each solve step).
    pub solves: u64,
    /// Newton iterations, blade-set sweeps and, of those, sweeps that built the Jacobian.
    pub iterations: u64,
    pub sweeps: u64,
    pub jacobian_sweeps: u64,
    /// Warm starts that did not converge and restarted cold ([`RotorSolution::fell_back`]).
    pub fallbacks: u64,
    /// Solves that did not converge even cold (the last iterate was used).
    pub unconverged: u64,
    /// The solves of the control sensitivities ([`crate::rotor::ControlSensitivity`]), counted
    /// in the sweeps above but not in `solves`.
    pub sensitivity_solves: u64,
}

impl RotorCost {
    fn add(&mut self, s: &RotorSolution) {
        self.solves += 1;
        self.add_sweeps(s);
    }
    fn add_sensitivity(&mut self, s: &RotorSolution) {
        self.sensitivity_solves += 1;
        self.add_sweeps(s);
    }
    fn add_sweeps(&mut self, s: &RotorSolution) {
        self.iterations += s.iterations as u64;
        self.sweeps += s.sweeps as u64;
        self.jacobian_sweeps += s.jacobian_sweeps as u64;
        self.fallbacks += u64::from(s.fell_back);
        self.unconverged += u64::from(!s.converged);
    }
    /// Mean Newton iterations per solve (0 without solves).
    pub fn iterations_per_solve(&self) -> f64 {
        self.iterations as f64 / (self.solves + self.sensitivity_solves).max(1) as f64
    }
}

/// Outcome of a completed (or stopped) run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunStats {
    pub steps: u64,
    pub simulated_s: f64,
    pub rotor_cost: RotorCost,
}

/// Runs a scenario from `start` ([`Scenario::start`]) to its end, recording every step some
/// log channel is due on ([`crate::scenario::LogRates::record_every_steps`]) and the final
/// state. `progress` is called now and then with the
/// fraction done.
pub fn run(
    scenario: &Scenario,
    start: &StartPoint,
    sink: &mut dyn FnMut(&StepRecord) -> Result<(), RunError>,
    progress: &mut dyn FnMut(f64),
) -> Result<RunStats, (RunStats, RunError)> {
    let mut sim = match Simulation::new(scenario, start) {
        Ok(s) => s,
        Err(e) => {
            return Err((RunStats::default(), e));
        }
    };
    let every = scenario.log_rates.record_every_steps();
    let report_every = (scenario.steps / 200).max(1);
    for i in 0..scenario.steps {
        if let Err(e) = sim.step(i % every == 0, sink) {
            return Err((
                RunStats {
                    steps: sim.step_index,
                    simulated_s: sim.time_s,
                    rotor_cost: sim.rotor_cost(),
                },
                e,
            ));
        }
        if i % report_every == 0 {
            progress(i as f64 / scenario.steps as f64);
        }
        if sim.stop_requested.is_some() {
            break;
        }
    }
    // The final state, so a log always ends where the run ended.
    let stats = RunStats {
        steps: sim.step_index,
        simulated_s: sim.time_s,
        rotor_cost: sim.rotor_cost(),
    };
    let result = sim.record_now(sink);
    progress(1.0);
    result.map(|_| stats.clone()).map_err(|e| (stats, e))
}
