//! The solve's fixed inputs in the computational frame, and the inflow an iterate implies.

use super::{HubMotion, InflowInput, Rotor, RotorControls};
use crate::rotor::data::HubLoads;
use crate::rotor::element::Conditions;
use crate::rotor::inflow::{InflowDistribution, ground_effect_factor};
use nalgebra::Vector3;

/// What one solve holds fixed: the blade conditions (hub motion mirrored for a clockwise
/// rotor, controls, section options), the advance and climb ratios, the inflow choice and the
/// scales of the momentum equation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Flow {
    /// Conditions of the blade sweeps; `inflow_m_s` is set per iterate by [`Rotor::inflow_at`].
    pub(crate) cond: Conditions,
    /// μ = V_xy/ΩR and λ_c = V_z/ΩR relative to the shaft.
    pub(crate) mu: f64,
    pub(crate) lambda_climb: f64,
    /// The μ and λ_c the momentum equation sees: none in RTVIB's hover form.
    pub(crate) mu_momentum: f64,
    pub(crate) climb_momentum: f64,
    pub(crate) inflow: InflowInput,
    pub(crate) hub_height_m: Option<f64>,
    pub(crate) tip_speed_m_s: f64,
    /// ρπR²(ΩR)², N: C_T = T / this.
    pub(crate) thrust_scale_n: f64,
    /// α_c of the hub velocity, rad.
    pub(crate) disc_angle_of_attack_rad: f64,
}

impl Flow {
    /// The momentum equation is solved with the blades (not a prescribed distribution).
    pub(super) fn momentum(&self) -> bool {
        !matches!(self.inflow, InflowInput::Prescribed(_))
    }
}

impl Rotor {
    /// The conditions of a solve: a clockwise rotor is solved mirrored in the x-z plane
    /// (velocity (x, −y, z), rates (−p, q, −r), lateral cyclic −A₁).
    pub(super) fn flow(
        &self,
        motion: &HubMotion,
        controls: &RotorControls,
        inflow: InflowInput,
    ) -> Flow {
        let m = if self.mirrored() { -1.0 } else { 1.0 };
        let v = motion.velocity_m_s;
        let w = motion.omega_rad_s;
        let omega = self.data.rotor_speed_rad_s;
        let tip_speed = omega * self.disc_radius_m;
        let rho = motion.density_kg_m3;
        let cond = Conditions {
            velocity_m_s: Vector3::new(v.x, m * v.y, v.z),
            omega_rad_s: Vector3::new(m * w.x, w.y, m * w.z),
            rotor_speed_rad_s: omega,
            density_kg_m3: rho,
            speed_of_sound_m_s: motion.speed_of_sound_m_s,
            collective_rad: controls.collective_rad,
            lon_cyclic_rad: controls.lon_cyclic_rad,
            lat_cyclic_rad: m * controls.lat_cyclic_rad,
            tan_delta3: self.data.delta3_rad.tan(),
            model: self.data.section_model,
            radial_flow: self.data.radial_flow,
            aerodynamic_hub_loads: self.data.hub_loads == HubLoads::Aerodynamic,
            inflow_m_s: [0.0; 3],
        };
        let mu = (v.x * v.x + v.y * v.y).sqrt() / tip_speed;
        let lambda_climb = v.z / tip_speed;
        let (mu_momentum, climb_momentum) = match inflow {
            InflowInput::HoverMomentum => (0.0, 0.0),
            _ => (mu, lambda_climb),
        };
        Flow {
            cond,
            mu,
            lambda_climb,
            mu_momentum,
            climb_momentum,
            inflow,
            hub_height_m: motion.hub_height_m,
            tip_speed_m_s: tip_speed,
            thrust_scale_n: rho * self.disc_area_m2() * tip_speed * tip_speed,
            disc_angle_of_attack_rad: v.z.atan2((v.x * v.x + v.y * v.y).sqrt()),
        }
    }

    /// The induced velocity (v₀, v_s, v_c), m/s, at momentum inflow ratio `lambda_i`, and the
    /// ground-effect factor on it (Cheeseman & Bennett; 1 out of ground effect and for a
    /// prescribed distribution, which is used as given).
    pub(super) fn inflow_at(&self, flow: &Flow, lambda_i: f64) -> ([f64; 3], f64) {
        let tip_speed = flow.tip_speed_m_s;
        match flow.inflow {
            InflowInput::Prescribed(d) => (
                [
                    d.lambda0 * tip_speed,
                    d.lambda_sin * tip_speed,
                    d.lambda_cos * tip_speed,
                ],
                1.0,
            ),
            InflowInput::Momentum | InflowInput::HoverMomentum => {
                let ground_factor = match (self.data.ground_effect, flow.hub_height_m) {
                    (Some(_), Some(h)) => {
                        ground_effect_factor(h, self.disc_radius_m, flow.mu, lambda_i)
                    }
                    _ => 1.0,
                };
                (
                    [ground_factor * lambda_i * tip_speed, 0.0, 0.0],
                    ground_factor,
                )
            }
        }
    }
}

/// The inflow distribution of induced velocities `inflow_m_s`, as ratios of ΩR.
pub(super) fn distribution(inflow_m_s: [f64; 3], tip_speed_m_s: f64) -> InflowDistribution {
    InflowDistribution {
        lambda0: inflow_m_s[0] / tip_speed_m_s,
        lambda_sin: inflow_m_s[1] / tip_speed_m_s,
        lambda_cos: inflow_m_s[2] / tip_speed_m_s,
    }
}
