//! The warm start from a hint, and the solution a Newton run leaves.

use super::conditions::{Flow, distribution};
use super::newton::{Iterate, RotorSums, Run};
use super::{InflowInput, Rotor};
use crate::rotor::data::MAX_DISTINCT_BLADES;
use crate::rotor::element::Conditions;
use crate::rotor::inflow::InflowForcing;
use crate::rotor::linalg::Square;
use crate::rotor::solution::BladeFlap;
use crate::rotor::solution::RotorSolution;
use nalgebra::Const;

/// What a solve cost.
#[derive(Debug, Clone, Copy)]
pub(super) struct Cost {
    iterations: usize,
    sweeps: usize,
    jacobian_sweeps: usize,
    pub(super) fell_back: bool,
}

impl Cost {
    pub(super) fn of<const N: usize>(run: &Run<N>) -> Self
    where
        Const<N>: Square,
    {
        Self {
            iterations: run.iterations,
            sweeps: run.sweeps,
            jacobian_sweeps: run.jacobian_sweeps,
            fell_back: false,
        }
    }

    pub(super) fn plus(self, other: &Cost) -> Self {
        Self {
            iterations: self.iterations + other.iterations,
            sweeps: self.sweeps + other.sweeps,
            jacobian_sweeps: self.jacobian_sweeps + other.jacobian_sweeps,
            fell_back: self.fell_back || other.fell_back,
        }
    }
}

impl Rotor {
    /// The warm start: the hint's flap and torsion coefficients and its momentum inflow ratio
    /// (a prescribed distribution's λ₀ instead, as given).
    pub(super) fn warm_start(&self, flow: &Flow, hint: &RotorSolution) -> Iterate {
        Iterate {
            flaps: hint.flaps,
            lambda_i: match flow.inflow {
                InflowInput::Prescribed(d) => d.lambda0,
                _ => hint.lambda_i,
            },
        }
    }

    /// The solution: the loads of the run's last sweep back in the physical frame, with its
    /// iterate, inflow and cost.
    pub(super) fn assemble<const N: usize>(
        &self,
        flow: &Flow,
        run: &Run<N>,
        cost: Cost,
    ) -> RotorSolution
    where
        Const<N>: Square,
    {
        let mut solution =
            self.solution_of(flow, &run.cond, &run.sums, run.x.flaps, run.x.lambda_i);
        solution.iterations = cost.iterations;
        solution.sweeps = cost.sweeps;
        solution.jacobian_sweeps = cost.jacobian_sweeps;
        solution.converged = run.converged;
        solution.fell_back = cost.fell_back;
        solution
    }

    /// The solution of rotor loads `sums` (computational frame) at `cond`, with flapping
    /// `flaps` and momentum inflow ratio `lambda_i`, at no cost and converged: the harmonic
    /// balance's ([`Rotor::assemble`]) and the time-domain blade states' (`blade_states`).
    pub(crate) fn solution_of(
        &self,
        flow: &Flow,
        cond: &Conditions,
        sums: &RotorSums,
        flaps: [BladeFlap; MAX_DISTINCT_BLADES],
        lambda_i: f64,
    ) -> RotorSolution {
        let tip_speed = flow.tip_speed_m_s;
        let hub = self.mirror_load(sums.hub);
        let torque = if self.mirrored() {
            -hub.moment_nm.z
        } else {
            hub.moment_nm.z
        };
        let inflow_used = distribution(cond.inflow_m_s, tip_speed);
        let moment_scale = flow.thrust_scale_n * self.disc_radius_m;
        let forcing = InflowForcing {
            thrust: sums.thrust_n / flow.thrust_scale_n,
            lift_moment_sin: sums.lift_moment_sin_nm / moment_scale,
            lift_moment_cos: sums.lift_moment_cos_nm / moment_scale,
        };
        RotorSolution {
            hub,
            thrust_n: -hub.force_n.z,
            h_force_n: -hub.force_n.x,
            y_force_n: hub.force_n.y,
            torque_nm: torque,
            power_w: torque * self.data.rotor_speed_rad_s,
            hub_roll_moment_nm: hub.moment_nm.x,
            hub_pitch_moment_nm: hub.moment_nm.y,
            inflow: inflow_used,
            induced_velocity_m_s: cond.inflow_m_s[0],
            inflow_ratio: flow.lambda_climb - inflow_used.lambda0,
            advance_ratio: flow.mu,
            climb_inflow_ratio: flow.lambda_climb,
            disc_angle_of_attack_rad: flow.disc_angle_of_attack_rad,
            tip_speed_m_s: tip_speed,
            forcing,
            thrust_coefficient: forcing.thrust,
            iterations: 0,
            sweeps: 0,
            jacobian_sweeps: 0,
            converged: true,
            fell_back: false,
            flaps,
            lambda_i,
            distinct_blades: self.distinct.len(),
            conditions: *cond,
        }
    }
}
