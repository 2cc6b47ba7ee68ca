//! Rotor-level set-up shared by the rotor tests.

use helidyn::rotor::{HubLoad, HubMotion, InflowInput, Rotor, RotorControls, RotorSolution};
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

/// A rotor with dynamic flapping on a hub held at `motion` with `controls` and `inflow`,
/// its blade states integrated by classical RK4 in steps of `step_rad` of azimuth (the tests'
/// own integrator, independent of the executive's), evaluated by
/// [`Rotor::evaluate_blade_states`].
pub struct HeldHub<'a> {
    pub rotor: &'a Rotor,
    pub motion: HubMotion,
    pub controls: RotorControls,
    pub inflow: InflowInput,
    pub step_rad: f64,
}

impl HeldHub<'_> {
    /// Advances `x` from blade-0 azimuth `psi` by `steps` steps; `each` sees every state
    /// (after each step) with its azimuth.
    pub fn integrate(
        &self,
        x: &mut [f64],
        psi: &mut f64,
        steps: usize,
        mut each: impl FnMut(f64, &[f64]),
    ) {
        let omega = self.rotor.data().rotor_speed_rad_s;
        let h = self.step_rad / omega;
        let n = x.len();
        let f = |psi: f64, x: &[f64]| -> Vec<f64> {
            let mut d = vec![0.0; n];
            self.rotor.evaluate_blade_states(
                &self.motion,
                &self.controls,
                self.inflow,
                psi,
                x,
                Some(&mut d),
            );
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

    /// The instantaneous solution with the blades at `x` and blade 0 at `psi`.
    pub fn at(&self, psi: f64, x: &[f64]) -> RotorSolution {
        self.rotor
            .evaluate_blade_states(&self.motion, &self.controls, self.inflow, psi, x, None)
    }
}

/// A hub load's six components: force x, y, z (N), then moment x, y, z (N·m).
pub fn load_components(h: &HubLoad) -> [f64; 6] {
    [
        h.force_n.x,
        h.force_n.y,
        h.force_n.z,
        h.moment_nm.x,
        h.moment_nm.y,
        h.moment_nm.z,
    ]
}
