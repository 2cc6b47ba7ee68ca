//! Blade-element rotor with quasi-static (harmonic-balance) flapping and momentum inflow, used
//! for main, tail and tandem rotors alike (design.md "Rotor").
//!
//! * `blade`: per-blade data (so a damaged blade can differ), `airfoil`: section data.
//! * `data`: the rotor description (plain SI) and its validation.
//! * `solver`: the built [`Rotor`] and its Newton solution of flapping and inflow.
//! * `blade_states`: dynamic flapping, each blade's flap angle and rate as states integrated
//!   in time ([`Flapping::Dynamic`]).
//! * `element`, `section`: the blade-element kinematics and section forces.
//! * `inflow`: Glauert momentum, ground effect, Pitt-Peters state derivative.
//! * `component`: [`RotorComponent`], a rotor as the aircraft carries it (role, control
//!   mixing, inflow model, wake exposure).
//! * `spec`: the aircraft-file form of a rotor ([`RotorSpec`]), built into a component.
//! * `track`: a rotor's solution carried between solves in a multi-rate run
//!   ([`SolutionTrack`]).
//!
//! Conventions (docs/design.md; the signs of A₁, B₁, a₀, a₁, b₁ and λ as TR 67-63's List of
//! Symbols, pp. xxxi-xxxix, defines them): rotor frame x forward, y right, z down the shaft;
//! ψ from the tail in the direction of rotation; θ = θ₀ + θ_tw r/R − A₁ cos ψ − B₁ sin ψ;
//! β = a₀ − a₁ cos ψ − b₁ sin ψ; λ positive up through the disc. SI throughout. Blades are
//! numbered from 0 in the code and the logs (`blades[b]`, the `blade<b>_…` fields, blade 0 at
//! ψ₀ = Ω t); the aircraft and scenario files number them from 1 (`blade = 1` is `blades[0]`).

mod airfoil;
mod blade;
mod blade_states;
mod component;
mod data;
mod element;
mod inflow;
mod linalg;
mod quadrature;
mod section;
mod solution;
mod solver;
mod spec;
mod track;

pub use airfoil::{Airfoil, AirfoilTable, LinearAirfoil, SectionCoefficients};
pub use blade::{Blade, BladeMassMoments, BladeTorsion, DEFAULT_TIP_LOSS_FACTOR};
pub use blade_states::{
    DEFAULT_AZIMUTH_STEP_DEG, DIVERGED_FLAP_RAD, FLAP_STATES_PER_BLADE, Flapping,
};
pub use component::{ControlMixing, InflowModel, PITT_PETERS_STATES, RotorComponent, RotorRole};
pub use data::{
    GroundEffect, HubLoads, MAX_DISTINCT_BLADES, MAX_FLAP_HARMONICS, Orientation, Quadrature,
    Rotation, RotorData, SectionModel, SolverSettings, ThrustSide, TorsionDynamics,
};
pub use inflow::{InflowDistribution, InflowForcing, ground_effect_factor, pitt_peters_derivative};
pub use quadrature::{gauss_legendre, gauss_legendre_on};
pub use solution::{BladeFlap, HubLoad, RotorSolution};
pub use solver::{HubMotion, InflowInput, Rotor, RotorControls, SolveStart};
pub use spec::{
    AirfoilSpec, BladeSpec, FlappingKind, GroundEffectSpec, LOCK_NUMBER_REFERENCE_DENSITY_KG_M3,
    MAX_PRESET_BREAKPOINTS, MixingSpec, PresetSpec, QuadratureSpec, RotationalDamping,
    RotationalStiffness, RotorKind, RotorSpec, SolverSpec,
};
pub use track::{CONTROL_STEP_RAD, ControlSensitivity, SolutionTrack};
