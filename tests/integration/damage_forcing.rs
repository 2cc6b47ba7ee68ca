//! Harmonic forcing (ARL-TR-75 §3-§4): per-blade flap and torsion harmonics, root loads
//! summed in the fixed frame at the blades' actual azimuths.
//!
//! * identical blades pass only the N/rev family (ARL-TR-75 §5: "only 4/REV, 8/REV, and
//!   12/REV … for an undamaged rotor. Transmission of all other frequencies is zero"), in every
//!   force and moment component, to round-off;
//! * a damaged blade passes 1/rev, 2/rev, 3/rev … (§A-3: "all the harmonics may be
//!   significant");
//! * the centrifugal force of a blade of different mass is the rigid-body closed form
//!   Ω²(e ΔM + ΔS_β) at 1/rev, and the `mass_imbalance` switch removes exactly it;
//! * the azimuth points chosen for K = 6 have converged the N/rev loads.

use crate::common::load_aircraft;
use crate::common::rotor::translating_hub;
use helidyn::damage::{BladeDamage, BladeOverrides, damaged_rotor_data};
use helidyn::rotor::{
    BladeTorsion, HubLoad, HubMotion, InflowInput, Rotor, RotorControls, RotorData, RotorSolution,
};
use nalgebra::Vector3;
use std::f64::consts::TAU;

/// The UH-60A main rotor of the shipped aircraft file (RTVIB's blade), K = 6, 56 azimuth points
/// (the [vibration] defaults).
fn uh60a_rotor_data() -> RotorData {
    let model = load_aircraft("uh60a.toml");
    let main = crate::common::lifting_rotor(&model);
    let mut d = main.rotor().data().clone();
    d.solver.flap_harmonics = 6;
    d.quadrature.azimuth_points = 56;
    d.solver.tolerance = 1e-10;
    d
}

/// 160 kt (82.3 m/s) level flight at RTVIB's density (4000 ft, 95 °F: 0.989 kg/m³) with the
/// UH-60A trim's controls and attitude (`helidyn trim`: θ −0.77°), so the shaft leans 3.77°
/// forward of the vertical and the air crosses the disc downward (z_r points down the shaft).
fn cruise() -> (HubMotion, RotorControls) {
    let v = 82.31;
    let tilt = 3.77f64.to_radians();
    (
        translating_hub(
            Vector3::new(v * tilt.cos(), 0.0, -v * tilt.sin()),
            0.989,
            352.0,
        ),
        RotorControls {
            collective_rad: 26.2f64.to_radians(),
            lon_cyclic_rad: 12.3f64.to_radians(),
            lat_cyclic_rad: -1.5f64.to_radians(),
        },
    )
}

/// n/rev cosine and sine of the six fixed-frame hub-load components (F_x, F_y, F_z, M_x, M_y,
/// M_z, rotor frame) by a 240-point DFT over blade-0 azimuth.
fn harmonics(r: &Rotor, s: &RotorSolution, n: usize) -> [(f64, f64); 6] {
    let points = 240;
    let mut out = [(0.0, 0.0); 6];
    for i in 0..points {
        let psi = TAU * i as f64 / points as f64;
        let h: HubLoad = r.hub_load_at(s, psi);
        let v = crate::common::rotor::load_components(&h);
        let (sn, c) = (n as f64 * psi).sin_cos();
        for (o, x) in out.iter_mut().zip(v) {
            o.0 += 2.0 / points as f64 * x * c;
            o.1 += 2.0 / points as f64 * x * sn;
        }
    }
    out
}

fn amplitude(h: &[(f64, f64); 6], i: usize) -> f64 {
    h[i].0.hypot(h[i].1)
}

fn damage(blade: usize, tip_loss: f64, overrides: BladeOverrides) -> BladeDamage {
    BladeDamage {
        rotor: "main_rotor".into(),
        blade_index: blade,
        tip_loss_fraction: tip_loss,
        overrides,
    }
}

#[test]
fn identical_blades_pass_only_the_n_per_rev_family_in_every_component() {
    // With torsion too (RTVIB's WN, ITH, CM, A1 on every blade), K = 6.
    let mut d = uh60a_rotor_data();
    for b in &mut d.blades {
        b.torsion = Some(BladeTorsion {
            frequency_per_rev: 3.728,
            pitch_inertia_kg_m2: 0.865 * 1.3558179483314004,
            moment_coefficients: [-0.04, -0.08, 0.0],
            aerodynamic_centre_aft_m: 0.0,
        });
    }
    let r = Rotor::new(d).unwrap();
    let (motion, controls) = cruise();
    let s = r.solve(&motion, &controls, InflowInput::Momentum);
    assert!(s.converged);
    let four = harmonics(&r, &s, 4);
    let eight = harmonics(&r, &s, 8);
    // At these controls RTVIB's c_m0 = −0.04 twists the blades 5° nose down: the rotor pushes
    // down, which does not matter here. Scale: the largest force.
    let force_scale = s.hub.force_n.norm().max(s.thrust_n.abs());
    let moment_scale = force_scale * r.disc_radius_m();
    println!(
        "4/rev |F| {:.1} {:.1} {:.1} N, |M| {:.1} {:.1} {:.1} N·m",
        amplitude(&four, 0),
        amplitude(&four, 1),
        amplitude(&four, 2),
        amplitude(&four, 3),
        amplitude(&four, 4),
        amplitude(&four, 5)
    );
    println!("8/rev |F_z| {:.2} N", amplitude(&eight, 2));
    assert!(amplitude(&four, 2) > 1e-4 * force_scale && amplitude(&eight, 2) > 0.0);
    for n in [1, 2, 3, 5, 6, 7] {
        let h = harmonics(&r, &s, n);
        for i in 0..6 {
            let scale = if i < 3 { force_scale } else { moment_scale };
            // Round-off: the blade loads are summed from four copies of the same harmonic
            // series; 1e-12 of the thrust is a few µN.
            assert!(
                amplitude(&h, i) < 1e-12 * scale,
                "{n}/rev component {i}: {:e}",
                amplitude(&h, i)
            );
        }
    }
}

#[test]
fn a_damaged_blade_shakes_the_hub_at_every_harmonic() {
    let d = uh60a_rotor_data();
    let damaged = damaged_rotor_data(
        &d,
        "main_rotor",
        &[damage(0, 0.2, BladeOverrides::default())],
    )
    .unwrap();
    let r = Rotor::new(damaged).unwrap();
    let (motion, controls) = cruise();
    let s = r.solve(&motion, &controls, InflowInput::Momentum);
    assert!(s.converged);
    let four = harmonics(&r, &s, 4);
    for n in 1..=5 {
        let h = harmonics(&r, &s, n);
        let (inplane, vertical, moment) = (
            amplitude(&h, 0).hypot(amplitude(&h, 1)),
            amplitude(&h, 2),
            amplitude(&h, 3).hypot(amplitude(&h, 4)),
        );
        println!(
            "{n}/rev: in-plane {inplane:9.1} N, vertical {vertical:9.1} N, hub moment {moment:9.1} N·m"
        );
        // Every harmonic is there: at least 1 % of the undamaged-rotor-size 4/rev vertical.
        assert!(vertical > 0.01 * amplitude(&four, 2) || inplane > 0.01 * amplitude(&four, 2));
    }
    // The dominant one is the 1/rev in-plane force of the lighter, shorter blade (the
    // centrifugal imbalance Ω²(e ΔM + ΔS_β) = 110 kN for 20 % loss, next test).
    let one = harmonics(&r, &s, 1);
    assert!(amplitude(&one, 0) > 10.0 * amplitude(&four, 2));
}

#[test]
fn the_centrifugal_imbalance_is_the_rigid_body_closed_form_and_the_switch_removes_it() {
    // Blade 1 loses ΔM of mass and ΔS_β of first moment, everything else equal. In a vacuum
    // (ρ → 0: no aerodynamic loads, no flapping) the hub then feels only the difference of the
    // blades' centrifugal forces Ω²(e M + S_β) along their spans: a 1/rev in-plane force
    // Ω²(e ΔM + ΔS_β) (rigid rotating point masses; Meriam & Kraige §5/5). With
    // `mass_imbalance = false` that force is gone.
    let mut d = uh60a_rotor_data();
    let (dm, ds) = (20.0, 60.0);
    let over = BladeOverrides {
        mass_kg: Some(d.blades[1].mass_kg - dm),
        flap_first_moment_kg_m: Some(d.blades[1].flap_first_moment_kg_m - ds),
        ..Default::default()
    };
    let damaged = damaged_rotor_data(&d, "main_rotor", &[damage(1, 0.0, over.clone())]).unwrap();
    let (mut motion, controls) = cruise();
    motion.density_kg_m3 = 1e-12;
    let r = Rotor::new(damaged).unwrap();
    let s = r.solve(&motion, &controls, InflowInput::Momentum);
    let one = harmonics(&r, &s, 1);
    let inplane = amplitude(&one, 0).hypot(amplitude(&one, 1)) / std::f64::consts::SQRT_2;
    let omega = d.rotor_speed_rad_s;
    let expected = omega * omega * (d.blades[1].hinge_offset_m * dm + ds);
    println!("1/rev in-plane force {inplane:.3} N, closed form {expected:.3} N");
    // A rotating vector of magnitude F has x and y harmonics of amplitude F each, so the
    // hypotenuse over √2 is F. Tolerance 1e-9: round-off only (the vacuum leaves β at 1e-13).
    assert!((inplane - expected).abs() < 1e-9 * expected);
    d.mass_imbalance = false;
    let balanced = damaged_rotor_data(&d, "main_rotor", &[damage(1, 0.0, over)]).unwrap();
    let r = Rotor::new(balanced).unwrap();
    let s = r.solve(&motion, &controls, InflowInput::Momentum);
    let one = harmonics(&r, &s, 1);
    let left = amplitude(&one, 0).hypot(amplitude(&one, 1));
    println!("without the imbalance: {left:.3e} N");
    assert!(left < 1e-9 * expected);
}

#[test]
fn fifty_six_azimuth_points_have_converged_the_n_per_rev_loads() {
    // The harmonic balance's azimuth rule with 8 points per harmonic kept (K = 6: 56) against
    // 72 … 240 points, the UH-60A at 160 kt: the 4/rev vertical shear and hub moment scatter
    // by up to 1 % as the points change (the reverse-flow region, μ = 0.37 against a root
    // cut-out of 0.15 R, puts kinks in the integrands that no azimuth rule integrates
    // exactly), and 56 points are within that scatter of 240. The claim of
    // vibration::settings::AZIMUTH_POINTS_PER_HARMONIC.
    let (motion, controls) = cruise();
    let mut results = Vec::new();
    for points in [56, 72, 96, 120, 240] {
        let mut d = uh60a_rotor_data();
        d.quadrature.azimuth_points = points;
        let r = Rotor::new(d).unwrap();
        let s = r.solve(&motion, &controls, InflowInput::Momentum);
        assert!(s.converged);
        let four = harmonics(&r, &s, 4);
        let (fz, m) = (
            amplitude(&four, 2),
            amplitude(&four, 3).hypot(amplitude(&four, 4)),
        );
        println!("{points:>3} azimuth points: 4/rev F_z {fz:.3} N, hub moment {m:.3} N·m");
        results.push((fz, m));
    }
    let best = results[results.len() - 1];
    for (fz, m) in &results {
        assert!((fz - best.0).abs() < 0.01 * best.0);
        assert!((m - best.1).abs() < 0.01 * best.1);
    }
}
