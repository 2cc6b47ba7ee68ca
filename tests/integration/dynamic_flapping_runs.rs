//! Dynamic flapping in the aircraft: the `flapping` and `azimuth_step` keys and their errors,
//! the run started on the periodic orbit of the trim and staying on it against the
//! quasi-static (harmonic-balance) run with the same instantaneous hub loads, and the
//! divergence stop that names the blade.

use crate::common::with_main_rotor_keys;
use helidyn::aircraft::Model;
use helidyn::log::proto::foxglove;
use helidyn::scenario::Scenario;
use std::path::Path;

fn load_error(text: String) -> String {
    match Model::from_text(Path::new("edited.toml"), text) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn dynamic_flapping_adds_two_states_per_blade_to_the_model() {
    let text = with_main_rotor_keys("uh60a.toml", "flapping = \"dynamic\"");
    let model = Model::from_text(Path::new("edited.toml"), text).unwrap();
    let names = model.state_names();
    assert_eq!(names.len(), 8);
    assert_eq!(names[0], "main_rotor.blade0_flap_rad");
    assert_eq!(names[7], "main_rotor.blade3_flap_rate_rad_s");
    assert_eq!(crate::common::load_aircraft("uh60a.toml").state_count(), 0);
}

#[test]
fn an_azimuth_step_that_is_not_positive_is_an_error_naming_the_key() {
    for step in ["0 deg", "-2 deg"] {
        let e = load_error(with_main_rotor_keys(
            "uh60a.toml",
            &format!("flapping = \"dynamic\"\nazimuth_step = \"{step}\""),
        ));
        println!("{e}");
        assert!(e.contains("edited.toml"), "{e}");
        assert!(e.contains("components[0].azimuth_step"), "{e}");
        assert!(e.contains("positive"), "{e}");
    }
}

#[test]
fn an_azimuth_step_without_dynamic_flapping_is_an_error() {
    let e = load_error(with_main_rotor_keys(
        "uh60a.toml",
        "azimuth_step = \"2 deg\"",
    ));
    println!("{e}");
    assert!(
        e.contains("components[0].azimuth_step") && e.contains("dynamic"),
        "{e}"
    );
}

#[test]
fn an_unknown_flapping_model_is_an_error() {
    let e = load_error(with_main_rotor_keys("uh60a.toml", "flapping = \"elastic\""));
    println!("{e}");
    assert!(e.contains("flapping") && e.contains("elastic"), "{e}");
}

#[test]
fn dynamic_flapping_needs_blade_flap_inertia() {
    // I_β comes from `flap_inertia` or `lock_number`; without either the blade has no mass
    // data for the flap equation.
    let text = with_main_rotor_keys("uh60a.toml", "flapping = \"dynamic\"");
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("flap_inertia"))
        .expect("the UH-60A blade gives flap_inertia")
        .to_string();
    let e = load_error(text.replacen(&format!("{line}\n"), "", 1));
    println!("{e}");
    assert!(e.contains("flap_inertia") && e.contains("missing"), "{e}");
}

#[test]
fn dynamic_flapping_on_blades_elastic_in_torsion_is_an_error() {
    let e = load_error(with_main_rotor_keys(
        "uh60a-rtvib.toml",
        "flapping = \"dynamic\"",
    ));
    println!("{e}");
    assert!(
        e.contains("components[0].flapping") && e.contains("torsion"),
        "{e}"
    );
}

/// A scenario flying `aircraft_text` (the edited `aircraft` file) from `scenario_text`.
fn scenario(aircraft_text: String, scenario_text: &str) -> Scenario {
    let path = crate::common::repo_path("scenarios/edited.toml");
    Scenario::from_text(&path, scenario_text.to_string(), Some(aircraft_text))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// One recorded instant of the main rotor: time, blade 0's flap angle (deg), the applied hub
/// force and moment (rotor frame), and the body rates and velocity.
struct Instant {
    time_s: f64,
    flap_deg: f64,
    hub: [f64; 6],
    velocity_m_s: [f64; 3],
    rates_rad_s: [f64; 3],
}

fn fly(s: &Scenario) -> Vec<Instant> {
    let fields = s.model.rotors[0].telemetry_fields();
    let index = |name: &str| fields.iter().position(|f| f == name).unwrap();
    let flap = index("blade0_flap_deg");
    let hub = index("hub_force_x_n");
    let mut out = Vec::new();
    helidyn::sim::run(
        s,
        &crate::common::start_of(s),
        &mut |r| {
            let t = &r.telemetry[0];
            out.push(Instant {
                time_s: r.time_s,
                flap_deg: t[flap],
                hub: std::array::from_fn(|k| t[hub + k]),
                velocity_m_s: r.state.velocity_body_m_s.into(),
                rates_rad_s: r.state.omega_body_rad_s.into(),
            });
            Ok(())
        },
        &mut |_| {},
    )
    .unwrap_or_else(|(_, e)| panic!("{e}"));
    out
}

/// The comparison of a dynamic-flapping run with the quasi-static one, both started from the
/// same trim with the instantaneous hub loads applied every step (`[vibration]`: the
/// harmonic solution's blades at their azimuths; the dynamic blades' own loads).
struct Comparison {
    /// The quasi-static scenario flown.
    quasi_static: Scenario,
    /// γ = ρacR⁴/I_β of the main rotor's blade at the start's density, and Ω, rad/s.
    lock_number: f64,
    rotor_speed_rad_s: f64,
    /// Largest |Δβ| of blade 0 over the run, deg.
    flap_deg: f64,
    /// Mean hub force and moment over the last whole revolution, relative difference of the
    /// thrust and absolute differences of the others (N, N·m).
    thrust_relative: f64,
    /// Largest difference of the body velocity (m/s) and rates (rad/s) over the run.
    velocity_m_s: f64,
    rates_rad_s: f64,
    /// The harmonic truncation at the trim: the largest |β_K6(ψ) − β_K(ψ)| of blade 0 over
    /// the azimuth (deg) and the relative change of the mean thrust, from the harmonic-balance
    /// solution with K = 6 harmonics against the aircraft's K.
    truncation_flap_deg: f64,
    truncation_thrust_relative: f64,
    /// The same drift of the quasi-static run from its own start.
    quasi_static_velocity_drift_m_s: f64,
    quasi_static_rate_drift_rad_s: f64,
}

fn compare(aircraft: &str, condition: &str, duration: &str) -> Comparison {
    let text = |extra: &str| with_main_rotor_keys(aircraft, extra);
    let scenario_text = format!(
        "aircraft = \"aircraft/{aircraft}\"\ndt = \"1 ms\"\nduration = \"{duration}\"\n\
         {condition}\n[vibration]\nharmonics = 4\n[log]\nrate = \"every step\"\n"
    );
    let quasi_static = scenario(text(""), &scenario_text);
    let quasi = fly(&quasi_static);
    let dynamic = fly(&scenario(text("flapping = \"dynamic\""), &scenario_text));
    assert_eq!(quasi.len(), dynamic.len());
    let model = Model::from_text(Path::new("a.toml"), text("")).unwrap();
    let omega = model.rotors[0].rotor().data().rotor_speed_rad_s;
    let revolution_s = std::f64::consts::TAU / omega;
    let end = quasi.last().unwrap().time_s;
    let last_rev = |run: &[Instant]| {
        let v: Vec<&Instant> = run
            .iter()
            .filter(|i| i.time_s > end - revolution_s)
            .collect();
        -v.iter().map(|i| i.hub[2]).sum::<f64>() / v.len() as f64
    };
    let max_diff = |f: &dyn Fn(&Instant) -> [f64; 3], a: &[Instant], b: &[Instant]| {
        a.iter()
            .zip(b)
            .flat_map(|(x, y)| {
                let (p, q) = (f(x), f(y));
                (0..3).map(move |k| (p[k] - q[k]).abs())
            })
            .fold(0.0f64, f64::max)
    };
    let start = |run: &[Instant]| -> Vec<Instant> {
        run.iter()
            .map(|_| Instant {
                time_s: 0.0,
                flap_deg: 0.0,
                hub: [0.0; 6],
                velocity_m_s: run[0].velocity_m_s,
                rates_rad_s: run[0].rates_rad_s,
            })
            .collect()
    };
    let (tq, td) = (last_rev(&quasi), last_rev(&dynamic));
    let (truncation_flap_deg, truncation_thrust_relative) =
        truncation(&scenario(text(""), &scenario_text));
    let (lock_number, rotor_speed_rad_s) = lock_number(&quasi_static);
    Comparison {
        lock_number,
        rotor_speed_rad_s,
        quasi_static,
        truncation_flap_deg,
        truncation_thrust_relative,
        flap_deg: quasi
            .iter()
            .zip(&dynamic)
            .map(|(a, b)| (a.flap_deg - b.flap_deg).abs())
            .fold(0.0, f64::max),
        thrust_relative: (td - tq).abs() / tq,
        velocity_m_s: max_diff(&|i| i.velocity_m_s, &quasi, &dynamic),
        rates_rad_s: max_diff(&|i| i.rates_rad_s, &quasi, &dynamic),
        quasi_static_velocity_drift_m_s: max_diff(&|i| i.velocity_m_s, &quasi, &start(&quasi)),
        quasi_static_rate_drift_rad_s: max_diff(&|i| i.rates_rad_s, &quasi, &start(&quasi)),
    }
}

/// γ = ρacR⁴/I_β of the main rotor's blade 0 at the start of `s`, and its Ω.
fn lock_number(s: &Scenario) -> (f64, f64) {
    let start = crate::common::start_of(s);
    let air = helidyn::atmosphere::isa(-start.state.position_ned_m.z, s.temperature).unwrap();
    let data = s.model.rotors[0].rotor().data();
    let b = &data.blades[0];
    let gamma = air.density_kg_m3
        * b.airfoil.nominal_lift_slope_per_rad()
        * b.chord_m
        * b.tip_radius_m.powi(4)
        / b.flap_inertia_kg_m2;
    (gamma, data.rotor_speed_rad_s)
}

/// [`Comparison::truncation_flap_deg`] and [`Comparison::truncation_thrust_relative`] at the
/// start of `s`.
fn truncation(s: &Scenario) -> (f64, f64) {
    let start = crate::common::start_of(s);
    let air = helidyn::atmosphere::isa(-start.state.position_ned_m.z, s.temperature).unwrap();
    let input = start.input(&air);
    let rotor = &s.model.rotors[0];
    let mut data = rotor.rotor().data().clone();
    data.solver.flap_harmonics = 6;
    let fine = rotor.with_data(data).unwrap();
    let (a, b) = (rotor.solve(&input), fine.solve(&input));
    let (fa, fb) = (
        rotor.rotor().blade_flap(&a, 0).unwrap(),
        fine.rotor().blade_flap(&b, 0).unwrap(),
    );
    let flap = (0..360)
        .map(|d| {
            let psi = (d as f64).to_radians();
            (fa.angle_at(psi).0 - fb.angle_at(psi).0).abs()
        })
        .fold(0.0, f64::max);
    (
        flap.to_degrees(),
        (a.thrust_n - b.thrust_n).abs() / a.thrust_n,
    )
}

/// The assertions of the three aircraft: `momentum_tolerance_rad` bounds the rotor-level
/// orbit with momentum inflow against the harmonic solution, `thrust_tolerance` the mean
/// thrust of the last revolution against the quasi-static run's (relative).
fn check(name: &str, c: &Comparison, momentum_tolerance_rad: f64, thrust_tolerance: f64) {
    report(name, c);
    let s = &c.quasi_static;
    let prescribed = orbit_at_trim(s, true);
    let momentum = orbit_at_trim(s, false);
    for (what, o) in [("prescribed", prescribed), ("momentum", momentum)] {
        println!(
            "{name} rotor orbit, {what} inflow: |β − β_K6| ≤ {:.2e}, |β_K6 − β_K| ≤ {:.2e}, \
             |β − β_K| ≤ {:.2e} rad",
            o[0], o[1], o[2]
        );
    }
    // With the harmonic solution's inflow held, the dynamic orbit is the K = 6 harmonic
    // solution to its Newton tolerance (1e-6 rad per coefficient, 13 of them) and the RK4
    // error at 1° (below 1e-8): bound 5e-5 rad (0.003°). Measured: 3.2e-6 (handbook sample),
    // 5.0e-7 (BO-105), 1.6e-5 (UH-60A, sections near reverse flow).
    assert!(prescribed[0] < 5e-5, "{name}: {prescribed:?}");
    // It differs from the aircraft's K-harmonic solution by that K's truncation and no more.
    assert!(
        prescribed[2] < prescribed[1] + 5e-5,
        "{name}: {prescribed:?}"
    );
    // With momentum inflow the dynamic rotor balances Glauert's equation with the
    // instantaneous thrust of its blades, the harmonic balance with the mean: equal for four
    // blades to the bound above (measured 8e-7 BO-105, 1.9e-5 UH-60A); a two-bladed rotor's
    // 2/rev thrust ripple makes a 2/rev inflow ripple and flapping (measured 8.8e-4 rad,
    // 0.05°, handbook sample): its bound `momentum_tolerance_rad` is 2e-3.
    assert!(momentum[0] < momentum_tolerance_rad, "{name}: {momentum:?}");
    // In the aircraft the hub pitches and rolls (the N/rev vibration, the drift): the
    // quasi-static flapping follows a rate change at once, the dynamic blades with the TPP's
    // lag 16/(γΩ) (Padfield 2007 §3.2.1), so they part by up to 16|Δω|/(γΩ) for a rate
    // excursion Δω. Bound: the rotor-level difference plus twice that for the largest
    // excursion of the body rates from the trim (the rate and its first-order acceleration
    // share).
    let excursion = c.rates_rad_s.max(c.quasi_static_rate_drift_rad_s);
    let bound_rad = momentum[0] + 2.0 * 16.0 * excursion / (c.lock_number * c.rotor_speed_rad_s);
    assert!(
        c.flap_deg.to_radians() < bound_rad,
        "{name}: |Δβ| {} deg, bound {} deg",
        c.flap_deg,
        bound_rad.to_degrees()
    );
    // Mean thrust over the last revolution: the same instantaneous-inflow difference
    // (measured 9.5e-7 BO-105, 9.5e-5 UH-60A, 5.2e-3 the two-bladed handbook sample).
    assert!(
        c.thrust_relative < thrust_tolerance,
        "{name}: {}",
        c.thrust_relative
    );
    // The aircraft does not drift from the trim by more than the quasi-static run does
    // (the two runs differ by less than the quasi-static run moves).
    assert!(c.velocity_m_s < c.quasi_static_velocity_drift_m_s, "{name}");
    assert!(c.rates_rad_s < c.quasi_static_rate_drift_rad_s, "{name}");
}

fn report(name: &str, c: &Comparison) {
    println!(
        "{name}: harmonic truncation at the trim: |β_K6 − β_K| ≤ {:.4} deg, thrust {:.2e}",
        c.truncation_flap_deg, c.truncation_thrust_relative
    );
    println!(
        "{name}: |Δβ| ≤ {:.4} deg, mean thrust {:.2e} relative, |Δv| ≤ {:.2e} m/s, \
         |Δω| ≤ {:.2e} rad/s; quasi-static drift {:.2e} m/s, {:.2e} rad/s",
        c.flap_deg,
        c.thrust_relative,
        c.velocity_m_s,
        c.rates_rad_s,
        c.quasi_static_velocity_drift_m_s,
        c.quasi_static_rate_drift_rad_s
    );
}

#[test]
fn handbook_sample_started_from_the_trim_stays_on_the_periodic_orbit() {
    let c = compare(
        "handbook-sample.toml",
        "[initial]\naltitude = \"0 ft\"\ntrim = { speed = \"207 ft/s\" }",
        "0.6 s",
    );
    check("handbook sample", &c, 2e-3, 1e-2);
}

#[test]
fn bo105_started_from_the_trim_stays_on_the_periodic_orbit() {
    let c = compare(
        "bo105.toml",
        "[initial]\naltitude = \"0 ft\"\ntrim = { speed = \"80 kt\" }",
        "0.6 s",
    );
    check("BO-105", &c, 5e-5, 5e-4);
}

#[test]
fn uh60a_started_from_the_trim_stays_on_the_periodic_orbit() {
    let c = compare(
        "uh60a.toml",
        "[atmosphere]\ntemperature = \"95 degF\"\n[initial]\naltitude = \"4000 ft\"\n\
         trim = { speed = \"160 kt\" }",
        "0.6 s",
    );
    check("UH-60A", &c, 5e-5, 5e-4);
}

#[test]
fn a_blade_flapping_beyond_90_degrees_stops_the_run_naming_the_blade_and_the_log_is_complete() {
    let dir = tempfile::tempdir().unwrap();
    let aircraft = with_main_rotor_keys("handbook-sample.toml", "flapping = \"dynamic\"");
    std::fs::write(dir.path().join("aircraft.toml"), aircraft).unwrap();
    let scenario = dir.path().join("diverge.toml");
    std::fs::write(
        &scenario,
        "aircraft = \"aircraft.toml\"\ndt = \"2 ms\"\nduration = \"2 s\"\n\
         [initial]\naltitude = \"0 ft\"\ntrim = { speed = \"207 ft/s\" }\n\
         [[damage_cases.runaway]]\nblade = 2\npitch_offset = \"40 deg\"\nlift_slope = \"60 /rad\"\n\
         [[events]]\nname = \"runaway pitch\"\nat = \"0.1 s\"\n\
         actions = [{ type = \"damage\", case = \"runaway\" }]\n\
         [log]\npath = \"diverge.mcap\"\n",
    )
    .unwrap();
    let (code, out, err) =
        crate::common::cli::helidyn(dir.path(), &["run", scenario.to_str().unwrap()]);
    println!("{out}\n{err}");
    assert_eq!(code, 1, "a diverged run exits 1");
    assert!(err.contains("diverged"), "{err}");
    assert!(
        err.contains("blade 1") && err.contains("main_rotor"),
        "{err}"
    );
    let log = dir.path().join("diverge.mcap");
    let summary = helidyn::log::summarize(&log).unwrap();
    assert!(summary.is_complete(), "the log is finalized");
    let events: Vec<foxglove::Log> = helidyn::log::read_topic(&log, "/events")
        .unwrap()
        .map(|m| m.unwrap().decode().unwrap())
        .collect();
    let last = events.last().unwrap();
    assert_eq!(last.level, foxglove::log::Level::Error as i32);
    assert!(
        last.message.contains("diverged") && last.message.contains("blade 1"),
        "{}",
        last.message
    );
}

/// Blade 0's flap over one revolution, dynamic against harmonic, with the hub held at the
/// trim's motion: the rotor-level periodic orbit. Returns (max |β_dyn − β_K6|,
/// max |β_K6 − β_K|, max |β_dyn − β_K|), rad, over the fifth revolution after the start on
/// the K-harmonic orbit.
fn orbit_at_trim(s: &Scenario, inflow_prescribed: bool) -> [f64; 3] {
    use helidyn::rotor::InflowInput;
    let start = crate::common::start_of(s);
    let air = helidyn::atmosphere::isa(-start.state.position_ned_m.z, s.temperature).unwrap();
    let input = start.input(&air);
    let component = &s.model.rotors[0];
    let rotor = component.rotor();
    let motion = rotor.hub_motion(&input);
    let controls = component.controls(&input);
    let coarse = rotor.solve(&motion, &controls, InflowInput::Momentum);
    let inflow = if inflow_prescribed {
        InflowInput::Prescribed(coarse.inflow)
    } else {
        InflowInput::Momentum
    };
    let mut data = rotor.data().clone();
    data.solver.flap_harmonics = 6;
    let fine_rotor = helidyn::rotor::Rotor::new(data).unwrap();
    let fine = fine_rotor.solve(&motion, &controls, inflow);
    let (fc, ff) = (
        rotor.blade_flap(&coarse, 0).unwrap(),
        fine_rotor.blade_flap(&fine, 0).unwrap(),
    );
    let mut x = vec![0.0; rotor.blade_state_count()];
    rotor.blade_states_on_orbit(&coarse, 0.0, &mut x);
    let mut psi = 0.0;
    let mut worst = [0.0f64; 3];
    let hub = crate::common::rotor::HeldHub {
        rotor,
        motion,
        controls,
        inflow,
        step_rad: 1f64.to_radians(),
    };
    hub.integrate(&mut x, &mut psi, 5 * 360, |psi, x| {
        if psi > 4.0 * std::f64::consts::TAU {
            let (d, k6, k) = (x[0], ff.angle_at(psi).0, fc.angle_at(psi).0);
            worst[0] = worst[0].max((d - k6).abs());
            worst[1] = worst[1].max((k6 - k).abs());
            worst[2] = worst[2].max((d - k).abs());
        }
    });
    worst
}

#[test]
fn trim_and_linearize_of_a_dynamic_rotor_are_those_of_its_quasi_static_periodic_orbit() {
    // `helidyn trim` and `linearize --by-component` take the rotor with quasi-static
    // flapping (the orbit a dynamic run starts on): the same output, with Pitt-Peters states
    // in the state vector beside the blade states the model carries in a run.
    let dir = tempfile::tempdir().unwrap();
    let keys = |dynamic: bool| {
        let flapping = if dynamic {
            "flapping = \"dynamic\"\n"
        } else {
            ""
        };
        format!("{flapping}inflow = \"pitt_peters\"")
    };
    for dynamic in [false, true] {
        std::fs::write(
            dir.path().join(format!("bo105-{dynamic}.toml")),
            with_main_rotor_keys("bo105.toml", &keys(dynamic)),
        )
        .unwrap();
    }
    let output = |command: &[&str], dynamic: bool| {
        let file = format!("bo105-{dynamic}.toml");
        let args = [&command[..1], &[file.as_str()], &command[1..]].concat();
        let (code, stdout, stderr) = crate::common::cli::helidyn(dir.path(), &args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        stdout
    };
    for command in [
        &["trim", "--speed", "80kt", "--json"][..],
        &["linearize", "--speed", "80kt", "--by-component", "--json"][..],
    ] {
        assert_eq!(
            output(command, false),
            output(command, true),
            "{command:?}: the dynamic rotor's output differs"
        );
    }
}
