//! One blade's pass around the azimuth: the harmonic-balance residual of its flap (and torsion)
//! equation, projected onto 1, cos kψ, sin kψ by the N-point rule, with its analytic Jacobian,
//! the mean thrust and its derivatives, and the mean hub load (module doc of [`super`]).
//!
//! The Jacobian's entries are projections Σ_i f(ψ_i) φ_j(ψ_i) φ_c(ψ_i) (and with dφ_c/dψ) of a
//! pointwise derivative f on products of two basis functions. By the product-to-sum identities
//! (cos a cos b = ½[cos(a − b) + cos(a + b)], and so on) each is a combination of the N-point
//! sums Σ f cos mψ_i and Σ f sin mψ_i for m = 0 … 2K. So a pass accumulates those 2(2K + 1)
//! sums per pointwise derivative instead of the (2K + 1)² entries per point, and assembles the
//! Jacobian from them once ([`Projections`]); the identities hold at every point, so the
//! result is the same sum to round-off (`jacobian_tests` checks it against central
//! differences).

use super::{DistinctBlade, Rotor};
use crate::rotor::data::{SectionModel, TorsionDynamics};
use crate::rotor::element::{Conditions, Flap, LANES, SpanSums, Winds, hub_load, integrate_span};
use crate::rotor::solution::{BladeFlap, HubLoad, MAX_FLAP_COEFFICIENTS};
use nalgebra::{SMatrix, SVector};

/// Harmonics m = 0 … 2K of the projections (module doc).
const MAX_PRODUCT_HARMONICS: usize = MAX_FLAP_COEFFICIENTS;

/// The pass's results for a blade of `N` unknowns: the flap coefficients c₀ … c_{nc−1}, then,
/// for a blade elastic in torsion, the torsion coefficients (the same layout) at nc … 2nc − 1.
/// A blade rigid in torsion on a rotor whose other blades are not has identity rows beyond nc.
/// Flap rows are in rad (divided by I_β Ω²), torsion rows likewise (by I_θ Ω²).
pub(super) struct Sweep<const N: usize> {
    pub(super) residual: SVector<f64, N>,
    /// ∂residual/∂unknowns.
    pub(super) jacobian: SMatrix<f64, N, N>,
    /// ∂residual/∂v₀, per m/s.
    pub(super) d_residual_d_v: SVector<f64, N>,
    /// Revolution-mean thrust of the blade, N.
    pub(super) thrust_n: f64,
    pub(super) d_thrust_d_coef: SVector<f64, N>,
    pub(super) d_thrust_d_v: f64,
    /// Revolution-mean root load on the hub, computational frame.
    pub(super) hub: HubLoad,
    /// Revolution means of the lift moment about the disc centre times sin ψ and cos ψ, N·m.
    pub(super) lift_moment_sin_nm: f64,
    pub(super) lift_moment_cos_nm: f64,
}

/// What a pass computes besides the residual, the thrust and the lift moments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Need {
    /// The Jacobian, the inflow column and the thrust's derivatives.
    pub(super) jacobian: bool,
    /// The mean hub load.
    pub(super) loads: bool,
}

/// How many pointwise derivatives' projections make the Jacobian: of the flap residual with
/// respect to β and dβ/dψ (a blade rigid in torsion), and besides, for a blade elastic in
/// torsion, of −M_ea with respect to β, dβ/dψ and θ_e, and of the flap residual with respect
/// to θ_e.
const FLAP_DERIVATIVES: usize = 2;
const ALL_DERIVATIVES: usize = 6;

/// Σ_i f(ψ_i) cos mψ_i and Σ_i f(ψ_i) sin mψ_i, m = 0 … 2K, of each pointwise derivative f
/// (module doc).
struct Projections {
    cos: [[f64; MAX_PRODUCT_HARMONICS]; ALL_DERIVATIVES],
    sin: [[f64; MAX_PRODUCT_HARMONICS]; ALL_DERIVATIVES],
}

/// Basis function `index` (1, cos ψ, sin ψ, cos 2ψ, …) as (is a sine, harmonic).
fn basis(index: usize) -> (bool, isize) {
    (
        index > 0 && index.is_multiple_of(2),
        index.div_ceil(2) as isize,
    )
}

impl Projections {
    fn new() -> Self {
        Self {
            cos: [[0.0; MAX_PRODUCT_HARMONICS]; ALL_DERIVATIVES],
            sin: [[0.0; MAX_PRODUCT_HARMONICS]; ALL_DERIVATIVES],
        }
    }

    /// Adds point i's `values` of the first `count` derivatives, with cos mψ_i and sin mψ_i in
    /// `cos_m` and `sin_m`.
    fn add(&mut self, values: &[f64; ALL_DERIVATIVES], count: usize, cos_m: &[f64], sin_m: &[f64]) {
        let rows = self.cos.iter_mut().zip(self.sin.iter_mut());
        for ((cos, sin), &v) in rows.zip(values).take(count) {
            for ((c, s), (cm, sm)) in cos
                .iter_mut()
                .zip(sin.iter_mut())
                .zip(cos_m.iter().zip(sin_m))
            {
                *c += v * cm;
                *s += v * sm;
            }
        }
    }

    fn cos_sum(&self, f: usize, m: isize) -> f64 {
        self.cos[f][m.unsigned_abs()]
    }

    fn sin_sum(&self, f: usize, m: isize) -> f64 {
        (m.signum() as f64) * self.sin[f][m.unsigned_abs()]
    }

    /// Σ_i f φ_j φ_c over two basis functions given as (is a sine, harmonic).
    fn product(&self, f: usize, (sin_j, hj): (bool, isize), (sin_c, hc): (bool, isize)) -> f64 {
        let (d, s) = (hj - hc, hj + hc);
        0.5 * match (sin_j, sin_c) {
            (false, false) => self.cos_sum(f, d) + self.cos_sum(f, s),
            (true, true) => self.cos_sum(f, d) - self.cos_sum(f, s),
            (false, true) => self.sin_sum(f, s) - self.sin_sum(f, d),
            (true, false) => self.sin_sum(f, s) + self.sin_sum(f, d),
        }
    }

    /// Σ_i f φ_j φ_c, by basis index.
    fn with_basis(&self, f: usize, j: usize, c: usize) -> f64 {
        self.product(f, basis(j), basis(c))
    }

    /// Σ_i f φ_j dφ_c/dψ, by basis index: d(cos hψ)/dψ = −h sin hψ, d(sin hψ)/dψ = h cos hψ.
    fn with_basis_derivative(&self, f: usize, j: usize, c: usize) -> f64 {
        let (sin_c, hc) = basis(c);
        let h = hc as f64;
        if sin_c {
            h * self.product(f, basis(j), (false, hc))
        } else {
            -h * self.product(f, basis(j), (true, hc))
        }
    }
}

impl Rotor {
    /// One pass around the azimuth for blade `d` at iterate `flap`.
    pub(super) fn sweep<const N: usize>(
        &self,
        d: &DistinctBlade,
        cond: &Conditions,
        flap: &BladeFlap,
        need: Need,
    ) -> Sweep<N> {
        let nc = 2 * flap.harmonics + 1;
        let mut out = if need.jacobian {
            self.azimuth_sums::<N, true>(d, cond, flap, need.loads)
        } else {
            self.azimuth_sums::<N, false>(d, cond, flap, need.loads)
        };
        self.add_flap_linear_terms(d, cond, flap, &mut out);
        let nu = if d.blade.torsion.is_some() {
            self.add_torsion_linear_terms(d, cond, flap, &mut out);
            2 * nc
        } else {
            nc
        };
        // Scale the flap rows to radians (divide by I_β Ω²) for a meaningful tolerance.
        let omega = cond.rotor_speed_rad_s;
        let scale = 1.0 / (d.blade.flap_inertia_kg_m2 * omega * omega);
        for j in 0..nc {
            out.residual[j] *= scale;
            out.d_residual_d_v[j] *= scale;
            for c in 0..nu {
                out.jacobian[(j, c)] *= scale;
            }
        }
        for j in nu..N {
            out.jacobian[(j, j)] = 1.0;
        }
        out
    }

    /// The azimuth sums: the nonlinear part of each residual row (centrifugal stiffness minus
    /// the aerodynamic flap moment, RTVIB eqs. 33-42's harmonic projections; the torsion rows'
    /// −M_ea), with its Jacobian if `JACOBIAN`, the mean thrust (and its derivatives), the lift
    /// moments, and the mean hub load if `loads`. The azimuth points go through the span
    /// integral [`LANES`] at a time.
    #[allow(clippy::needless_range_loop)] // rows, columns and basis functions indexed together
    fn azimuth_sums<const N: usize, const JACOBIAN: bool>(
        &self,
        d: &DistinctBlade,
        cond: &Conditions,
        flap: &BladeFlap,
        loads: bool,
    ) -> Sweep<N> {
        let b = &d.blade;
        let k = flap.harmonics;
        let nc = 2 * k + 1;
        let n = self.data.quadrature.azimuth_points;
        let omega = cond.rotor_speed_rad_s;
        let w = cond.omega_rad_s;
        let i_b = b.flap_inertia_kg_m2;
        let e_s = b.hinge_offset_m * b.flap_first_moment_kg_m;
        let omega_eff_sq = omega * omega - 2.0 * omega * w.z;
        let inv_n = 1.0 / n as f64;
        let exact = cond.model == SectionModel::Exact;
        let torsion = b.torsion.is_some();
        let mut out: Sweep<N> = Sweep {
            residual: SVector::zeros(),
            jacobian: SMatrix::zeros(),
            d_residual_d_v: SVector::zeros(),
            thrust_n: 0.0,
            d_thrust_d_coef: SVector::zeros(),
            d_thrust_d_v: 0.0,
            hub: HubLoad::default(),
            lift_moment_sin_nm: 0.0,
            lift_moment_cos_nm: 0.0,
        };
        let mut phi = [[0.0; MAX_FLAP_COEFFICIENTS]; LANES];
        let mut dphi = [[0.0; MAX_FLAP_COEFFICIENTS]; LANES];
        let mut flaps = [Flap::default(); LANES];
        let mut winds = Winds::default();
        let mut span = SpanSums::default();
        let mut projections = Projections::new();
        let derivatives = if torsion {
            ALL_DERIVATIVES
        } else {
            FLAP_DERIVATIVES
        };
        for first in (0..n).step_by(LANES) {
            let lanes = (n - first).min(LANES);
            for l in 0..lanes {
                let i = first + l;
                flaps[l] = self.flap_at_point(cond, flap, i, &mut phi[l], &mut dphi[l]);
                let (c1, s1) = self.harmonic_at(i, 1);
                winds.set(l, b, cond, c1, s1, &flaps[l]);
            }
            winds.fill_from_first(lanes);
            integrate_span::<JACOBIAN>(b, &d.stations, cond, &winds, &mut span);
            for l in 0..lanes {
                let i = first + l;
                let (c1, s1) = self.harmonic_at(i, 1);
                let (f, phi, dphi) = (&flaps[l], &phi[l], &dphi[l]);
                let sums = span.point(l, &winds, b, cond);
                // Pointwise nonlinear centrifugal stiffness and its β-derivative.
                let (centrifugal, d_centrifugal) = if exact {
                    let (sb, cb) = (f.sin_beta, f.cos_beta);
                    (
                        omega_eff_sq * (e_s * sb + i_b * sb * cb),
                        omega_eff_sq * (e_s * cb + i_b * (cb * cb - sb * sb)),
                    )
                } else {
                    (
                        omega_eff_sq * (e_s + i_b) * f.beta,
                        omega_eff_sq * (e_s + i_b),
                    )
                };
                let pointwise = centrifugal - sums.flap_moment_nm;
                let d_pointwise_d_beta = d_centrifugal - sums.d_flap_moment[0];
                let d_pointwise_d_dbeta = -sums.d_flap_moment[1];
                // The rule's weights on the basis functions: 1/N on a₀'s row, 2/N on the others.
                let mut wphi = [0.0; MAX_FLAP_COEFFICIENTS];
                for j in 0..nc {
                    wphi[j] = if j == 0 { inv_n } else { 2.0 * inv_n } * phi[j];
                    out.residual[j] += wphi[j] * pointwise;
                }
                if JACOBIAN {
                    for j in 0..nc {
                        out.d_residual_d_v[j] -= wphi[j] * sums.d_flap_moment[2];
                    }
                    let dm = sums.d_pitch_moment;
                    let values = [
                        d_pointwise_d_beta,
                        d_pointwise_d_dbeta,
                        dm[0],
                        dm[1],
                        dm[3],
                        sums.d_flap_moment_d_pitch,
                    ];
                    let row = i * self.table_harmonics;
                    projections.add(
                        &values,
                        derivatives,
                        &self.cos_table[row..=row + 2 * k],
                        &self.sin_table[row..=row + 2 * k],
                    );
                }
                out.thrust_n += inv_n * sums.thrust_n;
                if JACOBIAN {
                    out.d_thrust_d_v += inv_n * sums.d_thrust[2];
                    for c in 0..nc {
                        out.d_thrust_d_coef[c] +=
                            inv_n * (sums.d_thrust[0] * phi[c] + sums.d_thrust[1] * dphi[c]);
                    }
                }
                if torsion {
                    // Torsion rows: the pointwise residual −M_ea(ψ) (the linear inertia and
                    // spring terms are added exactly by `add_torsion_linear_terms`); the flap
                    // rows' and the thrust's θ_e columns.
                    let dm = sums.d_pitch_moment;
                    for j in 0..nc {
                        out.residual[nc + j] -= wphi[j] * sums.pitch_moment_nm;
                    }
                    if JACOBIAN {
                        for j in 0..nc {
                            out.d_residual_d_v[nc + j] -= wphi[j] * dm[2];
                        }
                    }
                    if JACOBIAN {
                        for c in 0..nc {
                            out.d_thrust_d_coef[nc + c] += inv_n * sums.d_thrust_d_pitch * phi[c];
                        }
                    }
                }
                out.lift_moment_sin_nm += inv_n * sums.lift_moment_nm * s1;
                out.lift_moment_cos_nm += inv_n * sums.lift_moment_nm * c1;
                if loads {
                    let (force, moment) =
                        hub_load(b, cond, c1, s1, f, &sums, d.centrifugal_correction);
                    out.hub.force_n += force * inv_n;
                    out.hub.moment_nm += moment * inv_n;
                }
            }
        }
        if JACOBIAN {
            // The rule's weights: 1/N on a₀'s row, 2/N on the others (as `wphi`).
            let jac = &mut out.jacobian;
            for j in 0..nc {
                let w = if j == 0 { inv_n } else { 2.0 * inv_n };
                for c in 0..nc {
                    jac[(j, c)] += w
                        * (projections.with_basis(0, j, c)
                            + projections.with_basis_derivative(1, j, c));
                    if torsion {
                        jac[(nc + j, c)] -= w
                            * (projections.with_basis(2, j, c)
                                + projections.with_basis_derivative(3, j, c));
                        jac[(nc + j, nc + c)] -= w * projections.with_basis(4, j, c);
                        jac[(j, nc + c)] -= w * projections.with_basis(5, j, c);
                    }
                }
            }
        }
        out
    }

    /// cos hψ_i and sin hψ_i.
    fn harmonic_at(&self, i: usize, h: usize) -> (f64, f64) {
        let at = i * self.table_harmonics + h;
        (self.cos_table[at], self.sin_table[at])
    }

    /// The flap state at azimuth point `i`, ψ_i = 2πi/N, and the basis functions φ (1, cos kψ,
    /// sin kψ) with their ψ-derivatives there.
    fn flap_at_point(
        &self,
        cond: &Conditions,
        flap: &BladeFlap,
        i: usize,
        phi: &mut [f64; MAX_FLAP_COEFFICIENTS],
        dphi: &mut [f64; MAX_FLAP_COEFFICIENTS],
    ) -> Flap {
        phi[0] = 1.0;
        dphi[0] = 0.0;
        let (mut beta, mut dbeta, mut ddbeta) = (flap.coefficients[0], 0.0, 0.0);
        let mut elastic_pitch = flap.torsion[0];
        for h in 1..=flap.harmonics {
            let (ch, sh) = self.harmonic_at(i, h);
            let hf = h as f64;
            phi[2 * h - 1] = ch;
            phi[2 * h] = sh;
            dphi[2 * h - 1] = -hf * sh;
            dphi[2 * h] = hf * ch;
            let (bc, bs) = (flap.coefficients[2 * h - 1], flap.coefficients[2 * h]);
            beta += bc * ch + bs * sh;
            dbeta += hf * (-bc * sh + bs * ch);
            ddbeta -= hf * hf * (bc * ch + bs * sh);
            elastic_pitch += flap.torsion[2 * h - 1] * ch + flap.torsion[2 * h] * sh;
        }
        Flap::new(cond.model, beta, dbeta, ddbeta, elastic_pitch)
    }

    /// The flap equation's terms linear in the coefficients, exact in the harmonics (module doc
    /// of [`super`]): inertia −k²Ω²I_β, damping kΩC_β, spring K_β(β − β_p), and the hub-rate
    /// forcing −2Ω(I_β + e S_β)(p cos ψ − q sin ψ).
    fn add_flap_linear_terms<const N: usize>(
        &self,
        d: &DistinctBlade,
        cond: &Conditions,
        flap: &BladeFlap,
        out: &mut Sweep<N>,
    ) {
        let b = &d.blade;
        let omega = cond.rotor_speed_rad_s;
        let w = cond.omega_rad_s;
        let i_b = b.flap_inertia_kg_m2;
        let e_s = b.hinge_offset_m * b.flap_first_moment_kg_m;
        let gyro = 2.0 * omega * (i_b + e_s);
        out.residual[0] += b.flap_spring_nm_per_rad * (flap.coefficients[0] - b.precone_rad);
        out.jacobian[(0, 0)] += b.flap_spring_nm_per_rad;
        for h in 1..=flap.harmonics {
            let hf = h as f64;
            let (ic, is) = (2 * h - 1, 2 * h);
            let diag = b.flap_spring_nm_per_rad - hf * hf * omega * omega * i_b;
            let damp = hf * omega * b.flap_damping_nm_s_per_rad;
            out.residual[ic] += diag * flap.coefficients[ic] + damp * flap.coefficients[is];
            out.residual[is] += diag * flap.coefficients[is] - damp * flap.coefficients[ic];
            out.jacobian[(ic, ic)] += diag;
            out.jacobian[(ic, is)] += damp;
            out.jacobian[(is, is)] += diag;
            out.jacobian[(is, ic)] -= damp;
            if h == 1 {
                out.residual[ic] -= gyro * w.x;
                out.residual[is] += gyro * w.y;
            }
        }
    }

    /// The torsion equation's linear terms, I_θ θ̈_e + K_θ θ_e = M_ea:
    /// harmonic h contributes (K_θ − h²Ω²I_θ) on the diagonal (no structural damping is given,
    /// ARL-TR-75 §A-2); quasi-static, K_θ. Then the torsion rows are scaled to radians (by I_θ Ω²).
    fn add_torsion_linear_terms<const N: usize>(
        &self,
        d: &DistinctBlade,
        cond: &Conditions,
        flap: &BladeFlap,
        out: &mut Sweep<N>,
    ) {
        let Some(t) = d.blade.torsion else {
            return;
        };
        let nc = 2 * flap.harmonics + 1;
        let omega = cond.rotor_speed_rad_s;
        let i_t = t.pitch_inertia_kg_m2;
        let k_t = t.stiffness_nm_per_rad(omega);
        let inertia = match self.data.torsion_dynamics {
            TorsionDynamics::Dynamic => i_t,
            TorsionDynamics::QuasiStatic => 0.0,
        };
        for c in 0..nc {
            let h = c.div_ceil(2);
            let diag = k_t - (h * h) as f64 * omega * omega * inertia;
            out.residual[nc + c] += diag * flap.torsion[c];
            out.jacobian[(nc + c, nc + c)] += diag;
        }
        let scale = 1.0 / (i_t * omega * omega);
        for j in nc..2 * nc {
            out.residual[j] *= scale;
            out.d_residual_d_v[j] *= scale;
            for c in 0..2 * nc {
                out.jacobian[(j, c)] *= scale;
            }
        }
    }
}

#[cfg(test)]
mod jacobian_tests {
    //! The Newton iteration's analytic derivatives (the harmonic-balance Jacobian of each blade,
    //! its inflow column, and the thrust's derivatives that couple the blades through the
    //! momentum equation) against central differences of the same residual, at the states where
    //! the iteration is slow: a damaged rotor in a fast roll.

    use super::*;
    use crate::rotor::solver::InflowInput;
    use crate::rotor::solver::fixtures::{damaged_main_rotor, rolling_state};

    const NEED: Need = Need {
        jacobian: true,
        loads: false,
    };

    /// `flap` with unknown `c` (flap coefficients, then torsion coefficients) moved by `h`.
    fn moved(flap: &BladeFlap, nc: usize, c: usize, h: f64) -> BladeFlap {
        let mut f = *flap;
        if c < nc {
            f.coefficients[c] += h;
        } else {
            f.torsion[c - nc] += h;
        }
        f
    }

    /// Largest error of the analytic derivatives against central differences over every
    /// distinct blade, relative to the largest analytic entry of the same kind (so a term
    /// missing anywhere shows at its own size, whatever the entry it sits in).
    /// Returns (Jacobian, inflow column, thrust derivatives) errors.
    fn worst_relative_error<const N: usize>(
        rotor: &Rotor,
        cond: &Conditions,
        flaps: &[BladeFlap],
    ) -> [f64; 3] {
        // Steps: 1e-5 rad (flap and torsion coefficients, residual rows in rad), 1e-3 m/s
        // (induced velocity, about 1e-3 of its value).
        let (h, hv) = (1e-5, 1e-3);
        let mut worst = [0.0f64; 3];
        for (d, flap) in rotor.distinct.iter().zip(flaps) {
            let nc = 2 * flap.harmonics + 1;
            let nu = if d.blade.torsion.is_some() {
                2 * nc
            } else {
                nc
            };
            let s = rotor.sweep::<N>(d, cond, flap, NEED);
            let j_scale = s.jacobian.view((0, 0), (nu, nu)).amax();
            let v_scale = s.d_residual_d_v.as_slice()[..nu]
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs()));
            let t_scale = s.d_thrust_d_coef.as_slice()[..nu]
                .iter()
                .fold(s.d_thrust_d_v.abs() * hv / h, |m, x| m.max(x.abs()));
            for c in 0..nu {
                let plus = rotor.sweep::<N>(d, cond, &moved(flap, nc, c, h), NEED);
                let minus = rotor.sweep::<N>(d, cond, &moved(flap, nc, c, -h), NEED);
                for j in 0..nu {
                    let fd = (plus.residual[j] - minus.residual[j]) / (2.0 * h);
                    worst[0] = worst[0].max((fd - s.jacobian[(j, c)]).abs() / j_scale);
                }
                let fd = (plus.thrust_n - minus.thrust_n) / (2.0 * h);
                worst[2] = worst[2].max((fd - s.d_thrust_d_coef[c]).abs() / t_scale);
            }
            let (mut up, mut down) = (*cond, *cond);
            up.inflow_m_s[0] += hv;
            down.inflow_m_s[0] -= hv;
            let (plus, minus) = (
                rotor.sweep::<N>(d, &up, flap, NEED),
                rotor.sweep::<N>(d, &down, flap, NEED),
            );
            for j in 0..nu {
                let fd = (plus.residual[j] - minus.residual[j]) / (2.0 * hv);
                worst[1] = worst[1].max((fd - s.d_residual_d_v[j]).abs() / v_scale);
            }
            // The thrust's inflow derivative, on the scale of its flap derivatives × hv/h.
            let fd = (plus.thrust_n - minus.thrust_n) / (2.0 * hv);
            worst[2] = worst[2].max((fd - s.d_thrust_d_v).abs() * (hv / h) / t_scale);
        }
        worst
    }

    /// Checks the derivatives at the start of the iteration, two iterates on (far from the
    /// root, where a missing term would slow Newton down) and at the solution.
    fn check(aircraft: &str, inflow: InflowInput) {
        let mut rotor = damaged_main_rotor(aircraft, 0.48);
        let (motion, controls) = rolling_state();
        for iterations in [1, 3, 50] {
            rotor.data.solver.max_iterations = iterations;
            let sol = rotor.solve(&motion, &controls, inflow);
            let flaps = &sol.flaps[..rotor.distinct.len()];
            let worst = match rotor.block_size() {
                13 => worst_relative_error::<13>(&rotor, &sol.conditions, flaps),
                26 => worst_relative_error::<26>(&rotor, &sol.conditions, flaps),
                n => panic!("K = 6 has blocks of 13 or 26 unknowns, not {n}"),
            };
            println!("{aircraft}, after {iterations} iterations: {worst:?}");
            // Central differences err by h²/6·|r'''| plus rounding ε·|r|/h ≈ 1e-16 · 10 / 1e-5
            // = 1e-10 of the scale; measured ≤ 2.5e-10 at all three iterates of both rotors.
            // The bound 1e-6 leaves a factor 4000 for that and still catches a missing term:
            // dropping the hub-rate part s ∂(ω·n)/∂β of ∂U_T/∂β gives 5e-4, dropping the
            // hinge-offset part −e ∂(cos β)/∂β ω·e_t of ∂U_P/∂β 8e-5 (both tried).
            // A section crossing the folded airfoil's α = ±90° within ±h would break the
            // difference (c_l jumps there); none does at these iterates.
            for (what, e) in ["Jacobian", "inflow column", "thrust derivatives"]
                .iter()
                .zip(worst)
            {
                assert!(
                    e < 1e-6,
                    "{aircraft}, iterate {iterations}: {what} off by {e:e} relative"
                );
            }
        }
    }

    /// The UH-60A as flown: exact section, reverse flow, Glauert inflow, rigid blades.
    #[test]
    fn jacobian_matches_central_differences_on_a_rolling_damaged_uh60a() {
        check("uh60a.toml", InflowInput::Momentum);
    }

    /// RTVIB's options: small-angle section, pitch-flap coupling δ₃, quasi-static torsion
    /// (the elastic-pitch rows and columns), hover momentum inflow.
    #[test]
    fn jacobian_matches_central_differences_on_a_rolling_damaged_rtvib_rotor() {
        check("uh60a-rtvib.toml", InflowInput::HoverMomentum);
    }
}
