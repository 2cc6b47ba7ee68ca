//! Blade damage: what a damaged blade is, and the damaged rotor and aircraft it makes.
//!
//! RTVIB (ARL-TR-75 §A-1) describes damage as an edit of one blade's property line (program
//! lines 3060-3090, one per blade): tip loss changes its radius, weight and first and second flap
//! moments (§4 Table 1); "a hole" changes its flap moments, weight, lift slope, drag coefficient,
//! torsion frequency, pitch inertia and pitching-moment coefficients. A [`BladeDamage`] is that
//! edit for one blade of one main rotor: a tip loss ([`tip_loss`]) followed by any
//! [`BladeOverrides`].
//!
//! Damage is applied to a [`Model`] by rebuilding the named rotor with the damaged blades
//! ([`apply_in_place`] for a model the caller owns, [`damaged_copy`] during a run). The
//! scenario side (`[[damage]]`, `[[damage_cases.<name>]]`, the `damage` event action) is
//! [`DamageSpec`], compiled against the model by [`compile_all`] and [`compile_event_data`].

mod spec;

pub use spec::{DamageSpec, compile_all, compile_event_data};

use crate::aircraft::Model;
use crate::input::KeyError;
use crate::rotor::{Airfoil, Blade, BladeTorsion, RotorData};

/// One blade's damage.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeDamage {
    /// The damaged rotor's component name.
    pub rotor: String,
    /// Index of the blade in the rotor's blade list, 0-based (the spec's `blade = 1` is 0).
    pub blade_index: usize,
    /// Fraction of the tip radius lost, in [0, 1).
    pub tip_loss_fraction: f64,
    /// Properties set after the tip loss.
    pub overrides: BladeOverrides,
}

/// Blade properties a damage case sets (RTVIB §A-1's per-blade list plus chord, twist and
/// pitch); `None` leaves a property as it is. SI units.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BladeOverrides {
    pub chord_m: Option<f64>,
    pub twist_rate_rad_per_m: Option<f64>,
    /// Blade mass outboard of the hinge (RTVIB W as a mass), kg.
    pub mass_kg: Option<f64>,
    /// S_β about the hinge (RTVIB SB), kg·m.
    pub flap_first_moment_kg_m: Option<f64>,
    /// I_β about the hinge (RTVIB IB), kg·m².
    pub flap_inertia_kg_m2: Option<f64>,
    /// Lift-curve slope of a linear airfoil (RTVIB A), per rad.
    pub lift_slope_per_rad: Option<f64>,
    /// A constant profile-drag coefficient replacing a linear airfoil's polar (RTVIB CD).
    pub drag_coefficient: Option<f64>,
    /// A whole new section (any airfoil, tabulated too).
    pub airfoil: Option<Airfoil>,
    pub pitch_offset_rad: Option<f64>,
    /// First torsion frequency per rev (RTVIB WN); a rigid blade becomes elastic in torsion
    /// only if `pitch_inertia_kg_m2` is set too.
    pub torsion_frequency_per_rev: Option<f64>,
    /// Pitch inertia about the elastic axis (RTVIB ITH), kg·m².
    pub pitch_inertia_kg_m2: Option<f64>,
    /// [c_m0, c_mα, c_mα²] (RTVIB CM, A1, Q).
    pub moment_coefficients: Option<[f64; 3]>,
}

/// The blade with the outer `fraction` of its radius shot away, RTVIB's rule (Table 1): the
/// blade is taken as uniform, so the radius and mass scale with the remaining length k = 1 − f,
/// the first flap moment with k² and the second with k³ (S = M R/2, I = M R²/3 for a uniform
/// blade from the rotation axis). Table 1 is exactly this rule applied to a uniform blade of
/// RTVIB's weight 211 lb and radius 26.83 ft (`tests/integration/damage_tip_loss.rs`, all 25 rows). With a
/// hinge offset e the moments of a uniform blade about the hinge would scale with
/// ((kR − e)/(R − e))² and ³ instead (for the UH-60A at 48 % loss, S_β 13 % and I_β 17 % lower
/// than RTVIB's); the rule follows RTVIB, and a case that knows better sets the moments.
///
/// Chord, twist rate (a rate, so the remaining span keeps its twist), root cut-out, hinge,
/// tip-loss factor (now of the new radius) and torsion data are unchanged.
pub fn tip_loss(blade: &Blade, fraction: f64) -> Blade {
    blade.with_tip_lost(fraction)
}

impl BladeOverrides {
    /// Sets the given properties on `blade`. Keys of errors are those of [`DamageSpec`].
    pub fn apply(&self, blade: &mut Blade) -> Result<(), KeyError> {
        let set = |target: &mut f64, value: Option<f64>| {
            if let Some(v) = value {
                *target = v;
            }
        };
        set(&mut blade.chord_m, self.chord_m);
        set(&mut blade.twist_rate_rad_per_m, self.twist_rate_rad_per_m);
        set(&mut blade.mass_kg, self.mass_kg);
        set(
            &mut blade.flap_first_moment_kg_m,
            self.flap_first_moment_kg_m,
        );
        set(&mut blade.flap_inertia_kg_m2, self.flap_inertia_kg_m2);
        set(&mut blade.pitch_offset_rad, self.pitch_offset_rad);
        if let Some(a) = &self.airfoil {
            blade.airfoil = a.clone();
        }
        for (key, value) in [
            ("lift_slope", self.lift_slope_per_rad),
            ("drag_coefficient", self.drag_coefficient),
        ] {
            let Some(value) = value else { continue };
            let Airfoil::Linear(linear) = &mut blade.airfoil else {
                return Err(KeyError::new(
                    key,
                    "the blade's airfoil is a table: give a whole `airfoil` instead",
                ));
            };
            if key == "lift_slope" {
                linear.lift_slope_per_rad = value;
            } else {
                linear.drag_d0 = value;
                linear.drag_d1_per_rad = 0.0;
                linear.drag_d2_per_rad2 = 0.0;
            }
        }
        let torsion_given = self.torsion_frequency_per_rev.is_some()
            || self.pitch_inertia_kg_m2.is_some()
            || self.moment_coefficients.is_some();
        if torsion_given {
            let mut t = match blade.torsion {
                Some(t) => t,
                None => {
                    let (Some(frequency_per_rev), Some(pitch_inertia_kg_m2)) =
                        (self.torsion_frequency_per_rev, self.pitch_inertia_kg_m2)
                    else {
                        return Err(KeyError::new(
                            if self.torsion_frequency_per_rev.is_none() {
                                "torsion_frequency"
                            } else {
                                "pitch_inertia"
                            },
                            "is missing: the blade is rigid in torsion, so torsion data \
                             (`torsion_frequency`, `pitch_inertia`, `pitching_moment`) need \
                             both `torsion_frequency` and `pitch_inertia`",
                        ));
                    };
                    BladeTorsion {
                        frequency_per_rev,
                        pitch_inertia_kg_m2,
                        moment_coefficients: [0.0; 3],
                        aerodynamic_centre_aft_m: 0.0,
                    }
                }
            };
            set(&mut t.frequency_per_rev, self.torsion_frequency_per_rev);
            set(&mut t.pitch_inertia_kg_m2, self.pitch_inertia_kg_m2);
            if let Some(c) = self.moment_coefficients {
                t.moment_coefficients = c;
            }
            blade.torsion = Some(t);
        }
        Ok(())
    }
}

impl BladeDamage {
    /// The damaged blade: the tip loss, then the overrides, checked. Keys are those of the
    /// [`DamageSpec`] that produced it.
    pub fn apply(&self, blade: &Blade) -> Result<Blade, KeyError> {
        let mut out = tip_loss(blade, self.tip_loss_fraction);
        self.overrides.apply(&mut out)?;
        out.validate().map_err(|e| {
            // A blade key that the damage changed is named as the damage key that changed it.
            let key = match e.key.split('.').next().unwrap_or("") {
                // The hinge and root cut-out stay where they were: only a tip loss moves the
                // tip in past them.
                "radius" | "root_cutout" | "hinge_offset" => "tip_loss".to_string(),
                "twist_rate" => "twist_rate".to_string(),
                "airfoil" => "airfoil".to_string(),
                k => k.to_string(),
            };
            KeyError::new(
                key,
                format!(
                    "the damaged blade is not valid: its {}: {}",
                    e.key, e.message
                ),
            )
        })?;
        Ok(out)
    }
}

/// The rotor data with every damage of `damage` aimed at `rotor` applied, in order.
pub fn damaged_rotor_data(
    data: &RotorData,
    rotor: &str,
    damage: &[BladeDamage],
) -> Result<RotorData, KeyError> {
    let mut out = data.clone();
    for d in damage.iter().filter(|d| d.rotor == rotor) {
        let count = out.blades.len();
        let blade = out.blades.get_mut(d.blade_index).ok_or_else(|| {
            KeyError::new(
                "blade",
                format!(
                    "is {}, but the rotor `{rotor}` has {count} blades",
                    d.blade_index + 1
                ),
            )
        })?;
        *blade = d.apply(blade)?;
    }
    Ok(out)
}

/// Applies `damage` to the rotors it names, in a model the caller owns.
pub fn apply_in_place(model: &mut Model, damage: &[BladeDamage]) -> Result<(), KeyError> {
    for rotor in model.rotors.iter_mut() {
        if !damage.iter().any(|d| d.rotor == rotor.name()) {
            continue;
        }
        let data = damaged_rotor_data(rotor.rotor().data(), rotor.name(), damage)?;
        *rotor = rotor.with_data(data)?;
    }
    Ok(())
}

/// A copy of `model` (possibly damaged already) with `damage` added: the executive's way of
/// damaging the aircraft during a run.
pub fn damaged_copy(model: &Model, damage: &[BladeDamage]) -> Result<Model, KeyError> {
    let mut copy = model.clone();
    apply_in_place(&mut copy, damage)?;
    Ok(copy)
}
