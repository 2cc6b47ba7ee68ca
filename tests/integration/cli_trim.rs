//! `helidyn trim`: the JSON object has the documented keys; bad values exit 2 naming the option.

use crate::common::cli::helidyn_at_root as helidyn;

#[test]
fn json_has_the_documented_keys() {
    let (code, stdout, stderr) = helidyn(&[
        "trim",
        "scenarios/aircraft/rigid-body.toml",
        "--speed",
        "160kt",
        "--altitude",
        "4000ft",
        "--temperature",
        "95degF",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    for key in [
        "collective_deg",
        "theta75_deg",
        "lon_cyclic_deg",
        "lat_cyclic_deg",
        "pedal_deg",
        "theta_deg",
        "phi_deg",
        "a0_deg",
        "a1_deg",
        "b1_deg",
        "a1_nfa_deg",
        "b1_nfa_deg",
        "inflow_ratio",
        "mu",
        "rotor_thrust_n",
        "tail_rotor_thrust_n",
        "main_rotor_torque_nm",
        "power_kw",
    ] {
        assert!(v.get(key).is_some(), "missing {key} in {stdout}");
    }
    // 160 kt = 82.311 m/s (1 kt = 1852/3600 m/s); 95 °F = 308.15 K.
    assert!((v["airspeed_m_s"].as_f64().unwrap() - 160.0 * 1852.0 / 3600.0).abs() < 1e-9);
    assert!((v["temperature_k"].as_f64().unwrap() - 308.15).abs() < 1e-9);
}

/// The handbook sample at its worked condition, V₀ = 207 ft/s at sea level: the flapping
/// relative to the no-feathering axis, in the JSON and the text, against the handbook's own
/// trim (TR 67-63 §10.1.1 steps (p)-(r), pp. 10.1-16 and 10.1-17: a₁ = 0.0846 rad,
/// b₁ = 0.0288 rad, which the handbook refers to the no-feathering axis, its List of
/// Symbols). Tolerances as in `validation_handbook_trim`, where their reasons are given:
/// ±0.01 rad on a₁ (classical uniform-inflow theory gives 0.070 at the same θ and λ, 0.015
/// below the handbook's charts) and ±0.0087 rad (0.5°, the charts' reading resolution) on b₁.
/// The shaft-plane values differ from these by the cyclic (a₁ − B₁ = 0.0846 − 0.123 rad), so
/// reading the wrong key fails.
#[test]
fn flapping_is_reported_in_both_planes() {
    let args = [
        "trim",
        "scenarios/aircraft/handbook-sample.toml",
        "--speed",
        "207ft/s",
    ];
    let (code, stdout, stderr) = helidyn(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let deg = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} in {stdout}"));
    let (a1_nfa, b1_nfa) = (
        deg("a1_nfa_deg").to_radians(),
        deg("b1_nfa_deg").to_radians(),
    );
    assert!((a1_nfa - 0.0846).abs() <= 0.01, "a1 NFA {a1_nfa} rad");
    assert!((b1_nfa - 0.0288).abs() <= 0.0087, "b1 NFA {b1_nfa} rad");
    // No δ₃ on this rotor: a₁,NFA = a₁ + B₁ and b₁,NFA = b₁ − A₁ (the report's definition).
    assert!((deg("a1_nfa_deg") - deg("a1_deg") - deg("lon_cyclic_deg")).abs() < 1e-9);
    assert!((deg("b1_nfa_deg") - deg("b1_deg") + deg("lat_cyclic_deg")).abs() < 1e-9);
    let (code, text, stderr) = helidyn(&args);
    assert_eq!(code, 0, "{stderr}");
    let expected = format!(
        "a1 {:.3} deg, b1 {:.3} deg (relative to the no-feathering axis)",
        deg("a1_nfa_deg"),
        deg("b1_nfa_deg")
    );
    assert!(text.contains(&expected), "{text}");
}

#[test]
fn bad_condition_values_exit_2_naming_the_option() {
    for (args, needle) in [
        (vec!["--speed", "160furlong"], "--speed"),
        (vec!["--speed", "160kt", "--altitude", "3kg"], "--altitude"),
        (
            vec!["--speed", "160kt", "--turn-rate", "3deg"],
            "--turn-rate",
        ),
    ] {
        let mut all = vec!["trim", "scenarios/aircraft/rigid-body.toml"];
        all.extend(args);
        let (code, _, stderr) = helidyn(&all);
        assert_eq!(code, 2, "{stderr}");
        assert!(
            stderr.contains(needle) && !stderr.contains("panicked"),
            "{stderr}"
        );
    }
}

#[test]
fn impossible_condition_is_a_clear_error() {
    let (code, _, stderr) = helidyn(&[
        "trim",
        "scenarios/aircraft/rigid-body.toml",
        "--speed",
        "10kt",
        "--climb",
        "5000ft/min",
    ]);
    assert_eq!(code, 1);
    assert!(
        stderr.contains("climb rate") && stderr.contains("rigid-body.toml"),
        "{stderr}"
    );
}

#[test]
fn linearize_json_has_the_documented_keys() {
    let (code, stdout, stderr) = helidyn(&[
        "linearize",
        "scenarios/aircraft/rigid-body.toml",
        "--speed",
        "100kt",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    for key in [
        "A",
        "B",
        "states",
        "controls",
        "derivatives",
        "eigenvalues",
        "modes",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    // A bare rigid body held up by a constant force: the only non-zero entries of A are
    // kinematic and gravitational; ∂u̇/∂θ = −g cos θ₀ with θ₀ = 0 (Etkin, Dynamics of Flight,
    // eq. 4.9,18).
    let states: Vec<String> = serde_json::from_value(v["states"].clone()).unwrap();
    let (u, theta) = (
        states.iter().position(|s| s == "u").unwrap(),
        states.iter().position(|s| s == "theta").unwrap(),
    );
    let a_u_theta = v["A"][u][theta].as_f64().unwrap();
    // The central difference over the default θ step h = 1e-3 rad has the truncation error
    // g h²/6 = 1.6e-6 m/s² per rad; 3e-6 allows it and nothing more.
    assert!(
        (a_u_theta + 9.80665).abs() < 3e-6,
        "A[u][theta] = {a_u_theta}"
    );
}

#[test]
fn linearize_reports_the_trim_error() {
    let (code, stdout, stderr) = helidyn(&[
        "linearize",
        "scenarios/aircraft/rigid-body.toml",
        "--speed",
        "10kt",
        "--climb",
        "5000ft/min",
    ]);
    assert_eq!(code, 1);
    assert!(
        stdout.is_empty() && stderr.contains("climb rate"),
        "{stderr}"
    );
}

/// A tandem's trim lists both rotors by name, in the text and under `rotors` in the JSON, each
/// with its own controls after the mixing: the handbook tandem's preset B₁ of 3° and 5° (TR
/// 67-63 §10.2.1 Table I, scenarios/aircraft/handbook-tandem.toml) and the front wake's
/// downwash on the rear rotor only.
#[test]
fn a_tandem_trim_reports_each_rotor_by_name() {
    let args = [
        "trim",
        "scenarios/aircraft/handbook-tandem.toml",
        "--speed",
        "207ft/s",
    ];
    let (code, text, stderr) = helidyn(&args);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        text.contains("rotor front:") && text.contains("rotor rear:"),
        "{text}"
    );
    let (code, stdout, stderr) = helidyn(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let rotors = v["rotors"].as_object().expect("a `rotors` object");
    assert_eq!(rotors.keys().collect::<Vec<_>>(), ["front", "rear"]);
    let preset = |rotor: &str| rotors[rotor]["lon_cyclic_deg"].as_f64().unwrap();
    assert!((preset("front") - 3.0).abs() < 1e-12 && (preset("rear") - 5.0).abs() < 1e-12);
    assert_eq!(rotors["front"]["downwash_deg"].as_f64(), Some(0.0));
    assert!(rotors["rear"]["downwash_deg"].as_f64().unwrap() > 1.0);
}
