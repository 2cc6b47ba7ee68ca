//! Linearization about a trim: the state and control matrices A and B of the complete
//! nonlinear model, its stability and control derivatives, its characteristic equations with
//! Routh's criteria, and its modes.
//!
//! The model is ẋ = f(x, u) with x = (u, v, w, p, q, r, φ, θ, ψ) followed by the component
//! states (dynamic inflow) and u = (θ₀, B₁, A₁, θ₀TR) (see [`jacobian`] for f). A and B are
//! central differences of f about a [`TrimPoint`], one step per kind of variable
//! ([`StepSizes`]). This is the handbook's small-perturbation theory (TR 67-63 §6 eqs.
//! (a)-(f)) with the derivatives measured on the full model instead of built up component by
//! component (§7), so every coupling the model has is kept.
//!
//! With the aircraft's SAS closed ([`Linearization::analyse_with_sas`], module `sas`), the
//! system grows by the SAS states; [`sweep`] trims and linearizes over a range of speeds for a
//! root-locus table, and [`crate::plot::draw_root_locus`] draws it.
//!
//! ```no_run
//! use helidyn::aircraft::Model;
//! use helidyn::dynamics::STANDARD_GRAVITY_M_S2;
//! use helidyn::linearize::{StepSizes, trim_and_linearize};
//! use helidyn::trim::TrimCondition;
//!
//! let model = Model::load("aircraft/sample.toml".as_ref()).unwrap();
//! let condition = TrimCondition::level(63.1, 0.0);
//! let lin = trim_and_linearize(&model, &condition, STANDARD_GRAVITY_M_S2, &StepSizes::default())
//!     .unwrap();
//! println!("M_q = {} N*m/(rad/s)", lin.derivatives.si("M_q").unwrap());
//! let analysis = lin.analyse().unwrap();
//! println!("{}", helidyn::linearize::LinearizationReport::new(&model, &lin, &analysis));
//! ```

mod by_component;
mod derivatives;
mod eigen;
mod handbook;
mod jacobian;
mod modes;
mod polynomial;
mod report;
mod routh;
mod sas;
mod steps;
mod sweep;
mod system;
mod tracking;

pub use by_component::{ComponentDerivatives, ComponentKind, derivatives_by_component};
pub use derivatives::{Derivative, Derivatives};
pub use eigen::{EigenError, characteristic_polynomial, eigenvalues, eigenvector};
pub use handbook::HandbookLongitudinal;
pub use jacobian::{CONTROLS, RIGID_STATES};
pub use modes::{Mode, ModeKind, ZERO_ROOT_FRACTION, is_zero_root, name_modes};
pub use polynomial::{Polynomial, polynomial_determinant};
pub use report::{LinearizationReport, SasReport};
pub use routh::{
    Discriminant, RouthCriteria, routh_criteria, routh_first_column, unstable_root_count,
};
pub use sas::{SasAnalysis, control_name, sas_compensator};
pub use steps::StepSizes;
pub use sweep::{
    LOCUS_KINDS, MAX_SWEEP_POINTS, STEP_CHANGE_LIMIT, SpeedRange, SpeedRangeError, StepCheck,
    Sweep, SweepPoint, kind_label, sweep,
};
pub use system::{Compensator, LinearSystem, RATE_SUFFIX, SystemError};

use crate::aircraft::Model;
use crate::dynamics::MassProperties;
use crate::trim::{TrimCondition, TrimError, TrimPoint, trim};
use derivatives::Per;
use jacobian::{StateEquation, central_differences};
use nalgebra::Complex;
use std::fmt;

/// A linearization and everything needed to reproduce it.
#[derive(Debug, Clone)]
pub struct Linearization {
    /// The equilibrium it was taken about.
    pub trim: TrimPoint,
    pub gravity_m_s2: f64,
    pub mass: MassProperties,
    /// The step sizes asked for.
    pub steps: StepSizes,
    /// The step used for each variable (states, then controls), by name.
    pub steps_used: Vec<(String, f64)>,
    /// ẋ = A x + B u about the trim, SI; states [`RIGID_STATES`] then the model's component
    /// states, controls [`CONTROLS`].
    pub system: LinearSystem,
    pub derivatives: Derivatives,
    /// Largest residual body acceleration at the trim, in g (angular ones as the linear
    /// acceleration at 1 m), as [`crate::trim::TOLERANCE_G`] measures it.
    pub equilibrium_residual_g: f64,
}

/// Why there is no linearization.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearizeError {
    /// The condition does not trim.
    Trim(TrimError),
    /// A step size is not a positive finite number.
    InvalidStep {
        name: &'static str,
        value: f64,
    },
    /// |θ| too near 90°, where the 3-2-1 Euler angles are singular.
    SingularAttitude {
        pitch_deg: f64,
    },
    /// The trim point's component states do not match the model's.
    StateCount {
        model: usize,
        trim: usize,
    },
    /// The trim point is not an equilibrium of this model.
    NotInEquilibrium {
        residual_g: f64,
    },
    /// A perturbed evaluation of the model gave NaN or infinity.
    NotFinite {
        variable: String,
    },
    System(SystemError),
    /// The SAS-on system was asked for an aircraft without `[sas]` channels.
    NoSas,
}

impl fmt::Display for LinearizeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LinearizeError::Trim(e) => write!(f, "cannot linearize: {e}"),
            LinearizeError::InvalidStep { name, value } => {
                write!(
                    f,
                    "step size {name} must be positive and finite, got {value}"
                )
            }
            LinearizeError::SingularAttitude { pitch_deg } => write!(
                f,
                "pitch attitude {pitch_deg:.2} deg is too near 90 deg for Euler-angle states"
            ),
            LinearizeError::StateCount { model, trim } => write!(
                f,
                "the model has {model} component states but the trim point carries {trim}"
            ),
            LinearizeError::NotInEquilibrium { residual_g } => write!(
                f,
                "the trim point is not an equilibrium of this model (residual {residual_g:.3e} g)"
            ),
            LinearizeError::NotFinite { variable } => write!(
                f,
                "the model's loads are not finite when {variable} is perturbed"
            ),
            LinearizeError::System(e) => write!(f, "{e}"),
            LinearizeError::NoSas => write!(
                f,
                "the aircraft has no [sas] channels to close (--sas on needs at least one)"
            ),
        }
    }
}

impl std::error::Error for LinearizeError {}

impl From<SystemError> for LinearizeError {
    fn from(e: SystemError) -> Self {
        LinearizeError::System(e)
    }
}

impl From<EigenError> for LinearizeError {
    fn from(e: EigenError) -> Self {
        LinearizeError::System(SystemError::Eigen(e))
    }
}

/// Largest |θ| accepted: 85°, where tan θ ≈ 11 and the Euler kinematics are still well
/// conditioned (trim itself stops at 80°).
const PITCH_LIMIT_RAD: f64 = 85.0 * std::f64::consts::PI / 180.0;
/// A trim point is accepted as an equilibrium up to 1e-4 g, a hundred times the trim solver's
/// own tolerance ([`crate::trim::TOLERANCE_G`]): tight enough to catch a point from another
/// model or condition, loose enough for a trim converged with a looser tolerance.
pub const EQUILIBRIUM_TOLERANCE_G: f64 = 1e-4;

/// Trims `model` at `condition` ([`trim`]) and linearizes about the result; a condition that
/// does not trim returns the trim's error.
pub fn trim_and_linearize(
    model: &Model,
    condition: &TrimCondition,
    gravity_m_s2: f64,
    steps: &StepSizes,
) -> Result<Linearization, LinearizeError> {
    let point = trim(model, condition, gravity_m_s2).map_err(LinearizeError::Trim)?;
    linearize(model, &point, gravity_m_s2, steps)
}

/// Linearizes `model` about `point` (see the module notes).
pub fn linearize(
    model: &Model,
    point: &TrimPoint,
    gravity_m_s2: f64,
    steps: &StepSizes,
) -> Result<Linearization, LinearizeError> {
    if let Some((name, value)) = steps.invalid() {
        return Err(LinearizeError::InvalidStep { name, value });
    }
    // About the trim with quasi-static flapping (the blade states are not linearized).
    let quasi_static = model.with_quasi_static_flapping();
    let model = &*quasi_static;
    let n_c = model.state_count();
    if point.component_states.len() != n_c {
        return Err(LinearizeError::StateCount {
            model: n_c,
            trim: point.component_states.len(),
        });
    }
    let euler0 = point.state.euler();
    if !euler0.pitch_rad.is_finite() || euler0.pitch_rad.abs() >= PITCH_LIMIT_RAD {
        return Err(LinearizeError::SingularAttitude {
            pitch_deg: euler0.pitch_rad.to_degrees(),
        });
    }
    let f = StateEquation {
        model,
        trim: point,
        gravity_m_s2,
        euler0,
    };
    let n = f.state_count();
    // The equilibrium check, in the trim solver's measure (rates in 1/s for component states).
    let at_trim = f.evaluate(&vec![0.0; n], &[0.0; 4]);
    let g = if gravity_m_s2 > 0.0 {
        gravity_m_s2
    } else {
        1.0
    };
    let residuals: Vec<f64> = at_trim.x_dot[..6]
        .iter()
        .map(|a| a.abs() / g)
        .chain(at_trim.x_dot[9..].iter().map(|r| r.abs()))
        .collect();
    // f64::max would skip a NaN: a non-finite residual is reported as such.
    let residual_g = if residuals.iter().all(|r| r.is_finite()) {
        residuals.iter().copied().fold(0.0, f64::max)
    } else {
        f64::NAN
    };
    if residual_g.is_nan() || residual_g > EQUILIBRIUM_TOLERANCE_G {
        return Err(LinearizeError::NotInEquilibrium { residual_g });
    }

    let variables = variables(model, steps);
    let step_list: Vec<f64> = variables.iter().map(|v| v.1).collect();
    let jac = central_differences(&f, &step_list).map_err(|j| LinearizeError::NotFinite {
        variable: variables[j].0.clone(),
    })?;
    let mut state_names: Vec<String> = RIGID_STATES.map(String::from).to_vec();
    state_names.extend(model.state_names());
    let system = LinearSystem::new(
        jac.a,
        jac.b,
        state_names,
        CONTROLS.map(String::from).to_vec(),
    )?;
    let kinds: Vec<(String, Option<Per>)> = variables.iter().map(|v| (v.0.clone(), v.2)).collect();
    let derivatives = Derivatives::from_loads(&jac.loads, &kinds, &model.mass);
    Ok(Linearization {
        trim: point.clone(),
        gravity_m_s2,
        mass: model.mass,
        steps: *steps,
        steps_used: variables.into_iter().map(|v| (v.0, v.1)).collect(),
        system,
        derivatives,
        equilibrium_residual_g: residual_g,
    })
}

/// The linearizer's variables, states then controls: name, central-difference step, and what
/// a derivative is taken per (None for the attitudes, which have no load derivatives).
fn variables(model: &Model, steps: &StepSizes) -> Vec<(String, f64, Option<Per>)> {
    let mut variables = Vec::new();
    for (i, name) in RIGID_STATES.iter().enumerate() {
        let (h, per) = match i {
            0..=2 => (steps.velocity_m_s, Some(Per::Velocity)),
            3..=5 => (steps.rate_rad_s, Some(Per::Rate)),
            _ => (steps.angle_rad, None),
        };
        variables.push((name.to_string(), h, per));
    }
    for name in model.state_names() {
        variables.push((name, steps.component_state, Some(Per::State)));
    }
    for name in CONTROLS {
        variables.push((name.to_string(), steps.control_rad, Some(Per::Angle)));
    }
    variables
}

/// Linearizes about `point` with `steps` and with every step halved, and returns the
/// largest relative change of a derivative between the two (name, fraction; see
/// [`Linearization::largest_relative_change`]): the convergence evidence of
/// `tests/integration/linearize_toy.rs` and `tests/integration/linearize_rotor.rs`, for a user's own aircraft.
pub fn step_convergence(
    model: &Model,
    point: &TrimPoint,
    gravity_m_s2: f64,
    steps: &StepSizes,
) -> Result<(String, f64), LinearizeError> {
    let base = linearize(model, point, gravity_m_s2, steps)?;
    let half = linearize(model, point, gravity_m_s2, &steps.scaled(0.5))?;
    Ok(half.largest_relative_change(&base))
}

/// The longitudinal 3-DOF states (handbook §8.2, with q = θ̇).
pub const LONGITUDINAL_STATES: [&str; 4] = ["u", "w", "q", "theta"];
/// The lateral-directional states with heading (handbook §8.3: λ times a quartic).
pub const LATERAL_STATES: [&str; 5] = ["v", "p", "r", "phi", "psi"];
/// The lateral-directional states without heading (the quartic itself).
pub const LATERAL_STATES_NO_HEADING: [&str; 4] = ["v", "p", "r", "phi"];
/// Below this airspeed the mode shapes compare velocities with attitudes as if flying at it
/// (in hover a 1 m/s perturbation would otherwise outweigh every angle).
pub const MODE_REFERENCE_SPEED_FLOOR_M_S: f64 = 10.0;

/// det(λI − A) of one system, its roots and Routh's criteria.
#[derive(Debug, Clone, PartialEq)]
pub struct CharacteristicEquation {
    pub states: Vec<String>,
    /// det(λI − A), monic, with the zero roots set exactly to zero.
    pub polynomial: Polynomial,
    /// How many roots are zero ([`is_zero_root`]): 1 with heading, as the handbook's
    /// lateral F(λ) = λ(Aλ⁴ + …) (§8.3).
    pub zero_roots: usize,
    /// The polynomial with the zero roots divided out, to which Routh's criteria apply.
    pub reduced: Polynomial,
    pub routh: RouthCriteria,
    /// Eigenvalues of A, sorted by decreasing real part.
    pub roots: Vec<Complex<f64>>,
}

impl CharacteristicEquation {
    pub fn of(system: &LinearSystem) -> Result<Self, LinearizeError> {
        let roots = system.eigenvalues()?;
        let (zero, other): (Vec<Complex<f64>>, Vec<Complex<f64>>) =
            roots.iter().partition(|&&r| is_zero_root(r, &roots));
        let reduced = Polynomial::from_roots(&other);
        let mut all = other.clone();
        all.extend(zero.iter().map(|_| Complex::new(0.0, 0.0)));
        Ok(Self {
            states: system.state_names.clone(),
            polynomial: Polynomial::from_roots(&all),
            zero_roots: zero.len(),
            routh: routh_criteria(&reduced),
            reduced,
            roots,
        })
    }
}

/// The characteristic equations and modes of a linearization.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// All states, inflow included.
    pub coupled: CharacteristicEquation,
    /// (u, w, q, θ), component states residualized first (quasi-static inflow).
    pub longitudinal: CharacteristicEquation,
    /// (v, p, r, φ, ψ), likewise.
    pub lateral: CharacteristicEquation,
    /// (v, p, r, φ).
    pub lateral_no_heading: CharacteristicEquation,
    /// The coupled system's modes, in the order of its roots.
    pub modes: Vec<Mode>,
}

impl Linearization {
    /// The rigid-body system with the component states eliminated as quasi-static
    /// ([`LinearSystem::residualize`]); the system itself when there are none.
    pub fn quasi_static(&self) -> Result<LinearSystem, LinearizeError> {
        let fast: Vec<&String> = self.system.state_names[RIGID_STATES.len()..]
            .iter()
            .collect();
        Ok(self.system.residualize(&fast)?)
    }

    /// The speed that makes velocity perturbations comparable with angles in mode shapes: the
    /// trim's, at least [`MODE_REFERENCE_SPEED_FLOOR_M_S`].
    pub fn mode_reference_speed_m_s(&self) -> f64 {
        self.trim
            .state
            .velocity_body_m_s
            .norm()
            .max(MODE_REFERENCE_SPEED_FLOOR_M_S)
    }

    /// Characteristic equations of the coupled and uncoupled systems, and the named modes.
    pub fn analyse(&self) -> Result<Analysis, LinearizeError> {
        let coupled = CharacteristicEquation::of(&self.system)?;
        let rigid = self.quasi_static()?;
        let modes = name_modes(
            &self.system.a,
            &self.system.state_names,
            &coupled.roots,
            self.mode_reference_speed_m_s(),
        )?;
        Ok(Analysis {
            longitudinal: CharacteristicEquation::of(&rigid.subsystem(&LONGITUDINAL_STATES)?)?,
            lateral: CharacteristicEquation::of(&rigid.subsystem(&LATERAL_STATES)?)?,
            lateral_no_heading: CharacteristicEquation::of(
                &rigid.subsystem(&LATERAL_STATES_NO_HEADING)?,
            )?,
            coupled,
            modes,
        })
    }

    /// Largest relative difference between this linearization's derivatives and `other`'s,
    /// with its name, over the derivatives whose magnitude in `other` exceeds 1e-6 of the
    /// largest with the same units (those below are zero by symmetry, up to rounding). Used to
    /// check step-size convergence.
    pub fn largest_relative_change(&self, other: &Linearization) -> (String, f64) {
        let mut worst = (String::new(), 0.0);
        for d in &self.derivatives.list {
            let Some(o) = other.derivatives.get(&d.name) else {
                continue;
            };
            // Compare against the largest derivative with the same units, so that a
            // derivative that is zero by symmetry (rounded to 1e-12 of its neighbours) is not
            // divided by itself.
            let scale = other
                .derivatives
                .list
                .iter()
                .filter(|x| x.unit_si == o.unit_si)
                .map(|x| x.value_si.abs())
                .fold(0.0, f64::max);
            if o.value_si.abs() <= 1e-6 * scale || scale == 0.0 {
                continue;
            }
            let change = ((d.value_si - o.value_si) / o.value_si).abs();
            if change > worst.1 {
                worst = (d.name.clone(), change);
            }
        }
        worst
    }
}
