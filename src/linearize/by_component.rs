//! Where each stability and control derivative comes from: the total derivatives of
//! [`super::linearize`] split into the shares of the main rotor, the tail rotor, the fuselage,
//! the tailplane, the fin, the rotor-wake interference and any other (prescribed) loads. This
//! is the handbook's build-up by component (TR 67-63 §7: each derivative is the sum of the
//! main-rotor, fuselage, tail, fin and tail-rotor terms of §7.1-§7.5, with the §7.6 downwash
//! interference on those behind the rotor) read off the complete model instead of assembled.
//!
//! # How a share is measured
//!
//! Each part's wrench comes from [`Model::loads_by_part`], taken at the same perturbed states
//! and controls, with the same steps, as the total: a part's share of X_u is the central
//! difference of that part's X. The shares of all parts therefore add up to the total
//! derivative to round-off (the total is the sum of the same wrenches).
//!
//! A part behind a lifting rotor feels a perturbation twice: directly (its own velocity and
//! angle of attack change) and through the rotor's wake (the rotor's inflow, hence the downwash
//! at the part, changes with the rotor's response). The second is the handbook's interference
//! (§7.6, the ∂ε/∂(·) terms of its tail and fuselage derivatives). It is separated by
//! evaluating every part a second time with the wake it sees held at its trim value: that
//! evaluation is the part's own share (in the trim flow field, trim downwash included), and
//! the difference from the full evaluation is the part's interference, summed over all parts
//! into [`ComponentKind::Interference`]. A rotor that sits in another's wake (a tail rotor
//! with a downwash factor, the rear rotor of a tandem) is split the same way.
//!
//! Each part's whole share is given by name as well ([`ComponentDerivatives::parts`]): the
//! handbook's component contributions, which carry the interference on the part (TR 67-63
//! §10.2.2.4: (X_u)_R = X_uR + X_αR ∂α_R/∂u).

use super::derivatives::Derivatives;
use super::jacobian::{StateEquation, differentiate};
use super::{Linearization, LinearizeError, variables};
use crate::aircraft::Model;
use crate::airframe::{AirframePart, SurfaceOrientation};
use crate::dynamics::Wrench;
use crate::rotor::{RotorComponent, RotorRole};
use nalgebra::DMatrix;

/// What kind of component a share belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ComponentKind {
    /// The lifting rotors (main rotor, or both rotors of a tandem), in their trim inflow.
    MainRotor,
    /// The anti-torque rotors.
    TailRotor,
    Fuselage,
    /// Horizontal lifting surfaces (tailplane, stabilator, wing).
    Tailplane,
    /// Vertical lifting surfaces.
    Fin,
    /// The change of every part's load through the change of the lifting rotor's wake.
    Interference,
    /// Prescribed loads (constant, tabulated) and load models written in code.
    Other,
}

impl ComponentKind {
    /// Every kind, in the order the tables list them.
    pub const ALL: [ComponentKind; 7] = [
        ComponentKind::MainRotor,
        ComponentKind::TailRotor,
        ComponentKind::Fuselage,
        ComponentKind::Tailplane,
        ComponentKind::Fin,
        ComponentKind::Interference,
        ComponentKind::Other,
    ];

    /// Its key in the JSON and its column heading.
    pub fn key(self) -> &'static str {
        match self {
            ComponentKind::MainRotor => "main_rotor",
            ComponentKind::TailRotor => "tail_rotor",
            ComponentKind::Fuselage => "fuselage",
            ComponentKind::Tailplane => "tailplane",
            ComponentKind::Fin => "fin",
            ComponentKind::Interference => "interference",
            ComponentKind::Other => "other",
        }
    }

    fn of_rotor(rotor: &RotorComponent) -> Self {
        match rotor.role() {
            RotorRole::Lifting => ComponentKind::MainRotor,
            RotorRole::AntiTorque => ComponentKind::TailRotor,
        }
    }

    fn of_airframe(part: &AirframePart) -> Self {
        match part {
            AirframePart::Fuselage(_) => ComponentKind::Fuselage,
            AirframePart::LiftingSurface(s) => match s.orientation {
                SurfaceOrientation::Horizontal => ComponentKind::Tailplane,
                SurfaceOrientation::Vertical => ComponentKind::Fin,
            },
            AirframePart::ConstantLoad(_)
            | AirframePart::TabulatedLoad(_)
            | AirframePart::Custom(_) => ComponentKind::Other,
        }
    }

    fn index(self) -> usize {
        Self::ALL.iter().position(|k| *k == self).unwrap_or(0)
    }
}

/// Each kind's share of every derivative, [`ComponentKind::ALL`] order: `None` for a kind the
/// aircraft has no part of (absent, which is not the same as a zero share).
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentDerivatives {
    pub shares: Vec<(ComponentKind, Option<Derivatives>)>,
    /// Each part's share by name, [`Model::parts`] order: its whole load, the interference
    /// on it included (so a tandem's front rotor, rear rotor and fuselage, as the handbook
    /// splits its totals, TR 67-63 §10.2.2.4). They add up to the totals too.
    pub parts: Vec<(String, Derivatives)>,
}

impl ComponentDerivatives {
    /// The share of `kind`, if the aircraft has such parts.
    pub fn of(&self, kind: ComponentKind) -> Option<&Derivatives> {
        self.shares
            .iter()
            .find(|(k, _)| *k == kind)
            .and_then(|(_, d)| d.as_ref())
    }

    /// The sum of the shares of derivative `name` (SI), over the kinds present.
    pub fn sum_si(&self, name: &str) -> f64 {
        self.shares
            .iter()
            .filter_map(|(_, d)| d.as_ref().and_then(|d| d.si(name)))
            .sum()
    }
}

/// Which kinds the model has parts of. Interference needs a lifting rotor and something else
/// that can sit in its wake.
fn kinds_present(model: &Model) -> [bool; 7] {
    let mut present = [false; 7];
    for r in &model.rotors {
        present[ComponentKind::of_rotor(r).index()] = true;
    }
    for a in &model.airframe {
        present[ComponentKind::of_airframe(a).index()] = true;
    }
    let lifting = model.rotors_with(RotorRole::Lifting).count();
    present[ComponentKind::Interference.index()] = lifting > 0 && model.part_count() > 1;
    present
}

fn components(w: &Wrench) -> [f64; 6] {
    let (f, m) = (w.force_n, w.moment_nm);
    [f.x, f.y, f.z, m.x, m.y, m.z]
}

/// Each component kind's share of every derivative of `lin` (see the module notes), with the
/// steps `lin` was taken with. `model` must be the one `lin` was taken of.
pub fn derivatives_by_component(
    model: &Model,
    lin: &Linearization,
) -> Result<ComponentDerivatives, LinearizeError> {
    // As `linearize` takes it: with quasi-static flapping.
    let quasi_static = model.with_quasi_static_flapping();
    let model = &*quasi_static;
    let f = StateEquation {
        model,
        trim: &lin.trim,
        gravity_m_s2: lin.gravity_m_s2,
        euler0: lin.trim.state.euler(),
    };
    let variables = variables(model, &lin.steps);
    let steps: Vec<f64> = variables.iter().map(|v| v.1).collect();
    let n = f.state_count();
    let at_trim = f.perturbed(&vec![0.0; n], &[0.0; 4]);
    let trim_wakes = model.wake_field(&f.input(&at_trim));
    let part_kinds: Vec<ComponentKind> = model
        .rotors
        .iter()
        .map(ComponentKind::of_rotor)
        .chain(model.airframe.iter().map(ComponentKind::of_airframe))
        .collect();
    let kind_count = ComponentKind::ALL.len();
    let shares = differentiate(&f, &steps, |p| {
        let input = f.input(p);
        let full = model.loads_by_part(&input);
        let frozen = model.loads_by_part_in(&input, &trim_wakes);
        let mut by_kind = vec![0.0; 6 * kind_count];
        let interference = 6 * ComponentKind::Interference.index();
        for ((kind, full), frozen) in part_kinds.iter().zip(&full).zip(&frozen) {
            let (full, frozen) = (components(full), components(frozen));
            let at = 6 * kind.index();
            for k in 0..6 {
                by_kind[at + k] += frozen[k];
                by_kind[interference + k] += full[k] - frozen[k];
            }
        }
        // Then each part's whole load, interference on it included: the handbook's component
        // contributions (TR 67-63 §10.2.2.4, (X_u)_F, (X_u)_R, (X_u)_FUS).
        by_kind.extend(full.iter().flat_map(components));
        by_kind
    })
    .map_err(|j| LinearizeError::NotFinite {
        variable: variables[j].0.clone(),
    })?;
    let kinds: Vec<_> = variables.iter().map(|v| (v.0.clone(), v.2)).collect();
    let present = kinds_present(model);
    let parts = model
        .parts()
        .enumerate()
        .map(|(j, part)| {
            let rows: DMatrix<f64> = shares.rows(6 * (kind_count + j), 6).into_owned();
            (
                part.name().to_string(),
                Derivatives::from_loads(&rows, &kinds, &lin.mass),
            )
        })
        .collect();
    Ok(ComponentDerivatives {
        parts,
        shares: ComponentKind::ALL
            .iter()
            .map(|&kind| {
                let i = kind.index();
                let share = present[i].then(|| {
                    let rows: DMatrix<f64> = shares.rows(6 * i, 6).into_owned();
                    Derivatives::from_loads(&rows, &kinds, &lin.mass)
                });
                (kind, share)
            })
            .collect(),
    })
}
