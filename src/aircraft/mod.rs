//! The aircraft: the validated [`Model`] the executive, trim and linearization fly, and the
//! file it is read from (`spec`).
//!
//! A model is a plain value: it can be copied, and a copy edited (blade damage during a run
//! copies the aircraft and edits one rotor). Its loads come in a fixed order: the rotors are
//! solved first, lifting rotors before anti-torque rotors, and the lifting rotor's wake is
//! handed to everything after it (TR 67-63 §7.6 downwash); then the airframe's parts.

pub mod interference;
mod spec;

pub use spec::{
    AircraftSpec, ComponentSpec, ConstantLoadSpec, ControlLimitsSpec, ControlRatesSpec, MassSpec,
    ReferenceSpec, TabulatedLoadSpec,
};

use crate::airframe::AirframePart;
use crate::component::{Component, ComponentInput, Outline, RotorWake};
use crate::dynamics::{MassProperties, Wrench};
use crate::geometry::ReferenceFrame;
use crate::input::InputError;
use crate::inputs::ActuatorLimits;
use crate::rotor::{
    ControlSensitivity, DIVERGED_FLAP_RAD, Flapping, RotorComponent, RotorRole, RotorSolution,
    SolveStart,
};
use crate::sas::Sas;
use interference::{InterferenceTarget, WakeInterference};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

/// A validated aircraft, ready to fly.
#[derive(Debug, Clone)]
pub struct Model {
    pub name: String,
    pub mass: MassProperties,
    /// Travel (`[control_limits]`) and rate limits (`[control_rates]`) of the controls, the
    /// actuators' limits and the trim's bounds.
    pub actuator_limits: ActuatorLimits,
    /// The SAS as designed (channels engaged as the scenario says).
    pub sas: Sas,
    /// Lifting rotors first, then anti-torque rotors, each in file order: the order they are
    /// solved in.
    pub rotors: Vec<RotorComponent>,
    /// Fuselage, surfaces and prescribed loads, in file order.
    pub airframe: Vec<AirframePart>,
    /// The file it came from, and its text (logged as an attachment).
    pub source_path: PathBuf,
    pub source_text: String,
    /// How the file places points (station/butt line/water line against the c.g.), for
    /// positions given later, in a scenario.
    pub frame: ReferenceFrame,
    /// The pilot's seat in body axes relative to the c.g., m, if the file gives it.
    pub cockpit_body_m: Option<Vector3<f64>>,
    /// Wake interference between named parts (`[[interference]]`, [`interference`]), in
    /// file order.
    pub interference: Vec<WakeInterference>,
}

/// The wakes each part of a model sees at one input ([`Model::wake_field`]), rotors then
/// airframe in [`Model::parts`] order.
#[derive(Debug, Clone, PartialEq)]
pub struct WakeField {
    pub rotors: Vec<SeenWake>,
    pub airframe: Vec<SeenWake>,
}

/// What one part sees of the rotors' wakes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeenWake {
    /// The wake its own downwash factor applies to (the last lifting rotor's before it).
    pub rotor_wake: Option<RotorWake>,
    /// The downwash of the `[[interference]]` on it, NED, m/s.
    pub downwash_ned_m_s: Vector3<f64>,
}

/// One logged part of the aircraft: a rotor or a part of the airframe.
#[derive(Debug, Clone, Copy)]
pub enum Part<'a> {
    Rotor(&'a RotorComponent),
    Airframe(&'a AirframePart),
}

impl<'a> Part<'a> {
    /// The part as a load model: its name, logged fields, loads and outline.
    pub fn component(&self) -> &'a dyn Component {
        match *self {
            Part::Rotor(r) => r,
            Part::Airframe(a) => a,
        }
    }
    pub fn name(&self) -> &'a str {
        self.component().name()
    }
    /// Names of the values it logs (`/components/<name>`), units in the names.
    pub fn telemetry_fields(&self) -> Vec<String> {
        self.component().telemetry_fields()
    }
    /// What the 3D scene draws of it.
    pub fn outline(&self) -> Option<Outline> {
        self.component().outline()
    }
}

impl Model {
    /// Reads, parses and validates an aircraft file.
    pub fn load(path: &Path) -> Result<Model, InputError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| InputError::new(path, "", format!("cannot read file: {e}")))?;
        Self::from_text(path, text)
    }

    /// Parses and validates an aircraft file's text, as if read from `path`.
    pub fn from_text(path: &Path, text: String) -> Result<Model, InputError> {
        let spec: AircraftSpec = crate::input::parse_toml(path, &text)?;
        spec.validate(path.to_path_buf(), text)
            .map_err(|e| e.in_file(path))
    }

    /// The rotors and then the airframe's parts: the order of the telemetry slots
    /// [`Model::loads`] fills and of the log's component channels.
    pub fn parts(&self) -> impl Iterator<Item = Part<'_>> {
        self.rotors
            .iter()
            .map(Part::Rotor)
            .chain(self.airframe.iter().map(Part::Airframe))
    }

    /// How many parts [`Model::parts`] lists.
    pub fn part_count(&self) -> usize {
        self.rotors.len() + self.airframe.len()
    }

    /// The rotor called `name`.
    pub fn rotor(&self, name: &str) -> Option<&RotorComponent> {
        self.rotors.iter().find(|r| r.name() == name)
    }

    /// The rotor called `name`, to edit.
    pub fn rotor_mut(&mut self, name: &str) -> Option<&mut RotorComponent> {
        self.rotors.iter_mut().find(|r| r.name() == name)
    }

    /// The rotors of `role`, in solution order.
    pub fn rotors_with(&self, role: RotorRole) -> impl Iterator<Item = &RotorComponent> {
        self.rotors.iter().filter(move |r| r.role() == role)
    }

    /// Number of dynamic states: the rotors' (Pitt-Peters inflow) in rotor order, then one per
    /// lagged wake interference ([`interference`]) in file order.
    pub fn state_count(&self) -> usize {
        self.rotor_state_count() + self.lagged_interference().count()
    }

    fn rotor_state_count(&self) -> usize {
        self.rotors.iter().map(|r| r.state_count()).sum()
    }

    /// The interferences that carry a lag state, in file order.
    fn lagged_interference(&self) -> impl Iterator<Item = &WakeInterference> {
        self.interference
            .iter()
            .filter(|e| e.lag_distance_m.is_some())
    }

    /// `<rotor>.<state>` names of all states, then `<target>.downwash_from_<source>_m_s` of
    /// each lagged interference.
    pub fn state_names(&self) -> Vec<String> {
        let rotor_states = self.rotors.iter().flat_map(|r| {
            r.state_names()
                .into_iter()
                .map(move |n| format!("{}.{n}", r.name()))
        });
        let lag_states = self.lagged_interference().map(|e| {
            let target = match e.target {
                InterferenceTarget::Rotor(i) => self.rotors[i].name(),
                InterferenceTarget::Airframe(i) => self.airframe[i].name(),
            };
            format!(
                "{target}.downwash_from_{}_m_s",
                self.rotors[e.source].name()
            )
        });
        rotor_states.chain(lag_states).collect()
    }

    /// Rotor `i`'s input at the aircraft's `input`, with `solved` the solutions of the rotors
    /// before it: its own states, the wake of the last lifting rotor before it (TR 67-63 §7.6,
    /// for its own downwash factor) and the downwash of every interference on it.
    fn rotor_input<'a>(
        &self,
        i: usize,
        input: &ComponentInput<'a>,
        solved: &[RotorSolution],
    ) -> ComponentInput<'a> {
        let offset: usize = self.rotors[..i].iter().map(|r| r.state_count()).sum();
        let states = if input.states.is_empty() {
            &[][..]
        } else {
            &input.states[offset..offset + self.rotors[i].state_count()]
        };
        let rotor_wake = self.rotors[..i]
            .iter()
            .zip(solved)
            .rfind(|(r, _)| r.role() == RotorRole::Lifting)
            .map(|(_, s)| RotorComponent::wake(s))
            .or(input.rotor_wake);
        ComponentInput {
            states,
            rotor_wake,
            wind_ned_m_s: input.wind_ned_m_s
                + self.interference_wind_ned(InterferenceTarget::Rotor(i), input, solved),
            ..*input
        }
    }

    /// The downwash every interference on `target` adds to its air, NED, m/s: the sum of
    /// K λ_i ΩR along body +z over the entries, each from its source's solution in `solved`
    /// (or its lag state in `input.states`).
    fn interference_wind_ned(
        &self,
        target: InterferenceTarget,
        input: &ComponentInput,
        solved: &[RotorSolution],
    ) -> Vector3<f64> {
        let downwash: f64 = self
            .interference_downwash_m_s(input, solved)
            .zip(&self.interference)
            .filter(|(_, e)| e.target == target)
            .map(|(w, _)| w)
            .sum();
        if downwash == 0.0 {
            return Vector3::zeros();
        }
        input
            .state
            .attitude
            .transform_vector(&Vector3::new(0.0, 0.0, downwash))
    }

    /// Each interference's downwash at its target, m/s positive down, file order: its lag
    /// state when `input` carries the model's states, otherwise its source's present wake
    /// (an entry whose source is not in `solved` yet delivers nothing).
    fn interference_downwash_m_s<'s>(
        &'s self,
        input: &'s ComponentInput,
        solved: &'s [RotorSolution],
    ) -> impl Iterator<Item = f64> + 's {
        let lag_states = input.states.get(self.rotor_state_count()..).unwrap_or(&[]);
        let mut lag_index = 0;
        self.interference.iter().map(move |e| {
            if e.lag_distance_m.is_some() && !lag_states.is_empty() {
                lag_index += 1;
                return lag_states[lag_index - 1];
            }
            solved
                .get(e.source)
                .map_or(0.0, |s| e.downwash_m_s(&RotorComponent::wake(s)))
        })
    }

    /// Each rotor's downwash angle from the interference on it at `input`, rotor order, rad:
    /// atan(w/V) with w the downwash of every `[[interference]]` entry on it (positive down)
    /// and V the airspeed at its hub (the handbook's ε_R of a tandem's rear rotor, TR 67-63
    /// §10.2.1 step (i)).
    pub fn interference_downwash_angles_rad(&self, input: &ComponentInput) -> Vec<f64> {
        let mut solved = Vec::with_capacity(self.rotors.len());
        self.solve_rotors(input, &mut solved);
        let downwash: Vec<f64> = self.interference_downwash_m_s(input, &solved).collect();
        (0..self.rotors.len())
            .map(|i| {
                let w: f64 = downwash
                    .iter()
                    .zip(&self.interference)
                    .filter(|(_, e)| e.target == InterferenceTarget::Rotor(i))
                    .map(|(w, _)| w)
                    .sum();
                let hub = self.rotors[i].rotor().data().hub_position_body_m;
                w.atan2(input.relative_wind_at(hub).norm())
            })
            .collect()
    }

    /// The rotors' solutions at `input` (whose `states` are the whole model's, or empty), one
    /// per rotor in [`Model::rotors`] order, written to `solutions`. Each rotor after the
    /// first lifting one sees the wake of the lifting rotors before it.
    pub fn solve_rotors(&self, input: &ComponentInput, solutions: &mut Vec<RotorSolution>) {
        self.solve_rotors_from(input, &[], solutions)
    }

    /// [`Model::solve_rotors`] with each rotor's iteration started from its entry in `hints`
    /// (one per rotor in [`Model::rotors`] order, a time-domain run's last solutions; a rotor
    /// without one starts cold): the solutions equal the cold start's to the solver tolerance
    /// ([`crate::rotor::Rotor::solve_from`]).
    pub fn solve_rotors_from(
        &self,
        input: &ComponentInput,
        hints: &[RotorSolution],
        solutions: &mut Vec<RotorSolution>,
    ) {
        solutions.clear();
        for (i, r) in self.rotors.iter().enumerate() {
            let own = self.rotor_input(i, input, solutions);
            let start = hints.get(i).map_or(SolveStart::Cold, SolveStart::From);
            let s = r.solve_from(&own, start);
            solutions.push(s);
        }
    }

    /// Each rotor's solution in `predicted` (one per rotor, a multi-rate run's between solves,
    /// [`crate::rotor::SolutionTrack`]) moved to the blade-element conditions of `input`
    /// ([`RotorComponent::at_input`]), each rotor in the wake of the lifting rotors before it.
    pub fn rotors_at_input(&self, input: &ComponentInput, predicted: &mut [RotorSolution]) {
        for i in 0..self.rotors.len() {
            let own = self.rotor_input(i, input, &predicted[..i]);
            predicted[i] = self.rotors[i].at_input(&own, &predicted[i]);
        }
    }

    /// Each rotor's sensitivity to its own controls at `input` (a multi-rate run's,
    /// [`crate::rotor::SolutionTrack`]), `solutions` the model's there
    /// ([`Model::solve_rotors`]), each rotor in the wake of the lifting rotors before it.
    pub fn control_sensitivities(
        &self,
        input: &ComponentInput,
        solutions: &[RotorSolution],
    ) -> Vec<ControlSensitivity> {
        self.rotors
            .iter()
            .zip(solutions)
            .enumerate()
            .map(|(i, (r, s))| {
                r.control_sensitivity(&self.rotor_input(i, input, &solutions[..i]), s)
            })
            .collect()
    }

    /// The wake the airframe sees with these rotor solutions: the last lifting rotor's.
    pub fn wake_of(&self, solutions: &[RotorSolution]) -> Option<RotorWake> {
        self.rotors
            .iter()
            .zip(solutions)
            .rfind(|(r, _)| r.role() == RotorRole::Lifting)
            .map(|(_, s)| RotorComponent::wake(s))
    }

    /// Airframe part `i`'s input at the aircraft's `input` with all rotors `solved`: the last
    /// lifting rotor's wake (for the part's own downwash factor) and the downwash of every
    /// interference on it.
    pub fn airframe_input<'a>(
        &self,
        i: usize,
        input: &ComponentInput<'a>,
        solved: &[RotorSolution],
    ) -> ComponentInput<'a> {
        ComponentInput {
            rotor_wake: self.wake_of(solved).or(input.rotor_wake),
            wind_ned_m_s: input.wind_ned_m_s
                + self.interference_wind_ned(InterferenceTarget::Airframe(i), input, solved),
            ..*input
        }
    }

    /// The sum of all loads at one instant with the rotors' `solutions` given (one per rotor,
    /// from [`Model::solve_rotors`] or held by the executive), body axes about the c.g.
    /// (gravity excluded). With `periodic` forcing each lifting rotor applies its instantaneous
    /// hub load at its blades' azimuths at `input.time_s` instead of the revolution mean
    /// ([`RotorComponent::hub_load`]). `telemetry`, when given, gets one vector per part in
    /// [`Model::parts`] order.
    pub fn loads_from(
        &self,
        input: &ComponentInput,
        solutions: &[RotorSolution],
        periodic: bool,
        telemetry: Option<&mut [Vec<f64>]>,
    ) -> Wrench {
        let mut total = Wrench::ZERO;
        self.each_load(input, solutions, periodic, telemetry, |_, w| total += w);
        total
    }

    /// Each part's loads at one instant, in [`Model::parts`] order (rotors solved at `input`,
    /// the airframe in the lifting rotor's wake, as [`Model::loads`] sums them): where a total
    /// comes from.
    pub fn loads_by_part(&self, input: &ComponentInput) -> Vec<Wrench> {
        let mut solutions = Vec::with_capacity(self.rotors.len());
        self.solve_rotors(input, &mut solutions);
        let mut parts = Vec::with_capacity(self.part_count());
        self.each_load(input, &solutions, false, None, |_, w| parts.push(w));
        parts
    }

    /// The wakes every part sees at `input` ([`WakeField`]): what
    /// [`Model::loads_by_part_in`] holds fixed.
    pub fn wake_field(&self, input: &ComponentInput) -> WakeField {
        let mut solutions = Vec::with_capacity(self.rotors.len());
        self.solve_rotors(input, &mut solutions);
        let rotor_inputs: Vec<ComponentInput> = (0..self.rotors.len())
            .map(|i| self.rotor_input(i, input, &solutions[..i]))
            .collect();
        let airframe_inputs: Vec<ComponentInput> = (0..self.airframe.len())
            .map(|i| self.airframe_input(i, input, &solutions))
            .collect();
        let seen = |part: &ComponentInput| SeenWake {
            rotor_wake: part.rotor_wake,
            downwash_ned_m_s: part.wind_ned_m_s - input.wind_ned_m_s,
        };
        WakeField {
            rotors: rotor_inputs.iter().map(seen).collect(),
            airframe: airframe_inputs.iter().map(seen).collect(),
        }
    }

    /// Each part's loads at `input`, [`Model::parts`] order, every part in the wake `field`
    /// gives it (taken at another input, a trim) instead of the wakes the rotors make at
    /// `input`: a part's load in a frozen flow field, which is how the interference's share of a
    /// derivative is told from the part's own ([`crate::linearize::derivatives_by_component`]).
    pub fn loads_by_part_in(&self, input: &ComponentInput, field: &WakeField) -> Vec<Wrench> {
        let mut scratch = Vec::new();
        let mut parts = Vec::with_capacity(self.part_count());
        let mut offset = 0;
        let in_wake = |seen: &SeenWake, states| ComponentInput {
            rotor_wake: seen.rotor_wake,
            wind_ned_m_s: input.wind_ned_m_s + seen.downwash_ned_m_s,
            states,
            ..*input
        };
        for (r, seen) in self.rotors.iter().zip(&field.rotors) {
            let n = r.state_count();
            let states = if input.states.is_empty() {
                &[][..]
            } else {
                &input.states[offset..offset + n]
            };
            offset += n;
            let own = in_wake(seen, states);
            let solution = r.solve(&own);
            scratch.clear();
            parts.push(r.loads_from(&own, &solution, false, &mut scratch));
        }
        for (a, seen) in self.airframe.iter().zip(&field.airframe) {
            scratch.clear();
            parts.push(a.loads(&in_wake(seen, input.states), &mut scratch));
        }
        parts
    }

    /// Hands `each` every part's loads with its index in [`Model::parts`] order.
    fn each_load(
        &self,
        input: &ComponentInput,
        solutions: &[RotorSolution],
        periodic: bool,
        mut telemetry: Option<&mut [Vec<f64>]>,
        mut each: impl FnMut(usize, Wrench),
    ) {
        let mut scratch = Vec::new();
        for (i, (r, s)) in self.rotors.iter().zip(solutions).enumerate() {
            let own = self.rotor_input(i, input, &solutions[..i]);
            each(
                i,
                r.loads_from(&own, s, periodic, slot(&mut telemetry, &mut scratch, i)),
            );
        }
        let first = self.rotors.len();
        for (i, a) in self.airframe.iter().enumerate() {
            let slot = slot(&mut telemetry, &mut scratch, first + i);
            each(
                first + i,
                a.loads(&self.airframe_input(i, input, solutions), slot),
            );
        }
    }

    /// The sum of all loads at one instant, body axes about the c.g. (gravity excluded): the
    /// rotors solved at `input` ([`Model::solve_rotors`]) and their revolution-mean loads, then
    /// the airframe in their wake ([`Model::loads_from`]). What trim and linearization
    /// evaluate.
    pub fn loads(&self, input: &ComponentInput, telemetry: Option<&mut [Vec<f64>]>) -> Wrench {
        self.loads_with(input, false, telemetry)
    }

    /// [`Model::loads`] with or without periodic rotor forcing.
    pub fn loads_with(
        &self,
        input: &ComponentInput,
        periodic: bool,
        telemetry: Option<&mut [Vec<f64>]>,
    ) -> Wrench {
        let mut solutions = Vec::with_capacity(self.rotors.len());
        self.solve_rotors(input, &mut solutions);
        self.loads_from(input, &solutions, periodic, telemetry)
    }

    /// Quasi-static starting values of all states at `input` (whose `states` are ignored),
    /// each rotor in the wake of the lifting rotors before it, each lag state at its source's
    /// present downwash.
    pub fn initial_states(&self, input: &ComponentInput) -> Vec<f64> {
        let mut states = vec![0.0; self.state_count()];
        let input = ComponentInput {
            states: &[],
            ..*input
        };
        let mut solved = Vec::with_capacity(self.rotors.len());
        let mut offset = 0;
        for (i, r) in self.rotors.iter().enumerate() {
            let own = self.rotor_input(i, &input, &solved);
            let n = r.state_count();
            r.initial_states(&own, &mut states[offset..offset + n]);
            offset += n;
            // Only lifting rotors (listed first) have a wake to hand on.
            if r.role() == RotorRole::Lifting {
                solved.push(r.solve(&own));
            }
        }
        let instantaneous: Vec<f64> = self.interference_downwash_m_s(&input, &solved).collect();
        for (state, (w, _)) in states[offset..].iter_mut().zip(
            instantaneous
                .iter()
                .zip(&self.interference)
                .filter(|(_, e)| e.lag_distance_m.is_some()),
        ) {
            *state = *w;
        }
        states
    }

    /// This model with every rotor's flapping quasi-static: what trim and linearization
    /// take (the periodic orbit a dynamic rotor starts on is the harmonic-balance solution
    /// at the trim, [`Model::states_on_orbit`]). Borrowed when no rotor flaps dynamically.
    pub fn with_quasi_static_flapping(&self) -> std::borrow::Cow<'_, Model> {
        if self
            .rotors
            .iter()
            .all(|r| r.flapping() == Flapping::QuasiStatic)
        {
            return std::borrow::Cow::Borrowed(self);
        }
        let mut model = self.clone();
        for r in &mut model.rotors {
            *r = r
                .clone()
                .with_flapping(Flapping::QuasiStatic)
                .expect("quasi-static flapping is valid on every rotor");
        }
        std::borrow::Cow::Owned(model)
    }

    /// All states at `input` from the states of [`Model::with_quasi_static_flapping`]
    /// (`quasi_static_states`, a trim's): each rotor's inflow states as given, then its blade
    /// states on the periodic orbit there ([`RotorComponent::states_on_orbit`]), each rotor
    /// at its own input (wake and interference of the rotors before it); then the lag states
    /// as given. `None` if the count does not fit.
    pub fn states_on_orbit(
        &self,
        input: &ComponentInput,
        quasi_static_states: &[f64],
    ) -> Option<Vec<f64>> {
        let quasi_static = self.with_quasi_static_flapping();
        if quasi_static.state_count() != quasi_static_states.len() {
            return None;
        }
        let input = ComponentInput {
            states: quasi_static_states,
            ..*input
        };
        let mut states = Vec::with_capacity(self.state_count());
        let mut solved = Vec::with_capacity(self.rotors.len());
        for (i, (r, q)) in self.rotors.iter().zip(&quasi_static.rotors).enumerate() {
            let own = quasi_static.rotor_input(i, &input, &solved);
            let start = states.len();
            states.extend_from_slice(own.states);
            states.resize(start + r.state_count(), 0.0);
            r.states_on_orbit(&own, own.states, &mut states[start + own.states.len()..]);
            solved.push(q.solve(&own));
        }
        states.extend_from_slice(&quasi_static_states[quasi_static.rotor_state_count()..]);
        Some(states)
    }

    /// Sub-steps the component states need over a step of `dt_s`: the most any rotor's
    /// blade states need to keep within its azimuth step ([`RotorComponent::substeps`]).
    pub fn state_substeps(&self, dt_s: f64) -> usize {
        self.rotors
            .iter()
            .map(|r| r.substeps(dt_s))
            .max()
            .unwrap_or(1)
    }

    /// Why the blade states in `states` (all the model's) count as diverged, if they do: the
    /// first blade not finite or flapped beyond ±90°, named by rotor and blade.
    pub fn blade_divergence(&self, states: &[f64]) -> Option<String> {
        let mut offset = 0;
        self.rotors.iter().find_map(|r| {
            let own = states.get(offset..offset + r.state_count()).unwrap_or(&[]);
            offset += r.state_count();
            r.diverged_blade(own).map(|(b, beta)| {
                format!(
                    "rotor `{}` blade {b} (blade = {} in the files, the log's blade{b}_…) flaps \
                     {:.1} deg, beyond ±{:.0} deg (or is not finite)",
                    r.name(),
                    b + 1,
                    beta.to_degrees(),
                    DIVERGED_FLAP_RAD.to_degrees()
                )
            })
        })
    }

    /// d(states)/dt of all states; `input.states` holds them all.
    pub fn state_derivative(&self, input: &ComponentInput, derivative: &mut [f64]) {
        let mut solved = Vec::with_capacity(self.rotors.len());
        let mut offset = 0;
        for (i, r) in self.rotors.iter().enumerate() {
            let own = self.rotor_input(i, input, &solved);
            let n = r.state_count();
            if n > 0 {
                r.state_derivative(&own, &mut derivative[offset..offset + n]);
            }
            offset += n;
            // Only lifting rotors (listed first) have a wake to hand on.
            if r.role() == RotorRole::Lifting {
                solved.push(r.solve(&own));
            }
        }
        let lag_states = &input.states[offset..];
        for ((d, w), e) in derivative[offset..]
            .iter_mut()
            .zip(lag_states)
            .zip(self.lagged_interference())
        {
            *d = e.lag_derivative(input, &RotorComponent::wake(&solved[e.source]), *w);
        }
    }
}

/// Telemetry slot `i`, cleared: the caller's, or `scratch` when the caller keeps none.
fn slot<'a>(
    telemetry: &'a mut Option<&mut [Vec<f64>]>,
    scratch: &'a mut Vec<f64>,
    i: usize,
) -> &'a mut Vec<f64> {
    let v = match telemetry.as_deref_mut() {
        Some(slots) => &mut slots[i],
        None => scratch,
    };
    v.clear();
    v
}
