//! Main-rotor downwash interference on the fuselage, wing, tails and tail rotor (TR 67-63
//! §7.6, pp. 7.6-1 to 7.6-6).
//!
//! The handbook takes the change of a component's local angle of attack to be "the average
//! downwash velocity of the rotor, divided by the free stream velocity, and multiplied by an
//! appropriate downwash interference factor" (§7.6, p. 7.6-1), written with the rotor's trim
//! quantities as ε = K (tan α_c − λ/μ) (§7.6 (a)-(g), pp. 7.6-2, 7.6-3; §5.1.2 step (h), p. 5.1-4).
//! Since λ = μ tan α_c − v_i/ΩR (List of Symbols: λ = (V₀ sin α_c − v_i)/ΩR, μ = V₀ cos α_c/ΩR),
//! the bracket is λ_i/μ with λ_i = v_i/ΩR = μ tan α_c − λ, i.e. ε = K v_i/(V cos α_c). It
//! neglects the change of the local speed (§7.6, p. 7.6-1).
//!
//! # What this module does with it
//!
//! The components here add the downwash as a **velocity**, K·λ_i·ΩR along body +z (air moving
//! down), to their local relative wind, and take α, β and q from the sum. In forward flight
//! this changes the local angle by atan(K v_i/u) ≈ K v_i/V, the handbook's ε to first order
//! (at the handbook's first-approximation trim, 0.012072 rad against its 0.012085, 0.1 %;
//! `tests/integration/airframe_surfaces.rs`), and
//! changes q only to second order, as the handbook assumes. As μ → 0 it stays defined: in hover
//! the component sits in a vertical stream of speed K v_i (a fully developed wake has about
//! twice the disc value, so K ≈ 2 for a surface inside it and 0 outside; the handbook's K = 1
//! is its forward-flight value). That is the hover blend: no division, no switch.
//!
//! K may be constant (the handbook recommends K_FFUS = K_FT = K_FVT = K_FTR = 1.0 for a single
//! rotor, §7.6, p. 7.6-4, and uses K = 1.0 in its sample trim, §10.1.1 step (h), p. 10.1-9) or
//! a table against the wake skew angle χ = 90° + tan⁻¹(λ/μ) (§7.6 "wake angle", p. 7.6-3;
//! its Fig. 1, p. 7.6-5, gives K this way for a tandem rear rotor), which is how a hover value
//! and a cruise value are joined.
//!
//! Not modelled: the wake's transport delay to the tail, the lateral skew of the wake in
//! sideslip, and the shaft tilt (the downwash is taken along body z; the handbook's ε is
//! itself a small-angle quantity).

use super::table::Table1;
use crate::component::RotorWake;
use nalgebra::Vector3;

/// λ_i = μ tan α_c − λ, the induced inflow ratio v_i/ΩR recovered from the handbook's
/// quantities (TR 67-63 List of Symbols, λ and μ; `RotorWake` field definitions). Finite for
/// any finite wake: tan of a finite f64 is finite.
///
/// At μ = 0 (hover, and climb or descent along the shaft) μ tan α_c = V sin α_c/ΩR is the
/// axial velocity ratio, which the product no longer carries (α_c = ±90° or 0 with V = 0);
/// there λ_i is v_i/ΩR from the wake's own induced velocity, the limit of the expression as
/// μ → 0. Taking μ tan α_c = 0 instead would count a vertical velocity of the aircraft in
/// the downwash, so that a heave perturbation about hover moved the wake at the tail with
/// the aircraft (a wrong airframe heave damping, issue #5).
pub fn induced_inflow_ratio(wake: &RotorWake) -> f64 {
    let mu = wake.advance_ratio;
    if mu == 0.0 {
        // A wake of zero tip speed (a rotor at rest, `RotorWake::default()`) has no downwash.
        return if wake.tip_speed_m_s > 0.0 {
            wake.induced_velocity_m_s / wake.tip_speed_m_s
        } else {
            0.0
        };
    }
    mu * wake.disc_angle_of_attack_rad.tan() - wake.inflow_ratio
}

/// The handbook's downwash angle at a component with interference factor `k`, rad:
/// ε = atan2(K λ_i, μ), so that **tan ε = K (tan α_c − λ/μ)**, the handbook's §7.6 expression
/// (the deflection of a stream of in-plane speed μΩR by a normal velocity K λ_i ΩR).
///
/// The handbook uses the small-angle value ε = K (tan α_c − λ/μ) itself; the two differ by
/// ε³/3 (3·10⁻⁶ rad at the §10.1 trim, ε = 0.0212). As μ → 0 the handbook value diverges
/// while this one tends to ±π/2, the vertical wake of hover, with no division by μ.
/// For the tail rotor (or any component that works with angles rather than velocities).
pub fn downwash_angle_rad(k: f64, wake: &RotorWake) -> f64 {
    (k * induced_inflow_ratio(wake)).atan2(wake.advance_ratio)
}

/// The downwash velocity at a component with interference factor `k`, m/s, positive down:
/// K λ_i ΩR (= K v_i for a consistent wake). What [`Downwash::velocity_body_m_s`] adds to
/// the local relative wind.
pub fn downwash_velocity_m_s(k: f64, wake: &RotorWake) -> f64 {
    k * induced_inflow_ratio(wake) * wake.tip_speed_m_s
}

/// Wake skew angle χ = 90° + tan⁻¹(λ/μ) (TR 67-63 §7.6, p. 7.6-3), rad, written as
/// atan2(μ, −λ): 0 for the vertical wake of hover (λ < 0, μ = 0), near 90° in fast flight.
/// Equal to the handbook's form for μ > 0 and defined at μ = 0.
pub fn wake_skew_angle_rad(wake: &RotorWake) -> f64 {
    wake.advance_ratio.atan2(-wake.inflow_ratio)
}

/// The interference factor K of one component (handbook §7.6).
#[derive(Debug, Clone, PartialEq)]
pub enum DownwashFactor {
    /// The same K at every flight condition (the handbook's practice).
    Constant(f64),
    /// K against wake skew angle χ (rad), linearly interpolated and clamped at the ends.
    VsWakeSkew(Table1),
}

/// A component's exposure to the main rotor's wake.
#[derive(Debug, Clone, PartialEq)]
pub struct Downwash {
    pub factor: DownwashFactor,
}

impl Downwash {
    /// No interference (K = 0): a component outside the wake, or a rotorless test.
    pub fn none() -> Self {
        Self {
            factor: DownwashFactor::Constant(0.0),
        }
    }

    pub fn constant(k: f64) -> Self {
        Self {
            factor: DownwashFactor::Constant(k),
        }
    }

    /// K at the present wake.
    pub fn k(&self, wake: &RotorWake) -> f64 {
        match &self.factor {
            DownwashFactor::Constant(k) => *k,
            DownwashFactor::VsWakeSkew(table) => table.eval(wake_skew_angle_rad(wake)),
        }
    }

    /// The velocity the wake adds to the component's relative wind, body axes, m/s:
    /// (0, 0, K λ_i ΩR); zero without a wake.
    pub fn velocity_body_m_s(&self, wake: Option<&RotorWake>) -> Vector3<f64> {
        match wake {
            Some(w) => Vector3::new(0.0, 0.0, downwash_velocity_m_s(self.k(w), w)),
            None => Vector3::zeros(),
        }
    }
}
