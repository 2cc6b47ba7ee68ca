//! What a trim means to an engineer: controls, attitudes, flapping, inflow, rotor forces,
//! torque and power, in the handbook's quantities. Printed by `helidyn trim`, as text or JSON.

use super::TrimPoint;
use crate::aircraft::Model;
use crate::component::ComponentInput;
use crate::rotor::{Rotation, RotorComponent, RotorRole};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;

/// One trim, reported. Angles in degrees, forces in N, torque in N·m, power in kW (the keys
/// carry the units). Rotor values are NaN when the aircraft has no such rotor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrimReport {
    pub aircraft: String,
    pub airspeed_m_s: f64,
    pub pressure_altitude_m: f64,
    pub temperature_k: f64,
    pub density_kg_m3: f64,
    pub climb_rate_m_s: f64,
    pub turn_rate_deg_s: f64,
    pub sideslip_deg: f64,
    /// θ₀: blade pitch at the shaft axis with the linear twist extrapolated (Padfield's).
    pub collective_deg: f64,
    /// θ₇₅: blade pitch at 0.75 R (the handbook's collective).
    pub theta75_deg: f64,
    /// B₁, positive forward.
    pub lon_cyclic_deg: f64,
    /// A₁, positive right.
    pub lat_cyclic_deg: f64,
    /// θ₀TR.
    pub pedal_deg: f64,
    pub theta_deg: f64,
    pub phi_deg: f64,
    /// Fuselage angle of attack atan2(w, u).
    pub alpha_deg: f64,
    /// Flapping of the main rotor relative to the shaft (hub plane), β = a₀ − a₁ cos ψ − b₁ sin ψ.
    pub a0_deg: f64,
    pub a1_deg: f64,
    pub b1_deg: f64,
    /// The same flapping relative to the no-feathering axis, the handbook's plane (TR 67-63
    /// List of Symbols; its §10.1 trim prints a₁, b₁ in it): see [`no_feathering_flapping`].
    pub a1_nfa_deg: f64,
    pub b1_nfa_deg: f64,
    /// λ = (V sin α_c − v_i)/ΩR, positive up through the disc.
    pub inflow_ratio: f64,
    pub mu: f64,
    pub rotor_thrust_n: f64,
    pub rotor_h_force_n: f64,
    pub rotor_y_force_n: f64,
    pub tail_rotor_thrust_n: f64,
    pub main_rotor_torque_nm: f64,
    pub tail_rotor_torque_nm: f64,
    pub main_rotor_power_kw: f64,
    pub tail_rotor_power_kw: f64,
    /// Main plus tail rotor shaft power.
    pub power_kw: f64,
    pub iterations: usize,
    /// Largest residual body acceleration, in g (angular ones as the linear acceleration at 1 m).
    pub residual_g: f64,
    /// Every rotor's trim by name (both rotors of a tandem; the main and tail rotor).
    pub rotors: BTreeMap<String, RotorTrim>,
}

/// One rotor at the trim, in the handbook's quantities (TR 67-63 §10.2.1 Table VI). Angles in
/// degrees, forces in N, torque in N·m, power in kW.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RotorTrim {
    /// `lifting` or `anti_torque`.
    pub role: &'static str,
    /// The rotor's own θ₀, B₁, A₁ after the control mixing (presets included).
    pub collective_deg: f64,
    pub theta75_deg: f64,
    pub lon_cyclic_deg: f64,
    pub lat_cyclic_deg: f64,
    /// Flapping relative to the shaft, β = a₀ − a₁ cos ψ − b₁ sin ψ, and a₁, b₁ relative to
    /// the no-feathering axis ([`no_feathering_flapping`]).
    pub a0_deg: f64,
    pub a1_deg: f64,
    pub b1_deg: f64,
    pub a1_nfa_deg: f64,
    pub b1_nfa_deg: f64,
    pub inflow_ratio: f64,
    pub mu: f64,
    /// α_c, the disc's angle of attack in the air it sees (interference included).
    pub disc_angle_of_attack_deg: f64,
    /// The downwash of other rotors' wakes on it (ε_R of a tandem's rear rotor): the angle
    /// its [`crate::aircraft::interference`] turns the air at its hub through, positive down.
    pub downwash_deg: f64,
    pub thrust_n: f64,
    pub h_force_n: f64,
    pub y_force_n: f64,
    /// The hub force normal to the flight path (up positive) and along it (aft positive): the
    /// handbook's L and D of each rotor.
    pub lift_n: f64,
    pub drag_n: f64,
    pub torque_nm: f64,
    pub power_kw: f64,
}

/// Telemetry value `field` of the first rotor with `role`, NaN if there is none (the rotors'
/// telemetry slots come first, [`Model::parts`]).
fn telemetry(model: &Model, slots: &[Vec<f64>], role: RotorRole, field: &str) -> f64 {
    model
        .rotors
        .iter()
        .zip(slots)
        .find(|(r, _)| r.role() == role)
        .and_then(|(r, values)| {
            r.telemetry_fields()
                .iter()
                .position(|f| f == field)
                .map(|i| values[i])
        })
        .unwrap_or(f64::NAN)
}

/// Longitudinal and lateral flapping (a₁, b₁) relative to the no-feathering axis, rad, from
/// the hub-plane flapping of `rotor` at the pilot's controls and airspeed of `input`.
///
/// The blade pitch is θ = θ₀ − A₁ cos ψ − B₁ sin ψ − tan δ₃ (β − β_p) (TR 67-63 List of
/// Symbols, A₁, B₁; the δ₃ coupling of [`crate::rotor`]), so with β = a₀ − a₁ cos ψ −
/// b₁ sin ψ the whole first-harmonic feathering is −(A₁ − a₁ tan δ₃) cos ψ − (B₁ − b₁ tan δ₃)
/// sin ψ. The no-feathering axis is the shaft tilted forward by that B₁ and to the right by
/// that A₁, where a tip path tilted back by a₁,NFA lies a₁,NFA − B₁ behind the shaft
/// (the handbook's hub moments K(a₁ − B₁) and K(b₁ + A₁), TR 67-63 §4 eqs. (d), (e) and the
/// §10.2.1 worked example): hence
/// a₁,NFA = a₁ + B₁ − b₁ tan δ₃ and b₁,NFA = b₁ − A₁ + a₁ tan δ₃. A clockwise rotor's
/// flapping is reported in its mirrored frame, where its lateral cyclic enters as −A₁.
pub fn no_feathering_flapping(
    rotor: &RotorComponent,
    input: &ComponentInput,
    a1_rad: f64,
    b1_rad: f64,
) -> (f64, f64) {
    let controls = rotor.controls(input);
    let data = rotor.rotor().data();
    let mirror = if data.rotation == Rotation::Clockwise {
        -1.0
    } else {
        1.0
    };
    let tan_delta3 = data.delta3_rad.tan();
    let lon = controls.lon_cyclic_rad - b1_rad * tan_delta3;
    let lat = mirror * controls.lat_cyclic_rad - a1_rad * tan_delta3;
    (a1_rad + lon, b1_rad - lat)
}

impl TrimReport {
    pub fn new(model: &Model, point: &TrimPoint, gravity_m_s2: f64) -> Self {
        // The trim is the quasi-static model's (dynamic flapping trims on its periodic orbit).
        let quasi_static = model.with_quasi_static_flapping();
        let model = &*quasi_static;
        let mut slots: Vec<Vec<f64>> = vec![Vec::new(); model.part_count()];
        let input = ComponentInput::still_air(
            &point.state,
            &point.controls,
            &point.air,
            &point.component_states,
        );
        model.loads(&input, Some(&mut slots));
        let main = |f: &str| telemetry(model, &slots, RotorRole::Lifting, f);
        let tail = |f: &str| telemetry(model, &slots, RotorRole::AntiTorque, f);
        let c = &point.controls;
        let e = point.state.euler();
        let (a1_nfa_rad, b1_nfa_rad) =
            model
                .rotors_with(RotorRole::Lifting)
                .next()
                .map_or((f64::NAN, f64::NAN), |r| {
                    no_feathering_flapping(
                        r,
                        &input,
                        main("a1_deg").to_radians(),
                        main("b1_deg").to_radians(),
                    )
                });
        let rotors = rotor_trims(model, &input, &slots, point.alpha_rad);
        let main_power_kw = main("power_w") / 1000.0;
        let tail_power_kw = tail("power_w") / 1000.0;
        let cond = &point.condition;
        Self {
            aircraft: model.name.clone(),
            airspeed_m_s: cond.airspeed_m_s,
            pressure_altitude_m: cond.pressure_altitude_m,
            temperature_k: point.air.temperature_k,
            density_kg_m3: point.air.density_kg_m3,
            climb_rate_m_s: cond.climb_rate_m_s,
            turn_rate_deg_s: cond.turn_rate_rad_s.to_degrees(),
            sideslip_deg: cond.sideslip_rad.to_degrees(),
            collective_deg: c.collective_rad.to_degrees(),
            theta75_deg: main("collective_75_deg"),
            lon_cyclic_deg: c.lon_cyclic_rad.to_degrees(),
            lat_cyclic_deg: c.lat_cyclic_rad.to_degrees(),
            pedal_deg: c.tail_collective_rad.to_degrees(),
            theta_deg: e.pitch_rad.to_degrees(),
            phi_deg: e.roll_rad.to_degrees(),
            alpha_deg: point.alpha_rad.to_degrees(),
            a0_deg: main("a0_deg"),
            a1_deg: main("a1_deg"),
            b1_deg: main("b1_deg"),
            a1_nfa_deg: a1_nfa_rad.to_degrees(),
            b1_nfa_deg: b1_nfa_rad.to_degrees(),
            inflow_ratio: main("inflow_ratio"),
            mu: main("advance_ratio"),
            rotor_thrust_n: main("thrust_n"),
            rotor_h_force_n: main("h_force_n"),
            rotor_y_force_n: main("y_force_n"),
            tail_rotor_thrust_n: tail("thrust_n"),
            main_rotor_torque_nm: main("torque_nm"),
            tail_rotor_torque_nm: tail("torque_nm"),
            main_rotor_power_kw: main_power_kw,
            tail_rotor_power_kw: tail_power_kw,
            power_kw: [main_power_kw, tail_power_kw]
                .iter()
                .filter(|p| p.is_finite())
                .sum(),
            iterations: point.iterations,
            residual_g: point
                .accelerations
                .iter()
                .fold(0.0_f64, |m, a| m.max(a.abs()))
                / gravity_m_s2,
            rotors,
        }
    }
}

/// Every rotor's [`RotorTrim`] at `input`, `slots` the model's telemetry there, `alpha_rad`
/// the angle of attack of the flight path.
fn rotor_trims(
    model: &Model,
    input: &ComponentInput,
    slots: &[Vec<f64>],
    alpha_rad: f64,
) -> BTreeMap<String, RotorTrim> {
    let wrenches = model.loads_by_part(input);
    let downwash = model.interference_downwash_angles_rad(input);
    model
        .rotors
        .iter()
        .zip(slots)
        .zip(wrenches.iter().zip(downwash))
        .map(|((r, values), (wrench, downwash_rad))| {
            let fields = r.telemetry_fields();
            let get = |name: &str| {
                fields
                    .iter()
                    .position(|f| f == name)
                    .map_or(f64::NAN, |i| values[i])
            };
            let controls = r.controls(input);
            let (a1_nfa, b1_nfa) = no_feathering_flapping(
                r,
                input,
                get("a1_deg").to_radians(),
                get("b1_deg").to_radians(),
            );
            let f = wrench.force_n;
            let (sin_a, cos_a) = alpha_rad.sin_cos();
            let trim = RotorTrim {
                role: match r.role() {
                    RotorRole::Lifting => "lifting",
                    RotorRole::AntiTorque => "anti_torque",
                },
                collective_deg: controls.collective_rad.to_degrees(),
                theta75_deg: get("collective_75_deg"),
                lon_cyclic_deg: controls.lon_cyclic_rad.to_degrees(),
                lat_cyclic_deg: controls.lat_cyclic_rad.to_degrees(),
                a0_deg: get("a0_deg"),
                a1_deg: get("a1_deg"),
                b1_deg: get("b1_deg"),
                a1_nfa_deg: a1_nfa.to_degrees(),
                b1_nfa_deg: b1_nfa.to_degrees(),
                inflow_ratio: get("inflow_ratio"),
                mu: get("advance_ratio"),
                disc_angle_of_attack_deg: get("disc_angle_of_attack_deg"),
                downwash_deg: downwash_rad.to_degrees(),
                thrust_n: get("thrust_n"),
                h_force_n: get("h_force_n"),
                y_force_n: get("y_force_n"),
                lift_n: f.x * sin_a - f.z * cos_a,
                drag_n: -(f.x * cos_a + f.z * sin_a),
                torque_nm: get("torque_nm"),
                power_kw: get("power_w") / 1000.0,
            };
            (r.name().to_string(), trim)
        })
        .collect()
}

impl fmt::Display for TrimReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "trim of {}", self.aircraft)?;
        writeln!(
            f,
            "  condition   V {:.2} m/s ({:.1} kt), h {:.0} m, T {:.2} K, rho {:.5} kg/m^3, climb {:.2} m/s, turn {:.2} deg/s, beta {:.2} deg",
            self.airspeed_m_s,
            self.airspeed_m_s / crate::units::KT_M_S,
            self.pressure_altitude_m,
            self.temperature_k,
            self.density_kg_m3,
            self.climb_rate_m_s,
            self.turn_rate_deg_s,
            self.sideslip_deg
        )?;
        writeln!(
            f,
            "  controls    collective {:.3} deg (theta75 {:.3} deg), B1 {:.3} deg, A1 {:.3} deg, pedal {:.3} deg",
            self.collective_deg,
            self.theta75_deg,
            self.lon_cyclic_deg,
            self.lat_cyclic_deg,
            self.pedal_deg
        )?;
        writeln!(
            f,
            "  attitude    theta {:.3} deg, phi {:.3} deg, alpha {:.3} deg",
            self.theta_deg, self.phi_deg, self.alpha_deg
        )?;
        writeln!(
            f,
            "  flapping    a0 {:.3} deg, a1 {:.3} deg, b1 {:.3} deg (relative to the shaft); a1 {:.3} deg, b1 {:.3} deg (relative to the no-feathering axis)",
            self.a0_deg, self.a1_deg, self.b1_deg, self.a1_nfa_deg, self.b1_nfa_deg
        )?;
        writeln!(
            f,
            "  inflow      lambda {:.5}, mu {:.4}",
            self.inflow_ratio, self.mu
        )?;
        writeln!(
            f,
            "  main rotor  thrust {:.1} N, H {:.1} N, Y {:.1} N, torque {:.1} N*m, power {:.1} kW",
            self.rotor_thrust_n,
            self.rotor_h_force_n,
            self.rotor_y_force_n,
            self.main_rotor_torque_nm,
            self.main_rotor_power_kw
        )?;
        writeln!(
            f,
            "  tail rotor  thrust {:.1} N, torque {:.1} N*m, power {:.1} kW",
            self.tail_rotor_thrust_n, self.tail_rotor_torque_nm, self.tail_rotor_power_kw
        )?;
        if self.rotors.len() > 1 {
            for (name, r) in &self.rotors {
                writeln!(
                    f,
                    "  rotor {name}: theta0 {:.3} deg (theta75 {:.3} deg), B1 {:.3} deg, A1 {:.3} deg; a0 {:.3} deg, a1 {:.3} deg, b1 {:.3} deg (shaft); lambda {:.5}, mu {:.4}, alpha_c {:.3} deg, downwash {:.3} deg; lift {:.1} N, drag {:.1} N, thrust {:.1} N, torque {:.1} N*m, power {:.1} kW",
                    r.collective_deg,
                    r.theta75_deg,
                    r.lon_cyclic_deg,
                    r.lat_cyclic_deg,
                    r.a0_deg,
                    r.a1_deg,
                    r.b1_deg,
                    r.inflow_ratio,
                    r.mu,
                    r.disc_angle_of_attack_deg,
                    r.downwash_deg,
                    r.lift_n,
                    r.drag_n,
                    r.thrust_n,
                    r.torque_nm,
                    r.power_kw
                )?;
            }
        }
        writeln!(f, "  total power {:.1} kW", self.power_kw)?;
        write!(
            f,
            "  converged in {} iterations, residual {:.2e} g",
            self.iterations, self.residual_g
        )
    }
}
