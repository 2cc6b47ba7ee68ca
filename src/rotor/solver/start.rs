//! The cold start: closed-form flapping and inflow, so that an evaluation without a hint
//! depends on its inputs only.

use super::conditions::Flow;
use super::newton::Iterate;
use super::{InflowInput, Rotor, RotorControls};
use crate::rotor::blade::Blade;
use crate::rotor::data::MAX_DISTINCT_BLADES;
use crate::rotor::inflow::{momentum_residual, momentum_residual_slope};
use crate::rotor::solution::BladeFlap;
use nalgebra::Vector3;

impl Rotor {
    /// The history-free start: λ_i from the closed-form thrust ([`Rotor::initial_inflow`]),
    /// each blade's coning from the closed form ([`initial_coning`]), its first harmonic from
    /// the hinged-rotor forward-flight and hub-rate closed forms ([`first_harmonic_flapping`],
    /// [`rate_flapping`]); higher harmonics and torsion zero.
    pub(super) fn cold_start(&self, flow: &Flow, controls: &RotorControls) -> Iterate {
        let k = self.data.solver.flap_harmonics;
        let rho = flow.cond.density_kg_m3;
        let omega = self.data.rotor_speed_rad_s;
        let lambda_i = match flow.inflow {
            InflowInput::Prescribed(d) => d.lambda0,
            _ => self.initial_inflow(
                controls,
                flow.mu,
                flow.lambda_climb,
                flow.mu_momentum,
                flow.climb_momentum,
            ),
        };
        let mut flaps = [BladeFlap::zero(k); MAX_DISTINCT_BLADES];
        for (f, d) in flaps.iter_mut().zip(&self.distinct) {
            let lambda = flow.lambda_climb - lambda_i;
            let a0 = initial_coning(&d.blade, rho, omega, controls, lambda, flow.mu);
            f.coefficients[0] = a0;
            if k >= 1
                && flow.mu > 1e-6
                && let Some([cos_rad, sin_rad]) =
                    first_harmonic_flapping(&d.blade, flow, a0, lambda)
            {
                f.coefficients[1] = cos_rad;
                f.coefficients[2] = sin_rad;
            }
            if k >= 1 {
                let [cos_rad, sin_rad] =
                    rate_flapping(&d.blade, rho, omega, &flow.cond.omega_rad_s);
                f.coefficients[1] += cos_rad;
                f.coefficients[2] += sin_rad;
            }
        }
        Iterate { flaps, lambda_i }
    }

    /// Closed-form uniform-inflow estimate used as the (history-free) starting point:
    /// C_T/σ = (a/2)[θ₀(B³/3 + Bμ²/2) + θ_tw(B⁴/4 + B²μ²/4) + (B²/2)(λ_c − λ_i)] (Gessow &
    /// Myers 1952 ch. 8, with NACA R-716's tip loss B) with Glauert's equation, solved by a few
    /// scalar Newton steps.
    /// `mu_momentum`, `climb_momentum`: what the momentum equation sees (zero for RTVIB's
    /// hover inflow), `mu`, `lambda_climb`: what the blades see.
    fn initial_inflow(
        &self,
        controls: &RotorControls,
        mu: f64,
        lambda_climb: f64,
        mu_momentum: f64,
        climb_momentum: f64,
    ) -> f64 {
        let b0 = &self.distinct[0].blade;
        let a = b0.airfoil.nominal_lift_slope_per_rad();
        let bt = b0.tip_loss_factor;
        let sigma = self.solidity();
        let ct_of = |li: f64| {
            0.5 * sigma
                * a
                * (controls.collective_rad * (bt.powi(3) / 3.0 + bt * mu * mu / 2.0)
                    + b0.twist_rate_rad_per_m
                        * b0.tip_radius_m
                        * (bt.powi(4) / 4.0 + bt * bt * mu * mu / 4.0)
                    + 0.5 * bt * bt * (lambda_climb - li))
        };
        let dct = -0.25 * sigma * a * bt * bt;
        let mut li = (ct_of(0.0).abs() / 2.0).sqrt().max(0.01);
        for _ in 0..20 {
            let r = momentum_residual(li, mu_momentum, climb_momentum, ct_of(li));
            let j = momentum_residual_slope(li, mu_momentum, climb_momentum) - dct;
            if j.abs() < 1e-12 {
                break;
            }
            let step = (r / j).clamp(-0.02, 0.02);
            li -= step;
            if step.abs() < 1e-10 {
                break;
            }
        }
        if li.is_finite() { li } else { 0.02 }
    }
}

/// Closed-form coning estimate a₀ = γ[θ₀(B⁴/8 + B²μ²/8) + θ_tw B⁵/10 + B³λ/6]/λ_β² (Gessow &
/// Myers 1952 ch. 8 with NACA R-716's tip loss B, over the flap frequency λ_β²), used only as a
/// start.
fn initial_coning(b: &Blade, rho: f64, omega: f64, c: &RotorControls, lambda: f64, mu: f64) -> f64 {
    let gamma = b.lock_number(rho);
    let bt = b.tip_loss_factor;
    let a0 = gamma
        * (c.collective_rad * (bt.powi(4) + bt * bt * mu * mu) / 8.0
            + b.twist_rate_rad_per_m * b.tip_radius_m * bt.powi(5) / 10.0
            + bt.powi(3) * lambda / 6.0);
    let guess = (a0 + b.precone_rad * (b.flap_frequency_ratio_squared(omega) - 1.0))
        / b.flap_frequency_ratio_squared(omega);
    if guess.is_finite() {
        guess.clamp(-0.3, 0.3)
    } else {
        0.0
    }
}

/// Forward-flight first-harmonic flapping (β_1c, β_1s, rad) for the start, from the
/// hinged-rotor closed forms (Gessow & Myers 1952 ch. 8, B = 1) a₁ = (16μθ₀/3 + 4μθ_tw + 4μλ)/(2 − μ²),
/// b₁ = (8μa₀/3)/(2 + μ²), relative to the control plane and the wind, moved to the shaft
/// (a₁ − B₁, b₁ + A₁) and rotated into the rotor frame; each limited to 0.3 rad. `None` if
/// not finite.
fn first_harmonic_flapping(b: &Blade, flow: &Flow, a0: f64, lambda: f64) -> Option<[f64; 2]> {
    let cond = &flow.cond;
    let (mu, tip_speed) = (flow.mu, flow.tip_speed_m_s);
    let twist_total = b.twist_rate_rad_per_m * b.tip_radius_m;
    let a1_wind =
        (16.0 / 3.0 * mu * cond.collective_rad + 4.0 * mu * twist_total + 4.0 * mu * lambda)
            / (2.0 - mu * mu);
    let b1_wind = 8.0 / 3.0 * mu * a0 / (2.0 + mu * mu);
    let (cy, sy) = (
        cond.velocity_m_s.x / (mu * tip_speed),
        cond.velocity_m_s.y / (mu * tip_speed),
    );
    let a1 = a1_wind * cy - b1_wind * sy - cond.lon_cyclic_rad;
    let b1 = a1_wind * sy + b1_wind * cy + cond.lat_cyclic_rad;
    (a1.is_finite() && b1.is_finite()).then(|| [-a1.clamp(-0.3, 0.3), -b1.clamp(-0.3, 0.3)])
}

/// First-harmonic flapping (cos ψ, sin ψ coefficients, rad) of a blade on a hub rolling and
/// pitching at (p, q), for the solver's start: the module doc's flap equation in hover, divided
/// by I_β Ω², with the blade's hinge-rate aerodynamic damping γ/8 (Lock number γ; Padfield
/// 2007 §3.2.1) acting on β′ − (p̄ sin ψ + q̄ cos ψ) (the hub rotation moves a point r out
/// along the blade by r(p sin ψ + q cos ψ) down, as a flap rate would up):
///
/// β″ + (γ/8)β′ + λ_β²β = (γ/8)(p̄ sin ψ + q̄ cos ψ) + 2(1 + e S_β/I_β)(p̄ cos ψ − q̄ sin ψ),
///
/// p̄ = p/Ω, q̄ = q/Ω. For λ_β = 1 its solution is Padfield's gyroscopic 16/γ flapping
/// (Padfield 2007 §3.2.1, hub-rate flapping; `start_tests`). A damaged UH-60A rolls at 2-4
/// rad/s with its controls held, and without this term Newton started up to 0.8 rad from the
/// undamaged blades' solution, which the 0.3-rad step limit made 10-18 iterations; with it the
/// mean after the damage of `scenarios/uh60a-tip-loss-48.toml` is 6.4 iterations per solve
/// instead of 7.1 (the damaged blade itself stays far from any closed form: module doc of
/// [`super`]).
fn rate_flapping(b: &Blade, rho: f64, omega: f64, hub_rate_rad_s: &Vector3<f64>) -> [f64; 2] {
    let g = b.lock_number(rho) / 8.0;
    let eps = b.flap_frequency_ratio_squared(omega) - 1.0;
    let gyro = 2.0 * (1.0 + b.hinge_offset_m * b.flap_first_moment_kg_m / b.flap_inertia_kg_m2);
    let (p, q) = (hub_rate_rad_s.x / omega, hub_rate_rad_s.y / omega);
    // cos ψ: ε A + g B = g q̄ + 2k p̄;  sin ψ: −g A + ε B = g p̄ − 2k q̄.
    let (rc, rs) = (g * q + gyro * p, g * p - gyro * q);
    let det = eps * eps + g * g;
    let a = (eps * rc - g * rs) / det;
    let bs = (g * rc + eps * rs) / det;
    if a.is_finite() && bs.is_finite() {
        [a.clamp(-0.5, 0.5), bs.clamp(-0.5, 0.5)]
    } else {
        [0.0, 0.0]
    }
}

#[cfg(test)]
mod start_tests {
    //! The solver's start for a rolling and pitching hub against the classical hover result
    //! (Padfield 2007 §3.2.1; Johnson 1980 ch. 5): for a centre-hinged
    //! blade with no spring, in β = a₀ − a₁ cos ψ − b₁ sin ψ, ∂a₁/∂q = −16/(γΩ),
    //! ∂a₁/∂p = 1/Ω, ∂b₁/∂q = −1/Ω, ∂b₁/∂p = −16/(γΩ) (the classical forms
    //! `tests/integration/rotor_closed_form.rs` checks the converged solution against at μ = 0).

    use super::*;
    use crate::rotor::{Airfoil, LinearAirfoil};

    #[test]
    fn hub_rate_start_is_the_classical_hover_flapping() {
        let (rho, radius, chord, a, gamma, omega): (f64, f64, f64, f64, f64, f64) =
            (1.225, 8.0, 0.5, 5.73, 8.0, 30.0);
        let inertia = rho * a * chord * radius.powi(4) / gamma;
        let mass = 3.0 * inertia / radius.powi(2);
        let blade = Blade::uniform(
            radius,
            chord,
            Airfoil::Linear(LinearAirfoil::new(a, 0.01)),
            mass,
        )
        .with_flap_inertia(inertia)
        .with_tip_loss_factor(1.0);
        let (p, q) = (0.3, -0.2);
        let [cos_rad, sin_rad] = rate_flapping(&blade, rho, omega, &Vector3::new(p, q, 0.0));
        let (a1, b1) = (-cos_rad, -sin_rad);
        let a1_expected = -16.0 / (gamma * omega) * q + p / omega;
        let b1_expected = -q / omega - 16.0 / (gamma * omega) * p;
        // The start is that closed form exactly (the same linear equations), to round-off.
        assert!((a1 - a1_expected).abs() < 1e-14, "{a1} {a1_expected}");
        assert!((b1 - b1_expected).abs() < 1e-14, "{b1} {b1_expected}");
    }
}
