//! The tandem's hub loads, rotor by rotor: with identical blades an N-bladed rotor passes to
//! the fixed frame only the harmonics pN/rev of its blade loads (the blades' loads are the same
//! function of azimuth shifted by 2π/N, so their sum has period 2π/N: the rotor as a filter of
//! its blades' loads, Johnson 1980), here 3/rev and 6/rev of the eight reported, at
//! each hub of the three-bladed handbook tandem (scenarios/aircraft/handbook-tandem.toml). A
//! damaged blade breaks the symmetry: its rotor's hub then carries 1/rev, the other's does not.

use crate::common::load_aircraft;
use helidyn::aircraft::Model;
use helidyn::component::ComponentInput;
use helidyn::damage::{BladeDamage, BladeOverrides, damaged_copy};
use helidyn::trim::{TrimCondition, trim};
use helidyn::units::FT_M;
use std::f64::consts::TAU;

/// Azimuth samples per revolution of the discrete Fourier transform: harmonics up to 8 are
/// aliased only by 120 ± n, far above anything the two-harmonic flapping puts into the loads.
const SAMPLES: usize = 120;

/// |n/rev| of each rotor's hub force and moment (rotor frame), n = 1 … 8, over its mean
/// thrust and mean torque: one array per rotor in model order.
fn hub_harmonics(model: &Model, input: &ComponentInput) -> Vec<[f64; 8]> {
    let mut solutions = Vec::new();
    model.solve_rotors(input, &mut solutions);
    model
        .rotors
        .iter()
        .zip(&solutions)
        .map(|(r, s)| {
            let loads: Vec<_> = (0..SAMPLES)
                .map(|k| r.rotor().hub_load_at(s, TAU * k as f64 / SAMPLES as f64))
                .collect();
            std::array::from_fn(|i| {
                let n = (i + 1) as f64;
                let mut amplitude = 0.0_f64;
                for c in 0..6 {
                    let (mut a, mut b) = (0.0, 0.0);
                    for (k, l) in loads.iter().enumerate() {
                        let psi = n * TAU * k as f64 / SAMPLES as f64;
                        let v = if c < 3 {
                            l.force_n[c]
                        } else {
                            l.moment_nm[c - 3]
                        };
                        a += v * psi.cos();
                        b += v * psi.sin();
                    }
                    let scale = if c < 3 { s.thrust_n } else { s.torque_nm };
                    amplitude = amplitude.max(2.0 * a.hypot(b) / SAMPLES as f64 / scale.abs());
                }
                amplitude
            })
        })
        .collect()
}

#[test]
fn each_hub_passes_only_3_and_6_per_rev_and_a_damaged_front_blade_adds_1_per_rev() {
    let model = load_aircraft("handbook-tandem.toml");
    let point = trim(
        &model,
        &TrimCondition::level(207.0 * FT_M, 0.0),
        helidyn::dynamics::STANDARD_GRAVITY_M_S2,
    )
    .unwrap();
    let input = ComponentInput::still_air(
        &point.state,
        &point.controls,
        &point.air,
        &point.component_states,
    );
    let intact = hub_harmonics(&model, &input);
    for (r, h) in model.rotors.iter().zip(&intact) {
        println!("{} intact: {h:?}", r.name());
        for (i, a) in h.iter().enumerate() {
            let n = i + 1;
            if n % 3 == 0 {
                // 3/rev and 6/rev are there: the blades' 1/rev-2/rev and 4/rev-5/rev flapping
                // loads at μ = 0.3 (a few percent of the thrust).
                assert!(*a > 1e-4, "{}: {n}/rev is missing ({a:e})", r.name());
            } else {
                // Round-off of the DFT of loads of order 10⁵ N.
                assert!(*a < 1e-9, "{}: {n}/rev passes ({a:e})", r.name());
            }
        }
    }
    // Blade 1 of the front rotor loses 10 % of its span (a tip loss as RTVIB's, ARL-TR-75).
    let damaged = damaged_copy(
        &model,
        &[BladeDamage {
            rotor: "front".into(),
            blade_index: 0,
            tip_loss_fraction: 0.1,
            overrides: BladeOverrides::default(),
        }],
    )
    .unwrap();
    let hit = hub_harmonics(&damaged, &input);
    println!("front damaged: {:?}", hit[0]);
    println!("rear:          {:?}", hit[1]);
    // 10 % of one blade's span is about a quarter of its lift (the outer span carries most of
    // it): the unbalanced 1/rev is of order a tenth of the mean thrust; 1 % is a safe floor.
    assert!(
        hit[0][0] > 0.01,
        "the damaged front rotor has no 1/rev: {:e}",
        hit[0][0]
    );
    // The rear rotor is in the front rotor's wake only through its revolution mean (momentum
    // inflow): it stays a balanced rotor.
    for (i, a) in hit[1].iter().enumerate() {
        if (i + 1) % 3 != 0 {
            assert!(*a < 1e-9, "the rear rotor passes {}/rev ({a:e})", i + 1);
        }
    }
}
