//! Rigid-body kinematics of a point of the airframe.

use crate::component::Wrench;
use crate::dynamics::MassProperties;
use nalgebra::Vector3;

/// The specific force (what an accelerometer reads: acceleration minus gravity) at the point
/// `r_body_m` (body axes relative to the c.g.) of a rigid body, m/s²:
///
/// f_P = f_cg + ω̇ × r + ω × (ω × r),
///
/// f_cg = F/m the specific force at the c.g. (F every load but gravity), ω and ω̇ the body
/// rates and angular accelerations (the acceleration of a point of a rigid body, e.g. Meriam &
/// Kraige, *Dynamics*, §7/4; the gravity terms are the same at every point and cancel).
pub fn station_specific_force(
    specific_force_cg_m_s2: &Vector3<f64>,
    omega_rad_s: &Vector3<f64>,
    omega_dot_rad_s2: &Vector3<f64>,
    r_body_m: &Vector3<f64>,
) -> Vector3<f64> {
    specific_force_cg_m_s2
        + omega_dot_rad_s2.cross(r_body_m)
        + omega_rad_s.cross(&omega_rad_s.cross(r_body_m))
}

/// The linear rigid-body response at `r_body_m` to a small periodic wrench about the c.g.
/// (one cosine or sine component of a harmonic), m/s²: a = F/m + (I⁻¹ M) × r. The terms of
/// [`station_specific_force`] quadratic in the motion (ω × (ω × r), and ω × Iω in Euler's
/// equation) and the airframe's aerodynamic reaction to the motion are left out, which is what
/// makes the harmonics separate (RTVIB's transfer, notes/rtvib.md §8.2, is this with F = 0 and
/// a diagonal inertia).
pub fn station_response(
    mass: &MassProperties,
    wrench: &Wrench,
    r_body_m: &Vector3<f64>,
) -> Vector3<f64> {
    let omega_dot = mass.inverse_inertia_per_kg_m2 * wrench.moment_nm;
    wrench.force_n / mass.mass_kg + omega_dot.cross(r_body_m)
}

/// What the executive records about vibration at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VibrationSample {
    /// Azimuth of the main rotor's blade 1, Ω t, rad (not wrapped).
    pub rotor_azimuth_rad: f64,
    /// Body angular acceleration (ṗ, q̇, ṙ) from the loads of this instant, rad/s².
    pub omega_dot_body_rad_s2: Vector3<f64>,
    /// The station, body axes relative to the c.g., m.
    pub station_body_m: Vector3<f64>,
    /// [`station_specific_force`] at the station, body axes, m/s².
    pub station_specific_force_m_s2: Vector3<f64>,
}
