//! The handbook tandem (scenarios/aircraft/handbook-tandem.toml) linearized about its trim at
//! 207 ft/s, sea level, against the handbook's total longitudinal derivatives, their front,
//! rear and fuselage contributions and its characteristic roots (TR 67-63 §10.2.2.4 and
//! Table VII; §10.2.3.3).
//!
//! The model has the rear rotor's share of the front rotor's wake as a lag state
//! ([`helidyn::aircraft::interference`]); the handbook's set has none, and takes the lag as ẇ
//! derivatives, which [`HandbookLongitudinal::from_linearization_with_lags`] forms from it.
//! docs/validation.md ("Tandem") explains each difference; the two that move the roots are
//! the sign of the lag (the handbook's ∂α_R/∂ẇ is −0.0658 s, a transport delay gives
//! +0.0658 s) and M_w.

use crate::common::linearize::level_linearization;
use helidyn::linearize::{HandbookLongitudinal, derivatives_by_component};
use helidyn::units::{FT_M, KT_M_S, LBF_N};

/// The rear rotor's lagged share of the front rotor's wake (the aircraft file's first
/// `[[interference]]`), the linearization's state of it.
const LAG_STATE: &str = "rear.downwash_from_front_m_s";

/// x_F − x_R = 20 + 18.92 ft (TR 67-63 §10.2.1 Table I), the aircraft file's `lag_distance`.
const HUB_SPACING_FT: f64 = 38.92;

fn check(what: &str, ours: f64, reference: f64, tolerance: f64) -> bool {
    crate::common::validation::check(what, ours, reference, tolerance, "")
}

#[test]
fn the_lag_state_follows_the_front_wake_with_the_transport_time() {
    let (_, lin) = level_linearization("handbook-tandem.toml", 207.0 * FT_M / KT_M_S);
    // τ = (x_F − x_R)/V₀ = 38.92/207 = 0.1880 s (TR 67-63 §10.2.2.4's lag). The model carries
    // the wake at √(V² + v_i²) (module notes of helidyn::aircraft::interference), v_i ≈ 1.4 m/s
    // against V = 63 m/s: 0.03 % shorter; ±0.1 % holds that and nothing more.
    let tau_s = -1.0 / lin.system.a_entry(LAG_STATE, LAG_STATE).unwrap();
    let expected_s = HUB_SPACING_FT / 207.0;
    println!("lag time constant {tau_s:.5} s, (x_F - x_R)/V0 = {expected_s:.5} s");
    assert!(
        ((tau_s - expected_s) / expected_s).abs() < 1e-3,
        "τ = {tau_s} s, expected {expected_s} s"
    );
    // The lag state stands for the downwash K_FR λ_iF ΩR at the rear hub, which grows with the
    // front rotor's angle of attack: ∂ε_R/∂α = K_FR (1 − (∂λ/∂α_c)/μ) (TR 67-63 §10.2.2.4). Its
    // quasi-static gain ∂w_lag/∂w = −A_lw/A_ll is that angle per angle. Reference: uniform
    // momentum theory in fast flight, λ_i = C_T/(2μ) (Glauert 1926) with the classical thrust
    // slope ∂(C_T/σ)/∂λ = aB²/4 (Gessow & Myers 1952 ch. 8; a = 5.73, B = 0.97): the lift slope
    // x = ∂(C_T/σ)/∂α solves x = (aB²/4)(μ − σx/(2μ)), x = 0.330, and ∂ε_R/∂α = K σ x/(2μ²) =
    // 1.5 × 0.1 × 0.330/0.18 = 0.275. ±0.014 (5 %): λ_i = C_T/(2μ) drops λ² against μ²
    // (λ/μ = 0.2, 2 % in λ_i) and the hinge offset and root cut-out. The handbook's charts give
    // 0.35 (∂λ/∂α_c = 0.23 against the 0.245 above: 1 − (∂λ/∂α_c)/μ is a small difference,
    // 0.233 against 0.183), which docs/validation.md carries into the derivatives.
    let gain = -lin.system.a_entry(LAG_STATE, "w").unwrap()
        / lin.system.a_entry(LAG_STATE, LAG_STATE).unwrap();
    assert!(
        check("d(eps_R)/d(alpha), momentum theory", gain, 0.275, 0.014),
        "the front wake's gradient at the rear rotor"
    );
    println!("TR 67-63 §10.2.2.4 (charts): 0.35");
}

#[test]
fn handbook_tandem_longitudinal_derivatives_and_roots_against_table_vii() {
    let (model, lin) = level_linearization("handbook-tandem.toml", 207.0 * FT_M / KT_M_S);
    let h = HandbookLongitudinal::from_linearization_with_lags(&lin, &[LAG_STATE])
        .unwrap()
        .in_ft_lb_s();
    println!("helidyn against TR 67-63 §10.2.2.4 Table VII (lb, ft, s, rad)");
    let mut ok = true;
    // Tolerances. The rotor force derivatives follow each rotor's lift slope
    // ∂(C_L/σ)/∂α_c, 0.368 off the charts (TR 67-63 §10.2.2.1) and 0.33 in uniform momentum
    // theory with tip loss ((a/4)(μ − σx/(2μ)) solved for x, B² = 0.94): a 12 % spread,
    // hence ±15 % where one lift slope dominates.
    ok &= check("X_u (lb-s/ft)", h.x_u, -43.3, 0.15 * 43.3);
    // X_w = (L + ∂L/∂α (α − ε) − ∂D/∂α)/V₀ per rotor: the drag slope 0.020-0.026 (charts) is a
    // third of it; ±20 %.
    ok &= check("X_w (lb-s/ft)", h.x_w, 74.3, 0.20 * 74.3);
    // Z_u = 58.7 − 5.95 + 0.05: the rear rotor's own 48.4 less its interference 54 (the
    // charts' ∂λ_F/∂μ = −0.137 in ∂α_R/∂u); 25 % of that term, ±15 lb-s/ft.
    ok &= check("Z_u (lb-s/ft)", h.z_u, 52.8, 15.0);
    ok &= check("Z_w (lb-s/ft)", h.z_w, -919.0, 0.15 * 919.0);
    // M_u is −x_F Z_uF to 25 % (−1174 of −946): ±15 %.
    ok &= check("M_u (lb-s)", h.m_u, -946.0, 0.15 * 946.0);
    // M_w = 10 533 − 6 882 + 498 (front, rear, fuselage; §10.2.2.4): the 12 % lift-slope spread
    // of the front rotor's term alone is 1 260; ±1 300.
    ok &= check("M_w (lb-s)", h.m_w, 4150.0, 1300.0);
    // M_θ̇ is Σ −x Z_θ̇ and the hub moments, the lift slopes times x²: ±15 %.
    ok &= check(
        "M_q (ft-lb-s/rad)",
        h.m_theta_dot,
        -455_000.0,
        0.15 * 455_000.0,
    );
    // Z_θ̇ = (W/g)V₀ + Z_q, the first exact: ±3 % (Z_q is 10 700 − 10 700 in the handbook).
    ok &= check(
        "Z_thetadot (lb-s/rad)",
        h.z_theta_dot,
        183_000.0,
        0.03 * 183_000.0,
    );
    // Z_θ = −W sin θ₀: the trim attitude (helidyn 2.05°, the handbook's α = 1.71°, both within
    // the trim test's ±1°) sets it; ±1° of θ is ±497 lb/rad.
    ok &= check("Z_theta (lb/rad)", h.z_theta, -849.0, 497.0);
    // The lag (see the module notes): the handbook's M_ẇ = (X_ẇ)_R z_R − (Z_ẇ)_R x_R = +700
    // with its ∂α_R/∂ẇ = −0.0658 s; a transport delay reverses its sign (α_R = α − ε(t − τ)
    // lags ε behind α, so ∂α_R/∂α̇ = +τ ∂ε_R/∂α, as the downwash lag of a tail, Etkin 1972).
    // Against −700: ±35 %, the product of the lift-slope spread (12 %) and that of ∂ε_R/∂α
    // (0.275 against the charts' 0.35, 21 %, the other test), with the hub arm exact.
    ok &= check(
        "M_wdot (lb-s^2), lag sign reversed",
        h.m_w_dot,
        -700.0,
        0.35 * 700.0,
    );
    // Z_ẇ = −W/g − (Z_ẇ)_R: −885 − 35.9 with the reversed sign; the mass is exact, the lag
    // term as M_ẇ: ±0.35 × 35.9 = ±13.
    ok &= check(
        "Z_wdot (lb-s^2/ft), lag sign reversed",
        h.z_w_dot,
        -885.0 - 35.9,
        13.0,
    );

    // The component contributions (§10.2.2.4): each part's share, the interference on it
    // included, with the lag state folded in quasi-statically (x_lag = w_lag(w)).
    let shares = derivatives_by_component(&model, &lin).unwrap();
    // ∂x_lag/∂(variable) of the quasi-static lag, −A_l,var/A_ll.
    let lag_gain = |variable: &str| {
        -lin.system.a_entry(LAG_STATE, variable).unwrap()
            / lin.system.a_entry(LAG_STATE, LAG_STATE).unwrap()
    };
    let share = |part: &str, name: &str| {
        let d = &shares.parts.iter().find(|(n, _)| n == part).unwrap().1;
        let (letter, variable) = name.split_at(2);
        d.si(name).unwrap() + d.si(&format!("{letter}{LAG_STATE}")).unwrap() * lag_gain(variable)
    };
    // (part, derivative, reference in lb and ft, tolerance), each with its reason:
    // * Z_w by part −541, −355 (§10.2.2.4; the rear's −546 × 0.65 carries ∂α_R/∂α = 1 − ∂ε_R/∂α)
    //   and M_w of the rotors 10 533, −6 882 (the handbook's terms summed per rotor): ±15 %, as
    //   the totals.
    // * The fuselage's data are the handbook's (the aircraft file), so its shares are the
    //   handbook's chain, Z_w,FUS = Z_α,FUS ∂α_FUS/∂α/V₀ = −43.8 × ∂α_FUS/∂α and M_w,FUS =
    //   194 000 ∂α_FUS/∂α/207, with ∂α_FUS/∂α = 1 − Σ∂ε/∂α. The charts give 0.533; momentum
    //   theory 1 − 2 × 0.275/1.5 = 0.633 (the lag test's closed form, K_FFUS = K_RFUS = 1), the
    //   reference here: −27.7 and 593. ±15 %: the fuselage's L, D and α at this model's trim.
    // * X_u by part −14.0, −7.87, −21.4: ±15 % of the total each (the drag slopes).
    println!("TR 67-63 §10.2.2.4 (charts, ∂α_FUS/∂α = 0.533): fuselage Z_w −23.3, M_w 498");
    let by_part: [(&str, &str, f64, f64); 9] = [
        ("front", "Z_w", -541.0, 0.15 * 541.0),
        ("rear", "Z_w", -355.0, 0.15 * 355.0),
        ("front", "M_w", 10_533.0, 0.15 * 10_533.0),
        ("rear", "M_w", -6_882.0, 0.15 * 6_882.0),
        ("fuselage", "Z_w", -27.7, 0.15 * 27.7),
        ("fuselage", "M_w", 593.0, 0.15 * 593.0),
        ("front", "X_u", -14.0, 0.15 * 43.3),
        ("rear", "X_u", -7.87, 0.15 * 43.3),
        ("fuselage", "X_u", -21.4, 0.15 * 43.3),
    ];
    for (part, name, reference, tolerance) in by_part {
        // Forces per velocity lbf·s/ft, moments per velocity lbf·s (ft·lbf per ft/s).
        let to_ft_lb_s = if name.starts_with('M') {
            1.0 / LBF_N
        } else {
            FT_M / LBF_N
        };
        let ours = share(part, name) * to_ft_lb_s;
        ok &= check(&format!("{part} {name}"), ours, reference, tolerance);
    }
    assert!(ok, "derivatives outside the tolerances above");

    // The characteristic roots of the §8.2 determinant.
    let p = h.characteristic_polynomial().monic().unwrap();
    let roots = p.roots().unwrap();
    println!("helidyn F(λ) = {p}");
    println!("helidyn roots {roots:?}");
    println!(
        "TR 67-63 §10.2.3.3: +0.771, −3.683, −0.0640 ± 0.225i (Table VII exactly: +0.7700, −3.6979, −0.0639 ± 0.2246i)"
    );
    // The pitch divergence comes out of the model: exactly one positive real root (the
    // handbook's Descartes count, §10.2.3.2), a fast heave subsidence and a slow stable
    // oscillation, as printed.
    let real: Vec<f64> = roots
        .iter()
        .filter(|r| r.im.abs() < 1e-9)
        .map(|r| r.re)
        .collect();
    let pair: Vec<_> = roots.iter().filter(|r| r.im > 1e-9).collect();
    assert_eq!(real.len(), 2, "{roots:?}");
    assert_eq!(real.iter().filter(|r| **r > 0.0).count(), 1, "{roots:?}");
    assert_eq!(pair.len(), 1, "{roots:?}");
    let divergence = real.iter().cloned().fold(f64::MIN, f64::max);
    let subsidence = real.iter().cloned().fold(f64::MAX, f64::min);
    let oscillation = pair[0];
    // The oscillation's period 2π/ω against 27.9 s (§10.2.3.4): ±15 %, as the derivatives that
    // set it (M_u, Z_θ̇, X_θ); it stays convergent.
    ok &= check(
        "oscillation period (s)",
        std::f64::consts::TAU / oscillation.im,
        27.9,
        0.15 * 27.9,
    );
    assert!(oscillation.re < 0.0, "{roots:?}");
    // The subsidence is faster than 2 /s (the handbook's −3.68: T½ = 0.19 s).
    assert!(subsidence < -2.0, "{roots:?}");
    // The divergence: +0.44 /s here against +0.770. Not held to the printed value: with the
    // handbook's own Table VII it moves to +0.536 with this model's M_w alone and to +0.597 with
    // the lag's sign alone (docs/validation.md, "Tandem"), so no tolerance that is not fitted to
    // this model covers it; the test holds that the divergence is there.
    println!(
        "divergence {divergence:+.4} /s, time to double {:.2} s (TR 67-63 §10.2.3.4: 0.90 s)",
        0.693 / divergence
    );
    assert!(divergence > 0.0, "{roots:?}");
    assert!(ok, "roots outside the tolerances above");
}
