//! The handbook's longitudinal 3-DOF derivative set and its coefficient determinant (TR 67-63
//! §8.2, pp. 8.2-1 to 8.2-4; §9; §10.2.3.1, p. 10.2-44).
//!
//! The handbook writes each perturbation equation as a sum of "total" derivatives times the
//! perturbations and their rates, equal to zero (§6 eqs. (a)-(f)), with the inertia
//! and kinematics inside the derivatives: X_u̇ = Z_ẇ = −m, M_θ̈ = −I_yy, X_θ = −W cos θ₀,
//! Z_θ = −W sin θ₀, X_θ̇ = X_q − m W₀, Z_θ̇ = Z_q + m U₀ (§9.1.2; the totals of §10.2.2.4,
//! where X_θ̇ carries −(W/g)V₀α and Z_θ̇ carries +(W/g)V₀, Table VII, p. 10.2-43).
//! In operator form, with the variables u, w, θ and the rows X, Z, M,
//!
//! ```text
//! | X_u + X_u̇λ   X_w + X_ẇλ   X_θ + X_θ̇λ + X_θ̈λ² |
//! | Z_u          Z_w + Z_ẇλ   Z_θ + Z_θ̇λ + Z_θ̈λ² | = F(λ) = 0
//! | M_u          M_w + M_ẇλ   M_θ + M_θ̇λ + M_θ̈λ² |
//! ```
//!
//! expanded as F(λ) = a11(a33a54 − a53a34) − a13(a31a54 − a51a34) + a14(a31a53 − a51a33)
//! (§8.2). The handbook has no M_θ (zero without attitude-dependent moments); it is kept here
//! so that a linearization with one is not silently truncated.

use super::Linearization;
use super::polynomial::{Polynomial, polynomial_determinant};
use super::system::{LinearSystem, SystemError};
use crate::units::{FT_M, LBF_N};
use nalgebra::DMatrix;
use serde::Serialize;

/// Total longitudinal derivatives as the handbook tabulates them (TR 67-63 §10.2.2.4 Table VII;
/// §9.1.5 and §9.2.5 Tables I-III), in any consistent unit system (the tables are in lb, ft,
/// s, slug; [`Self::from_linearization`] gives SI and [`Self::in_ft_lb_s`] converts).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct HandbookLongitudinal {
    pub x_u: f64,
    pub x_u_dot: f64,
    pub x_w: f64,
    pub x_w_dot: f64,
    pub x_theta: f64,
    pub x_theta_dot: f64,
    pub x_theta_ddot: f64,
    pub z_u: f64,
    pub z_w: f64,
    pub z_w_dot: f64,
    pub z_theta: f64,
    pub z_theta_dot: f64,
    pub z_theta_ddot: f64,
    pub m_u: f64,
    pub m_w: f64,
    pub m_w_dot: f64,
    pub m_theta: f64,
    pub m_theta_dot: f64,
    pub m_theta_ddot: f64,
}

impl HandbookLongitudinal {
    /// The operator matrix, rows X, Z, M and columns u, w, θ.
    pub fn operator_matrix(&self) -> Vec<Vec<Polynomial>> {
        let q = Polynomial::quadratic;
        vec![
            vec![
                q(self.x_u, self.x_u_dot, 0.0),
                q(self.x_w, self.x_w_dot, 0.0),
                q(self.x_theta, self.x_theta_dot, self.x_theta_ddot),
            ],
            vec![
                q(self.z_u, 0.0, 0.0),
                q(self.z_w, self.z_w_dot, 0.0),
                q(self.z_theta, self.z_theta_dot, self.z_theta_ddot),
            ],
            vec![
                q(self.m_u, 0.0, 0.0),
                q(self.m_w, self.m_w_dot, 0.0),
                q(self.m_theta, self.m_theta_dot, self.m_theta_ddot),
            ],
        ]
    }

    /// F(λ), the §8.2 determinant, unnormalised (its leading coefficient is the handbook's A,
    /// X_u̇(Z_ẇM_θ̈ − M_ẇZ_θ̈) = G1·X_u̇ when X_ẇ = X_θ̈ = 0). [`Polynomial::monic`] gives the
    /// handbook's "divide all the coefficients by A" (§10.2.3.1(c)).
    pub fn characteristic_polynomial(&self) -> Polynomial {
        polynomial_determinant(&self.operator_matrix())
    }

    /// The same equations as ẋ = A x with x = (u, w, q, θ), q = θ̇: the rates' coefficients
    /// E = [[X_u̇, X_ẇ, X_θ̈], [0, Z_ẇ, Z_θ̈], [0, M_ẇ, M_θ̈]] are moved to the left,
    /// E (u̇, ẇ, q̇) = −(K (u, w, q) + G θ). No controls. Errors if E is singular.
    pub fn state_space(&self) -> Result<LinearSystem, SystemError> {
        let e = DMatrix::from_row_slice(
            3,
            3,
            &[
                self.x_u_dot,
                self.x_w_dot,
                self.x_theta_ddot,
                0.0,
                self.z_w_dot,
                self.z_theta_ddot,
                0.0,
                self.m_w_dot,
                self.m_theta_ddot,
            ],
        );
        let k = DMatrix::from_row_slice(
            3,
            4,
            &[
                self.x_u,
                self.x_w,
                self.x_theta_dot,
                self.x_theta,
                self.z_u,
                self.z_w,
                self.z_theta_dot,
                self.z_theta,
                self.m_u,
                self.m_w,
                self.m_theta_dot,
                self.m_theta,
            ],
        );
        let Some(rates) = e.lu().solve(&(-k)) else {
            return Err(SystemError::SingularMassMatrix);
        };
        let mut a = DMatrix::zeros(4, 4);
        a.view_mut((0, 0), (3, 4)).copy_from(&rates);
        a[(3, 2)] = 1.0;
        LinearSystem::new(
            a,
            DMatrix::zeros(4, 0),
            ["u", "w", "q", "theta"].map(String::from).to_vec(),
            Vec::new(),
        )
    }

    /// The handbook's totals of a linearization, SI (N, m, s, kg, rad): each row of the state
    /// matrix times the mass (X, Z rows) or I_yy (M row), X_u̇ = Z_ẇ = −m, M_θ̈ = −I_yy, and
    /// the rate derivatives with respect to θ̇ taken as those with respect to q. That last step
    /// is exact wings-level (θ̇ = q cos φ − r sin φ); in a banked trim it is the handbook's own
    /// approximation. Component states (dynamic inflow) are not in the handbook's set: use a
    /// linearization of the quasi-static model, or read A after
    /// [`LinearSystem::residualize`]. Quasi-static models have no ẇ derivatives, so
    /// X_ẇ = Z_ẇ + m = M_ẇ = 0.
    pub fn from_linearization(lin: &Linearization) -> Self {
        Self::from_system(&lin.system, &lin.mass)
    }

    /// [`Self::from_linearization`] with the first-order lag states `lags` (a tandem's rear
    /// rotor in the front rotor's lagged wake, [`crate::aircraft::interference`]) folded into
    /// the ẇ derivatives as the handbook takes its downwash lag (TR 67-63 §10.2.2.4, ∂α_R/∂ẇ).
    ///
    /// A lag state x_l with ẋ_l = (g(x) − x_l)/τ stands for g(t − τ) ≈ g − τ ġ. The
    /// quasi-static part (x_l = g) is the residualized system ([`LinearSystem::residualize`]);
    /// to first order in τ the rest is a force F_l x_l with x_l = −τ (∂g/∂w) ẇ, i.e.
    /// F_ẇ = −F_l τ ∂g/∂w, with τ = −1/A_ll, ∂g/∂w = τ A_lw, and F_l = m A_ul, m A_wl, I_yy A_ql
    /// (the handbook keeps the ẇ term only; the lag's u̇ and q̇ terms are dropped likewise).
    pub fn from_linearization_with_lags(
        lin: &Linearization,
        lags: &[&str],
    ) -> Result<Self, SystemError> {
        let reduced = lin.system.residualize(lags)?;
        let mut h = Self::from_system(&reduced, &lin.mass);
        let m = lin.mass.mass_kg;
        let iyy = lin.mass.inertia_kg_m2[(1, 1)];
        for lag in lags {
            let a = |row: &str, col: &str| {
                lin.system
                    .a_entry(row, col)
                    .ok_or_else(|| SystemError::UnknownName {
                        name: format!("{row}/{col}"),
                        among: "states",
                    })
            };
            let tau_s = -1.0 / a(lag, lag)?;
            let dg_dw = tau_s * a(lag, "w")?;
            h.x_w_dot -= m * a("u", lag)? * tau_s * dg_dw;
            h.z_w_dot -= m * a("w", lag)? * tau_s * dg_dw;
            h.m_w_dot -= iyy * a("q", lag)? * tau_s * dg_dw;
        }
        Ok(h)
    }

    /// The handbook's totals of a linear system of the aircraft with mass properties `mass`
    /// (see [`Self::from_linearization`]).
    pub fn from_system(system: &LinearSystem, mass: &crate::dynamics::MassProperties) -> Self {
        let m = mass.mass_kg;
        let iyy = mass.inertia_kg_m2[(1, 1)];
        let a = |row: &str, col: &str| system.a_entry(row, col).unwrap_or(0.0);
        Self {
            x_u: m * a("u", "u"),
            x_u_dot: -m,
            x_w: m * a("u", "w"),
            x_w_dot: 0.0,
            x_theta: m * a("u", "theta"),
            x_theta_dot: m * a("u", "q"),
            x_theta_ddot: 0.0,
            z_u: m * a("w", "u"),
            z_w: m * a("w", "w"),
            z_w_dot: -m,
            z_theta: m * a("w", "theta"),
            z_theta_dot: m * a("w", "q"),
            z_theta_ddot: 0.0,
            m_u: iyy * a("q", "u"),
            m_w: iyy * a("q", "w"),
            m_w_dot: 0.0,
            m_theta: iyy * a("q", "theta"),
            m_theta_dot: iyy * a("q", "q"),
            m_theta_ddot: -iyy,
        }
    }

    /// SI values converted to the handbook's lb-ft-s-slug units (force per velocity
    /// lbf·s/ft, force per angle lbf/rad, force per rate lbf·s/rad, mass slug, moment per
    /// velocity lbf·s, moment per rate ft·lbf·s/rad, inertia slug·ft²).
    pub fn in_ft_lb_s(&self) -> Self {
        let force = 1.0 / LBF_N;
        let moment = 1.0 / (LBF_N * FT_M);
        // Per m/s → per ft/s multiplies by FT_M; per m/s² likewise.
        Self {
            x_u: self.x_u * force * FT_M,
            x_u_dot: self.x_u_dot * force * FT_M,
            x_w: self.x_w * force * FT_M,
            x_w_dot: self.x_w_dot * force * FT_M,
            x_theta: self.x_theta * force,
            x_theta_dot: self.x_theta_dot * force,
            x_theta_ddot: self.x_theta_ddot * force,
            z_u: self.z_u * force * FT_M,
            z_w: self.z_w * force * FT_M,
            z_w_dot: self.z_w_dot * force * FT_M,
            z_theta: self.z_theta * force,
            z_theta_dot: self.z_theta_dot * force,
            z_theta_ddot: self.z_theta_ddot * force,
            m_u: self.m_u * moment * FT_M,
            m_w: self.m_w * moment * FT_M,
            m_w_dot: self.m_w_dot * moment * FT_M,
            m_theta: self.m_theta * moment,
            m_theta_dot: self.m_theta_dot * moment,
            m_theta_ddot: self.m_theta_ddot * moment,
        }
    }
}
