//! Rotor-level set-up shared by the rotor tests.

use helidyn::rotor::{HubMotion, InflowInput, Rotor, RotorControls};
use nalgebra::Vector3;

/// A hub moving at `velocity_m_s` (rotor frame, relative to the air) without rotating, out of
/// ground effect.
pub fn translating_hub(
    velocity_m_s: Vector3<f64>,
    density_kg_m3: f64,
    speed_of_sound_m_s: f64,
) -> HubMotion {
    HubMotion {
        velocity_m_s,
        omega_rad_s: Vector3::zeros(),
        density_kg_m3,
        speed_of_sound_m_s,
        hub_height_m: None,
    }
}

/// Classical RK4 on the blade states of `rotor` (dynamic flapping, evaluated by
/// [`Rotor::evaluate_blade_states`] with the hub and controls held) from `x` at blade-0
/// azimuth `psi`, for `steps` steps of `step_rad` of azimuth; `each` sees every state (after
/// each step) with its azimuth. The tests' own integrator, independent of the executive's.
#[allow(clippy::too_many_arguments)]
pub fn integrate_blade_states(
    step_rad: f64,
    rotor: &Rotor,
    motion: &HubMotion,
    controls: &RotorControls,
    inflow: InflowInput,
    x: &mut [f64],
    psi: &mut f64,
    steps: usize,
    mut each: impl FnMut(f64, &[f64]),
) {
    let h = step_rad / rotor.data().rotor_speed_rad_s;
    let n = x.len();
    let omega = rotor.data().rotor_speed_rad_s;
    let f = |psi: f64, x: &[f64]| -> Vec<f64> {
        let mut d = vec![0.0; n];
        rotor.evaluate_blade_states(motion, controls, inflow, psi, x, Some(&mut d));
        d
    };
    for _ in 0..steps {
        let k1 = f(*psi, x);
        let x2: Vec<f64> = x.iter().zip(&k1).map(|(x, k)| x + 0.5 * h * k).collect();
        let k2 = f(*psi + 0.5 * h * omega, &x2);
        let x3: Vec<f64> = x.iter().zip(&k2).map(|(x, k)| x + 0.5 * h * k).collect();
        let k3 = f(*psi + 0.5 * h * omega, &x3);
        let x4: Vec<f64> = x.iter().zip(&k3).map(|(x, k)| x + h * k).collect();
        let k4 = f(*psi + h * omega, &x4);
        for i in 0..n {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        *psi += h * omega;
        each(*psi, x);
    }
}
