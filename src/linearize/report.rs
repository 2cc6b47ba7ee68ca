//! A linearization reported: a human table (`Display`) and JSON (`Serialize`) with the keys
//! `A`, `B`, `states`, `controls`, `derivatives` (name → SI value), `eigenvalues` ([re, im]
//! pairs) and `modes`, plus the trim, the derivatives in ft-lb-s and normalised form with
//! their units, the characteristic equations with Routh's criteria, and the steps used.

use super::polynomial::significant;
use super::{
    Analysis, CharacteristicEquation, ComponentDerivatives, Derivative, Linearization, Mode,
    RouthCriteria, SasAnalysis,
};
use crate::aircraft::Model;
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};
use std::fmt;

/// Name → value, serialized as a JSON object in this order (the handbook's), not sorted.
#[derive(Debug, Clone, PartialEq)]
pub struct Named<T>(pub Vec<(String, T)>);

/// Name → number.
pub type NamedValues = Named<f64>;

impl<T: Serialize> Serialize for Named<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

/// The units of one derivative in its three forms.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DerivativeUnits {
    pub si: String,
    pub ft_lb_s: String,
    pub normalized_si: String,
}

/// One characteristic equation, reported.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EquationReport {
    pub name: &'static str,
    pub states: Vec<String>,
    /// det(λI − A), monic, highest power first.
    pub coefficients: Vec<f64>,
    pub zero_roots: usize,
    pub routh: RouthCriteria,
    pub roots: Vec<[f64; 2]>,
}

impl EquationReport {
    fn new(name: &'static str, e: &CharacteristicEquation) -> Self {
        Self {
            name,
            states: e.states.clone(),
            coefficients: e.polynomial.coefficients().to_vec(),
            zero_roots: e.zero_roots,
            routh: e.routh.clone(),
            roots: e.roots.iter().map(|r| [r.re, r.im]).collect(),
        }
    }
}

/// Everything `helidyn linearize` prints. Angles of the trim in degrees; matrices and
/// derivatives in SI unless a key says otherwise.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizationReport {
    pub aircraft: String,
    pub airspeed_m_s: f64,
    pub pressure_altitude_m: f64,
    pub climb_rate_m_s: f64,
    pub turn_rate_deg_s: f64,
    pub sideslip_deg: f64,
    /// θ₀, B₁, A₁, θ₀TR at trim, deg.
    pub trim_controls_deg: NamedValues,
    pub theta_deg: f64,
    pub phi_deg: f64,
    pub equilibrium_residual_g: f64,
    pub states: Vec<String>,
    pub controls: Vec<String>,
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    /// SI.
    pub derivatives: NamedValues,
    pub derivatives_ft_lb_s: NamedValues,
    /// Padfield's normalised form (X/m; L′, M/I_yy, N′), SI.
    pub derivatives_normalized: NamedValues,
    pub derivative_units: Named<DerivativeUnits>,
    /// Of A, [re, im], by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    pub modes: Vec<Mode>,
    pub characteristic_equations: Vec<EquationReport>,
    /// The central-difference step of each variable, SI.
    pub steps: NamedValues,
    /// The aircraft with its SAS closed (`--sas on`); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sas: Option<SasReport>,
    /// Each component kind's share of every derivative, SI, kind → (name → value), `null` for
    /// a kind the aircraft has no part of (`--by-component`; the key is absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivatives_by_component: Option<Named<Option<NamedValues>>>,
    /// The same shares in Padfield's normalised form (X/m; L′, M/I_yy, N′), SI.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivatives_by_component_normalized: Option<Named<Option<NamedValues>>>,
    /// Each part's whole share by its name (interference on it included), SI, part → (name →
    /// value): a tandem's `front`, `rear` and `fuselage` (`--by-component`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivatives_by_part: Option<Named<NamedValues>>,
}

/// The augmented (SAS-on) system, reported: key `sas` of the JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SasReport {
    pub channels: Vec<String>,
    /// Aircraft states, then the SAS states (`sas.<channel>.<state>`).
    pub states: Vec<String>,
    pub controls: Vec<String>,
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    pub characteristic_equation: EquationReport,
    /// [re, im], by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    pub modes: Vec<Mode>,
    /// The law's command at the trim state, deg (zero in level flight; see
    /// [`SasAnalysis::trim_commands_rad`]).
    pub trim_commands_deg: NamedValues,
}

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

impl SasReport {
    pub fn new(s: &SasAnalysis) -> Self {
        Self {
            channels: s.channels.clone(),
            states: s.system.state_names.clone(),
            controls: s.system.control_names.clone(),
            a: rows(&s.system.a),
            b: rows(&s.system.b),
            characteristic_equation: EquationReport::new("sas_on", &s.equation),
            eigenvalues: s.equation.roots.iter().map(|r| [r.re, r.im]).collect(),
            modes: s.modes.clone(),
            trim_commands_deg: Named(
                super::CONTROLS
                    .iter()
                    .zip(s.trim_commands_rad)
                    .map(|(n, v)| (n.to_string(), v.to_degrees()))
                    .collect(),
            ),
        }
    }
}

impl LinearizationReport {
    pub fn new(model: &Model, lin: &Linearization, analysis: &Analysis) -> Self {
        let c = &lin.trim.condition;
        let tc = &lin.trim.controls;
        let euler = lin.trim.state.euler();
        let d = &lin.derivatives.list;
        Self {
            aircraft: model.name.clone(),
            airspeed_m_s: c.airspeed_m_s,
            pressure_altitude_m: c.pressure_altitude_m,
            climb_rate_m_s: c.climb_rate_m_s,
            turn_rate_deg_s: c.turn_rate_rad_s.to_degrees(),
            sideslip_deg: c.sideslip_rad.to_degrees(),
            trim_controls_deg: Named(
                super::CONTROLS
                    .iter()
                    .zip([
                        tc.collective_rad,
                        tc.lon_cyclic_rad,
                        tc.lat_cyclic_rad,
                        tc.tail_collective_rad,
                    ])
                    .map(|(n, v)| (n.to_string(), v.to_degrees()))
                    .collect(),
            ),
            theta_deg: euler.pitch_rad.to_degrees(),
            phi_deg: euler.roll_rad.to_degrees(),
            equilibrium_residual_g: lin.equilibrium_residual_g,
            states: lin.system.state_names.clone(),
            controls: lin.system.control_names.clone(),
            a: rows(&lin.system.a),
            b: rows(&lin.system.b),
            derivatives: Named(d.iter().map(|x| (x.name.clone(), x.value_si)).collect()),
            derivatives_ft_lb_s: Named(
                d.iter()
                    .map(|x| (x.name.clone(), x.value_ft_lb_s))
                    .collect(),
            ),
            derivatives_normalized: Named(
                d.iter()
                    .map(|x| (x.name.clone(), x.normalized_si))
                    .collect(),
            ),
            derivative_units: Named(
                d.iter()
                    .map(|x| {
                        (
                            x.name.clone(),
                            DerivativeUnits {
                                si: x.unit_si.clone(),
                                ft_lb_s: x.unit_ft_lb_s.clone(),
                                normalized_si: x.unit_normalized_si.clone(),
                            },
                        )
                    })
                    .collect(),
            ),
            eigenvalues: analysis
                .coupled
                .roots
                .iter()
                .map(|r| [r.re, r.im])
                .collect(),
            modes: analysis.modes.clone(),
            characteristic_equations: vec![
                EquationReport::new("coupled", &analysis.coupled),
                EquationReport::new("longitudinal", &analysis.longitudinal),
                EquationReport::new("lateral", &analysis.lateral),
                EquationReport::new("lateral_no_heading", &analysis.lateral_no_heading),
            ],
            steps: Named(lin.steps_used.clone()),
            sas: None,
            derivatives_by_component: None,
            derivatives_by_component_normalized: None,
            derivatives_by_part: None,
        }
    }

    /// The report with the component shares `by_component` added.
    pub fn with_components(mut self, by_component: &ComponentDerivatives) -> Self {
        let table = |value: fn(&Derivative) -> f64| {
            Named(
                by_component
                    .shares
                    .iter()
                    .map(|(kind, d)| {
                        let values = d.as_ref().map(|d| {
                            Named(d.list.iter().map(|x| (x.name.clone(), value(x))).collect())
                        });
                        (kind.key().to_string(), values)
                    })
                    .collect(),
            )
        };
        self.derivatives_by_component = Some(table(|d| d.value_si));
        self.derivatives_by_component_normalized = Some(table(|d| d.normalized_si));
        self.derivatives_by_part = Some(Named(
            by_component
                .parts
                .iter()
                .map(|(name, d)| {
                    let values = d.list.iter().map(|x| (x.name.clone(), x.value_si));
                    (name.clone(), Named(values.collect()))
                })
                .collect(),
        ));
        self
    }
}

fn opt(x: Option<f64>) -> String {
    x.map(|v| significant(v, 4)).unwrap_or_else(|| "-".into())
}

fn matrix(
    f: &mut fmt::Formatter<'_>,
    rows: &[Vec<f64>],
    row_names: &[String],
    col_names: &[String],
) -> fmt::Result {
    write!(f, "{:>14}", "")?;
    for c in col_names {
        write!(f, " {:>12}", short(c))?;
    }
    writeln!(f)?;
    for (name, row) in row_names.iter().zip(rows) {
        write!(f, "{:>14}", format!("d{}/dt", short(name)))?;
        for x in row {
            write!(f, " {:>12}", significant(*x, 5))?;
        }
        writeln!(f)?;
    }
    Ok(())
}

/// The part of a component-state name after the component (`main_rotor.inflow_lambda0` →
/// `inflow_lambda0`), for column headings.
/// SAS states keep their channel (`sas.pitch.lag_state_rad` → `pitch.lag_state_rad`).
fn short(name: &str) -> &str {
    if let Some(rest) = name.strip_prefix("sas.") {
        return rest;
    }
    name.rsplit('.').next().unwrap_or(name)
}

impl fmt::Display for LinearizationReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "Linearization of {} at V = {:.2} m/s, pressure altitude {:.0} m, climb {:.2} m/s, turn {:.2} deg/s, sideslip {:.2} deg",
            self.aircraft,
            self.airspeed_m_s,
            self.pressure_altitude_m,
            self.climb_rate_m_s,
            self.turn_rate_deg_s,
            self.sideslip_deg
        )?;
        write!(f, "trim:")?;
        for (n, v) in &self.trim_controls_deg.0 {
            write!(f, " {n} {v:.3} deg,")?;
        }
        writeln!(
            f,
            " theta {:.3} deg, phi {:.3} deg; residual {:.2e} g",
            self.theta_deg, self.phi_deg, self.equilibrium_residual_g
        )?;
        write!(f, "steps:")?;
        for (n, h) in &self.steps.0 {
            write!(f, " {n} {h:.1e}")?;
        }
        writeln!(f, "\n")?;

        writeln!(
            f,
            "Stability and control derivatives (loads only; gravity and kinematics are in A)"
        )?;
        writeln!(
            f,
            "{:<34} {:>13} {:<18} {:>13} {:<18} {:>13} {:<18}",
            "derivative", "SI", "", "ft-lb-s", "", "normalized", ""
        )?;
        for (i, (name, u)) in self.derivative_units.0.iter().enumerate() {
            writeln!(
                f,
                "{:<34} {:>13} {:<18} {:>13} {:<18} {:>13} {:<18}",
                name,
                significant(self.derivatives.0[i].1, 5),
                u.si,
                significant(self.derivatives_ft_lb_s.0[i].1, 5),
                u.ft_lb_s,
                significant(self.derivatives_normalized.0[i].1, 5),
                u.normalized_si
            )?;
        }
        if let Some(shares) = &self.derivatives_by_component {
            by_component(f, "component", shares, &self.derivative_units)?;
        }
        if let Some(parts) = &self.derivatives_by_part {
            let parts = Named(
                parts
                    .0
                    .iter()
                    .map(|(n, v)| (n.clone(), Some(v.clone())))
                    .collect(),
            );
            by_component(
                f,
                "part (interference on it included)",
                &parts,
                &self.derivative_units,
            )?;
        }
        writeln!(f, "\nState matrix A (SI)")?;
        matrix(f, &self.a, &self.states, &self.states)?;
        writeln!(f, "\nControl matrix B (SI, per rad)")?;
        matrix(f, &self.b, &self.states, &self.controls)?;

        writeln!(f, "\nCharacteristic equations det(λI - A) = 0")?;
        for e in &self.characteristic_equations {
            equation(f, e)?;
        }

        writeln!(f, "\nModes (coupled system)")?;
        modes(f, &self.modes)?;
        if let Some(s) = &self.sas {
            writeln!(
                f,
                "\nWith the SAS closed (channels {}; states {})",
                s.channels.join(", "),
                s.states.len()
            )?;
            write!(f, "SAS command at the trim state:")?;
            for (n, v) in &s.trim_commands_deg.0 {
                write!(f, " {n} {v:.3e} deg")?;
            }
            writeln!(f)?;
            writeln!(f, "\nState matrix A, SAS on (SI)")?;
            matrix(f, &s.a, &s.states, &s.states)?;
            writeln!(f, "\nCharacteristic equation, SAS on")?;
            equation(f, &s.characteristic_equation)?;
            writeln!(f, "\nModes, SAS on")?;
            modes(f, &s.modes)?;
        }
        Ok(())
    }
}

/// The component shares as a table, one column per kind present, then their sum; the kinds the
/// aircraft has no part of are named as absent instead of printed as zero columns.
fn by_component(
    f: &mut fmt::Formatter<'_>,
    by_what: &str,
    shares: &Named<Option<NamedValues>>,
    units: &Named<DerivativeUnits>,
) -> fmt::Result {
    let present: Vec<(&String, &NamedValues)> = shares
        .0
        .iter()
        .filter_map(|(k, v)| v.as_ref().map(|v| (k, v)))
        .collect();
    let absent: Vec<&str> = shares
        .0
        .iter()
        .filter(|(_, v)| v.is_none())
        .map(|(k, _)| k.as_str())
        .collect();
    writeln!(
        f,
        "\nDerivatives by {by_what} (SI; each part's loads differenced with the same steps)"
    )?;
    if !absent.is_empty() {
        writeln!(f, "absent (no such part): {}", absent.join(", "))?;
    }
    write!(f, "{:<34}", "derivative")?;
    for (kind, _) in &present {
        write!(f, " {:>13}", kind)?;
    }
    writeln!(f, " {:>13} unit", "sum")?;
    for (i, (name, u)) in units.0.iter().enumerate() {
        write!(f, "{name:<34}")?;
        let mut sum = 0.0;
        for (_, values) in &present {
            let v = values.0.get(i).map_or(f64::NAN, |x| x.1);
            sum += v;
            write!(f, " {:>13}", significant(v, 5))?;
        }
        writeln!(f, " {:>13} {}", significant(sum, 5), u.si)?;
    }
    Ok(())
}

fn equation(f: &mut fmt::Formatter<'_>, e: &EquationReport) -> fmt::Result {
    let poly = super::Polynomial::new(e.coefficients.clone());
    writeln!(f, "  {} ({}): {poly} = 0", e.name, e.states.join(", "))?;
    write!(
        f,
        "    Routh ({}, zero roots removed: {}): coefficients positive {}",
        e.routh.rule, e.zero_roots, e.routh.coefficients_positive
    )?;
    for d in &e.routh.discriminants {
        write!(f, ", {} = {}", d.name, significant(d.value, 5))?;
    }
    writeln!(
        f,
        " => {}",
        if e.routh.stable {
            "stable"
        } else {
            "not stable"
        }
    )
}

fn modes(f: &mut fmt::Formatter<'_>, modes: &[Mode]) -> fmt::Result {
    writeln!(
        f,
        "{:<28} {:>11} {:>11} {:>10} {:>8} {:>9} {:>9} {:>9} {:>9}  dominant",
        "mode", "re 1/s", "im rad/s", "wn rad/s", "zeta", "P s", "T s", "T1/2 s", "T2 s"
    )?;
    for m in modes {
        let dominant: Vec<String> = m
            .dominant
            .iter()
            .take(4)
            .map(|(n, w)| format!("{} {:.2}", short(n), w))
            .collect();
        writeln!(
            f,
            "{:<28} {:>11} {:>11} {:>10} {:>8} {:>9} {:>9} {:>9} {:>9}  {}",
            m.name,
            significant(m.real_per_s, 4),
            significant(m.imag_rad_s, 4),
            significant(m.natural_frequency_rad_s, 4),
            if m.damping_ratio.is_finite() {
                format!("{:.3}", m.damping_ratio)
            } else {
                "-".into()
            },
            opt(m.period_s),
            opt(m.time_constant_s),
            opt(m.time_to_half_s),
            opt(m.time_to_double_s),
            dominant.join(", ")
        )?;
    }
    Ok(())
}
