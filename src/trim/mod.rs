//! Trim: the controls and attitude at which the full nonlinear model is in steady flight.
//!
//! Newton's method with a central-difference Jacobian and a backtracking line search
//! (Dennis & Schnabel, *Numerical Methods for Unconstrained Optimization and Nonlinear
//! Equations*, 1983, §6.3) on six unknowns, collective θ₀, cyclics B₁ and A₁, pedal θ₀TR,
//! pitch θ and roll φ, and six residuals, the body accelerations u̇, v̇, ẇ, ṗ, q̇, ṙ of
//! [`crate::dynamics::derivative`]. The flight condition fixes airspeed, altitude,
//! temperature, climb rate, sideslip and turn rate; the heading is taken as north.
//!
//! This replaces the handbook's hand iteration (TR 67-63 §5.1.2 steps (a)-(r)) with a
//! solution of the complete equations, so every component's coupling is included.

mod report;
pub use report::TrimReport;

use crate::aircraft::Model;
use crate::atmosphere::{AirState, TemperatureSpec, isa};
use crate::component::{BladePitch, ComponentInput};
use crate::dynamics::{RigidBodyState, derivative};
use crate::inputs::ActuatorLimits;
use nalgebra::{DMatrix, DVector, Vector3, Vector6};
use std::fmt;

/// A steady flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimCondition {
    /// True airspeed (no wind), m/s.
    pub airspeed_m_s: f64,
    pub pressure_altitude_m: f64,
    pub temperature: TemperatureSpec,
    /// Rate of climb, m/s (positive up).
    pub climb_rate_m_s: f64,
    /// Sideslip β, positive with the relative wind from the right (v > 0), rad.
    pub sideslip_rad: f64,
    /// Turn rate ψ̇, positive to the right, rad/s.
    pub turn_rate_rad_s: f64,
}

impl TrimCondition {
    /// Straight and level flight at `airspeed_m_s`, ISA.
    pub fn level(airspeed_m_s: f64, pressure_altitude_m: f64) -> Self {
        Self {
            airspeed_m_s,
            pressure_altitude_m,
            temperature: TemperatureSpec::Standard,
            climb_rate_m_s: 0.0,
            sideslip_rad: 0.0,
            turn_rate_rad_s: 0.0,
        }
    }
}

/// A converged trim.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimPoint {
    pub condition: TrimCondition,
    pub controls: BladePitch,
    /// The trimmed flight state (heading north, at the condition's altitude).
    pub state: RigidBodyState,
    pub air: AirState,
    /// Fuselage angle of attack, atan2(w, u), rad.
    pub alpha_rad: f64,
    /// Residual body accelerations (u̇, v̇, ẇ in m/s², ṗ, q̇, ṙ in rad/s²).
    pub accelerations: [f64; 6],
    /// The component states (dynamic inflow) at equilibrium, in model order; empty when the
    /// model has none.
    pub component_states: Vec<f64>,
    pub iterations: usize,
}

/// Why there is no trim.
#[derive(Debug, Clone, PartialEq)]
pub enum TrimError {
    /// The condition itself is impossible (climb faster than the airspeed, ...).
    InvalidCondition(String),
    /// The atmosphere model rejects the altitude or temperature.
    Atmosphere(String),
    /// Newton's method ended against a control stop: no trim within the control limits.
    Saturated {
        control: &'static str,
        value_deg: f64,
        limit_deg: f64,
        residual_g: f64,
    },
    /// No convergence (and no control at a stop).
    NotConverged { iterations: usize, residual_g: f64 },
    /// An unknown of the trim moves none of the accelerations: the aircraft has nothing it
    /// acts on (no rotor for a control).
    NoEffect { unknown: &'static str },
}

impl fmt::Display for TrimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrimError::InvalidCondition(m) => write!(f, "impossible trim condition: {m}"),
            TrimError::Atmosphere(m) => {
                write!(f, "trim condition outside the atmosphere model: {m}")
            }
            TrimError::Saturated {
                control,
                value_deg,
                limit_deg,
                residual_g,
            } => write!(
                f,
                "no trim within the control limits: {control} saturated at {value_deg:.2} deg (limit {limit_deg:.2} deg), residual acceleration {residual_g:.3e} g"
            ),
            TrimError::NoEffect { unknown } => write!(
                f,
                "the trim's `{unknown}` moves none of the accelerations: the aircraft has no \
                 component it acts on (the controls act through rotors)"
            ),
            TrimError::NotConverged {
                iterations,
                residual_g,
            } => {
                write!(
                    f,
                    "trim did not converge in {iterations} iterations (residual {residual_g:.3e} g)"
                )
            }
        }
    }
}

impl std::error::Error for TrimError {}

/// Convergence: every body acceleration below 1e-6 g; angular accelerations are compared as
/// the linear acceleration they give at 1 m (rad/s² × 1 m), so the same 1e-6 g applies.
pub const TOLERANCE_G: f64 = 1e-6;
const MAX_ITERATIONS: usize = 60;
/// Central-difference step: 1e-6 rad balances truncation (∝ h²) against the model's
/// round-off and its internal iteration tolerances (∝ 1/h).
const JACOBIAN_STEP_RAD: f64 = 1e-6;
/// Attitudes beyond ±80° are not trims a helicopter flies; the bound keeps Newton from them.
const ATTITUDE_LIMIT_RAD: f64 = 80.0 * std::f64::consts::PI / 180.0;
const UNKNOWNS: [&str; 6] = [
    "collective",
    "lon_cyclic",
    "lat_cyclic",
    "pedal",
    "pitch",
    "roll",
];

/// Body velocity and rates of the condition at pitch θ and roll φ (heading north).
///
/// The climb constraint −(R v)_z = V sin γ with v = V (cos α cos β, sin β, sin α cos β) is
/// A cos α + B sin α = C with A = sin θ cos β, B = −cos θ cos φ cos β,
/// C = sin γ + cos θ sin φ sin β (Stevens & Lewis, *Aircraft Control and Simulation*, 3rd
/// ed., §3.6, rate-of-climb constraint, solved here for α instead of θ); of its two roots the
/// one nearer θ − γ is flown. The turn gives body rates ψ̇ (−sin θ, sin φ cos θ, cos φ cos θ)
/// (Euler kinematics with θ̇ = φ̇ = 0).
pub fn flight_state(
    condition: &TrimCondition,
    pitch_rad: f64,
    roll_rad: f64,
) -> Result<RigidBodyState, TrimError> {
    let v = condition.airspeed_m_s;
    let beta = condition.sideslip_rad;
    let (st, ct) = pitch_rad.sin_cos();
    let (sp, cp) = roll_rad.sin_cos();
    let velocity_body_m_s = if v == 0.0 {
        if condition.climb_rate_m_s != 0.0 {
            return Err(TrimError::InvalidCondition(
                "a climb rate needs an airspeed at least as large".into(),
            ));
        }
        Vector3::zeros()
    } else {
        let sin_gamma = condition.climb_rate_m_s / v;
        if sin_gamma.abs() > 1.0 {
            return Err(TrimError::InvalidCondition(format!(
                "climb rate {:.2} m/s exceeds the airspeed {v:.2} m/s",
                condition.climb_rate_m_s
            )));
        }
        let a = st * beta.cos();
        let b = -ct * cp * beta.cos();
        let c = sin_gamma + ct * sp * beta.sin();
        let r = a.hypot(b);
        if r < c.abs() {
            return Err(TrimError::InvalidCondition(
                "no angle of attack meets the climb rate at this attitude".into(),
            ));
        }
        let delta = b.atan2(a);
        let spread = (c / r).acos();
        let gamma = sin_gamma.asin();
        let wrap = |x: f64| {
            (x + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
        };
        let roots = [wrap(delta + spread), wrap(delta - spread)];
        let target = pitch_rad - gamma;
        let alpha = if (roots[0] - target).abs() <= (roots[1] - target).abs() {
            roots[0]
        } else {
            roots[1]
        };
        Vector3::new(
            alpha.cos() * beta.cos(),
            beta.sin(),
            alpha.sin() * beta.cos(),
        ) * v
    };
    let psi_dot = condition.turn_rate_rad_s;
    Ok(RigidBodyState {
        position_ned_m: Vector3::new(0.0, 0.0, -condition.pressure_altitude_m),
        attitude: crate::dynamics::EulerAngles {
            roll_rad,
            pitch_rad,
            yaw_rad: 0.0,
        }
        .to_quaternion(),
        velocity_body_m_s,
        omega_body_rad_s: Vector3::new(-st, sp * ct, cp * ct) * psi_dot,
    })
}

/// The trim's unknowns (θ₀, B₁, A₁, θ₀TR, θ, φ), rad, in the order [`trim_from`] takes them.
pub fn unknowns(controls: &BladePitch, attitude: crate::dynamics::EulerAngles) -> Vector6<f64> {
    Vector6::new(
        controls.collective_rad,
        controls.lon_cyclic_rad,
        controls.lat_cyclic_rad,
        controls.tail_collective_rad,
        attitude.pitch_rad,
        attitude.roll_rad,
    )
}

impl TrimPoint {
    /// Its controls and attitude as [`unknowns`]: the start of a neighbouring trim.
    pub fn unknowns(&self) -> Vector6<f64> {
        unknowns(&self.controls, self.state.euler())
    }
}

fn controls_of(x: &DVector<f64>) -> BladePitch {
    BladePitch {
        collective_rad: x[0],
        lon_cyclic_rad: x[1],
        lat_cyclic_rad: x[2],
        tail_collective_rad: x[3],
    }
}

/// The residuals at unknowns `x` = (θ₀, B₁, A₁, θ₀TR, θ, φ, component states...): the six body
/// accelerations scaled by g (see [`TOLERANCE_G`]), then the component-state derivatives in
/// 1/s (for Pitt-Peters inflow, 1e-6 /s is a thrust-coefficient imbalance of order 1e-8).
fn residual(
    model: &Model,
    condition: &TrimCondition,
    air: &AirState,
    gravity_m_s2: f64,
    x: &DVector<f64>,
) -> Result<DVector<f64>, TrimError> {
    let state = flight_state(condition, x[4], x[5])?;
    let controls = controls_of(x);
    let input = ComponentInput::still_air(&state, &controls, air, &x.as_slice()[6..]);
    let wrench = model.loads(&input, None);
    let d = derivative(&model.mass, &state, &wrench, gravity_m_s2);
    let (lin, ang) = (d.velocity_dot_body_m_s2, d.omega_dot_body_rad_s2);
    let mut r = DVector::zeros(x.len());
    r.as_mut_slice()[..6]
        .copy_from_slice(&[lin.x, lin.y, lin.z, ang.x, ang.y, ang.z].map(|a| a / gravity_m_s2));
    model.state_derivative(&input, &mut r.as_mut_slice()[6..]);
    Ok(r)
}

fn bounds(limits: &ActuatorLimits, state_count: usize) -> (DVector<f64>, DVector<f64>) {
    let n = 6 + state_count;
    let mut lo = DVector::from_element(n, f64::NEG_INFINITY);
    let mut hi = DVector::from_element(n, f64::INFINITY);
    for (i, channel) in limits.channels.iter().enumerate() {
        lo[i] = channel.min_rad;
        hi[i] = channel.max_rad;
    }
    for i in 4..6 {
        lo[i] = -ATTITUDE_LIMIT_RAD;
        hi[i] = ATTITUDE_LIMIT_RAD;
    }
    (lo, hi)
}

/// Trims `model` at `condition`, starting from a generic guess (8° collective and pedal,
/// level attitude, zero cyclic), clamped to the control limits, with the component states
/// (dynamic inflow) at their quasi-static values for that guess.
pub fn trim(
    model: &Model,
    condition: &TrimCondition,
    gravity_m_s2: f64,
) -> Result<TrimPoint, TrimError> {
    let guess = Vector6::new(8f64.to_radians(), 0.0, 0.0, 8f64.to_radians(), 0.0, 0.0);
    trim_from(model, condition, gravity_m_s2, guess)
}

/// Trims from an explicit starting point (θ₀, B₁, A₁, θ₀TR, θ, φ in rad), e.g. a neighbouring
/// trim in a speed sweep.
pub fn trim_from(
    model: &Model,
    condition: &TrimCondition,
    gravity_m_s2: f64,
    start: Vector6<f64>,
) -> Result<TrimPoint, TrimError> {
    // A rotor with dynamic flapping trims on its periodic orbit: the harmonic balance's.
    let quasi_static = model.with_quasi_static_flapping();
    let model = &*quasi_static;
    let air = isa(condition.pressure_altitude_m, condition.temperature)
        .map_err(|e| TrimError::Atmosphere(e.to_string()))?;
    let n_states = model.state_count();
    let (lo, hi) = bounds(&model.actuator_limits, n_states);
    let clamp = |x: DVector<f64>| x.zip_zip_map(&lo, &hi, |v, l, h| v.clamp(l, h));
    let mut x = DVector::zeros(6 + n_states);
    x.as_mut_slice()[..6].copy_from_slice(start.as_slice());
    x = clamp(x);
    if n_states > 0 {
        let state = flight_state(condition, x[4], x[5])?;
        let controls = controls_of(&x);
        let input = ComponentInput::still_air(&state, &controls, &air, &[]);
        x.as_mut_slice()[6..].copy_from_slice(&model.initial_states(&input));
    }
    let mut r = residual(model, condition, &air, gravity_m_s2, &x)?;
    let mut last_step = DVector::zeros(x.len());
    for iteration in 0..MAX_ITERATIONS {
        if r.amax() < TOLERANCE_G {
            return finish(model, condition, air, gravity_m_s2, x, iteration);
        }
        let mut jacobian = DMatrix::zeros(x.len(), x.len());
        for j in 0..x.len() {
            let mut plus = x.clone();
            let mut minus = x.clone();
            plus[j] += JACOBIAN_STEP_RAD;
            minus[j] -= JACOBIAN_STEP_RAD;
            let column = (residual(model, condition, &air, gravity_m_s2, &plus)?
                - residual(model, condition, &air, gravity_m_s2, &minus)?)
                / (2.0 * JACOBIAN_STEP_RAD);
            jacobian.set_column(j, &column);
        }
        // A control that moves no acceleration at all is missing from the aircraft, not a
        // trim that failed to converge.
        let without_effect = (0..6).find(|&j| jacobian.column(j).iter().all(|d| *d == 0.0));
        let Some(step) = jacobian.lu().solve(&(-&r)) else {
            if let Some(j) = without_effect {
                return Err(TrimError::NoEffect {
                    unknown: UNKNOWNS[j],
                });
            }
            return Err(TrimError::NotConverged {
                iterations: iteration,
                residual_g: r.amax(),
            });
        };
        // Backtracking on ‖r‖ with the Armijo condition; the clamp keeps controls in travel.
        let norm0 = r.norm();
        let mut fraction = 1.0;
        let (mut x_new, mut r_new);
        loop {
            x_new = clamp(&x + &step * fraction);
            r_new = residual(model, condition, &air, gravity_m_s2, &x_new)?;
            if r_new.norm() <= (1.0 - 1e-4 * fraction) * norm0 || fraction < 1e-3 {
                break;
            }
            fraction *= 0.5;
        }
        last_step = step;
        if (&x_new - &x).amax() < 1e-12 && r_new.norm() >= norm0 {
            break;
        }
        x = x_new;
        r = r_new;
    }
    if r.amax() < TOLERANCE_G {
        return finish(model, condition, air, gravity_m_s2, x, MAX_ITERATIONS);
    }
    // A control held at a stop while Newton pushes past it is the one that saturated.
    for i in 0..6 {
        let at_low = x[i] <= lo[i] + 1e-12 && last_step[i] < 0.0;
        let at_high = x[i] >= hi[i] - 1e-12 && last_step[i] > 0.0;
        if at_low || at_high {
            return Err(TrimError::Saturated {
                control: UNKNOWNS[i],
                value_deg: x[i].to_degrees(),
                limit_deg: if at_low { lo[i] } else { hi[i] }.to_degrees(),
                residual_g: r.amax(),
            });
        }
    }
    Err(TrimError::NotConverged {
        iterations: MAX_ITERATIONS,
        residual_g: r.amax(),
    })
}

fn finish(
    model: &Model,
    condition: &TrimCondition,
    air: AirState,
    gravity_m_s2: f64,
    x: DVector<f64>,
    iterations: usize,
) -> Result<TrimPoint, TrimError> {
    let state = flight_state(condition, x[4], x[5])?;
    let r = residual(model, condition, &air, gravity_m_s2, &x)? * gravity_m_s2;
    let component_states = x.as_slice()[6..].to_vec();
    Ok(TrimPoint {
        condition: *condition,
        controls: controls_of(&x),
        alpha_rad: state.velocity_body_m_s.z.atan2(state.velocity_body_m_s.x),
        state,
        air,
        accelerations: [r[0], r[1], r[2], r[3], r[4], r[5]],
        component_states,
        iterations,
    })
}
