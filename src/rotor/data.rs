//! Plain SI description of a rotor: its blades, speed, sense of rotation, mounting, and the
//! numerical settings of the blade-element solution.

use super::blade::Blade;
use crate::input::KeyError;
use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;

/// Sense of rotation seen from the side the thrust points to ("from above" for a main rotor).
/// Azimuth ψ is measured from the tail (−x of the rotor frame) in the direction of rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rotation {
    /// Counter-clockwise from above (US practice; the handbook's convention).
    #[default]
    CounterClockwise,
    Clockwise,
}

/// Which side of the fuselage a tail rotor pushes the tail toward.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThrustSide {
    /// Thrust along +y body (right), the anti-torque direction for a counter-clockwise main rotor.
    Right,
    Left,
}

/// How the rotor is mounted. Both define the rotor frame: z_r along the shaft, opposite to the
/// thrust; x_r the body x axis projected onto the disc plane (ψ = 0 lies along −x_r);
/// y_r = z_r × x_r.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Orientation {
    /// A lifting rotor: the top of the shaft leans forward by `forward_tilt_rad` (handbook
    /// i, shaft incidence forward positive) and to the right by `lateral_tilt_rad`.
    Shaft {
        forward_tilt_rad: f64,
        lateral_tilt_rad: f64,
    },
    /// A tail rotor: thrust toward `side`, tilted upward by `cant_rad` (UH-60A: 20°).
    Tail { side: ThrustSide, cant_rad: f64 },
}

impl Orientation {
    /// Unit thrust axis in body axes.
    pub fn thrust_axis_body(&self) -> Vector3<f64> {
        match *self {
            Orientation::Shaft {
                forward_tilt_rad,
                lateral_tilt_rad,
            } => Vector3::new(
                forward_tilt_rad.sin() * lateral_tilt_rad.cos(),
                lateral_tilt_rad.sin(),
                -forward_tilt_rad.cos() * lateral_tilt_rad.cos(),
            ),
            Orientation::Tail { side, cant_rad } => {
                let s = if side == ThrustSide::Right { 1.0 } else { -1.0 };
                Vector3::new(0.0, s * cant_rad.cos(), -cant_rad.sin())
            }
        }
    }

    /// Matrix whose rows are the rotor-frame axes in body axes: v_rotor = C v_body.
    pub fn body_to_rotor(&self) -> Matrix3<f64> {
        let z = -self.thrust_axis_body();
        let x_body = Vector3::x();
        let x = (x_body - z * x_body.dot(&z)).normalize();
        let y = z.cross(&x);
        Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
    }
}

/// Section-aerodynamics model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SectionModel {
    /// Full blade-element kinematics: the local wind √(U_T² + U_P²), inflow angle
    /// atan2(U_P, U_T), lift and drag resolved normal to the blade, exact flap angles, reverse
    /// flow (trailing-edge-first wind, folded angle of attack) and the airfoil's stall and
    /// compressibility.
    #[default]
    Exact,
    /// The classical linearised section of Gessow & Myers ch. 8 / Johnson §5.2:
    /// F_n = ½ρca(θU_T² − U_P U_T), in-plane −½ρc[a(θU_T U_P − U_P²) + δ₀U_T²], sin β ≈ β,
    /// cos β ≈ 1, no reverse-flow correction. Requires linear airfoils. Used to verify the
    /// solution against the closed forms it reduces to.
    SmallAngle,
}

/// Quadrature point counts (see [`super::quadrature`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quadrature {
    /// Gauss-Legendre points over the lifting span, root cut-out … B·R.
    pub lifting_points: usize,
    /// Gauss-Legendre points over the lift-free tip B·R … R (profile drag only).
    pub tip_points: usize,
    /// Equally spaced azimuth stations per revolution.
    pub azimuth_points: usize,
}

impl Default for Quadrature {
    /// 10 × 2 radial, 24 azimuthal: thrust, flapping and torque within 0.1 % of the converged
    /// values for the UH-60A at 160 kt (`tests/integration/rotor_quadrature.rs`).
    fn default() -> Self {
        Self {
            lifting_points: 10,
            tip_points: 2,
            azimuth_points: 24,
        }
    }
}

/// Settings of the joint flapping / inflow Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Flap harmonics K kept in β = a₀ + Σ_{k≤K}(β_kc cos kψ + β_ks sin kψ); 1 … 6.
    pub flap_harmonics: usize,
    /// Converged when every Newton correction is below this: flap harmonics in rad and the
    /// inflow ratio λ_i (dimensionless). Default 1e-6 (6e-5° of flapping); Newton converging
    /// quadratically, the loads are then within about 1e-6 relative of the limit.
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            flap_harmonics: 2,
            tolerance: 1e-6,
            max_iterations: 30,
        }
    }
}

/// Ground effect on the momentum inflow (Cheeseman & Bennett, ARC R&M 3021, 1955).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundEffect {
    /// NED down coordinate of the (flat) ground plane, m. Hub height z = ground − hub.
    pub ground_down_m: f64,
}

/// The complete plain-SI description of one rotor.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorData {
    pub blade_count: usize,
    /// One entry per blade, in the order they follow each other in the direction of rotation;
    /// blade b sits at ψ₀ + 2πb/N.
    pub blades: Vec<Blade>,
    /// Ω, governed (constant), rad/s.
    pub rotor_speed_rad_s: f64,
    pub rotation: Rotation,
    /// Hub centre in body axes relative to the c.g. (l_x, l_y, l_z), m.
    pub hub_position_body_m: Vector3<f64>,
    pub orientation: Orientation,
    /// Pitch-flap coupling angle δ₃: Δθ = −tan δ₃ (β − β_p), rad.
    pub delta3_rad: f64,
    pub section_model: SectionModel,
    pub quadrature: Quadrature,
    pub solver: SolverSettings,
    pub ground_effect: Option<GroundEffect>,
    /// Whether the in-plane centrifugal forces of blades of unequal mass reach the hub (true,
    /// the physics). False computes each blade's centrifugal force Ω²(e M + S_β cos β) with the
    /// rotor's mean M and S_β instead of its own, which removes the mass-imbalance force of a
    /// damaged blade and leaves the aerodynamic and flap-inertia forcing: RTVIB's model, which
    /// has no such term (its blade load is the aerodynamic shaft force of ARL-TR-75 eq. (24)).
    /// Identical blades are unaffected.
    pub mass_imbalance: bool,
    /// Whether the flow along the flapped blade's span enters U_P (the μβ cos ψ term of
    /// Johnson 1980 ch. 5; true, the physics). False drops the free stream's component along the
    /// blade (V·n with n's e_r part removed): RTVIB's U_P, ARL-TR-75 eqs. (6) and (14) as
    /// printed, has no radial-flow term.
    pub radial_flow: bool,
    /// Which blade loads reach the hub (see [`HubLoads`]).
    pub hub_loads: HubLoads,
    /// How a blade elastic in torsion responds (see [`TorsionDynamics`]).
    pub torsion_dynamics: TorsionDynamics,
}

/// Which blade root loads the hub receives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HubLoads {
    /// Aerodynamic plus inertial: the root shear and moment of the flapping blade (the
    /// physics; [`super::element`]'s `hub_load`).
    #[default]
    AerodynamicAndInertial,
    /// The aerodynamic force alone, acting at the flap hinge (its moment e × F about the hub
    /// centre), no blade inertia: RTVIB's hub loads, which are sums of its shaft force F
    /// (ARL-TR-75 eq. (24), summed into the §A-4 outputs; the report derives no inertial blade
    /// load). With [`RotorData::mass_imbalance`] the centrifugal force of each blade's own mass
    /// minus the rotor mean is added, so a damaged blade's imbalance can be switched on in this
    /// mode too.
    Aerodynamic,
}

/// The torsion equation of a blade elastic in torsion, I_θ θ̈_e + K_θ θ_e = M_ea.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TorsionDynamics {
    /// With the pitch inertia: harmonic k balances (K_θ − k²Ω²I_θ) θ_e,k (the physics).
    #[default]
    Dynamic,
    /// Without it, K_θ θ_e = M_ea at every azimuth. RTVIB gives no torsion equation (ARL-TR-75
    /// §3, after eq. (42)); its 4/rev hub loads (§A-4) are those of a blade whose torsion does
    /// not resonate near 4/rev, which the dynamic form with its ν_θ = 3.728 does
    /// (amplification 1/|1 − (4/3.728)²| = 6.6): see `tests/integration/rtvib_example.rs`.
    QuasiStatic,
}

/// Most blades that may differ from one another (identical blades are solved once).
pub const MAX_DISTINCT_BLADES: usize = 8;
/// Most flap harmonics K.
pub const MAX_FLAP_HARMONICS: usize = 6;
/// Most blades on one rotor. Main rotors carry up to eight (Mi-26) and shrouded tail fans up
/// to about 18; the bound is there so a mistyped count is an error, not a rotor of billions of
/// blades that exhausts memory.
pub const MAX_BLADES: usize = 24;

/// `blade_count` lies in 2 … [`MAX_BLADES`].
pub(crate) fn check_blade_count(blade_count: usize) -> Result<(), KeyError> {
    if (2..=MAX_BLADES).contains(&blade_count) {
        Ok(())
    } else {
        Err(KeyError::new(
            "blade_count",
            format!("must lie in 2 … {MAX_BLADES}, got {blade_count}"),
        ))
    }
}

impl RotorData {
    /// A rotor of `blade_count` copies of `blade`, default numerics, no ground effect.
    pub fn identical_blades(
        blade_count: usize,
        blade: Blade,
        rotor_speed_rad_s: f64,
        orientation: Orientation,
    ) -> Self {
        Self {
            blade_count,
            blades: vec![blade; blade_count],
            rotor_speed_rad_s,
            rotation: Rotation::CounterClockwise,
            hub_position_body_m: Vector3::zeros(),
            orientation,
            delta3_rad: 0.0,
            section_model: SectionModel::Exact,
            quadrature: Quadrature::default(),
            solver: SolverSettings::default(),
            ground_effect: None,
            mass_imbalance: true,
            radial_flow: true,
            hub_loads: HubLoads::AerodynamicAndInertial,
            torsion_dynamics: TorsionDynamics::Dynamic,
        }
    }

    /// Checks the data; keys are relative to the rotor spec (`blades[2].chord`).
    pub fn validate(&self) -> Result<(), KeyError> {
        check_blade_count(self.blade_count)?;
        if self.blades.len() != self.blade_count {
            return Err(KeyError::new(
                "blades",
                format!(
                    "lists {} blades but blade_count is {}",
                    self.blades.len(),
                    self.blade_count
                ),
            ));
        }
        for (i, b) in self.blades.iter().enumerate() {
            b.validate()
                .map_err(|e| e.within(&format!("blades[{i}]")))?;
            if self.section_model == SectionModel::SmallAngle
                && !matches!(b.airfoil, super::airfoil::Airfoil::Linear(_))
            {
                return Err(KeyError::new(
                    format!("blades[{i}].airfoil"),
                    "the small-angle section model needs a linear airfoil (lift slope and drag polar)",
                ));
            }
        }
        let mut distinct: Vec<&Blade> = Vec::new();
        for b in &self.blades {
            if !distinct.contains(&b) {
                distinct.push(b);
            }
        }
        if distinct.len() > MAX_DISTINCT_BLADES {
            return Err(KeyError::new(
                "blades",
                format!(
                    "{} different blade definitions; at most {MAX_DISTINCT_BLADES} may differ",
                    distinct.len()
                ),
            ));
        }
        if !(self.rotor_speed_rad_s.is_finite() && self.rotor_speed_rad_s > 0.0) {
            return Err(KeyError::new(
                "rotor_speed",
                format!("must be positive, got {} rad/s", self.rotor_speed_rad_s),
            ));
        }
        if self.hub_position_body_m.iter().any(|v| !v.is_finite()) {
            return Err(KeyError::new("hub_position", "must be finite"));
        }
        let (key, angles) = match self.orientation {
            Orientation::Shaft {
                forward_tilt_rad,
                lateral_tilt_rad,
            } => ("shaft_tilt", [forward_tilt_rad, lateral_tilt_rad]),
            Orientation::Tail { cant_rad, .. } => ("cant", [cant_rad, 0.0]),
        };
        if angles.iter().any(|a| !(a.is_finite() && a.abs() < 1.2)) {
            return Err(KeyError::new(
                key,
                "must be finite and smaller than about 70° in magnitude",
            ));
        }
        if !(self.delta3_rad.is_finite() && self.delta3_rad.abs() < 1.4) {
            return Err(KeyError::new(
                "delta3",
                "must be finite and smaller than 80° in magnitude",
            ));
        }
        let q = &self.quadrature;
        if !(2..=64).contains(&q.lifting_points) {
            return Err(KeyError::new(
                "quadrature.lifting_points",
                "must lie in 2 … 64",
            ));
        }
        if q.tip_points > 16 {
            return Err(KeyError::new("quadrature.tip_points", "must lie in 0 … 16"));
        }
        let k = self.solver.flap_harmonics;
        if k > MAX_FLAP_HARMONICS {
            return Err(KeyError::new(
                "solver.flap_harmonics",
                format!("must lie in 0 … {MAX_FLAP_HARMONICS}, got {k}"),
            ));
        }
        if q.azimuth_points < 4 * (k + 1) || q.azimuth_points > 720 {
            return Err(KeyError::new(
                "quadrature.azimuth_points",
                format!(
                    "must lie in {} … 720 for {k} flap harmonics (aliasing), got {}",
                    4 * (k + 1),
                    q.azimuth_points
                ),
            ));
        }
        if !(self.solver.tolerance > 0.0 && self.solver.tolerance < 1e-2) {
            return Err(KeyError::new("solver.tolerance", "must lie in (0, 0.01)"));
        }
        if self.solver.max_iterations == 0 {
            return Err(KeyError::new("solver.max_iterations", "must be at least 1"));
        }
        if let Some(g) = self.ground_effect
            && !g.ground_down_m.is_finite()
        {
            return Err(KeyError::new("ground_effect.ground_down", "must be finite"));
        }
        Ok(())
    }
}
