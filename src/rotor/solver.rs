//! The built rotor and its quasi-static solution: harmonic balance of each blade's flap
//! equation with blade-element aerodynamic moments, solved jointly with momentum inflow by
//! Newton's method (quasi-static flapping as TR 67-63 §4, p. 4-1, takes it after Hohenemser
//! 1939; ARL-TR-75 eqs. (33)-(42) for the harmonic form).
//!
//! Flap equation of a rigid blade hinged at e with spring K_β and damper C_β on a hub turning
//! at (p, q, r) (Lagrange: the centre-hinged equation of Padfield 2007 §3.2.1 and Johnson 1980
//! ch. 5, extended to the offset hinge; first order in the hub rates):
//!
//! I_β β̈ + C_β β̇ + (Ω² − 2Ωr)(e S_β sin β + I_β sin β cos β) + K_β(β − β_p)
//!     − 2Ω(I_β + e S_β)(p cos ψ − q sin ψ) = M_aero(ψ).
//!
//! With β = a₀ + Σ_{k≤K}(β_kc cos kψ + β_ks sin kψ), the residual is projected onto 1, cos kψ,
//! sin kψ by the N-point azimuth rule (Galerkin harmonic balance). The Jacobian is analytic:
//! the spanwise sums carry ∂M/∂β, ∂M/∂β′ and ∂M/∂v₀ of the section model, so Newton converges
//! quadratically (3-5 sweeps). Uniform momentum inflow adds one unknown λ_i and Glauert's
//! equation; the blade blocks couple only through it and are eliminated by a Schur complement.
//! A solve starts cold, from closed forms (β from the closed-form coning, first-harmonic and
//! hub-rate flapping, λ_i from the closed-form thrust), so that an evaluation depends on its
//! inputs only; or warm, from a converged solution handed in as a hint ([`SolveStart::From`],
//! in a time-domain run the previous step's), by the simplified Newton method that keeps the
//! Jacobian of its first iterate while it contracts well. Both stop within the tolerance of the
//! root, so their results agree to it (tests/integration/rotor_warm_start.rs); a warm start that does not converge
//! restarts cold and says so.
//!
//! A blade far outside the closed forms' reach costs more iterations although the Jacobian is
//! exact (`jacobian_tests`): after a 48 % tip loss at 160 kt in a 2.6 rad/s roll the short
//! blade flaps ±50° (β_1c ≈ −0.86 rad, its start +0.11) with sections near α = 90°, and Newton
//! needs 6-8 iterations; when sections cross a linear airfoil's reverse-flow fold at α = ±90°
//! (c_l jumps by aπ there) between iterates it needs up to 22, or cycles without converging.

mod assemble;
mod conditions;
#[cfg(test)]
mod fixtures;
mod newton;
mod start;
mod sweep;

use assemble::Cost;
pub(crate) use conditions::Flow;
use newton::Jacobian;
pub(crate) use newton::RotorSums;

use super::blade::Blade;
use super::data::{HubLoads, Orientation, Rotation, RotorData};
use super::element::{Flap, LANES, SpanSums, Station, Winds, hub_load, integrate_span};
use super::inflow::InflowDistribution;
use super::linalg::with_block_size;
use super::quadrature::gauss_legendre_on;
use super::solution::{BladeFlap, HubLoad, RotorSolution};
use crate::component::ComponentInput;
use crate::dynamics::Wrench;
use crate::input::KeyError;
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// Hub motion relative to the air, in the (physical) rotor frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HubMotion {
    /// Hub velocity relative to the air mass, rotor frame, m/s.
    pub velocity_m_s: Vector3<f64>,
    /// Hub angular velocity, rotor frame, rad/s.
    pub omega_rad_s: Vector3<f64>,
    pub density_kg_m3: f64,
    pub speed_of_sound_m_s: f64,
    /// Hub height above the ground plane, m (used only with ground effect).
    pub hub_height_m: Option<f64>,
}

/// Blade-pitch controls of this rotor, θ = θ₀ + θ_tw r/R − A₁ cos ψ − B₁ sin ψ (design.md):
/// B₁ tilts the control axis forward, A₁ to the right (in the rotor frame).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotorControls {
    pub collective_rad: f64,
    pub lon_cyclic_rad: f64,
    pub lat_cyclic_rad: f64,
}

/// Where a solve's iteration starts.
#[derive(Debug, Clone, Copy)]
pub enum SolveStart<'a> {
    /// The closed-form start: the result depends on the inputs only (trim and linearization
    /// use it).
    Cold,
    /// A converged solution of this rotor, typically the last one of a time-domain run: a
    /// hint for the iteration, not an input. The result equals the cold start's to the
    /// solver tolerance, in fewer sweeps.
    From(&'a RotorSolution),
}

/// How the induced velocity is found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InflowInput {
    /// Uniform inflow from Glauert's momentum theory, iterated with thrust and flapping
    /// (with the rotor's ground-effect option).
    Momentum,
    /// Uniform inflow from hover momentum theory at any speed, v_i = √(T/(2ρπR²)): ARL-TR-75
    /// eq. (15), for comparison with RTVIB only; in forward flight it is far above
    /// Glauert's, which falls with speed.
    HoverMomentum,
    /// Given distribution (Pitt-Peters states, or a fixed λ_i for checks), /ΩR, positive down.
    Prescribed(InflowDistribution),
}

#[derive(Debug, Clone)]
struct DistinctBlade {
    blade: Blade,
    multiplicity: usize,
    stations: Vec<Station>,
    /// (ΔM, ΔS_β) added to the blade's own in its centrifugal force: zero with
    /// [`RotorData::mass_imbalance`], the rotor mean minus its own without. With
    /// [`HubLoads::Aerodynamic`] (no inertial loads at all) it is the whole centrifugal mass
    /// that reaches the hub instead: its own minus the mean with the imbalance, zero without.
    centrifugal_correction: [f64; 2],
}

/// A validated rotor with its quadrature tables. Pure: evaluation takes `&self` and allocates
/// nothing.
#[derive(Debug, Clone)]
pub struct Rotor {
    data: RotorData,
    body_to_rotor: Matrix3<f64>,
    distinct: Vec<DistinctBlade>,
    blade_to_distinct: Vec<usize>,
    /// cos kψ_i and sin kψ_i, index i·(2K + 1) + k, k = 0 … 2K (the Jacobian projects
    /// products of two basis functions, harmonics up to 2K: `sweep`'s module doc); a point's
    /// harmonics are contiguous.
    cos_table: Vec<f64>,
    sin_table: Vec<f64>,
    /// 2K + 1: the tables' row length.
    table_harmonics: usize,
    disc_radius_m: f64,
}

impl Rotor {
    /// Validates `data` and precomputes the quadrature.
    pub fn new(data: RotorData) -> Result<Self, KeyError> {
        data.validate()?;
        let disc_radius_m = data
            .blades
            .iter()
            .map(|b| b.tip_radius_m)
            .fold(0.0, f64::max);
        let mut distinct: Vec<DistinctBlade> = Vec::new();
        let mut blade_to_distinct = Vec::with_capacity(data.blade_count);
        for b in &data.blades {
            if let Some(i) = distinct.iter().position(|d| &d.blade == b) {
                distinct[i].multiplicity += 1;
                blade_to_distinct.push(i);
            } else {
                blade_to_distinct.push(distinct.len());
                distinct.push(DistinctBlade {
                    blade: b.clone(),
                    multiplicity: 1,
                    stations: stations(b, &data, disc_radius_m),
                    centrifugal_correction: [0.0; 2],
                });
            }
        }
        let aerodynamic = data.hub_loads == HubLoads::Aerodynamic;
        if data.mass_imbalance == aerodynamic {
            let sign = if aerodynamic { -1.0 } else { 1.0 };
            let n = data.blades.len() as f64;
            let mean_mass = data.blades.iter().map(|b| b.mass_kg).sum::<f64>() / n;
            let mean_first = data
                .blades
                .iter()
                .map(|b| b.flap_first_moment_kg_m)
                .sum::<f64>()
                / n;
            for d in &mut distinct {
                d.centrifugal_correction = [
                    sign * (mean_mass - d.blade.mass_kg),
                    sign * (mean_first - d.blade.flap_first_moment_kg_m),
                ];
            }
        }
        let n = data.quadrature.azimuth_points;
        let k_max = 2 * data.solver.flap_harmonics.max(1);
        let table_harmonics = k_max + 1;
        let mut cos_table = vec![0.0; table_harmonics * n];
        let mut sin_table = vec![0.0; table_harmonics * n];
        for i in 0..n {
            for k in 0..=k_max {
                let (s, c) = (k as f64 * 2.0 * PI * i as f64 / n as f64).sin_cos();
                cos_table[i * table_harmonics + k] = c;
                sin_table[i * table_harmonics + k] = s;
            }
        }
        let body_to_rotor = data.orientation.body_to_rotor();
        Ok(Self {
            data,
            body_to_rotor,
            distinct,
            blade_to_distinct,
            cos_table,
            sin_table,
            table_harmonics,
            disc_radius_m,
        })
    }

    pub fn data(&self) -> &RotorData {
        &self.data
    }
    /// v_rotor = C v_body.
    pub fn body_to_rotor(&self) -> Matrix3<f64> {
        self.body_to_rotor
    }
    /// Disc radius (the longest blade), m.
    pub fn disc_radius_m(&self) -> f64 {
        self.disc_radius_m
    }
    pub fn disc_area_m2(&self) -> f64 {
        PI * self.disc_radius_m * self.disc_radius_m
    }
    pub fn tip_speed_m_s(&self) -> f64 {
        self.data.rotor_speed_rad_s * self.disc_radius_m
    }
    /// Solidity σ = Σc/(πR).
    pub fn solidity(&self) -> f64 {
        self.data.blades.iter().map(|b| b.chord_m).sum::<f64>() / (PI * self.disc_radius_m)
    }

    /// Hub motion for a component input: hub velocity v + ω × r_hub minus the wind, and the body
    /// rates, in the rotor frame; hub height above the ground plane if ground effect is on.
    pub fn hub_motion(&self, input: &ComponentInput) -> HubMotion {
        let hub = self.data.hub_position_body_m;
        let v_body = -input.relative_wind_at(hub);
        let hub_height_m = self.data.ground_effect.map(|g| {
            let hub_ned = input.state.position_ned_m + input.state.attitude.transform_vector(&hub);
            g.ground_down_m - hub_ned.z
        });
        HubMotion {
            velocity_m_s: self.body_to_rotor * v_body,
            omega_rad_s: self.body_to_rotor * input.state.omega_body_rad_s,
            density_kg_m3: input.air.density_kg_m3,
            speed_of_sound_m_s: input.air.speed_of_sound_m_s,
            hub_height_m,
        }
    }

    /// The steady hub load transferred to the c.g. in body axes: F_b = Cᵀ F_r,
    /// M_b = Cᵀ M_r + r_hub × F_b (handbook §4 (d)-(f)).
    pub fn wrench_at_cg(&self, solution: &RotorSolution) -> Wrench {
        self.hub_wrench_at_cg(&solution.hub)
    }

    /// A hub load (rotor frame, about the hub centre) transferred to the c.g. in body axes, as
    /// [`Rotor::wrench_at_cg`]: for the instantaneous loads of [`Rotor::hub_load_at`].
    pub fn hub_wrench_at_cg(&self, hub: &HubLoad) -> Wrench {
        let ct = self.body_to_rotor.transpose();
        let force_n = ct * hub.force_n;
        let moment_nm = ct * hub.moment_nm + self.data.hub_position_body_m.cross(&force_n);
        Wrench { force_n, moment_nm }
    }

    /// Flapping of blade `blade` (0-based; each blade's solution is its periodic response as a
    /// function of its own azimuth); `None` if there is no such blade.
    pub fn blade_flap(&self, solution: &RotorSolution, blade: usize) -> Option<BladeFlap> {
        self.blade_to_distinct
            .get(blade)
            .map(|&u| solution.flaps[u])
    }

    fn mirrored(&self) -> bool {
        self.data.rotation == Rotation::Clockwise
    }

    /// Maps a physical rotor-frame load to the computational frame or back (a reflection in
    /// the x-z plane, its own inverse): polar force (x, −y, z), axial moment (−x, y, −z).
    fn mirror_load(&self, h: HubLoad) -> HubLoad {
        if self.mirrored() {
            HubLoad {
                force_n: Vector3::new(h.force_n.x, -h.force_n.y, h.force_n.z),
                moment_nm: Vector3::new(-h.moment_nm.x, h.moment_nm.y, -h.moment_nm.z),
            }
        } else {
            h
        }
    }

    /// Root loads of blade `blade` on the hub at its azimuth `azimuth_rad`, rotor frame, about the
    /// hub centre. For vibration: summing all blades at their actual azimuths gives the
    /// instantaneous hub load ([`Rotor::hub_load_at`]).
    /// `None` if there is no such blade.
    pub fn blade_load_at(
        &self,
        solution: &RotorSolution,
        blade: usize,
        azimuth_rad: f64,
    ) -> Option<HubLoad> {
        let u = *self.blade_to_distinct.get(blade)?;
        Some(self.mirror_load(self.root_loads(solution, u, &[azimuth_rad])))
    }

    /// Instantaneous hub load with blade 0 at azimuth `azimuth_rad` and blade b at
    /// ψ + 2πb/N, rotor frame, about the hub centre.
    pub fn hub_load_at(&self, solution: &RotorSolution, azimuth_rad: f64) -> HubLoad {
        let n = self.data.blade_count;
        let mut total = HubLoad::default();
        let mut azimuths = [0.0; LANES];
        for u in 0..self.distinct.len() {
            let mut lanes = 0;
            for b in (0..n).filter(|&b| self.blade_to_distinct[b] == u) {
                azimuths[lanes] = azimuth_rad + 2.0 * PI * b as f64 / n as f64;
                lanes += 1;
                if lanes == LANES {
                    total += self.root_loads(solution, u, &azimuths);
                    lanes = 0;
                }
            }
            if lanes > 0 {
                total += self.root_loads(solution, u, &azimuths[..lanes]);
            }
        }
        self.mirror_load(total)
    }

    /// The summed root loads of distinct blade `u` at `azimuths` (at most [`LANES`]), in the
    /// computational frame.
    fn root_loads(&self, solution: &RotorSolution, u: usize, azimuths: &[f64]) -> HubLoad {
        let d = &self.distinct[u];
        let cond = &solution.conditions;
        let mut flaps = [Flap::default(); LANES];
        let mut winds = Winds::default();
        for (l, &psi) in azimuths.iter().enumerate() {
            flaps[l] = solution.flaps[u].state_at(cond.model, psi);
            let (s, c) = psi.sin_cos();
            winds.set(l, &d.blade, cond, c, s, &flaps[l]);
        }
        winds.fill_from_first(azimuths.len());
        let mut span = SpanSums::default();
        integrate_span::<false>(&d.blade, &d.stations, cond, &winds, &mut span);
        let mut total = HubLoad::default();
        for (l, &psi) in azimuths.iter().enumerate() {
            let (s, c) = psi.sin_cos();
            let sums = span.point(l, &winds, &d.blade, cond);
            let (force_n, moment_nm) = hub_load(
                &d.blade,
                cond,
                c,
                s,
                &flaps[l],
                &sums,
                d.centrifugal_correction,
            );
            total += HubLoad { force_n, moment_nm };
        }
        total
    }

    /// `solution` with the blade-element conditions of `motion`, `controls` and `inflow` in
    /// place of its own, its flapping and inflow kept: the flight condition at which
    /// [`Rotor::hub_load_at`] takes the instantaneous hub load of a solution predicted
    /// between solves ([`super::SolutionTrack`]), so that the blades' aerodynamic and inertial
    /// loads follow the hub motion and controls of every step.
    pub fn at_conditions(
        &self,
        solution: &RotorSolution,
        motion: &HubMotion,
        controls: &RotorControls,
        inflow: InflowInput,
    ) -> RotorSolution {
        let flow = self.flow(motion, controls, inflow);
        let mut out = *solution;
        out.conditions = flow.cond;
        out.conditions.inflow_m_s = self.inflow_at(&flow, solution.lambda_i).0;
        out
    }

    /// Solves flapping (and inflow) for the given hub motion and controls from the closed-form
    /// start and returns the steady loads: [`Rotor::solve_from`] with [`SolveStart::Cold`].
    pub fn solve(
        &self,
        motion: &HubMotion,
        controls: &RotorControls,
        inflow: InflowInput,
    ) -> RotorSolution {
        self.solve_from(motion, controls, inflow, SolveStart::Cold)
    }

    /// Solves flapping (and inflow) for the given hub motion and controls from `start` and
    /// returns the steady loads. Deterministic, allocation-free.
    ///
    /// A cold start runs Newton's method from the closed forms. A warm start runs the
    /// simplified Newton method from the hint (module doc); if it does not converge the solve
    /// restarts cold and says so ([`RotorSolution::fell_back`]). A hint that is not a converged
    /// solution of a rotor with this one's blades and harmonics is not used (a cold start).
    pub fn solve_from(
        &self,
        motion: &HubMotion,
        controls: &RotorControls,
        inflow: InflowInput,
        start: SolveStart,
    ) -> RotorSolution {
        let flow = self.flow(motion, controls, inflow);
        with_block_size!(self.block_size(), N => {
            let cold = || self.newton::<N>(&flow, self.cold_start(&flow, controls), Jacobian::EveryIterate);
            match start {
                SolveStart::From(hint) if self.fits(hint) => {
                    let warm = self.newton::<N>(&flow, self.warm_start(&flow, hint), Jacobian::Frozen);
                    if warm.converged {
                        self.assemble(&flow, &warm, Cost::of(&warm))
                    } else {
                        let run = cold();
                        let mut cost = Cost::of(&run).plus(&Cost::of(&warm));
                        cost.fell_back = true;
                        self.assemble(&flow, &run, cost)
                    }
                }
                _ => {
                    let run = cold();
                    self.assemble(&flow, &run, Cost::of(&run))
                }
            }
        })
    }

    /// Whether `hint` can start this rotor's iteration: a converged solution with as many
    /// distinct blades and harmonics.
    fn fits(&self, hint: &RotorSolution) -> bool {
        hint.converged
            && hint.distinct_blades == self.distinct.len()
            && hint.flaps[0].harmonics == self.data.solver.flap_harmonics
    }

    /// Unknowns per distinct blade in the Newton blocks: the 2K + 1 flap coefficients, twice
    /// as many if any blade is elastic in torsion.
    fn block_size(&self) -> usize {
        let nc = 2 * self.data.solver.flap_harmonics + 1;
        if self.distinct.iter().any(|d| d.blade.torsion.is_some()) {
            2 * nc
        } else {
            nc
        }
    }
}

/// What the time-domain blade states (`super::blade_states`) read of the rotor: the same
/// blades, stations, flight conditions and frame mirroring the harmonic balance uses, so that
/// both flapping models evaluate one blade-element model.
impl Rotor {
    /// Blade `blade`'s data, stations and centrifugal correction (see [`DistinctBlade`]).
    pub(crate) fn blade_element_parts(&self, blade: usize) -> (&Blade, &[Station], [f64; 2]) {
        let d = &self.distinct[self.blade_to_distinct[blade]];
        (&d.blade, &d.stations, d.centrifugal_correction)
    }
    /// The distinct-blade index of blade `blade`, and how many distinct blades there are.
    pub(crate) fn distinct_index(&self, blade: usize) -> (usize, usize) {
        (self.blade_to_distinct[blade], self.distinct.len())
    }
    /// The fixed inputs of an evaluation ([`Rotor::solve_from`]'s).
    pub(crate) fn flow_of(
        &self,
        motion: &HubMotion,
        controls: &RotorControls,
        inflow: InflowInput,
    ) -> Flow {
        self.flow(motion, controls, inflow)
    }
    /// The induced velocity (v₀, v_s, v_c), m/s, and the ground-effect factor at momentum
    /// inflow ratio `lambda_i`.
    pub(crate) fn induced_velocity_of(&self, flow: &Flow, lambda_i: f64) -> ([f64; 3], f64) {
        self.inflow_at(flow, lambda_i)
    }
}

/// Radial stations: Gauss-Legendre over the lifting span [r_root, B·R] and over the lift-free
/// tip [B·R, R].
fn stations(b: &Blade, data: &RotorData, disc_radius_m: f64) -> Vec<Station> {
    let q = &data.quadrature;
    let r_lift = b.tip_loss_factor * b.tip_radius_m;
    let mut out = Vec::with_capacity(q.lifting_points + q.tip_points);
    let mut push = |n: usize, r0: f64, r1: f64, lifting: bool| {
        if n == 0 || r1 <= r0 {
            return;
        }
        let (r, w) = gauss_legendre_on(n, r0, r1);
        for (ri, wi) in r.into_iter().zip(w) {
            out.push(Station {
                s_m: ri - b.hinge_offset_m,
                weight_m: wi,
                lifting,
                twist_rad: b.twist_rate_rad_per_m * ri,
                r_over_disc: ri / disc_radius_m,
            });
        }
    };
    push(q.lifting_points, b.root_cutout_m, r_lift, true);
    push(q.tip_points, r_lift, b.tip_radius_m, false);
    out
}

impl Orientation {
    /// Convenience: a main rotor shaft tilted forward only.
    pub fn shaft_forward(forward_tilt_rad: f64) -> Self {
        Orientation::Shaft {
            forward_tilt_rad,
            lateral_tilt_rad: 0.0,
        }
    }
}
