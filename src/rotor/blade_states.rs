//! Dynamic flapping: each blade's flap angle and rate are states integrated in time at the
//! blade's own azimuth, instead of the periodic response the harmonic balance solves for.
//!
//! The flap equation is the one [`super::Rotor::solve`] balances in harmonics (its module
//! doc: a rigid blade hinged at e with spring K_β and damper C_β on a hub turning at
//! (p, q, r); Lagrange, the centre-hinged equation of Padfield 2007 §3.2.1 and Johnson 1980
//! ch. 5 extended to the offset hinge, first order in the hub rates), read here as an ODE:
//!
//! I_β β̈ = M_aero(ψ, β, β̇) − C_β β̇ − (Ω² − 2Ωr)(e S_β sin β + I_β sin β cos β)
//!          − K_β(β − β_p) + 2Ω(I_β + e S_β)(p cos ψ − q sin ψ)
//!
//! (the small-angle section model takes the centrifugal term as (Ω² − 2Ωr)(e S_β + I_β)β, as
//! the harmonic balance does). M_aero is the blade-element flap moment of the same stations
//! and section model at the blade's instantaneous azimuth ψ_b = Ω t + 2πb/N, flap angle and
//! flap rate: no harmonic truncation. The root loads on the hub are the harmonic balance's
//! ([`super::element`]'s `hub_load`) with the instantaneous β, β̇ and the β̈ of the equation.
//!
//! Inflow: Pitt-Peters states as given (the forcing is the instantaneous C_T and lift moments
//! of all blades), or uniform momentum inflow solved at every evaluation by Newton's method on
//! Glauert's equation with the instantaneous thrust of all blades (its derivative from the
//! section model's ∂F_n/∂U_P), so that an evaluation depends on its inputs only.
//!
//! State layout: [`FLAP_STATES_PER_BLADE`] values per blade, blade 0 first: β (rad, up
//! positive from the hub plane) and β̇ (rad/s). A lag degree of freedom would add its angle
//! and rate after them. Blades elastic in torsion are not offered dynamic flapping (the
//! elastic pitch would need its own states or an inner iteration).
//!
//! Integration (the executive's, [`crate::sim`]): classical RK4 on all component states,
//! sub-stepped so that no step turns the rotor by more than [`Flapping::Dynamic`]'s azimuth
//! step. Why RK4: the flap mode is an oscillator at ν_β Ω (ν_β ≈ 1.0-1.15) with damping
//! ratio γ/16 ≈ 0.5, forced at up to N/rev; RK4's stability region reaches |λh| ≈ 2.8 on the
//! imaginary axis and its error per step is O((Ωh)⁵), so at the default 5° step
//! (Ωh = 0.087, 72 steps a revolution, 18 per 4/rev period) the phase and amplitude errors
//! of the flap mode are below 1e-6 per revolution. A semi-implicit (symplectic) Euler step
//! is first order and shifts the mode's damping by O(Ωh), of the order of the aerodynamic
//! damping difference the closed forms check.

use super::data::{MAX_DISTINCT_BLADES, SectionModel};
use super::element::{Conditions, Flap, LANES, SpanSums, Winds, hub_load, integrate_span};
use super::inflow::{momentum_residual, momentum_residual_slope};
use super::solution::{BladeFlap, HubLoad, RotorSolution};
use super::solver::{Flow, HubMotion, InflowInput, Rotor, RotorControls, RotorSums};
use std::f64::consts::{FRAC_PI_2, TAU};

/// States per blade: flap angle β (rad) and flap rate β̇ (rad/s).
pub const FLAP_STATES_PER_BLADE: usize = 2;

/// Default azimuth step limit of the blade-state integration, deg (module doc).
pub const DEFAULT_AZIMUTH_STEP_DEG: f64 = 5.0;

/// A blade flapped beyond this, rad, has left any rigid-blade model: the run diverged.
pub const DIVERGED_FLAP_RAD: f64 = FRAC_PI_2;

/// How a rotor's flapping is found.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Flapping {
    /// The periodic response at every evaluation, by harmonic balance ([`Rotor::solve`]).
    #[default]
    QuasiStatic,
    /// Each blade's flap angle and rate integrated in time (module doc), in steps of at most
    /// `azimuth_step_rad` of rotor azimuth.
    Dynamic { azimuth_step_rad: f64 },
}

/// Largest momentum inflow-ratio correction in one Newton step, and the iteration's limit.
const MAX_INFLOW_STEP: f64 = 0.05;
const MAX_INFLOW_ITERATIONS: usize = 30;
/// Where the momentum iteration starts (a typical hover λ_i; the iteration converges from it
/// in 3-5 steps on the shipped rotors from hover to 160 kt).
const INFLOW_START: f64 = 0.05;

/// What a pass computes besides the thrust and lift moments.
enum Loads<'r> {
    No,
    /// The flap equation and the root loads, and the states' rates into the slice if given.
    With(Option<&'r mut [f64]>),
}

/// One pass over all blades at their instantaneous states.
#[derive(Debug, Clone, Copy, Default)]
struct Pass {
    thrust_n: f64,
    /// ∂T/∂v₀, N per m/s.
    d_thrust_d_v: f64,
    lift_moment_sin_nm: f64,
    lift_moment_cos_nm: f64,
    /// Root loads summed, computational frame.
    hub: HubLoad,
}

impl Rotor {
    /// Number of blade states of this rotor with dynamic flapping.
    pub fn blade_state_count(&self) -> usize {
        FLAP_STATES_PER_BLADE * self.data().blade_count
    }

    /// The blade states on the periodic orbit of `solution` (a harmonic-balance solution of
    /// this rotor) with blade 0 at `blade0_azimuth_rad`: each blade's β and β̇ = Ω dβ/dψ at
    /// its own azimuth.
    pub fn blade_states_on_orbit(
        &self,
        solution: &RotorSolution,
        blade0_azimuth_rad: f64,
        states: &mut [f64],
    ) {
        let n = self.data().blade_count;
        let omega = self.data().rotor_speed_rad_s;
        for b in 0..n {
            let flap = self.blade_flap(solution, b).unwrap_or(BladeFlap::zero(1));
            let (beta, dbeta, _) = flap.angle_at(blade0_azimuth_rad + TAU * b as f64 / n as f64);
            states[FLAP_STATES_PER_BLADE * b] = beta;
            states[FLAP_STATES_PER_BLADE * b + 1] = omega * dbeta;
        }
    }

    /// The first blade whose state in `states` is not finite or flaps beyond ±90°, with its
    /// flap angle, rad.
    pub fn diverged_blade(&self, states: &[f64]) -> Option<(usize, f64)> {
        states
            .chunks(FLAP_STATES_PER_BLADE)
            .enumerate()
            .find(|(_, s)| !s.iter().all(|x| x.is_finite()) || s[0].abs() > DIVERGED_FLAP_RAD)
            .map(|(b, s)| (b, s[0]))
    }

    /// The rotor at one instant with its blades in `states` (layout in the module doc) and
    /// blade 0 at azimuth `blade0_azimuth_rad`: the instantaneous hub load (as
    /// [`RotorSolution::hub`], with the thrust, torque and Pitt-Peters forcing it implies),
    /// and, in `rates` when given, the states' time derivatives (β̇, β̈ per blade). The
    /// solution's flapping is the multiblade (Coleman) coning and first-harmonic tilt of the
    /// blades, β₀ = Σβ_b/N, β_1c = (2/N)Σβ_b cos ψ_b, β_1s = (2/N)Σβ_b sin ψ_b (tilt zero with
    /// two blades, which have no cyclic coordinates). Pure and allocation-free.
    pub fn evaluate_blade_states(
        &self,
        motion: &HubMotion,
        controls: &RotorControls,
        inflow: InflowInput,
        blade0_azimuth_rad: f64,
        states: &[f64],
        rates: Option<&mut [f64]>,
    ) -> RotorSolution {
        let flow = self.flow_of(motion, controls, inflow);
        let mut cond = flow.cond;
        let tip_speed = flow.tip_speed_m_s;
        let (mut iterations, mut converged) = (0, true);
        let lambda_i = match flow.inflow {
            InflowInput::Prescribed(d) => d.lambda0,
            InflowInput::Momentum | InflowInput::HoverMomentum => {
                let mut lambda_i = INFLOW_START;
                converged = false;
                while iterations < MAX_INFLOW_ITERATIONS {
                    iterations += 1;
                    let (v, ground) = self.induced_velocity_of(&flow, lambda_i);
                    cond.inflow_m_s = v;
                    let p = self.pass::<true>(&cond, blade0_azimuth_rad, states, Loads::No);
                    let ct = p.thrust_n / flow.thrust_scale_n;
                    let dct = p.d_thrust_d_v * ground * tip_speed / flow.thrust_scale_n;
                    let (mu, climb) = (flow.mu_momentum, flow.climb_momentum);
                    let r = momentum_residual(lambda_i, mu, climb, ct);
                    let slope = momentum_residual_slope(lambda_i, mu, climb) - dct;
                    let step = (r / slope).clamp(-MAX_INFLOW_STEP, MAX_INFLOW_STEP);
                    lambda_i -= step;
                    if step.abs() < self.data().solver.tolerance {
                        converged = true;
                        break;
                    }
                }
                lambda_i
            }
        };
        cond.inflow_m_s = self.induced_velocity_of(&flow, lambda_i).0;
        let p = self.pass::<false>(&cond, blade0_azimuth_rad, states, Loads::With(rates));
        self.instantaneous_solution(&flow, &cond, &p, states, blade0_azimuth_rad, lambda_i)
            .with_cost(iterations, converged)
    }

    /// One pass over every blade at its state: the span integrals [`LANES`] blades at a time
    /// (blades of one kind together), the thrust and lift moments, and with [`Loads::With`]
    /// the flap equation's β̈ and the root loads.
    fn pass<const DERIVATIVES: bool>(
        &self,
        cond: &Conditions,
        blade0_azimuth_rad: f64,
        states: &[f64],
        mut loads: Loads,
    ) -> Pass {
        let n = self.data().blade_count;
        let (_, distinct) = self.distinct_index(0);
        let mut out = Pass::default();
        let mut lanes = [0usize; LANES];
        for u in 0..distinct {
            let mut count = 0;
            for b in (0..n).filter(|&b| self.distinct_index(b).0 == u) {
                lanes[count] = b;
                count += 1;
                if count == LANES {
                    self.lanes::<DERIVATIVES>(
                        cond,
                        blade0_azimuth_rad,
                        states,
                        &lanes,
                        &mut loads,
                        &mut out,
                    );
                    count = 0;
                }
            }
            if count > 0 {
                self.lanes::<DERIVATIVES>(
                    cond,
                    blade0_azimuth_rad,
                    states,
                    &lanes[..count],
                    &mut loads,
                    &mut out,
                );
            }
        }
        out
    }

    /// [`Rotor::pass`] for `blades`, all of one kind (at most [`LANES`]).
    fn lanes<const DERIVATIVES: bool>(
        &self,
        cond: &Conditions,
        blade0_azimuth_rad: f64,
        states: &[f64],
        blades: &[usize],
        loads: &mut Loads,
        out: &mut Pass,
    ) {
        let n = self.data().blade_count as f64;
        let omega = cond.rotor_speed_rad_s;
        let (blade, stations, correction) = self.blade_element_parts(blades[0]);
        let mut flaps = [Flap::default(); LANES];
        let mut trig = [(0.0, 0.0); LANES];
        let mut winds = Winds::default();
        for (l, &b) in blades.iter().enumerate() {
            let psi = blade0_azimuth_rad + TAU * b as f64 / n;
            let (s, c) = psi.sin_cos();
            trig[l] = (s, c);
            let (beta, rate) = blade_state(states, b);
            flaps[l] = Flap::new(cond.model, beta, rate / omega, 0.0, 0.0);
            winds.set(l, blade, cond, c, s, &flaps[l]);
        }
        winds.fill_from_first(blades.len());
        let mut span = SpanSums::default();
        integrate_span::<DERIVATIVES>(blade, stations, cond, &winds, &mut span);
        let w = cond.omega_rad_s;
        let (i_b, e_s) = (
            blade.flap_inertia_kg_m2,
            blade.hinge_offset_m * blade.flap_first_moment_kg_m,
        );
        let omega_eff_sq = omega * omega - 2.0 * omega * w.z;
        for (l, &b) in blades.iter().enumerate() {
            let (s, c) = trig[l];
            let sums = span.point(l, &winds, blade, cond);
            out.thrust_n += sums.thrust_n;
            out.d_thrust_d_v += sums.d_thrust[2];
            out.lift_moment_sin_nm += sums.lift_moment_nm * s;
            out.lift_moment_cos_nm += sums.lift_moment_nm * c;
            let Loads::With(rates) = loads else {
                continue;
            };
            let f = &flaps[l];
            let (beta, rate) = blade_state(states, b);
            let centrifugal = match cond.model {
                SectionModel::Exact => omega_eff_sq * f.sin_beta * (e_s + i_b * f.cos_beta),
                SectionModel::SmallAngle => omega_eff_sq * (e_s + i_b) * beta,
            };
            let gyroscopic = 2.0 * omega * (i_b + e_s) * (w.x * c - w.y * s);
            let accel = (sums.flap_moment_nm
                - blade.flap_damping_nm_s_per_rad * rate
                - centrifugal
                - blade.flap_spring_nm_per_rad * (beta - blade.precone_rad)
                + gyroscopic)
                / i_b;
            if let Some(rates) = rates.as_deref_mut() {
                rates[FLAP_STATES_PER_BLADE * b] = rate;
                rates[FLAP_STATES_PER_BLADE * b + 1] = accel;
            }
            let flap = Flap::new(cond.model, beta, rate / omega, accel / (omega * omega), 0.0);
            let (force_n, moment_nm) = hub_load(blade, cond, c, s, &flap, &sums, correction);
            out.hub += HubLoad { force_n, moment_nm };
        }
    }

    /// The solution an instantaneous pass gives (the fields of [`RotorSolution`] as the
    /// harmonic balance fills them, from the instantaneous loads).
    fn instantaneous_solution(
        &self,
        flow: &Flow,
        cond: &Conditions,
        p: &Pass,
        states: &[f64],
        blade0_azimuth_rad: f64,
        lambda_i: f64,
    ) -> RotorSolution {
        let sums = RotorSums {
            thrust_n: p.thrust_n,
            lift_moment_sin_nm: p.lift_moment_sin_nm,
            lift_moment_cos_nm: p.lift_moment_cos_nm,
            hub: p.hub,
        };
        let multiblade = self.multiblade_flap(states, blade0_azimuth_rad);
        self.solution_of(
            flow,
            cond,
            &sums,
            [multiblade; MAX_DISTINCT_BLADES],
            lambda_i,
        )
    }

    /// The multiblade coordinates of the blades (doc of [`Rotor::evaluate_blade_states`]).
    fn multiblade_flap(&self, states: &[f64], blade0_azimuth_rad: f64) -> BladeFlap {
        let n = self.data().blade_count;
        let mut flap = BladeFlap::zero(1);
        for b in 0..n {
            let (beta, _) = blade_state(states, b);
            let (s, c) = (blade0_azimuth_rad + TAU * b as f64 / n as f64).sin_cos();
            flap.coefficients[0] += beta / n as f64;
            if n > 2 {
                flap.coefficients[1] += 2.0 * beta * c / n as f64;
                flap.coefficients[2] += 2.0 * beta * s / n as f64;
            }
        }
        flap
    }
}

impl RotorSolution {
    /// The solution with the momentum iteration's cost: `iterations` passes with
    /// derivatives (plus the final one), converged or not.
    fn with_cost(mut self, iterations: usize, converged: bool) -> Self {
        self.iterations = iterations;
        self.sweeps = iterations + 1;
        self.jacobian_sweeps = iterations;
        self.converged = converged;
        self
    }
}

/// Blade `b`'s (β, β̇).
fn blade_state(states: &[f64], b: usize) -> (f64, f64) {
    (
        states[FLAP_STATES_PER_BLADE * b],
        states[FLAP_STATES_PER_BLADE * b + 1],
    )
}
