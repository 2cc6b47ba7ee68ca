//! helidyn: a time-domain nonlinear helicopter flight simulator.
//!
//! Data flows one way, and the module tree follows it:
//!
//! 1. input files: [`units`] (numbers with units), [`input`] (TOML loading with key-path
//!    errors), [`aircraft`] (aircraft file → validated [`aircraft::Model`]),
//!    [`scenario`] (scenario file → validated [`scenario::Scenario`]), [`geometry`] (positions by
//!    body coordinates or station/butt line/water line);
//! 2. physical models, each behind one narrow interface ([`component::Component`]):
//!    [`atmosphere`], [`rotor`] (with blade [`damage`]), [`airframe`], generic body loads in
//!    [`component`]; the flight-control stages: scripted [`inputs`] and actuators, [`sas`],
//!    [`events`], and the wind ([`turbulence`]);
//! 3. propagation: [`dynamics`] (6-DOF equations, rapier and RK4 integrators); analysis about
//!    an equilibrium: [`trim`], then [`linearize`] (A, B, derivatives, roots, modes);
//! 4. the executive [`sim`], which calls the stages in a fixed order each step;
//! 5. batches: [`sweep`] (many variants of a scenario in parallel, one CSV row each);
//! 6. output: [`record`] (run → log messages), [`scene`] (the 3D scene in the log), [`log`]
//!    (MCAP writer and reader), [`plot`] (time-history figures from a log), [`export`] (CSV),
//!    [`vibration`] (n/rev vibration at a station, from a run or from the harmonic solution).
//!
//! The command-line front end is in [`cli`].

pub mod aircraft;
pub mod airframe;
pub mod atmosphere;
pub mod cli;
pub mod component;
pub mod damage;
pub mod dynamics;
pub mod events;
pub mod export;
pub mod geometry;
pub mod input;
pub mod inputs;
pub mod linearize;
pub mod log;
pub mod plot;
pub mod record;
pub mod rotor;
pub mod sas;
pub mod scenario;
pub mod scene;
pub mod sim;
pub mod sweep;
pub mod trim;
pub mod turbulence;
pub mod units;
pub mod vibration;
