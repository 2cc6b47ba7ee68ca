//! Dynamic flapping (each blade's flap integrated in time, `flapping = "dynamic"`) against the
//! classical closed forms of the hovering rotor: the blade's flap frequency
//! ν_β² = 1 + e S_β/I_β + K_β/(I_β Ω²) and damping ratio γ/16 (Johnson 1980 §9.2 and ch. 5;
//! Padfield 2007 §3.2.1: the hinged blade in hover, uniform inflow, constant lift slope, no
//! tip loss, β̈ + (γ/8)Ω β̇ + ν_β²Ω² β = forcing), the tip-path plane's time constant
//! 16/(γΩ) after a cyclic step (Padfield 2007 §3.2.1, the first-order TPP lag; Johnson §9.2,
//! both multiblade flap modes decay at γΩ/16), and, with identical blades in forward flight,
//! hub loads at multiples of N/rev only (Johnson 1980 §8.1, the filtering of the rotating
//! loads through the hub).
//!
//! The rotor is evaluated through its public interface ([`Rotor::evaluate_blade_states`])
//! with the hub held still, and integrated here by a plain RK4 at 0.5° of azimuth a step, an
//! independent integrator at four times the executive's resolution. The frequency and decay
//! rate are read off the response by Prony's method: samples of a linear second-order
//! response obey x_{k+2} = a₁x_{k+1} + a₀x_k (+ c) exactly, and the roots of z² − a₁z − a₀
//! are e^{sΔ} with s the response's eigenvalues.

use crate::common::rotor::{HeldHub, load_components};
use helidyn::rotor::{
    Airfoil, Blade, HubMotion, InflowDistribution, InflowInput, LinearAirfoil, Orientation, Rotor,
    RotorControls, RotorData, SectionModel,
};
use nalgebra::{Complex, DMatrix, DVector, Vector3};
use std::f64::consts::{PI, TAU};

const RHO: f64 = 1.225;
const RADIUS: f64 = 8.0;
const CHORD: f64 = 0.5;
const OMEGA: f64 = 30.0;
const A: f64 = 5.73;
const BLADES: usize = 4;
const THETA0: f64 = 0.15;
const LAMBDA_I: f64 = 0.05;
/// Integration step of these tests, rad of azimuth.
const STEP_RAD: f64 = 0.5 * PI / 180.0;

/// A rotor of identical blades with Lock number `gamma` (I_β = ρacR⁴/γ), hinge offset
/// `e_over_r`, spring `spring` (N·m/rad), the small-angle section model and a drag-free linear
/// airfoil over the whole span outboard of the hinge (no tip loss): the closed forms'
/// assumptions.
fn rotor(gamma: f64, e_over_r: f64, spring: f64) -> Rotor {
    let inertia = RHO * A * CHORD * RADIUS.powi(4) / gamma;
    let e = e_over_r * RADIUS;
    let span = RADIUS - e;
    let mass = 3.0 * inertia / (span * span);
    let blade = Blade::uniform(
        RADIUS,
        CHORD,
        Airfoil::Linear(LinearAirfoil::new(A, 0.0)),
        mass,
    )
    .with_hinge_offset(e)
    .with_root_cutout(e)
    .with_flap_inertia(inertia)
    .with_flap_first_moment(0.5 * mass * span)
    .with_flap_spring(spring)
    .with_tip_loss_factor(1.0);
    let mut data =
        RotorData::identical_blades(BLADES, blade, OMEGA, Orientation::shaft_forward(0.0));
    data.section_model = SectionModel::SmallAngle;
    data.quadrature.tip_points = 0;
    Rotor::new(data).expect("valid rotor")
}

fn hover() -> HubMotion {
    HubMotion {
        velocity_m_s: Vector3::zeros(),
        omega_rad_s: Vector3::zeros(),
        density_kg_m3: RHO,
        speed_of_sound_m_s: 340.0,
        hub_height_m: None,
    }
}

fn prescribed() -> InflowInput {
    InflowInput::Prescribed(InflowDistribution {
        lambda0: LAMBDA_I,
        ..Default::default()
    })
}

/// The rotor on a held hub, integrated at [`STEP_RAD`].
fn held(
    rotor: &Rotor,
    motion: HubMotion,
    controls: RotorControls,
    inflow: InflowInput,
) -> HeldHub<'_> {
    HeldHub {
        rotor,
        motion,
        controls,
        inflow,
        step_rad: STEP_RAD,
    }
}

/// The blade states on the periodic orbit of the harmonic-balance solution.
fn on_orbit(rotor: &Rotor, controls: &RotorControls, inflow: InflowInput, psi: f64) -> Vec<f64> {
    let s = rotor.solve(&hover(), controls, inflow);
    assert!(s.converged);
    let mut x = vec![0.0; rotor.blade_state_count()];
    rotor.blade_states_on_orbit(&s, psi, &mut x);
    x
}

/// Prony's method of order 2 with a constant on real samples `x` at spacing `dt`: the two
/// continuous eigenvalues s (e^{sΔ} the roots).
fn prony_real(x: &[f64], dt: f64) -> [Complex<f64>; 2] {
    let m = x.len() - 2;
    let a = DMatrix::from_fn(m, 3, |k, j| match j {
        0 => x[k + 1],
        1 => x[k],
        _ => 1.0,
    });
    let b = DVector::from_fn(m, |k, _| x[k + 2]);
    let c = a.svd(true, true).solve(&b, 1e-14).unwrap();
    roots(Complex::new(c[0], 0.0), Complex::new(c[1], 0.0), dt)
}

/// Prony's method of order 2 on complex samples (no constant: the samples are deviations).
fn prony_complex(z: &[Complex<f64>], dt: f64) -> [Complex<f64>; 2] {
    // z_{k+2} = a₁ z_{k+1} + a₀ z_k as a real least-squares problem in (Re a₁, Im a₁, Re a₀,
    // Im a₀): two rows per sample.
    let m = z.len() - 2;
    let mut a = DMatrix::zeros(2 * m, 4);
    let mut b = DVector::zeros(2 * m);
    for k in 0..m {
        let (p, q) = (z[k + 1], z[k]);
        a[(2 * k, 0)] = p.re;
        a[(2 * k, 1)] = -p.im;
        a[(2 * k, 2)] = q.re;
        a[(2 * k, 3)] = -q.im;
        a[(2 * k + 1, 0)] = p.im;
        a[(2 * k + 1, 1)] = p.re;
        a[(2 * k + 1, 2)] = q.im;
        a[(2 * k + 1, 3)] = q.re;
        b[2 * k] = z[k + 2].re;
        b[2 * k + 1] = z[k + 2].im;
    }
    let c = a.svd(true, true).solve(&b, 1e-14).unwrap();
    roots(Complex::new(c[0], c[1]), Complex::new(c[2], c[3]), dt)
}

/// The continuous eigenvalues ln(z)/Δ of the roots z of z² − a₁z − a₀.
fn roots(a1: Complex<f64>, a0: Complex<f64>, dt: f64) -> [Complex<f64>; 2] {
    let disc = (a1 * a1 + a0 * 4.0).sqrt();
    [(a1 + disc) / 2.0, (a1 - disc) / 2.0].map(|z| z.ln() / dt)
}

/// The free response of blade 0, displaced by 0.05 rad from its hover orbit, over two
/// revolutions: the eigenvalues of its flap mode.
fn free_response(rotor: &Rotor) -> [Complex<f64>; 2] {
    let controls = RotorControls {
        collective_rad: THETA0,
        ..Default::default()
    };
    let mut x = on_orbit(rotor, &controls, prescribed(), 0.0);
    x[0] += 0.05;
    let mut samples = vec![x[0]];
    let mut psi = 0.0;
    held(rotor, hover(), controls, prescribed())
        .integrate(&mut x, &mut psi, 1440, |_, x| samples.push(x[0]));
    prony_real(&samples, STEP_RAD / OMEGA)
}

#[test]
fn hover_flap_mode_of_a_centre_hinged_blade_has_unit_frequency_and_damping_ratio_gamma_over_16() {
    for gamma in [4.0, 8.0, 12.0] {
        let s = free_response(&rotor(gamma, 0.0, 0.0));
        let omega_n = s[0].norm();
        let zeta = -s[0].re / omega_n;
        println!(
            "γ = {gamma}: s = {:?}, ν = {}, ζ = {zeta}",
            s,
            omega_n / OMEGA
        );
        // Closed form: ν_β = 1, ζ = γ/16 (the aerodynamic damping γΩ/8 of β̇ with the whole
        // span lifting, which the Gauss rule integrates exactly). The response is that of a
        // linear system sampled from an RK4 solution at 0.5°: the eigenvalue error of RK4 is
        // (|s|h)⁵/120 relative ≈ 6e-11; the bound 1e-6 leaves room for the least-squares fit.
        assert!(
            (omega_n / OMEGA - 1.0).abs() < 1e-6,
            "γ = {gamma}: ν = {}",
            omega_n / OMEGA
        );
        assert!(
            (zeta - gamma / 16.0).abs() < 1e-6 * gamma,
            "γ = {gamma}: ζ = {zeta}, closed form {}",
            gamma / 16.0
        );
        assert!((s[0].im.abs() - s[1].im.abs()).abs() < 1e-9 * OMEGA);
    }
}

#[test]
fn hover_flap_frequency_with_hinge_offset_and_spring_matches_the_closed_form() {
    let gamma = 6.0;
    // A soft-in-plane hingeless-like blade (BO-105's ν_β ≈ 1.12, Padfield 2007 Table 4.1) made
    // of an offset and a spring, and each alone.
    for (e_over_r, spring) in [(0.05, 0.0), (0.0, 40_000.0), (0.1, 60_000.0)] {
        let r = rotor(gamma, e_over_r, spring);
        let b = &r.data().blades[0];
        let nu_sq = 1.0
            + b.hinge_offset_m * b.flap_first_moment_kg_m / b.flap_inertia_kg_m2
            + spring / (b.flap_inertia_kg_m2 * OMEGA * OMEGA);
        let s = free_response(&r);
        let nu = s[0].norm() / OMEGA;
        println!(
            "e/R = {e_over_r}, K = {spring}: ν = {nu}, closed form {}",
            nu_sq.sqrt()
        );
        // In hover the small-angle aerodynamic moment has no stiffness in β, so the undamped
        // frequency |s| is the structural-centrifugal one exactly; the tolerance as above.
        assert!(
            (nu - nu_sq.sqrt()).abs() < 1e-6,
            "e/R = {e_over_r}, K = {spring}: ν = {nu}, closed form {}",
            nu_sq.sqrt()
        );
    }
}

#[test]
fn tip_path_plane_follows_a_cyclic_step_with_time_constant_16_over_gamma_omega() {
    for gamma in [6.0, 8.0] {
        let r = rotor(gamma, 0.0, 0.0);
        let before = RotorControls {
            collective_rad: THETA0,
            ..Default::default()
        };
        let after = RotorControls {
            lon_cyclic_rad: 0.02,
            lat_cyclic_rad: -0.01,
            ..before
        };
        let mut x = on_orbit(&r, &before, prescribed(), 0.0);
        let target = r.solve(&hover(), &after, prescribed());
        let target_flap = r.blade_flap(&target, 0).unwrap();
        let (a1_end, b1_end) = (target_flap.a1_rad(), target_flap.b1_rad());
        let hub = held(&r, hover(), after, prescribed());
        let tilt = |psi: f64, x: &[f64]| -> Complex<f64> {
            let f = r.blade_flap(&hub.at(psi, x), 0).unwrap();
            Complex::new(f.a1_rad() - a1_end, f.b1_rad() - b1_end)
        };
        let mut samples = vec![tilt(0.0, &x)];
        let mut psi = 0.0;
        hub.integrate(&mut x, &mut psi, 1440, |psi, x| samples.push(tilt(psi, x)));
        let s = prony_complex(&samples, STEP_RAD / OMEGA);
        let tau_s = 16.0 / (gamma * OMEGA);
        println!("γ = {gamma}: s = {s:?}, τ = 16/(γΩ) = {tau_s} s");
        // Both multiblade modes (regressing, advancing) decay at γΩ/16: the TPP's time
        // constant. Tolerance as in the free-response tests.
        for root in s {
            assert!(
                (-1.0 / root.re / tau_s - 1.0).abs() < 1e-6,
                "γ = {gamma}: time constant {} s, closed form {tau_s} s",
                -1.0 / root.re
            );
        }
        // And the first sample moved by the whole step (no part of it is instantaneous).
        assert!(samples[0].norm() > 0.01);
    }
}

/// Hub load harmonic n (fixed frame, per rev) of `loads` sampled over whole revolutions at
/// [`STEP_RAD`]: the amplitude of each force and moment component.
fn harmonic(loads: &[[f64; 6]], n: usize) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (c, o) in out.iter_mut().enumerate() {
        let (mut re, mut im) = (0.0, 0.0);
        for (k, l) in loads.iter().enumerate() {
            let phase = n as f64 * k as f64 * STEP_RAD;
            re += l[c] * phase.cos();
            im += l[c] * phase.sin();
        }
        *o = 2.0 * (re * re + im * im).sqrt() / loads.len() as f64;
    }
    out
}

#[test]
fn identical_blades_in_forward_flight_pass_only_n_per_rev_hub_loads() {
    let aircraft = crate::common::load_aircraft("uh60a.toml");
    let rotor = crate::common::lifting_rotor(&aircraft).rotor();
    let n_blades = rotor.data().blade_count;
    let motion = HubMotion {
        velocity_m_s: Vector3::new(60.0, 0.0, 2.0),
        ..hover()
    };
    let controls = RotorControls {
        collective_rad: 0.35,
        lon_cyclic_rad: 0.08,
        lat_cyclic_rad: -0.02,
    };
    let inflow = InflowInput::Momentum;
    let s = rotor.solve(&motion, &controls, inflow);
    let mut x = vec![0.0; rotor.blade_state_count()];
    rotor.blade_states_on_orbit(&s, 0.0, &mut x);
    let mut psi = 0.0;
    let per_rev = (TAU / STEP_RAD).round() as usize;
    // Four revolutions for the start's truncation transient to decay, then two sampled.
    let hub = held(rotor, motion, controls, inflow);
    hub.integrate(&mut x, &mut psi, 4 * per_rev, |_, _| {});
    let mut loads = Vec::new();
    hub.integrate(&mut x, &mut psi, 2 * per_rev, |psi, x| {
        loads.push(load_components(&hub.at(psi, x).hub))
    });
    // The samples are ψ = step … 2 revs; harmonic() takes the phase from k, one step off,
    // which changes phases only.
    let n_rev = harmonic(&loads, n_blades);
    let mean_thrust = loads.iter().map(|l| -l[2]).sum::<f64>() / loads.len() as f64;
    println!("mean thrust {mean_thrust} N, {n_blades}/rev amplitudes {n_rev:?}");
    assert!(
        n_rev[2] > 1e-4 * mean_thrust,
        "the rotor has N/rev vertical vibration"
    );
    for h in (1..=3 * n_blades).filter(|h| h % n_blades != 0) {
        let a = harmonic(&loads, h);
        println!("{h}/rev: {a:?}");
        // Every non-N/rev family is what is left of the start's transient and the RK4 error;
        // bound: 1e-6 of the mean thrust (forces, N) and of the mean thrust × R (moments);
        // measured at most 5.5e-8 (2/rev moment), against 4/rev amplitudes of 1e-3 … 7e-3.
        for (c, v) in a.iter().enumerate() {
            let scale = if c < 3 {
                mean_thrust
            } else {
                mean_thrust * rotor.disc_radius_m()
            };
            assert!(v.abs() < 1e-6 * scale.abs(), "{h}/rev component {c}: {v}");
        }
    }
}
