//! Newton's method on the blades' harmonic-balance equations and the momentum equation
//! (module doc of [`super`]): per iterate the blade sweeps, the Newton step by a Schur
//! complement on the inflow, the convergence test, and the limited update.
//!
//! Two ways with the Jacobian: [`Jacobian::EveryIterate`] rebuilds it at every iterate
//! (Newton's method, converging quadratically: the cold start, on which trim and linearization
//! rely); [`Jacobian::Frozen`] keeps the factored Jacobian of an earlier iterate while it
//! contracts well (the simplified Newton method: a sweep without the Jacobian costs about 0.6 of
//! one with it), which pays from a warm start, where the first Jacobian is already close.

use super::Rotor;
use super::conditions::Flow;
use super::sweep::{Need, Sweep};
use crate::rotor::data::MAX_DISTINCT_BLADES;
use crate::rotor::element::Conditions;
use crate::rotor::inflow::{momentum_residual, momentum_residual_slope};
use crate::rotor::linalg::{Factored, Square, factor};
use crate::rotor::solution::{BladeFlap, HubLoad};
use nalgebra::{Const, SVector};

/// Largest flap (and torsion) correction applied in one iteration, rad, so that a poor start
/// cannot throw the iterate far.
const MAX_FLAP_STEP_RAD: f64 = 0.3;
/// Largest inflow-ratio correction in one iteration.
const MAX_INFLOW_STEP: f64 = 0.05;
/// A frozen Jacobian is rebuilt once the corrections shrink by less than this factor per
/// iteration. From a warm start one frozen step typically shrinks the correction by 1e-3 or
/// more; at 0.3 the iterate gains half a digit per sweep, when rebuilding the Jacobian (one
/// sweep at 1.7 times the cost) restores quadratic convergence.
const MAX_CONTRACTION: f64 = 0.3;

/// The Newton unknowns: each distinct blade's flap (and torsion) coefficients and the uniform
/// momentum inflow ratio λ_i (/ΩR, positive down, before ground effect; with a prescribed
/// distribution its λ₀, held).
#[derive(Debug, Clone, Copy)]
pub(super) struct Iterate {
    pub(super) flaps: [BladeFlap; MAX_DISTINCT_BLADES],
    pub(super) lambda_i: f64,
}

/// How the iteration treats its Jacobian (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Jacobian {
    EveryIterate,
    Frozen,
}

/// One iterate's blade sweeps summed over the rotor (each distinct blade times its
/// multiplicity): thrust, lift moments and the mean hub load, computational frame.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct RotorSums {
    pub(crate) thrust_n: f64,
    pub(crate) lift_moment_sin_nm: f64,
    pub(crate) lift_moment_cos_nm: f64,
    pub(crate) hub: HubLoad,
}

impl RotorSums {
    fn add<const N: usize>(&mut self, s: &Sweep<N>, multiplicity: usize) {
        let mult = multiplicity as f64;
        self.hub.force_n += s.hub.force_n * mult;
        self.hub.moment_nm += s.hub.moment_nm * mult;
        self.thrust_n += s.thrust_n * mult;
        self.lift_moment_sin_nm += s.lift_moment_sin_nm * mult;
        self.lift_moment_cos_nm += s.lift_moment_cos_nm * mult;
    }
}

/// One blade's block of the Newton system J_uu δc_u + j_u δλ = r_u, factored, with
/// x_j = J_uu⁻¹ j_u (j_u = ∂r_u/∂λ_i = ∂r_u/∂v₀ · dv₀/dλ_i) and the blade's part of the
/// momentum row: j_vu = ∂R_v/∂c_u = −(multiplicity/ρπR²(ΩR)²) ∂T/∂c_u and
/// −(multiplicity/ρπR²(ΩR)²) ∂T/∂v₀ · dv₀/dλ_i.
pub(super) struct Block<const N: usize>
where
    Const<N>: Square,
{
    pub(super) lu: Factored<N>,
    pub(super) x_j: SVector<f64, N>,
    pub(super) j_v: SVector<f64, N>,
    pub(super) j_vv: f64,
}

/// Newton's linear model at one iterate: the blade blocks and the Schur complement of the
/// momentum row, ∂R_v/∂λ_i − Σ_u j_vu·x_j,u (unused with a prescribed distribution).
pub(super) struct Linearization<const N: usize>
where
    Const<N>: Square,
{
    pub(super) blocks: [Option<Block<N>>; MAX_DISTINCT_BLADES],
    pub(super) schur: f64,
}

/// How a Newton run ended: the last swept iterate (the one the loads belong to; after an
/// unconverged last iteration, the iterate its step led to), its conditions and loads, and
/// what it cost.
pub(super) struct Run<const N: usize>
where
    Const<N>: Square,
{
    pub(super) x: Iterate,
    pub(super) cond: Conditions,
    pub(super) sums: RotorSums,
    pub(super) iterations: usize,
    /// Blade-set sweeps (the solve's unit of cost), with and without the Jacobian.
    pub(super) sweeps: usize,
    pub(super) jacobian_sweeps: usize,
    pub(super) converged: bool,
}

impl Rotor {
    /// Newton's method from `start` for blades of `N` unknowns: at most `max_iterations`
    /// sweeps, converged when the estimated distance to the root is below the tolerance in
    /// every unknown (flap and torsion harmonics in rad, λ_i): the correction itself after a
    /// Jacobian update, the correction over (1 − ρ) after a frozen step that shrank the last one
    /// by ρ (the remaining geometric series).
    pub(super) fn newton<const N: usize>(
        &self,
        flow: &Flow,
        start: Iterate,
        jacobian: Jacobian,
    ) -> Run<N>
    where
        Const<N>: Square,
    {
        let tolerance = self.data.solver.tolerance;
        let max_iterations = self.data.solver.max_iterations;
        let mut run = Run {
            x: start,
            cond: flow.cond,
            sums: RotorSums::default(),
            iterations: 0,
            sweeps: 0,
            jacobian_sweeps: 0,
            converged: false,
        };
        // The factored Jacobian last built; local, as a run's result does not need it (and
        // with torsion it is tens of kilobytes to move).
        let mut linearization: Option<Linearization<N>> = None;
        // The last two correction sizes, and whether the Jacobian must be rebuilt.
        let mut corrections = [f64::INFINITY; 2];
        let mut stale = true;
        for iter in 0..max_iterations {
            run.iterations = iter + 1;
            let refresh = jacobian == Jacobian::EveryIterate || stale;
            let (inflow_m_s, ground_factor) = self.inflow_at(flow, run.x.lambda_i);
            run.cond.inflow_m_s = inflow_m_s;
            let dv_dlambda = ground_factor * flow.tip_speed_m_s;
            // From a warm start the first two sweeps are often the last.
            let early = jacobian == Jacobian::Frozen && corrections[0].is_infinite();
            let need = Need {
                jacobian: refresh,
                loads: run.iterations == max_iterations
                    || early
                    || likely_last(corrections, refresh, tolerance),
            };
            let (sums, x_r) = self.sweeps(
                flow,
                &run.x,
                &run.cond,
                need,
                dv_dlambda,
                &mut linearization,
            );
            run.sums = sums;
            run.sweeps += 1;
            run.jacobian_sweeps += usize::from(refresh);
            let step = match (&x_r, &linearization) {
                (Some(x_r), Some(lin)) => self.newton_step(flow, &run.x, lin, &run.sums, x_r),
                _ => None,
            };
            let largest = step.as_ref().map_or(f64::NAN, |s| self.largest(s));
            if !largest.is_finite() {
                if !need.loads {
                    run.sums.hub = self.mean_hub_load::<N>(&run.cond, &run.x);
                    run.sweeps += 1;
                }
                break;
            }
            let contraction = largest / corrections[1];
            let estimate = if refresh {
                largest
            } else {
                largest / (1.0 - contraction)
            };
            if estimate < tolerance && (refresh || contraction < 1.0) {
                run.converged = true;
                if !need.loads {
                    run.sums.hub = self.mean_hub_load::<N>(&run.cond, &run.x);
                    run.sweeps += 1;
                }
                break;
            }
            stale = !refresh && contraction > MAX_CONTRACTION;
            if !refresh && contraction >= 1.0 {
                // The frozen step diverges: rebuild the Jacobian here instead of taking it.
                continue;
            }
            corrections = [corrections[1], largest];
            if let Some(step) = &step {
                self.apply_limited(&mut run.x, step, flow.momentum());
            }
        }
        run
    }

    /// Sweeps every blade at iterate `x`: the summed loads and each blade's x_r = J_uu⁻¹ r_u.
    /// With `need.jacobian` the linearization is rebuilt at `x` first; it is `None` (and so are
    /// the x_r) if a block or the Schur complement is singular.
    fn sweeps<const N: usize>(
        &self,
        flow: &Flow,
        x: &Iterate,
        cond: &Conditions,
        need: Need,
        dv_dlambda: f64,
        linearization: &mut Option<Linearization<N>>,
    ) -> (RotorSums, Option<[SVector<f64, N>; MAX_DISTINCT_BLADES]>)
    where
        Const<N>: Square,
    {
        let mut sums = RotorSums::default();
        let mut x_r = [SVector::zeros(); MAX_DISTINCT_BLADES];
        let mut solved = true;
        if need.jacobian {
            // Every block of this rotor's distinct blades is rebuilt below; storage already
            // there is reused rather than cleared.
            match linearization {
                Some(lin) => lin.schur = 0.0,
                None => {
                    *linearization = Some(Linearization {
                        blocks: Default::default(),
                        schur: 0.0,
                    })
                }
            }
        }
        for (u, d) in self.distinct.iter().enumerate() {
            let s = self.sweep::<N>(d, cond, &x.flaps[u], need);
            sums.add(&s, d.multiplicity);
            let Some(lin) = linearization.as_mut().filter(|_| solved) else {
                continue;
            };
            if need.jacobian {
                let mult = d.multiplicity as f64 / flow.thrust_scale_n;
                lin.blocks[u] = block_of(&s, dv_dlambda, mult);
            }
            x_r[u] = s.residual;
            solved = lin.blocks[u]
                .as_ref()
                .is_some_and(|block| block.lu.solve_mut(&mut x_r[u]));
        }
        if !solved {
            *linearization = None;
            return (sums, None);
        }
        let Some(lin) = linearization.as_mut() else {
            return (sums, None);
        };
        if need.jacobian && flow.momentum() {
            let (mu, climb) = (flow.mu_momentum, flow.climb_momentum);
            let mut schur = momentum_residual_slope(x.lambda_i, mu, climb);
            for block in lin.blocks.iter().flatten() {
                schur += block.j_vv;
                for c in 0..N {
                    schur -= block.j_v[c] * block.x_j[c];
                }
            }
            if schur.abs() < 1e-14 || !schur.is_finite() {
                *linearization = None;
                return (sums, None);
            }
            lin.schur = schur;
        }
        (sums, Some(x_r))
    }

    /// The Newton step. Each blade block couples to the others only through λ_i, so the
    /// blocks are solved first, J_uu [x_r x_j] = [r_u j_u], and λ_i's correction follows from
    /// the Schur complement of the momentum row R_v = 2λ_i√(μ² + (λ_i − λ_c)²) − C_T (Glauert;
    /// [`momentum_residual`]):
    ///
    /// (∂R_v/∂λ_i − Σ_u j_vu·x_j,u) δλ = R_v − Σ_u j_vu·x_r,u,  j_vu = ∂R_v/∂c_u = −∂C_T/∂c_u,
    ///
    /// then δc_u = x_r,u − x_j,u δλ. δλ is limited to ±0.05. `None` if the Schur complement
    /// is zero.
    fn newton_step<const N: usize>(
        &self,
        flow: &Flow,
        x: &Iterate,
        lin: &Linearization<N>,
        sums: &RotorSums,
        x_r: &[SVector<f64, N>; MAX_DISTINCT_BLADES],
    ) -> Option<Step<N>>
    where
        Const<N>: Square,
    {
        let mut step_v = 0.0;
        if flow.momentum() {
            let ct = sums.thrust_n / flow.thrust_scale_n;
            let mut rhs_v =
                momentum_residual(x.lambda_i, flow.mu_momentum, flow.climb_momentum, ct);
            for (block, x_r) in lin.blocks.iter().zip(x_r) {
                let Some(block) = block else { continue };
                for c in 0..N {
                    rhs_v -= block.j_v[c] * x_r[c];
                }
            }
            step_v = (rhs_v / lin.schur).clamp(-MAX_INFLOW_STEP, MAX_INFLOW_STEP);
        }
        let mut step = Step {
            blades: [SVector::zeros(); MAX_DISTINCT_BLADES],
            lambda_i: step_v,
        };
        for ((st, block), x_r) in step.blades.iter_mut().zip(&lin.blocks).zip(x_r) {
            if let Some(b) = block {
                *st = x_r - b.x_j * step_v;
            }
        }
        step.lambda_i.is_finite().then_some(step)
    }

    /// The convergence measure: the largest correction of any unknown.
    fn largest<const N: usize>(&self, step: &Step<N>) -> f64 {
        step.blades[..self.distinct.len()]
            .iter()
            .flat_map(|s| s.iter())
            .fold(step.lambda_i.abs(), |m, x| m.max(x.abs()))
    }

    /// Applies the step, its flap and torsion part scaled down to at most 0.3 rad in any
    /// coefficient, λ_i's in full.
    fn apply_limited<const N: usize>(&self, x: &mut Iterate, step: &Step<N>, momentum: bool) {
        let nd = self.distinct.len();
        let flap_largest = step.blades[..nd]
            .iter()
            .flat_map(|s| s.iter())
            .fold(0.0, |m: f64, v| m.max(v.abs()));
        let scale = if flap_largest > MAX_FLAP_STEP_RAD {
            MAX_FLAP_STEP_RAD / flap_largest
        } else {
            1.0
        };
        for (f, s) in x.flaps[..nd].iter_mut().zip(&step.blades) {
            let nc = 2 * f.harmonics + 1;
            for c in 0..nc {
                f.coefficients[c] -= scale * s[c];
            }
            for c in nc..N {
                f.torsion[c - nc] -= scale * s[c];
            }
        }
        if momentum {
            x.lambda_i -= step.lambda_i;
        }
    }

    /// The mean hub load of iterate `x` at `cond`: a pass without the Jacobian, for a sweep
    /// that turned out to be the last one without having built it.
    pub(super) fn mean_hub_load<const N: usize>(&self, cond: &Conditions, x: &Iterate) -> HubLoad {
        let need = Need {
            jacobian: false,
            loads: true,
        };
        let mut sums = RotorSums::default();
        for (u, d) in self.distinct.iter().enumerate() {
            sums.add(&self.sweep::<N>(d, cond, &x.flaps[u], need), d.multiplicity);
        }
        sums.hub
    }
}

/// The Newton correction of every unknown (subtracted from the iterate).
struct Step<const N: usize> {
    blades: [SVector<f64, N>; MAX_DISTINCT_BLADES],
    lambda_i: f64,
}

/// Factors a blade's Jacobian block and solves it for the inflow column
/// j_u = ∂r_u/∂v₀ · dv₀/dλ_i; `mult` = multiplicity/ρπR²(ΩR)². `None` if singular.
fn block_of<const N: usize>(s: &Sweep<N>, dv_dlambda: f64, mult: f64) -> Option<Block<N>>
where
    Const<N>: Square,
{
    let lu = factor(s.jacobian)?;
    let mut x_j = s.d_residual_d_v * dv_dlambda;
    if !lu.solve_mut(&mut x_j) {
        return None;
    }
    Some(Block {
        lu,
        x_j,
        j_v: -s.d_thrust_d_coef * mult,
        j_vv: -mult * s.d_thrust_d_v * dv_dlambda,
    })
}

/// Whether the next sweep will likely meet the tolerance, from the last two corrections δ₋₂,
/// δ₋₁: about δ₋₁³/δ₋₂² after a Jacobian update (quadratic convergence), δ₋₁²/δ₋₂ with a frozen
/// one (linear). The hub load is built only on such a sweep (only the last one's is used);
/// guessed wrong the other way, a pass without the Jacobian builds it after the fact. The
/// margin 10 covers the estimate's spread: a wasted hub load costs a tenth of a sweep, a missed
/// one six tenths.
fn likely_last(corrections: [f64; 2], refresh: bool, tolerance: f64) -> bool {
    let [older, last] = corrections;
    let ratio = last / older;
    let next = if refresh {
        last * ratio * ratio
    } else {
        last * ratio
    };
    older.is_finite() && next < 10.0 * tolerance
}
