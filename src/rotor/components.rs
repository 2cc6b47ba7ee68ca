//! The rotors as aircraft components: [`MainRotor`] (collective and cyclic) and [`TailRotor`]
//! (collective only), both the same blade-element [`Rotor`] with different data.

use super::data::Rotation;
use super::data::RotorData;
use super::inflow::InflowDistribution;
use super::solution::{HubLoad, RotorSolution};
use super::solver::{InflowInput, Rotor, RotorControls};
use crate::airframe::Downwash;
use crate::component::{
    BladeOutline, Component, ComponentInput, ComponentRole, Outline, RotorOutline, RotorWake,
    Wrench,
};
use crate::input::KeyError;
use std::f64::consts::TAU;

/// Telemetry fields of both rotor components, in order (units in the names; flapping in the
/// handbook's form β = a₀ − a₁ cos ψ − b₁ sin ψ relative to the hub plane; hub moments and
/// forces in the rotor frame). The first twenty are revolution means; the last six
/// (`hub_force_*`, `hub_moment_*`) are the hub load the airframe receives at this instant,
/// rotor frame about the hub centre: the same mean in a run without periodic forcing, the
/// instantaneous n/rev load of every blade at its azimuth ([`Rotor::hub_load_at`], blade 0 at
/// `azimuth_deg`) in a run with it ([`Component::loads_at_azimuth`]).
pub const ROTOR_TELEMETRY: [&str; 26] = [
    "thrust_n",
    "h_force_n",
    "y_force_n",
    "torque_nm",
    "power_w",
    "hub_roll_moment_nm",
    "hub_pitch_moment_nm",
    "a0_deg",
    "a1_deg",
    "b1_deg",
    "inflow_ratio",
    "advance_ratio",
    "induced_velocity_m_s",
    "disc_angle_of_attack_deg",
    "thrust_coefficient",
    "inflow_sin_ratio",
    "inflow_cos_ratio",
    "solver_iterations",
    "solver_converged",
    "collective_75_deg",
    "hub_force_x_n",
    "hub_force_y_n",
    "hub_force_z_n",
    "hub_moment_x_nm",
    "hub_moment_y_nm",
    "hub_moment_z_nm",
];

/// Collective pitch of blade 0 at 0.75 R (the handbook's θ₇₅): θ₀ plus the blade's pitch offset
/// and its linear twist out to 0.75 R.
fn collective_75_rad(rotor: &Rotor, collective_rad: f64) -> f64 {
    rotor.data().blades.first().map_or(collective_rad, |b| {
        collective_rad + b.pitch_offset_rad + b.twist_rate_rad_per_m * 0.75 * b.tip_radius_m
    })
}

/// The [`ROTOR_TELEMETRY`] values; `applied` is the hub load handed to the airframe (the mean
/// `s.hub`, or the instantaneous load with periodic forcing).
fn push_telemetry(
    rotor: &Rotor,
    s: &RotorSolution,
    applied: &HubLoad,
    collective_rad: f64,
    telemetry: &mut Vec<f64>,
) {
    // Blade 0 stands for the rotor; per-blade values are available from `Rotor::blade_flap`.
    let f = rotor.blade_flap(s, 0);
    let (a0, a1, b1) = f.map_or((0.0, 0.0, 0.0), |f| (f.a0_rad(), f.a1_rad(), f.b1_rad()));
    telemetry.extend_from_slice(&[
        s.thrust_n,
        s.h_force_n,
        s.y_force_n,
        s.torque_nm,
        s.power_w,
        s.hub_roll_moment_nm,
        s.hub_pitch_moment_nm,
        a0.to_degrees(),
        a1.to_degrees(),
        b1.to_degrees(),
        s.inflow_ratio,
        s.advance_ratio,
        s.induced_velocity_m_s,
        s.disc_angle_of_attack_rad.to_degrees(),
        s.thrust_coefficient,
        s.inflow.lambda_sin,
        s.inflow.lambda_cos,
        s.iterations as f64,
        if s.converged { 1.0 } else { 0.0 },
        collective_75_rad(rotor, collective_rad).to_degrees(),
        applied.force_n.x,
        applied.force_n.y,
        applied.force_n.z,
        applied.moment_nm.x,
        applied.moment_nm.y,
        applied.moment_nm.z,
    ]);
}

/// A lifting rotor controlled by θ₀, B₁, A₁ (`BladePitch::collective_rad`, `lon_cyclic_rad`,
/// `lat_cyclic_rad`). Main rotor of a single-rotor helicopter, or either rotor of a tandem.
#[derive(Debug, Clone)]
pub struct MainRotor {
    name: String,
    rotor: Rotor,
    /// Pitt-Peters inflow states integrated by the executive instead of momentum inflow.
    dynamic_inflow: bool,
    /// RTVIB's hover momentum inflow at every speed instead of Glauert's (comparison only).
    hover_momentum: bool,
}

/// Names of the Pitt-Peters states of a [`MainRotor`] with dynamic inflow (ratios of ΩR,
/// positive down; [`InflowDistribution`]).
pub const PITT_PETERS_STATES: [&str; 3] =
    ["inflow_lambda0", "inflow_lambda_sin", "inflow_lambda_cos"];

impl MainRotor {
    pub fn new(name: impl Into<String>, data: RotorData) -> Result<Self, KeyError> {
        Ok(Self {
            name: name.into(),
            rotor: Rotor::new(data)?,
            dynamic_inflow: false,
            hover_momentum: false,
        })
    }

    /// The same rotor with RTVIB's hover momentum inflow, v_i = √(T/(2ρπR²)) at every speed
    /// ([`InflowInput::HoverMomentum`]), for comparisons with RTVIB.
    pub fn with_hover_momentum_inflow(mut self, on: bool) -> Self {
        self.hover_momentum = on;
        self
    }

    fn momentum_inflow(&self) -> InflowInput {
        if self.hover_momentum {
            InflowInput::HoverMomentum
        } else {
            InflowInput::Momentum
        }
    }

    /// The same rotor with Pitt-Peters dynamic inflow: three states (see
    /// [`PITT_PETERS_STATES`]) that the executive integrates and trim solves for.
    pub fn with_dynamic_inflow(mut self, on: bool) -> Self {
        self.dynamic_inflow = on;
        self
    }

    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }

    /// The same component (name, inflow model) on other rotor data: a damaged blade, more
    /// flap harmonics.
    pub fn with_data(&self, data: RotorData) -> Result<Self, KeyError> {
        Ok(Self {
            name: self.name.clone(),
            rotor: Rotor::new(data)?,
            dynamic_inflow: self.dynamic_inflow,
            hover_momentum: self.hover_momentum,
        })
    }

    /// The solution for this input: with the input's inflow states when it carries them,
    /// with momentum inflow otherwise (what [`Component::loads`] flies with).
    pub fn solution(&self, input: &ComponentInput) -> RotorSolution {
        self.solve_for(input)
    }

    fn solve_for(&self, input: &ComponentInput) -> RotorSolution {
        match input.states {
            [lambda0, lambda_sin, lambda_cos] if self.dynamic_inflow => self.evaluate_with_inflow(
                input,
                InflowDistribution {
                    lambda0: *lambda0,
                    lambda_sin: *lambda_sin,
                    lambda_cos: *lambda_cos,
                },
            ),
            _ => self.evaluate(input),
        }
    }

    /// Controls as this rotor sees them.
    pub fn controls(input: &ComponentInput) -> RotorControls {
        RotorControls {
            collective_rad: input.controls.collective_rad,
            lon_cyclic_rad: input.controls.lon_cyclic_rad,
            lat_cyclic_rad: input.controls.lat_cyclic_rad,
        }
    }

    /// Full solution with momentum inflow for this input (Glauert's, or RTVIB's hover form if
    /// the rotor was built with it).
    pub fn evaluate(&self, input: &ComponentInput) -> RotorSolution {
        self.rotor.solve(
            &self.rotor.hub_motion(input),
            &Self::controls(input),
            self.momentum_inflow(),
        )
    }

    /// Solution with a given inflow distribution (Pitt-Peters states integrated by the
    /// executive, see [`super::inflow::pitt_peters_derivative`]).
    pub fn evaluate_with_inflow(
        &self,
        input: &ComponentInput,
        inflow: InflowDistribution,
    ) -> RotorSolution {
        self.rotor.solve(
            &self.rotor.hub_motion(input),
            &Self::controls(input),
            InflowInput::Prescribed(inflow),
        )
    }

    /// The wake for the same input, for the downstream components (handbook §7.6).
    pub fn wake(&self, input: &ComponentInput) -> RotorWake {
        wake_of(&self.evaluate(input))
    }
}

/// The [`RotorWake`] of a solution.
pub fn wake_of(s: &RotorSolution) -> RotorWake {
    RotorWake {
        inflow_ratio: s.inflow_ratio,
        advance_ratio: s.advance_ratio,
        disc_angle_of_attack_rad: s.disc_angle_of_attack_rad,
        induced_velocity_m_s: s.induced_velocity_m_s,
        tip_speed_m_s: s.tip_speed_m_s,
    }
}

impl Component for MainRotor {
    fn name(&self) -> &str {
        &self.name
    }
    fn telemetry_fields(&self) -> Vec<String> {
        telemetry_fields(&self.rotor)
    }
    fn outline(&self) -> Option<Outline> {
        Some(Outline::Rotor(outline(&self.rotor)))
    }
    fn loads(&self, input: &ComponentInput, telemetry: &mut Vec<f64>) -> Wrench {
        self.loads_and_wake(input, telemetry).0
    }
    fn role(&self) -> ComponentRole {
        ComponentRole::MainRotor
    }
    fn state_count(&self) -> usize {
        if self.dynamic_inflow {
            PITT_PETERS_STATES.len()
        } else {
            0
        }
    }
    fn state_names(&self) -> Vec<String> {
        if self.dynamic_inflow {
            PITT_PETERS_STATES.iter().map(|s| s.to_string()).collect()
        } else {
            Vec::new()
        }
    }
    /// The momentum-theory inflow of the same input: uniform, no gradients.
    fn initial_states(&self, input: &ComponentInput, states: &mut [f64]) {
        if self.dynamic_inflow {
            let s = self.evaluate(input);
            states.copy_from_slice(&[s.inflow.lambda0, s.inflow.lambda_sin, s.inflow.lambda_cos]);
        }
    }
    fn state_derivative(&self, input: &ComponentInput, derivative: &mut [f64]) {
        if let [lambda0, lambda_sin, lambda_cos] = input.states {
            let state = InflowDistribution {
                lambda0: *lambda0,
                lambda_sin: *lambda_sin,
                lambda_cos: *lambda_cos,
            };
            let s = self.evaluate_with_inflow(input, state);
            let d = super::inflow::pitt_peters_derivative(
                state,
                s.forcing,
                s.advance_ratio,
                s.climb_inflow_ratio,
                self.rotor.data().rotor_speed_rad_s,
            );
            derivative.copy_from_slice(&[d.lambda0, d.lambda_sin, d.lambda_cos]);
        }
    }
    fn loads_and_wake(
        &self,
        input: &ComponentInput,
        telemetry: &mut Vec<f64>,
    ) -> (Wrench, Option<RotorWake>) {
        let s = self.solve_for(input);
        push_telemetry(
            &self.rotor,
            &s,
            &s.hub,
            input.controls.collective_rad,
            telemetry,
        );
        let psi0 = blade0_azimuth_rad(&self.rotor, input.time_s);
        push_blade_telemetry(&self.rotor, &s, psi0, telemetry);
        (self.rotor.wrench_at_cg(&s), Some(wake_of(&s)))
    }
    /// The instantaneous hub load with blade 1 at `rotor_azimuth_rad`; the telemetry (blades
    /// drawn at that azimuth) and the wake are those of [`Component::loads_and_wake`].
    fn loads_at_azimuth(
        &self,
        input: &ComponentInput,
        rotor_azimuth_rad: f64,
        telemetry: &mut Vec<f64>,
    ) -> (Wrench, Option<RotorWake>) {
        let s = self.solve_for(input);
        let hub = self.rotor.hub_load_at(&s, rotor_azimuth_rad);
        push_telemetry(
            &self.rotor,
            &s,
            &hub,
            input.controls.collective_rad,
            telemetry,
        );
        push_blade_telemetry(&self.rotor, &s, rotor_azimuth_rad, telemetry);
        (self.rotor.hub_wrench_at_cg(&hub), Some(wake_of(&s)))
    }
    fn as_main_rotor(&self) -> Option<&MainRotor> {
        Some(self)
    }
}

/// An anti-torque rotor controlled by collective only (`BladePitch::tail_collective_rad`,
/// like θ₀ at the shaft axis). Its data's orientation is normally [`super::Orientation::Tail`].
/// The main-rotor wake's effect on it is not modelled.
#[derive(Debug, Clone)]
pub struct TailRotor {
    name: String,
    rotor: Rotor,
    /// Its exposure to the main rotor's wake (handbook §7.6, K_FTR): the wake's downwash
    /// K λ_i ΩR is added to the air at the hub. None by default.
    downwash: Downwash,
}

impl TailRotor {
    pub fn new(name: impl Into<String>, data: RotorData) -> Result<Self, KeyError> {
        Ok(Self {
            name: name.into(),
            rotor: Rotor::new(data)?,
            downwash: Downwash::none(),
        })
    }

    /// The same tail rotor in the main rotor's wake with interference factor `downwash`.
    pub fn with_downwash(mut self, downwash: Downwash) -> Self {
        self.downwash = downwash;
        self
    }
    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }
    /// The solution for this input, with the main rotor's downwash (when the input carries a
    /// wake) added to the wind at the hub, as for the airframe's surfaces.
    pub fn evaluate(&self, input: &ComponentInput) -> RotorSolution {
        let downwash_body = self.downwash.velocity_body_m_s(input.rotor_wake.as_ref());
        let input = ComponentInput {
            wind_ned_m_s: input.wind_ned_m_s
                + input.state.attitude.transform_vector(&downwash_body),
            ..*input
        };
        let input = &input;
        let controls = RotorControls {
            collective_rad: input.controls.tail_collective_rad,
            ..Default::default()
        };
        self.rotor.solve(
            &self.rotor.hub_motion(input),
            &controls,
            InflowInput::Momentum,
        )
    }
}

impl Component for TailRotor {
    fn name(&self) -> &str {
        &self.name
    }
    fn telemetry_fields(&self) -> Vec<String> {
        telemetry_fields(&self.rotor)
    }
    fn outline(&self) -> Option<Outline> {
        Some(Outline::Rotor(outline(&self.rotor)))
    }
    fn loads(&self, input: &ComponentInput, telemetry: &mut Vec<f64>) -> Wrench {
        let s = self.evaluate(input);
        push_telemetry(
            &self.rotor,
            &s,
            &s.hub,
            input.controls.tail_collective_rad,
            telemetry,
        );
        let psi0 = blade0_azimuth_rad(&self.rotor, input.time_s);
        push_blade_telemetry(&self.rotor, &s, psi0, telemetry);
        self.rotor.wrench_at_cg(&s)
    }
    fn role(&self) -> ComponentRole {
        ComponentRole::TailRotor
    }
}

/// Per-blade telemetry fields, after [`ROTOR_TELEMETRY`]: the azimuth ψ₀ of blade 0, then for
/// each blade b (0-based, as in the rotor's `blades[b]`) its flap angle at its own azimuth
/// ψ₀ + 2πb/N (all solved harmonics), its first-harmonic flapping a₀, a₁, b₁, and its tip
/// radius (shorter than its neighbours' for a damaged blade).
pub fn blade_telemetry_fields(blade_count: usize) -> Vec<String> {
    let mut names = vec!["azimuth_deg".to_string()];
    for b in 0..blade_count {
        for field in ["flap_deg", "a0_deg", "a1_deg", "b1_deg", "radius_m"] {
            names.push(format!("blade{b}_{field}"));
        }
    }
    names
}

fn telemetry_fields(rotor: &Rotor) -> Vec<String> {
    let mut names: Vec<String> = ROTOR_TELEMETRY.iter().map(|s| s.to_string()).collect();
    names.extend(blade_telemetry_fields(rotor.data().blade_count));
    names
}

/// Azimuth of blade 0 at `time_s`: ψ₀ = Ω t (the governed rotor starts at ψ₀ = 0), in
/// [0, 2π), rad.
pub fn blade0_azimuth_rad(rotor: &Rotor, time_s: f64) -> f64 {
    (rotor.data().rotor_speed_rad_s * time_s).rem_euclid(TAU)
}

/// Blade 0 at azimuth `psi0_rad`, the others following it at 2π/N.
fn push_blade_telemetry(rotor: &Rotor, s: &RotorSolution, psi0_rad: f64, telemetry: &mut Vec<f64>) {
    let data = rotor.data();
    let psi0 = psi0_rad.rem_euclid(TAU);
    telemetry.push(psi0.to_degrees());
    let n = data.blade_count;
    for (b, blade) in data.blades.iter().enumerate() {
        let (flap, a0, a1, b1) = rotor.blade_flap(s, b).map_or((0.0, 0.0, 0.0, 0.0), |f| {
            let psi = psi0 + TAU * b as f64 / n as f64;
            (f.angle_at(psi).0, f.a0_rad(), f.a1_rad(), f.b1_rad())
        });
        telemetry.extend_from_slice(&[
            flap.to_degrees(),
            a0.to_degrees(),
            a1.to_degrees(),
            b1.to_degrees(),
            blade.tip_radius_m,
        ]);
    }
}

/// The rotor as the 3D scene draws it. A blade `differs` when its data are not those of the
/// rotor's usual blade: the one most blades share; on a tie, the longest of the tied (a
/// shortened blade is never the usual one), then the first.
fn outline(rotor: &Rotor) -> RotorOutline {
    let data = rotor.data();
    let blades = &data.blades;
    let count = |b: &super::blade::Blade| blades.iter().filter(|o| *o == b).count();
    let usual = blades.iter().enumerate().max_by(|(i, a), (j, b)| {
        count(a)
            .cmp(&count(b))
            .then(a.tip_radius_m.total_cmp(&b.tip_radius_m))
            .then(j.cmp(i))
    });
    RotorOutline {
        hub_body_m: data.hub_position_body_m,
        body_to_hub: rotor.body_to_rotor(),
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
    }
}
