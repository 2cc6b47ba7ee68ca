//! A rotor as the aircraft carries it: the blade-element [`Rotor`] with its name, its role, how
//! the pilot's controls reach its blades, how its inflow is found, and how much of a lifting
//! rotor's wake it sits in. Main and tail rotors, and either rotor of a tandem, are all one
//! [`RotorComponent`] with different data.
//!
//! Unlike the airframe's [`crate::component::Component`]s a rotor is *solved*
//! ([`RotorComponent::solve`]) and its loads are then taken from the solution
//! ([`RotorComponent::loads_from`]): the executive holds the solutions between steps, so the two
//! stages are kept apart here.

use super::blade_states::{FLAP_STATES_PER_BLADE, Flapping};
use super::data::{Rotation, RotorData};
use super::inflow::{InflowDistribution, pitt_peters_derivative};
use super::solution::{HubLoad, RotorSolution};
use super::solver::{InflowInput, Rotor, RotorControls, SolveStart};
use super::track::{CONTROL_STEP_RAD, ControlSensitivity};
use crate::airframe::{Downwash, Table1};
use crate::component::{
    BladeOutline, BladePitch, Component, ComponentInput, Outline, RotorOutline, RotorWake,
};
use crate::dynamics::Wrench;
use crate::input::KeyError;
use nalgebra::Matrix3x4;
use serde::Deserialize;
use std::f64::consts::TAU;

/// What a rotor does for the aircraft.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RotorRole {
    /// Carries the aircraft, controlled by collective and cyclic; its wake reaches the
    /// components after it (a main rotor, either rotor of a tandem).
    Lifting,
    /// Balances the lifting rotor's torque, controlled by the pedals (a tail rotor).
    AntiTorque,
}

/// How a rotor's induced velocity is found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InflowModel {
    /// Uniform Glauert momentum inflow, solved with the flapping at every evaluation.
    #[default]
    Momentum,
    /// Pitt-Peters dynamic inflow: three states the executive integrates and trim solves for
    /// ([`pitt_peters_derivative`]).
    PittPeters,
    /// Hover momentum inflow √(T/(2ρπR²)) at every speed: ARL-TR-75 eq. (15), to compare with
    /// RTVIB only (in forward flight it is far above Glauert's).
    HoverMomentum,
}

/// Names of the Pitt-Peters states of a rotor with dynamic inflow (ratios of ΩR, positive
/// down; [`InflowDistribution`]).
pub const PITT_PETERS_STATES: [&str; 3] =
    ["inflow_lambda0", "inflow_lambda_sin", "inflow_lambda_cos"];

/// The rotor's blade-pitch controls as a linear function of the pilot's four plus angles
/// preset against airspeed: (θ₀, B₁, A₁) = M (collective, longitudinal cyclic, lateral cyclic,
/// pedal) + p(V), all angles. A single-rotor helicopter's main rotor takes the first three as
/// they are and its tail rotor takes the pedal as collective; a tandem mixes them and presets
/// each rotor's longitudinal cyclic "as a function of speed" (TR 67-63 §10.2, p. 10.2-1).
#[derive(Debug, Clone, PartialEq)]
pub struct ControlMixing {
    /// Rows θ₀, B₁, A₁; columns collective, longitudinal cyclic, lateral cyclic, pedal.
    pub pilot_to_rotor: Matrix3x4<f64>,
    /// Angles added to θ₀, B₁, A₁ against the aircraft's true airspeed (m/s), rad; `None`
    /// adds nothing.
    pub preset: [Option<Table1>; 3],
}

impl ControlMixing {
    /// A mixing matrix with nothing preset.
    pub fn from_matrix(pilot_to_rotor: Matrix3x4<f64>) -> Self {
        Self {
            pilot_to_rotor,
            preset: [None, None, None],
        }
    }

    /// Collective, longitudinal and lateral cyclic straight to the rotor.
    pub fn main_rotor() -> Self {
        Self::from_matrix(Matrix3x4::new(
            1.0, 0.0, 0.0, 0.0, //
            0.0, 1.0, 0.0, 0.0, //
            0.0, 0.0, 1.0, 0.0,
        ))
    }

    /// The pedal as collective, no cyclic.
    pub fn tail_rotor() -> Self {
        Self::from_matrix(Matrix3x4::new(
            0.0, 0.0, 0.0, 1.0, //
            0.0, 0.0, 0.0, 0.0, //
            0.0, 0.0, 0.0, 0.0,
        ))
    }

    /// The usual mixing of a rotor of this role.
    pub fn for_role(role: RotorRole) -> Self {
        match role {
            RotorRole::Lifting => Self::main_rotor(),
            RotorRole::AntiTorque => Self::tail_rotor(),
        }
    }

    /// Whether the pilot's control `column` (0 collective … 3 pedal) moves this rotor's blades.
    pub fn uses(&self, column: usize) -> bool {
        (0..3).any(|r| self.pilot_to_rotor[(r, column)] != 0.0)
    }

    /// The rotor's controls for the pilot's `pitch` at true airspeed `airspeed_m_s`.
    pub fn rotor_controls(&self, pitch: &BladePitch, airspeed_m_s: f64) -> RotorControls {
        let m = &self.pilot_to_rotor;
        let p = [
            pitch.collective_rad,
            pitch.lon_cyclic_rad,
            pitch.lat_cyclic_rad,
            pitch.tail_collective_rad,
        ];
        // Written out so that a zero entry contributes nothing at all: the identity rows of the
        // single-rotor mixings give the pilot's angles bit for bit.
        let row = |r: usize| {
            let mixed = (0..4)
                .filter(|&c| m[(r, c)] != 0.0)
                .map(|c| m[(r, c)] * p[c])
                .fold(0.0, |a, b| a + b);
            match &self.preset[r] {
                Some(table) => mixed + table.eval(airspeed_m_s),
                None => mixed,
            }
        };
        RotorControls {
            collective_rad: row(0),
            lon_cyclic_rad: row(1),
            lat_cyclic_rad: row(2),
        }
    }
}

/// A rotor of the aircraft. See the module documentation.
#[derive(Debug, Clone)]
pub struct RotorComponent {
    name: String,
    role: RotorRole,
    rotor: Rotor,
    inflow: InflowModel,
    mixing: ControlMixing,
    /// Its exposure to the lifting rotor's wake (TR 67-63 §7.6, K_FTR for a tail rotor): the
    /// wake's downwash K λ_i ΩR is added to the air at the hub. None by default.
    downwash: Downwash,
    /// Quasi-static (default) or dynamic flapping ([`super::blade_states`]).
    flapping: Flapping,
}

impl RotorComponent {
    /// A rotor of `role` on `data`, with momentum inflow, the role's usual control mixing and
    /// outside any wake.
    pub fn new(
        name: impl Into<String>,
        role: RotorRole,
        data: RotorData,
    ) -> Result<Self, KeyError> {
        Ok(Self {
            name: name.into(),
            role,
            rotor: Rotor::new(data)?,
            inflow: InflowModel::Momentum,
            mixing: ControlMixing::for_role(role),
            downwash: Downwash::none(),
            flapping: Flapping::QuasiStatic,
        })
    }

    /// The same rotor with another inflow model.
    pub fn with_inflow(mut self, inflow: InflowModel) -> Self {
        self.inflow = inflow;
        self
    }

    /// The same rotor with another flapping model. Dynamic flapping needs blades rigid in
    /// torsion and a positive azimuth step (errors name the keys of [`super::RotorSpec`]).
    pub fn with_flapping(mut self, flapping: Flapping) -> Result<Self, KeyError> {
        if let Flapping::Dynamic { azimuth_step_rad } = flapping {
            if !(azimuth_step_rad.is_finite() && azimuth_step_rad > 0.0) {
                return Err(KeyError::new(
                    "azimuth_step",
                    format!(
                        "must be a positive angle, got {:.6} deg",
                        azimuth_step_rad.to_degrees()
                    ),
                ));
            }
            if self.rotor.data().blades.iter().any(|b| b.torsion.is_some()) {
                return Err(KeyError::new(
                    "flapping",
                    "\"dynamic\" needs blades rigid in torsion: this rotor's blades have \
                     torsion data (torsion_frequency, pitch_inertia), whose elastic pitch only \
                     the quasi-static flapping solves",
                ));
            }
        }
        self.flapping = flapping;
        Ok(self)
    }

    /// The same rotor with the pilot's controls reaching it through `mixing`.
    pub fn with_mixing(mut self, mixing: ControlMixing) -> Self {
        self.mixing = mixing;
        self
    }

    /// The same rotor in the lifting rotor's wake with interference factor `downwash`.
    pub fn with_downwash(mut self, downwash: Downwash) -> Self {
        self.downwash = downwash;
        self
    }

    /// The same rotor (name, role, inflow, mixing, wake exposure) on other rotor data: a
    /// damaged blade, more flap harmonics.
    pub fn with_data(&self, data: RotorData) -> Result<Self, KeyError> {
        Ok(Self {
            name: self.name.clone(),
            role: self.role,
            rotor: Rotor::new(data)?,
            inflow: self.inflow,
            mixing: self.mixing.clone(),
            downwash: self.downwash.clone(),
            flapping: self.flapping,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn role(&self) -> RotorRole {
        self.role
    }
    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }
    pub fn inflow(&self) -> InflowModel {
        self.inflow
    }
    pub fn mixing(&self) -> &ControlMixing {
        &self.mixing
    }
    pub fn flapping(&self) -> Flapping {
        self.flapping
    }
    /// Its exposure to the lifting rotor's wake through its own factor.
    pub fn downwash(&self) -> &Downwash {
        &self.downwash
    }

    /// This rotor's controls at the pilot's controls and the airspeed of `input` (the
    /// aircraft's, at the c.g.: presets are scheduled on the flight condition).
    pub fn controls(&self, input: &ComponentInput) -> RotorControls {
        let airspeed_m_s = input.relative_wind_at(nalgebra::Vector3::zeros()).norm();
        self.mixing.rotor_controls(input.controls, airspeed_m_s)
    }

    /// Azimuth of blade 0 at `time_s`, ψ₀ = Ω t (the governed rotor starts at ψ₀ = 0), rad,
    /// not reduced to one revolution.
    pub fn blade0_azimuth_rad(&self, time_s: f64) -> f64 {
        self.rotor.data().rotor_speed_rad_s * time_s
    }

    /// How many dynamic states the rotor has: 3 with Pitt-Peters inflow, then with dynamic
    /// flapping [`FLAP_STATES_PER_BLADE`] per blade ([`super::blade_states`]).
    pub fn state_count(&self) -> usize {
        self.inflow_state_count() + self.blade_state_count()
    }

    fn inflow_state_count(&self) -> usize {
        match self.inflow {
            InflowModel::PittPeters => PITT_PETERS_STATES.len(),
            _ => 0,
        }
    }

    fn blade_state_count(&self) -> usize {
        match self.flapping {
            Flapping::Dynamic { .. } => self.rotor.blade_state_count(),
            Flapping::QuasiStatic => 0,
        }
    }

    /// Names of the states, [`RotorComponent::state_count`] of them: the inflow states, then
    /// `blade<b>_flap_rad` and `blade<b>_flap_rate_rad_s` for each blade (b 0-based).
    pub fn state_names(&self) -> Vec<String> {
        let mut names: Vec<String> = PITT_PETERS_STATES[..self.inflow_state_count()]
            .iter()
            .map(|s| s.to_string())
            .collect();
        if self.blade_state_count() > 0 {
            for b in 0..self.rotor.data().blade_count {
                names.push(format!("blade{b}_flap_rad"));
                names.push(format!("blade{b}_flap_rate_rad_s"));
            }
        }
        names
    }

    /// The rotor's states split into the inflow states and the blade states, if `states`
    /// holds them all (empty: not integrated, the quasi-static form).
    fn split_states<'s>(&self, states: &'s [f64]) -> Option<(&'s [f64], &'s [f64])> {
        (states.len() == self.state_count() && !states.is_empty())
            .then(|| states.split_at(self.inflow_state_count()))
    }

    /// The blade states in `states` (this rotor's), when the flapping is dynamic and they
    /// are there.
    fn blade_states<'s>(&self, states: &'s [f64]) -> Option<&'s [f64]> {
        self.split_states(states)
            .map(|(_, blades)| blades)
            .filter(|b| !b.is_empty())
    }

    /// Sub-steps the blade-state integration needs over `dt_s` to stay within the azimuth
    /// step (1 without dynamic flapping).
    pub fn substeps(&self, dt_s: f64) -> usize {
        match self.flapping {
            Flapping::Dynamic { azimuth_step_rad } => {
                let turn = self.rotor.data().rotor_speed_rad_s * dt_s / azimuth_step_rad;
                (turn.ceil() as usize).max(1)
            }
            Flapping::QuasiStatic => 1,
        }
    }

    /// The first blade of this rotor (0-based) whose state in `states` (this rotor's) is not
    /// finite or flaps beyond ±90°, with its flap angle, rad.
    pub fn diverged_blade(&self, states: &[f64]) -> Option<(usize, f64)> {
        self.blade_states(states)
            .and_then(|b| self.rotor.diverged_blade(b))
    }

    /// The dynamic rotor at `input` with its blades at `blades`, and the blade states'
    /// derivatives in `rates` when given.
    fn evaluate_blades(
        &self,
        input: &ComponentInput,
        blades: &[f64],
        rates: Option<&mut [f64]>,
    ) -> RotorSolution {
        let inflow = self.inflow_at(input);
        let controls = self.controls(input);
        let input = self.in_wake(input);
        self.rotor.evaluate_blade_states(
            &self.rotor.hub_motion(&input),
            &controls,
            inflow,
            self.blade0_azimuth_rad(input.time_s),
            blades,
            rates,
        )
    }

    /// The input as this rotor sees it: the lifting rotor's downwash, where the rotor sits in
    /// its wake, added to the wind at the hub as for the airframe's surfaces.
    fn in_wake<'a>(&self, input: &ComponentInput<'a>) -> ComponentInput<'a> {
        let downwash_body = self.downwash.velocity_body_m_s(input.rotor_wake.as_ref());
        if downwash_body == nalgebra::Vector3::zeros() {
            return *input;
        }
        ComponentInput {
            wind_ned_m_s: input.wind_ned_m_s
                + input.state.attitude.transform_vector(&downwash_body),
            ..*input
        }
    }

    /// The momentum-theory form of the inflow (Glauert's, or RTVIB's hover form).
    fn momentum_inflow(&self) -> InflowInput {
        match self.inflow {
            InflowModel::HoverMomentum => InflowInput::HoverMomentum,
            _ => InflowInput::Momentum,
        }
    }

    /// The rotor's solution at `input`, whose `states` are this rotor's own (Pitt-Peters:
    /// the inflow they hold; empty: momentum inflow), from the closed-form start. Pure: the
    /// same input, the same solution.
    pub fn solve(&self, input: &ComponentInput) -> RotorSolution {
        self.solve_from(input, SolveStart::Cold)
    }

    /// [`RotorComponent::solve`] from `start`: with [`SolveStart::From`] a converged solution
    /// of this rotor (a time-domain run's last) starts the iteration, and the result equals
    /// the cold start's to the solver tolerance ([`Rotor::solve_from`]).
    ///
    /// With dynamic flapping and its states in `input.states`, the rotor's instantaneous
    /// state instead ([`Rotor::evaluate_blade_states`]): nothing is solved.
    pub fn solve_from(&self, input: &ComponentInput, start: SolveStart) -> RotorSolution {
        if let Some(blades) = self.blade_states(input.states) {
            return self.evaluate_blades(input, blades, None);
        }
        self.solve_inflow(input, self.inflow_at(input), start)
    }

    /// The sensitivity of `base`, this rotor's solution at `input`, to the rotor's own
    /// collective, longitudinal and lateral cyclic ([`ControlSensitivity`]): three solves
    /// started from `base`.
    pub fn control_sensitivity(
        &self,
        input: &ComponentInput,
        base: &RotorSolution,
    ) -> ControlSensitivity {
        if self.blade_states(input.states).is_some() {
            // Evaluated afresh at every step ([`RotorComponent::at_input`]): no prediction.
            return ControlSensitivity {
                base: *base,
                moved: [*base; 3],
            };
        }
        let inflow = self.inflow_at(input);
        let controls = self.controls(input);
        let input = self.in_wake(input);
        let motion = self.rotor.hub_motion(&input);
        let moved = std::array::from_fn(|j| {
            let mut c = controls;
            match j {
                0 => c.collective_rad += CONTROL_STEP_RAD,
                1 => c.lon_cyclic_rad += CONTROL_STEP_RAD,
                _ => c.lat_cyclic_rad += CONTROL_STEP_RAD,
            }
            self.rotor
                .solve_from(&motion, &c, inflow, SolveStart::From(base))
        });
        ControlSensitivity { base: *base, moved }
    }

    /// `solution`, predicted for `input` between solves, with the blade-element conditions of
    /// `input` ([`Rotor::at_conditions`]).
    ///
    /// A rotor with dynamic flapping is evaluated at `input` afresh: its blade states are
    /// the executive's, and an evaluation costs one pass over the blades.
    pub fn at_input(&self, input: &ComponentInput, solution: &RotorSolution) -> RotorSolution {
        if let Some(blades) = self.blade_states(input.states) {
            return self.evaluate_blades(input, blades, None);
        }
        let inflow = self.inflow_at(input);
        let controls = self.controls(input);
        let input = self.in_wake(input);
        self.rotor
            .at_conditions(solution, &self.rotor.hub_motion(&input), &controls, inflow)
    }

    /// How the inflow is found at `input`: from this rotor's Pitt-Peters states in
    /// `input.states`, or by momentum theory.
    fn inflow_at(&self, input: &ComponentInput) -> InflowInput {
        match (self.inflow, self.split_states(input.states)) {
            (InflowModel::PittPeters, Some(([lambda0, lambda_sin, lambda_cos], _))) => {
                InflowInput::Prescribed(InflowDistribution {
                    lambda0: *lambda0,
                    lambda_sin: *lambda_sin,
                    lambda_cos: *lambda_cos,
                })
            }
            _ => self.momentum_inflow(),
        }
    }

    /// The solution with the inflow found as `inflow` says.
    pub fn solve_with(&self, input: &ComponentInput, inflow: InflowInput) -> RotorSolution {
        self.solve_inflow(input, inflow, SolveStart::Cold)
    }

    fn solve_inflow(
        &self,
        input: &ComponentInput,
        inflow: InflowInput,
        start: SolveStart,
    ) -> RotorSolution {
        let controls = self.controls(input);
        let input = self.in_wake(input);
        self.rotor
            .solve_from(&self.rotor.hub_motion(&input), &controls, inflow, start)
    }

    /// Quasi-static starting values of the states at `input`: the momentum-theory inflow,
    /// uniform, no gradients; then the blades on their periodic orbit with that inflow
    /// ([`RotorComponent::states_on_orbit`]).
    pub fn initial_states(&self, input: &ComponentInput, states: &mut [f64]) {
        let n_inflow = self.inflow_state_count();
        if self.inflow == InflowModel::PittPeters {
            let s = self.solve_with(input, self.momentum_inflow());
            states[..n_inflow].copy_from_slice(&[
                s.inflow.lambda0,
                s.inflow.lambda_sin,
                s.inflow.lambda_cos,
            ]);
        }
        let inflow_states = states[..n_inflow].to_vec();
        self.states_on_orbit(input, &inflow_states, &mut states[n_inflow..]);
    }

    /// With dynamic flapping, the blade states on the periodic orbit at `input`: the
    /// harmonic-balance solution with the inflow states `inflow_states` (this rotor's, as
    /// trim leaves them), each blade at its azimuth at `input.time_s`
    /// ([`Rotor::blade_states_on_orbit`]). Nothing without dynamic flapping.
    pub fn states_on_orbit(
        &self,
        input: &ComponentInput,
        inflow_states: &[f64],
        blade_states: &mut [f64],
    ) {
        if self.blade_state_count() == 0 {
            return;
        }
        let mut all = inflow_states.to_vec();
        all.resize(self.state_count(), 0.0);
        let inflow = self.inflow_at(&ComponentInput {
            states: &all,
            ..*input
        });
        let solution = self.solve_inflow(input, inflow, SolveStart::Cold);
        self.rotor.blade_states_on_orbit(
            &solution,
            self.blade0_azimuth_rad(input.time_s),
            blade_states,
        );
    }

    /// d(states)/dt at `input`, whose `states` are this rotor's current ones (Pitt-Peters,
    /// [`pitt_peters_derivative`]).
    ///
    /// With dynamic flapping the blade states' rates too, and the Pitt-Peters forcing is the
    /// blades' instantaneous one.
    pub fn state_derivative(&self, input: &ComponentInput, derivative: &mut [f64]) {
        let Some((inflow_states, blades)) = self.split_states(input.states) else {
            return;
        };
        let (inflow_rates, blade_rates) = derivative.split_at_mut(inflow_states.len());
        let dynamic =
            (!blades.is_empty()).then(|| self.evaluate_blades(input, blades, Some(blade_rates)));
        if let (InflowModel::PittPeters, [lambda0, lambda_sin, lambda_cos]) =
            (self.inflow, inflow_states)
        {
            let state = InflowDistribution {
                lambda0: *lambda0,
                lambda_sin: *lambda_sin,
                lambda_cos: *lambda_cos,
            };
            let s =
                dynamic.unwrap_or_else(|| self.solve_with(input, InflowInput::Prescribed(state)));
            let d = pitt_peters_derivative(
                state,
                s.forcing,
                s.advance_ratio,
                s.climb_inflow_ratio,
                self.rotor.data().rotor_speed_rad_s,
            );
            inflow_rates.copy_from_slice(&[d.lambda0, d.lambda_sin, d.lambda_cos]);
        }
    }

    /// The hub load the airframe receives from `solution` at `time_s`, rotor frame about the
    /// hub centre: with `periodic` forcing a lifting rotor's instantaneous load of every blade
    /// at its own azimuth ([`Rotor::hub_load_at`], blade 0 at Ω t; the RTVIB method,
    /// ARL-TR-75 §4), otherwise the revolution mean.
    /// A rotor with dynamic flapping always applies its solution's load, which is already
    /// the instantaneous one of its blades.
    pub fn hub_load(&self, solution: &RotorSolution, time_s: f64, periodic: bool) -> HubLoad {
        if periodic && self.role == RotorRole::Lifting && self.flapping == Flapping::QuasiStatic {
            self.rotor
                .hub_load_at(solution, self.blade0_azimuth_rad(time_s))
        } else {
            solution.hub
        }
    }

    /// The loads about the c.g. in body axes from `solution` at `input.time_s`
    /// ([`RotorComponent::hub_load`]), with the telemetry of [`RotorComponent::telemetry_fields`]
    /// pushed to `telemetry`.
    pub fn loads_from(
        &self,
        input: &ComponentInput,
        solution: &RotorSolution,
        periodic: bool,
        telemetry: &mut Vec<f64>,
    ) -> Wrench {
        let hub = self.hub_load(solution, input.time_s, periodic);
        let controls = self.controls(input);
        let blades = self.blade_states(input.states);
        self.push_telemetry(solution, &hub, &controls, input.time_s, blades, telemetry);
        self.rotor.hub_wrench_at_cg(&hub)
    }

    /// What the components downstream of a lifting rotor see of `solution`.
    pub fn wake(solution: &RotorSolution) -> RotorWake {
        RotorWake {
            inflow_ratio: solution.inflow_ratio,
            advance_ratio: solution.advance_ratio,
            disc_angle_of_attack_rad: solution.disc_angle_of_attack_rad,
            induced_velocity_m_s: solution.induced_velocity_m_s,
            tip_speed_m_s: solution.tip_speed_m_s,
        }
    }

    /// Names of the logged values: [`ROTOR_TELEMETRY`], then the blade-0 azimuth and each
    /// blade's [`BLADE_TELEMETRY`] as `blade<b>_<field>` (b 0-based, as in the rotor's
    /// `blades[b]`).
    pub fn telemetry_fields(&self) -> Vec<String> {
        let mut names: Vec<String> = ROTOR_TELEMETRY.iter().map(|(n, _)| n.to_string()).collect();
        names.push(AZIMUTH_FIELD.to_string());
        for b in 0..self.rotor.data().blade_count {
            names.extend(BLADE_TELEMETRY.iter().map(|(f, _)| format!("blade{b}_{f}")));
        }
        names
    }

    fn push_telemetry(
        &self,
        solution: &RotorSolution,
        applied: &HubLoad,
        controls: &RotorControls,
        time_s: f64,
        blade_states: Option<&[f64]>,
        telemetry: &mut Vec<f64>,
    ) {
        let context = TelemetryContext {
            rotor: &self.rotor,
            solution,
            applied,
            controls,
        };
        telemetry.extend(ROTOR_TELEMETRY.iter().map(|(_, value)| value(&context)));
        let psi0 = self.blade0_azimuth_rad(time_s).rem_euclid(TAU);
        telemetry.push(psi0.to_degrees());
        let data = self.rotor.data();
        let n = data.blade_count;
        for (b, blade) in data.blades.iter().enumerate() {
            let flap = self.rotor.blade_flap(solution, b);
            let blade = BladeContext {
                flap: flap.as_ref(),
                flap_state_rad: blade_states.map(|s| s[FLAP_STATES_PER_BLADE * b]),
                azimuth_rad: psi0 + TAU * b as f64 / n as f64,
                tip_radius_m: blade.tip_radius_m,
            };
            telemetry.extend(BLADE_TELEMETRY.iter().map(|(_, value)| value(&blade)));
        }
    }

    /// The rotor as the 3D scene draws it. A blade `differs` when its data are not those of
    /// the rotor's usual blade: the one most blades share; on a tie, the longest of the tied
    /// (a shortened blade is never the usual one), then the first.
    pub fn outline(&self) -> Outline {
        let data = self.rotor.data();
        let blades = &data.blades;
        let count = |b: &super::blade::Blade| blades.iter().filter(|o| *o == b).count();
        let usual = blades.iter().enumerate().max_by(|(i, a), (j, b)| {
            count(a)
                .cmp(&count(b))
                .then(a.tip_radius_m.total_cmp(&b.tip_radius_m))
                .then(j.cmp(i))
        });
        Outline::Rotor(RotorOutline {
            hub_body_m: data.hub_position_body_m,
            body_to_hub: self.rotor.body_to_rotor(),
            clockwise: data.rotation == Rotation::Clockwise,
            blades: blades
                .iter()
                .map(|b| BladeOutline {
                    radius_m: b.tip_radius_m,
                    hinge_offset_m: b.hinge_offset_m,
                    chord_m: b.chord_m,
                    differs: usual.is_some_and(|(_, u)| u != b),
                })
                .collect(),
        })
    }
}

/// A rotor standing alone: solved at the input and applying its revolution-mean load, with its
/// telemetry. The aircraft solves its rotors as a separate stage instead
/// ([`crate::aircraft::Model::solve_rotors`]), so that the executive can hold the solutions.
impl Component for RotorComponent {
    fn name(&self) -> &str {
        &self.name
    }
    fn telemetry_fields(&self) -> Vec<String> {
        RotorComponent::telemetry_fields(self)
    }
    fn loads(&self, input: &ComponentInput, telemetry: &mut Vec<f64>) -> Wrench {
        let solution = self.solve(input);
        self.loads_from(input, &solution, false, telemetry)
    }
    fn outline(&self) -> Option<Outline> {
        Some(RotorComponent::outline(self))
    }
}

/// What the rotor's logged values are read from.
struct TelemetryContext<'a> {
    rotor: &'a Rotor,
    solution: &'a RotorSolution,
    /// The hub load handed to the airframe: the mean, or the instantaneous load with periodic
    /// forcing.
    applied: &'a HubLoad,
    controls: &'a RotorControls,
}

impl TelemetryContext<'_> {
    /// Blade 0's flapping, standing for the rotor's (every blade's is in the blade fields).
    fn flap(&self, of: fn(&super::solution::BladeFlap) -> f64) -> f64 {
        self.rotor
            .blade_flap(self.solution, 0)
            .map_or(0.0, |f| of(&f))
    }

    /// Collective pitch of blade 0 at 0.75 R (the handbook's θ₇₅): θ₀ plus the blade's pitch
    /// offset and its linear twist out to 0.75 R.
    fn collective_75_rad(&self) -> f64 {
        let collective = self.controls.collective_rad;
        self.rotor.data().blades.first().map_or(collective, |b| {
            collective + b.pitch_offset_rad + b.twist_rate_rad_per_m * 0.75 * b.tip_radius_m
        })
    }
}

/// A logged rotor value: its field name (unit in the name) and where it comes from.
type RotorField = (&'static str, fn(&TelemetryContext) -> f64);

/// The rotor's logged values, each name bound to its value once. Flapping in the handbook's
/// form β = a₀ − a₁ cos ψ − b₁ sin ψ relative to the hub plane; hub moments and forces in the
/// rotor frame. All but the `hub_force_*` and `hub_moment_*` fields are revolution means; those
/// six are the hub load the airframe receives at this instant, rotor frame about the hub centre
/// ([`RotorComponent::hub_load`]).
const ROTOR_TELEMETRY: [RotorField; 28] = [
    ("thrust_n", |t| t.solution.thrust_n),
    ("h_force_n", |t| t.solution.h_force_n),
    ("y_force_n", |t| t.solution.y_force_n),
    ("torque_nm", |t| t.solution.torque_nm),
    ("power_w", |t| t.solution.power_w),
    ("hub_roll_moment_nm", |t| t.solution.hub_roll_moment_nm),
    ("hub_pitch_moment_nm", |t| t.solution.hub_pitch_moment_nm),
    ("a0_deg", |t| t.flap(|f| f.a0_rad()).to_degrees()),
    ("a1_deg", |t| t.flap(|f| f.a1_rad()).to_degrees()),
    ("b1_deg", |t| t.flap(|f| f.b1_rad()).to_degrees()),
    ("inflow_ratio", |t| t.solution.inflow_ratio),
    ("advance_ratio", |t| t.solution.advance_ratio),
    ("induced_velocity_m_s", |t| t.solution.induced_velocity_m_s),
    ("disc_angle_of_attack_deg", |t| {
        t.solution.disc_angle_of_attack_rad.to_degrees()
    }),
    ("thrust_coefficient", |t| t.solution.thrust_coefficient),
    ("inflow_sin_ratio", |t| t.solution.inflow.lambda_sin),
    ("inflow_cos_ratio", |t| t.solution.inflow.lambda_cos),
    ("solver_iterations", |t| t.solution.iterations as f64),
    ("solver_sweeps", |t| t.solution.sweeps as f64),
    ("solver_converged", |t| {
        if t.solution.converged { 1.0 } else { 0.0 }
    }),
    ("solver_fell_back", |t| {
        if t.solution.fell_back { 1.0 } else { 0.0 }
    }),
    ("collective_75_deg", |t| t.collective_75_rad().to_degrees()),
    ("hub_force_x_n", |t| t.applied.force_n.x),
    ("hub_force_y_n", |t| t.applied.force_n.y),
    ("hub_force_z_n", |t| t.applied.force_n.z),
    ("hub_moment_x_nm", |t| t.applied.moment_nm.x),
    ("hub_moment_y_nm", |t| t.applied.moment_nm.y),
    ("hub_moment_z_nm", |t| t.applied.moment_nm.z),
];

/// The field after [`ROTOR_TELEMETRY`]: the azimuth ψ₀ of blade 0, in [0°, 360°).
const AZIMUTH_FIELD: &str = "azimuth_deg";

/// What one blade's logged values are read from.
struct BladeContext<'a> {
    flap: Option<&'a super::solution::BladeFlap>,
    /// With dynamic flapping, the blade's own flap angle state, rad.
    flap_state_rad: Option<f64>,
    /// The blade's own azimuth ψ₀ + 2πb/N, rad.
    azimuth_rad: f64,
    tip_radius_m: f64,
}

impl BladeContext<'_> {
    fn flap(&self, of: impl Fn(&super::solution::BladeFlap) -> f64) -> f64 {
        self.flap.map_or(0.0, of)
    }
}

/// A logged blade value: its field name after `blade<b>_` and where it comes from.
type BladeField = (&'static str, fn(&BladeContext) -> f64);

/// Each blade's logged values: its flap angle at its own azimuth (all solved harmonics; with
/// dynamic flapping its state), its first-harmonic flapping a₀, a₁, b₁ (with dynamic
/// flapping the rotor's multiblade coordinates), and its tip radius (shorter than its neighbours' for a
/// damaged blade).
const BLADE_TELEMETRY: [BladeField; 5] = [
    ("flap_deg", |b| {
        b.flap_state_rad
            .unwrap_or_else(|| b.flap(|f| f.angle_at(b.azimuth_rad).0))
            .to_degrees()
    }),
    ("a0_deg", |b| b.flap(|f| f.a0_rad()).to_degrees()),
    ("a1_deg", |b| b.flap(|f| f.a1_rad()).to_degrees()),
    ("b1_deg", |b| b.flap(|f| f.b1_rad()).to_degrees()),
    ("radius_m", |b| b.tip_radius_m),
];
