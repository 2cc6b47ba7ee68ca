//! Finite-difference step sizes, one per kind of variable.
//!
//! A central difference [f(x + h) − f(x − h)]/2h has a truncation error h² f‴/6 and a
//! round-off (and inner-iteration) error of about δ/h, δ being the noise in f. With ℓ the
//! distance over which a variable changes the loads appreciably (f‴ ~ f′/ℓ²), the relative
//! error is about (h/ℓ)²/6 + δ/(h f′). The defaults put (h/ℓ)² near 1e-7 for the shortest ℓ of
//! each kind and keep h large enough that the blade-element rotor's converged-Newton noise
//! (loads within about 1e-8 relative at the default 1e-6 correction tolerance, quadratic
//! convergence) stays below 1e-5 of a derivative:
//!
//! | variable | default h | ℓ, shortest | why |
//! |---|---|---|---|
//! | u, v, w | 0.01 m/s | ~ v_i ≈ 5–10 m/s (induced velocity near hover) | (h/ℓ)² ≤ 4e-6 |
//! | p, q, r | 1e-3 rad/s | ~ Ω × flap angle, a rad/s or more | exact for the bilinear ω × v, ω × Iω |
//! | φ, θ, ψ | 1e-3 rad | 1 rad (gravity ∝ sin, cos) | (h/ℓ)²/6 ≈ 2e-7 |
//! | θ₀, B₁, A₁, θ₀TR | 1e-4 rad | ~ 0.1 rad (stall, the angle of attack range) | (h/ℓ)² ≈ 1e-6 |
//! | component states | 1e-5 | λ ≈ 0.01–0.1 (inflow ratio) | (h/ℓ)² ≤ 1e-6 |
//!
//! `tests/integration/linearize_toy.rs` and `tests/integration/linearize_rotor.rs` show that halving every step changes
//! no derivative by more than 0.1 % (the measured changes are recorded there).

use serde::Serialize;

/// Absolute central-difference steps, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepSizes {
    /// For u, v, w, m/s.
    pub velocity_m_s: f64,
    /// For p, q, r, rad/s.
    pub rate_rad_s: f64,
    /// For φ, θ, ψ, rad.
    pub angle_rad: f64,
    /// For θ₀, B₁, A₁, θ₀TR, rad.
    pub control_rad: f64,
    /// For component states (dynamic inflow ratios), in the states' own units.
    pub component_state: f64,
}

impl Default for StepSizes {
    fn default() -> Self {
        Self {
            velocity_m_s: 0.01,
            rate_rad_s: 1e-3,
            angle_rad: 1e-3,
            control_rad: 1e-4,
            component_state: 1e-5,
        }
    }
}

impl StepSizes {
    /// Every step multiplied by `factor` (0.5 for a halving check).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            velocity_m_s: self.velocity_m_s * factor,
            rate_rad_s: self.rate_rad_s * factor,
            angle_rad: self.angle_rad * factor,
            control_rad: self.control_rad * factor,
            component_state: self.component_state * factor,
        }
    }

    /// The first step that is not a positive finite number, by name.
    pub(crate) fn invalid(&self) -> Option<(&'static str, f64)> {
        [
            ("velocity_m_s", self.velocity_m_s),
            ("rate_rad_s", self.rate_rad_s),
            ("angle_rad", self.angle_rad),
            ("control_rad", self.control_rad),
            ("component_state", self.component_state),
        ]
        .into_iter()
        .find(|(_, h)| !(h.is_finite() && *h > 0.0))
    }
}
