//! Blade-section forces per unit span from the local wind, and their derivatives (for the
//! Newton Jacobian).
//!
//! U_T is the wind component along the blade's direction of motion (positive when the wind
//! meets the leading edge), U_P the component along the blade normal, positive down through
//! the disc. The normal force F_n acts along the blade's upward normal, F_t along its direction
//! of motion (negative: a drag on the rotor).

use super::airfoil::Airfoil;
use super::data::SectionModel;

/// Force per unit span and its partial derivatives.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SectionForce {
    pub normal_n_m: f64,
    pub inplane_n_m: f64,
    pub d_normal_d_up: f64,
    pub d_normal_d_ut: f64,
    pub d_normal_d_pitch: f64,
}

/// Section force at pitch `pitch_rad` in the local wind (u_t, u_p), m/s.
///
/// Exact model (Johnson *Helicopter Theory* §5.1): W = √(U_T² + U_P²), φ = atan2(U_P, U_T),
/// α = θ − φ, lift ½ρcW²c_l normal to the wind, drag ½ρcW²c_d along it:
/// F_n = ½ρcW(c_l U_T − c_d U_P), F_t = −½ρcW(c_l U_P + c_d U_T). With U_T < 0 (reverse flow) the
/// same expressions hold with the folded/tabulated α ≈ ±π: the lift reverses with the wind.
///
/// Small-angle model (Gessow & Myers ch. 8): F_n = ½ρca(θU_T² − U_P U_T),
/// F_t = −½ρc[a(θU_T U_P − U_P²) + δ₀U_T²].
///
/// `lifting` false: outboard of the tip-loss radius B·R, lift is zero and only drag remains.
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn section_force(
    model: SectionModel,
    airfoil: &Airfoil,
    lifting: bool,
    half_rho_chord: f64,
    speed_of_sound_m_s: f64,
    pitch_rad: f64,
    u_t: f64,
    u_p: f64,
) -> SectionForce {
    let q = half_rho_chord;
    match model {
        SectionModel::Exact => {
            let w2 = u_t * u_t + u_p * u_p;
            if w2 < 1e-18 {
                return SectionForce::default();
            }
            let w = w2.sqrt();
            let alpha = pitch_rad - atan2(u_p, u_t);
            let c = airfoil.coefficients(alpha, w / speed_of_sound_m_s);
            let (cl, dcl) = if lifting {
                (c.lift, c.lift_slope_per_rad)
            } else {
                (0.0, 0.0)
            };
            let (cd, dcd) = (c.drag, c.drag_slope_per_rad);
            let g = cl * u_t - cd * u_p;
            let h = dcl * u_t - dcd * u_p;
            let dalpha_dup = -u_t / w2;
            let dalpha_dut = u_p / w2;
            SectionForce {
                normal_n_m: q * w * g,
                inplane_n_m: -q * w * (cl * u_p + cd * u_t),
                d_normal_d_up: q * (u_p / w * g + w * (h * dalpha_dup - cd)),
                d_normal_d_ut: q * (u_t / w * g + w * (h * dalpha_dut + cl)),
                d_normal_d_pitch: q * w * h,
            }
        }
        SectionModel::SmallAngle => {
            let (a, d0) = match airfoil {
                Airfoil::Linear(l) => (if lifting { l.lift_slope_per_rad } else { 0.0 }, l.drag_d0),
                // Validation rejects tables with this model; fall back to the nominal slope.
                Airfoil::Table(_) => (
                    if lifting {
                        airfoil.nominal_lift_slope_per_rad()
                    } else {
                        0.0
                    },
                    0.0,
                ),
            };
            SectionForce {
                normal_n_m: q * a * (pitch_rad * u_t * u_t - u_p * u_t),
                inplane_n_m: -q * (a * (pitch_rad * u_t * u_p - u_p * u_p) + d0 * u_t * u_t),
                d_normal_d_up: -q * a * u_t,
                d_normal_d_ut: q * a * (2.0 * pitch_rad * u_t - u_p),
                d_normal_d_pitch: q * a * u_t * u_t,
            }
        }
    }
}

/// Section pitching moment about the quarter chord per unit span (nose up) and its partial
/// derivatives.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SectionMoment {
    pub moment: f64,
    pub d_up: f64,
    pub d_ut: f64,
    pub d_pitch: f64,
}

/// ½ρc²W² c_m with c_m = c₀ + c₁α + c₂α² (RTVIB eqs. 25-27).
///
/// Exact model: W² = U_T² + U_P², α = θ − atan2(U_P, U_T), folded into [−π/2, π/2) as the
/// linear airfoil folds it in reverse flow. Small-angle model: RTVIB's eq. (28) with
/// α = θ − U_P/U_T and W² ≈ U_T²,
/// ½ρc²[c₀U_T² + c₁(θU_T² − U_T U_P) + c₂(θ²U_T² − 2θU_T U_P)] (the U_P² part of α² dropped, as
/// RTVIB drops it).
#[inline]
pub(crate) fn section_moment(
    model: SectionModel,
    coefficients: &[f64; 3],
    half_rho_chord: f64,
    chord_m: f64,
    pitch_rad: f64,
    u_t: f64,
    u_p: f64,
) -> SectionMoment {
    let [c0, c1, c2] = *coefficients;
    let k = half_rho_chord * chord_m;
    match model {
        SectionModel::Exact => {
            let w2 = u_t * u_t + u_p * u_p;
            if w2 < 1e-18 {
                return SectionMoment::default();
            }
            let mut alpha = pitch_rad - atan2(u_p, u_t);
            let half_pi = 0.5 * std::f64::consts::PI;
            if !(-half_pi..half_pi).contains(&alpha) {
                alpha = super::airfoil::wrap_pi(alpha);
                if alpha >= half_pi {
                    alpha -= std::f64::consts::PI;
                } else if alpha < -half_pi {
                    alpha += std::f64::consts::PI;
                }
            }
            let cm = c0 + alpha * (c1 + c2 * alpha);
            let dcm = c1 + 2.0 * c2 * alpha;
            SectionMoment {
                moment: k * w2 * cm,
                d_up: k * (2.0 * u_p * cm - dcm * u_t),
                d_ut: k * (2.0 * u_t * cm + dcm * u_p),
                d_pitch: k * w2 * dcm,
            }
        }
        SectionModel::SmallAngle => {
            let (t, ut2, utup) = (pitch_rad, u_t * u_t, u_t * u_p);
            SectionMoment {
                moment: k
                    * (c0 * ut2 + c1 * (t * ut2 - utup) + c2 * (t * t * ut2 - 2.0 * t * utup)),
                d_up: k * (-c1 * u_t - 2.0 * c2 * t * u_t),
                d_ut: k
                    * (2.0 * c0 * u_t
                        + c1 * (2.0 * t * u_t - u_p)
                        + c2 * (2.0 * t * t * u_t - 2.0 * t * u_p)),
                d_pitch: k * (c1 * ut2 + c2 * (2.0 * t * ut2 - 2.0 * utup)),
            }
        }
    }
}

/// atan2(y, x) to within 2e-15 rad, about twice as fast as libm's on this hot path:
/// octant reduction to t = min/max ∈ [0, 1], then atan t = π/6 + atan((√3 t − 1)/(t + √3)) for
/// t > tan(π/12), and the odd Taylor series to u²¹ on |u| ≤ tan(π/12) (truncation
/// u²³/23 < 3e-15).
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};
    const SQRT3: f64 = 1.732_050_807_568_877_2;
    const TAN_PI_12: f64 = 0.267_949_192_431_122_7;
    let (ax, ay) = (x.abs(), y.abs());
    let (num, den, swap) = if ay <= ax {
        (ay, ax, false)
    } else {
        (ax, ay, true)
    };
    if den == 0.0 {
        return 0.0;
    }
    let t = num / den;
    let (u, base) = if t > TAN_PI_12 {
        ((SQRT3 * t - 1.0) / (t + SQRT3), FRAC_PI_6)
    } else {
        (t, 0.0)
    };
    let u2 = u * u;
    let mut p: f64 = 1.0 / 21.0;
    for c in [
        -1.0 / 19.0,
        1.0 / 17.0,
        -1.0 / 15.0,
        1.0 / 13.0,
        -1.0 / 11.0,
        1.0 / 9.0,
        -1.0 / 7.0,
        1.0 / 5.0,
        -1.0 / 3.0,
        1.0,
    ] {
        p = p.mul_add(u2, c);
    }
    let mut r = base + u * p;
    if swap {
        r = FRAC_PI_2 - r;
    }
    if x < 0.0 {
        r = PI - r;
    }
    if y < 0.0 { -r } else { r }
}

#[cfg(test)]
mod tests {
    #[test]
    fn fast_atan2_matches_libm() {
        let mut worst: f64 = 0.0;
        for i in 0..2000 {
            for j in 0..50 {
                let a = (i as f64 / 1000.0 - 1.0) * std::f64::consts::PI;
                let r = 0.01 + j as f64 * 0.7;
                let (y, x) = (r * a.sin(), r * a.cos());
                worst = worst.max((super::atan2(y, x) - y.atan2(x)).abs());
            }
        }
        assert!(worst < 5e-15, "{worst}");
        assert_eq!(super::atan2(0.0, 0.0), 0.0);
    }
}
