//! The handbook's sample tandem (scenarios/aircraft/handbook-tandem.toml) trimmed at its
//! worked condition, V₀ = 207 ft/s at sea level (μ = 0.3), against the handbook's final trim
//! (TR 67-63 §10.2.1 Table VI; its roll attitude from step (q)).
//!
//! # Planes
//!
//! As for the single-rotor sample (validation_handbook_trim.rs), the handbook refers a₁, b₁,
//! α_c and λ to each rotor's axis of no feathering (NFA) (TR 67-63 List of Symbols): with the
//! preset B₁ (3° front, 5° rear, Table I) a₁,NFA = a₁,shaft + B₁ and λ_NFA = (V sin α_c,NFA −
//! v_i)/ΩR with α_c,NFA = α_c,shaft − B₁. The trim report gives the NFA flapping
//! (`a1_nfa_deg`, `b1_nfa_deg`) per rotor.
//!
//! # Tolerances
//!
//! The handbook read its rotor quantities off Tanner's charts (NASA CR-114; TR 67-63 §5.3) for a
//! NACA 0012 section with stall and compressibility at an advancing-tip Mach number of 0.8,
//! iterated the trim by hand through Tables II-V and read the final point off its Fig. 5
//! curves (illegible; a linear fit of its own Table V gives a different C_M,FUS, see
//! docs/validation.md). This model has a linear section (a = 5.73 /rad), tip loss B = 0.97,
//! uniform momentum inflow per rotor, an assumed root cut-out and blade mass. The aim is the
//! brief's: angles within 1°, forces within 10 %; each tolerance is next to its quantity with
//! the reason for its size.

use crate::common::load_aircraft;
use crate::common::validation::{Telemetry, check, trim_level};
use helidyn::dynamics::STANDARD_GRAVITY_M_S2;
use helidyn::trim::TrimReport;
use helidyn::units::{FT_M, LBF_N};

#[test]
fn handbook_tandem_trim_at_207_ft_s_against_table_vi() {
    let model = load_aircraft("handbook-tandem.toml");
    let speed = 207.0 * FT_M; // TR 67-63 §10.2, p. 10.2-2
    let p = trim_level(&model, speed, 0.0);
    let t = Telemetry::at(&model, &p);
    let report = TrimReport::new(&model, &p, STANDARD_GRAVITY_M_S2);
    println!("{report}");
    let front = &report.rotors["front"];
    let rear = &report.rotors["rear"];
    let tip_speed = 690.0 * FT_M; // (ΩR)_F = (ΩR)_R, TR 67-63 §10.2, p. 10.2-2
    let lambda_nfa = |rotor: &str, preset_b1_deg: f64| {
        let alpha_c = t.get(rotor, "disc_angle_of_attack_deg") - preset_b1_deg;
        let v_i = t.get(rotor, "induced_velocity_m_s");
        (speed * alpha_c.to_radians().sin() - v_i) / tip_speed
    };
    let alpha = p.alpha_rad.to_degrees();
    let alpha_fus = t.get("fuselage", "alpha_rad").to_degrees();

    let mut ok = true;
    // α_FUS (Table VI: −0.85°), the fuselage's own angle of attack, α − ε_FUS. ±1°, the angle
    // aim: it is the end of the handbook's graphical iteration (the Fig. 5 intersection),
    // which its own Table V does not reproduce by interpolation to better than about 0.1 in
    // C_M,FUS, i.e. 0.2/0.614 rad of α_FUS.
    ok &= check("fuselage alpha_FUS (deg)", alpha_fus, -0.85, 1.0, "deg");
    // α = α_FUS + ε_FUS (Table VI: 1.71°) and ε_FUS (2.56°). ±1° on α (the aim); ±0.5° on ε_FUS:
    // ε_FUS = Σ(tan α_c − λ/μ) = Σ λ_i/μ, the two rotors' induced inflow over μ, within 20 %
    // of the charts' (momentum inflow against Tanner's charts at C_L/σ ≈ 0.047).
    ok &= check("aircraft alpha (deg)", alpha, 1.71, 1.0, "deg");
    ok &= check(
        "fuselage downwash eps_FUS (deg)",
        alpha - alpha_fus,
        2.56,
        0.5,
        "deg",
    );
    // θ.75 (Table VI: 7.0° front, 6.5° rear). ±1°, the aim; expected high by up to 0.6° from tip
    // loss, which the charts leave out (validation_handbook_trim.rs, (1/3 + μ²/2)/(B³/3 + Bμ²/2)).
    ok &= check("front theta75 (deg)", front.theta75_deg, 7.0, 1.0, "deg");
    ok &= check("rear theta75 (deg)", rear.theta75_deg, 6.5, 1.0, "deg");
    // a₀ (Table VI: 2.95°, 2.87°). ±0.5°: the Lock number and M_s are the handbook's (Table I),
    // so coning follows (γ/2)[(1 + μ²)θ.75/4 + λ/3] to within the tip-loss and hinge-offset
    // terms, 10-15 % of a₀.
    ok &= check("front coning a0 (deg)", front.a0_deg, 2.95, 0.5, "deg");
    ok &= check("rear coning a0 (deg)", rear.a0_deg, 2.87, 0.5, "deg");
    // a₁ relative to the NFA (Table VI: 4.2°, 4.0°). ±1°: classical uniform-inflow theory and
    // the charts differ by 0.9° in a₁ at μ = 0.3 (validation_handbook_trim.rs); the
    // blade-element rotor may fall anywhere in that spread.
    ok &= check("front a1, NFA (deg)", front.a1_nfa_deg, 4.2, 1.0, "deg");
    ok &= check("rear a1, NFA (deg)", rear.a1_nfa_deg, 4.0, 1.0, "deg");
    // b₁ relative to the NFA (Table VI: 1.2°, 1.18°). ±0.5°: the charts' reading resolution;
    // b₁ is set by coning and μ. The rear rotor turns clockwise: its flapping is in its mirrored
    // frame, as the handbook's rotor-by-rotor tables give it.
    ok &= check("front b1, NFA (deg)", front.b1_nfa_deg, 1.2, 0.5, "deg");
    ok &= check("rear b1, NFA (deg)", rear.b1_nfa_deg, 1.18, 0.5, "deg");
    // λ relative to the NFA (Table VI: −0.061, −0.056). ±0.006 (10 %): dominated by μ tan α_c,
    // it carries the α difference (0.1° of α is 0.0005 in λ) and the induced part's.
    ok &= check(
        "front lambda, NFA",
        lambda_nfa("front", 3.0),
        -0.061,
        0.006,
        "",
    );
    ok &= check(
        "rear lambda, NFA",
        lambda_nfa("rear", 5.0),
        -0.056,
        0.006,
        "",
    );
    // ε_R (Table VI: 1.90°), the front wake at the rear rotor, K_FR λ_iF/μ. ±0.4° (20 %): the
    // front rotor's induced inflow, as for ε_FUS.
    ok &= check(
        "rear downwash eps_R (deg)",
        rear.downwash_deg,
        1.90,
        0.4,
        "deg",
    );
    // L_F, L_R (Table VI: 14 600 lb, 14 500 lb). ±10 %, the force aim: their sum is W − L_FUS to
    // within the drag's share, and the split is set by the pitching-moment balance, where the
    // hub moments (M_s, e) and the fuselage moment enter.
    let lb = |n: f64| n / LBF_N;
    ok &= check(
        "front lift L_F (lb)",
        lb(front.lift_n),
        14_600.0,
        1_460.0,
        "lb",
    );
    ok &= check(
        "rear lift L_R (lb)",
        lb(rear.lift_n),
        14_500.0,
        1_450.0,
        "lb",
    );
    assert!(ok, "the tandem's trim is outside the tolerances above");
}

/// The lateral trim, roll attitude and lateral cyclics (TR 67-63 §10.2.1 steps (p), (q)).
/// KNOWN FAILURE, so not run by default: the model's φ is −0.46° against 0.336° and its A₁F
/// −0.57° against −2.13°, outside the tolerances below, which were set before the comparison
/// and are kept. Traced to the rotors' own side forces (in each rotor's no-feathering plane):
/// 171 lb front and 161 lb rear here against the handbook's (C_Y/σ) = 0.00106 and 0.000977 of
/// 309 000 lb, 328 lb and 302 lb (step (o), whose formula is illegible). With its own side
/// forces the handbook's yaw balance closes (−5 246 ft-lb from the rotors' side forces,
/// 3 646 from the torque difference, 1 580 from N_FUS: −20 ft-lb), so the tilts A₁ follow the
/// side forces; the single-rotor sample shows the same shortfall (75 lb against 129 lb,
/// validation_handbook_trim.rs), where the handbook's closed form has a term classical theory
/// lacks (docs/validation.md, "Tandem").
#[test]
#[ignore = "known failure, see the doc comment and docs/validation.md: the tandem's lateral trim"]
fn handbook_tandem_lateral_trim_against_steps_p_and_q() {
    let model = load_aircraft("handbook-tandem.toml");
    let p = trim_level(&model, 207.0 * FT_M, 0.0);
    let report = TrimReport::new(&model, &p, STANDARD_GRAVITY_M_S2);
    let front = &report.rotors["front"];
    let rear = &report.rotors["rear"];
    let mut ok = true;
    // φ (step (q): 0.336°). ±0.5°: φ balances the difference of two side forces of about
    // 330 lb each (C_Y/σ 0.00106 and 0.000977 of 309 000 lb) and the rotors' tilt; 100 lb of
    // difference in either moves φ by 0.2°.
    ok &= check("roll attitude phi (deg)", report.phi_deg, 0.336, 0.5, "deg");
    // A₁F, A₁R (step (p): −2.13°, +1.39°), both in body axes, positive right: the handbook's
    // roll balance (step (q)) adds −(C_L/σ)·A₁ of both rotors with one sign, while it mirrors
    // the rear rotor's own side force, (C_Y/σ)_R − (C_Y/σ)_F. ±1.5°: they are the quotients of
    // the roll and yaw balances, which carry the two side forces (whose closed form the
    // handbook does not print legibly, §10.2.1 step (o)) and the fuselage's rolling and yawing
    // moments read off Table VI.
    ok &= check("front A1 (deg)", front.lat_cyclic_deg, -2.13, 1.5, "deg");
    ok &= check("rear A1 (deg)", rear.lat_cyclic_deg, 1.39, 1.5, "deg");
    assert!(
        ok,
        "the tandem's lateral trim is outside the tolerances above"
    );
}
