//! RTVIB's UH-60A example (J. Fries, ARL-TR-75, 1993; seed 001): 160 kt, 4000 ft, 95 °F.
//!
//! * RTVIB-compatible mode (`scenarios/aircraft/uh60a-rtvib.toml`: its inflow, eq. 15; its
//!   small-angle sections, eqs. 10-16; its blade, torsion, mass, geometry; no centrifugal
//!   imbalance), flown at its printed trim (`scenarios/uh60a-rtvib-tip-loss-48.toml`: A-4
//!   collective 38.57°, pitch 8.32° nose down, A-2 cyclic T1 0.88°, T2 −10.79°), against its
//!   printed undamaged thrust, downwash, 4/rev hub loads and cockpit level, and its
//!   0-48 % tip-loss result (Figure 2, whose numbers are not in the report: only its text's
//!   "up to 2 Gs … at 1/REV" with "reduced amounts of 2/REV … 5/REV", L331);
//! * full physics (`scenarios/aircraft/uh60a.toml` trimmed by our 6-DOF trim, Glauert inflow,
//!   exact sections, centrifugal imbalance on) over the same sweep.
//!
//! Every case is the harmonic solution at the start, damage after the trim and no re-trim:
//! RTVIB's "one rotor revolution duration after the damage" (L382). `--nocapture` prints the
//! tables side by side.

use helidyn::damage::{BladeDamage, BladeOverrides};
use helidyn::scenario::Scenario;
use helidyn::units::{FT_M, G0_M_S2, LBF_N};
use helidyn::vibration::{VibrationTable, harmonic_vibration};
use helidyn::{aircraft::Model, component::ComponentInput};
use nalgebra::Vector3;
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The shipped RTVIB scenario with its damage line replaced by `damage` and, if given, the
/// `mass_imbalance` switch set; written to `dir` with the aircraft path made absolute.
fn rtvib_scenario(dir: &Path, damage: &str, imbalance: bool) -> Scenario {
    let text = std::fs::read_to_string(root().join("scenarios/uh60a-rtvib-tip-loss-48.toml"))
        .unwrap()
        .replace(
            "aircraft = \"aircraft/uh60a-rtvib.toml\"",
            &format!(
                "aircraft = {:?}",
                root()
                    .join("scenarios/aircraft/uh60a-rtvib.toml")
                    .display()
                    .to_string()
            ),
        )
        .replace("[[damage]]\nblade = 1\ntip_loss = 0.48\n", damage)
        .replace(
            "mass_imbalance = false",
            &format!("mass_imbalance = {imbalance}"),
        );
    let path = dir.join("rtvib.toml");
    std::fs::write(&path, text).unwrap();
    Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The UH-60A of the shipped aircraft file trimmed at RTVIB's condition, with periodic
/// forcing (K = 6) and the imbalance switch as given.
fn full_physics_scenario(dir: &Path, imbalance: bool) -> Scenario {
    let text = format!(
        "aircraft = {:?}\ndt = \"1 ms\"\nduration = \"1 s\"\n[atmosphere]\ntemperature = \"95 degF\"\n[initial]\naltitude = \"4000 ft\"\ntrim = {{ speed = \"160 kt\" }}\n[vibration]\nmass_imbalance = {imbalance}\n",
        root()
            .join("scenarios/aircraft/uh60a.toml")
            .display()
            .to_string()
    );
    let path = dir.join("full.toml");
    std::fs::write(&path, text).unwrap();
    Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn tip_loss(fraction: f64) -> BladeDamage {
    BladeDamage {
        rotor: "main_rotor".into(),
        blade_index: 0,
        tip_loss_fraction: fraction,
        overrides: BladeOverrides::default(),
    }
}

/// The model with blade 1 losing `fraction` of its radius, and the start input of `s`.
fn with_input<T>(s: &Scenario, fraction: f64, f: impl FnOnce(&Model, &ComponentInput) -> T) -> T {
    let damaged = helidyn::damage::damaged_copy(&s.model, &[tip_loss(fraction)]).unwrap();
    let air = helidyn::atmosphere::isa(-s.initial_state.position_ned_m.z, s.temperature).unwrap();
    let input = ComponentInput {
        time_s: 0.0,
        state: &s.initial_state,
        controls: &s.controls,
        air: &air,
        wind_ned_m_s: Vector3::zeros(),
        rotor_wake: None,
        states: &s.initial_component_states,
    };
    f(&damaged, &input)
}

fn table(s: &Scenario, fraction: f64, station: Vector3<f64>) -> VibrationTable {
    with_input(s, fraction, |m, i| {
        harmonic_vibration(m, i, station).unwrap()
    })
}

const FT_LB_NM: f64 = LBF_N * FT_M;

#[test]
fn undamaged_rtvib_compatible_rotor_against_rtvib_a4() {
    let dir = tempfile::tempdir().unwrap();
    let s = rtvib_scenario(dir.path(), "", false);
    let station = s.vibration.unwrap().station_body_m;
    let density = helidyn::atmosphere::isa(-s.initial_state.position_ned_m.z, s.temperature)
        .unwrap()
        .density_kg_m3;
    let n = 240;
    let (solution, disc_m2, four, rule, vibration) = with_input(&s, 0.0, |m, input| {
        let main = m.components.iter().find_map(|c| c.as_main_rotor()).unwrap();
        let rotor = main.rotor();
        let solution = main.solution(input);
        // 4/rev hub loads at the hub centre, rotor frame (RTVIB's axes but y and z reversed:
        // the vertical force up is −F_z; rolling and pitching moments are M_x and M_y), and
        // the cockpit through RTVIB's rule (hub moments and the vertical force's moment only,
        // diagonal inertia, no yaw: tests/rtvib_cockpit.rs), from the fixed-frame DFT.
        let (ct, hub) = (
            rotor.body_to_rotor().transpose(),
            rotor.data().hub_position_body_m,
        );
        let mut four = [[0.0; 2]; 3];
        let mut rule = [Vector3::zeros(); 2];
        for k in 0..n {
            let psi = TAU * k as f64 / n as f64;
            let h = rotor.hub_load_at(&solution, psi);
            let (sn, c) = (4.0 * psi).sin_cos();
            let w = 2.0 / n as f64;
            for (acc, v) in four
                .iter_mut()
                .zip([-h.force_n.z, h.moment_nm.x, h.moment_nm.y])
            {
                acc[0] += w * v * c;
                acc[1] += w * v * sn;
            }
            let (f, mh) = (ct * h.force_n, ct * h.moment_nm);
            let vertical = Vector3::new(0.0, 0.0, f.z);
            let wrench = helidyn::component::Wrench {
                force_n: Vector3::zeros(),
                moment_nm: Vector3::new(mh.x, mh.y, 0.0) + hub.cross(&vertical),
            };
            let a = helidyn::vibration::station_response(&m.mass, &wrench, &station);
            rule[0] += a * (w * c);
            rule[1] += a * (w * sn);
        }
        (
            solution,
            rotor.disc_area_m2(),
            four,
            rule,
            harmonic_vibration(m, input, station).unwrap(),
        )
    });
    assert!(solution.converged);

    // Thrust and downwash. RTVIB's N·TH = FV/cos(GA + PI) = 15 948.81/cos 11.32° = 16 266 lb
    // (A-4 L1271). Ours at its controls is 3.4 % less. RTVIB says neither where its collective
    // is measured nor how its twist input enters (its eq. 7 has no twist, notes/rtvib.md §10
    // item 6); with wash-out from the shaft axis, 5 % covers a collective difference of 0.2°.
    let thrust_lb = solution.thrust_n / LBF_N;
    let rtvib_thrust_lb = 15_948.81 / (11.32f64).to_radians().cos();
    let eq15 = (solution.thrust_n / (2.0 * density * disc_m2)).sqrt();
    let vi_ft_s = solution.induced_velocity_m_s / FT_M;
    println!(
        "thrust {thrust_lb:.0} lb (RTVIB {rtvib_thrust_lb:.0}); downwash {vi_ft_s:.2} ft/s, its eq. (15) {:.2} ft/s (RTVIB prints 49.71, which its own inputs do not give: 43.3, notes §10 item 5)",
        eq15 / FT_M
    );
    assert!((thrust_lb - rtvib_thrust_lb).abs() < 0.05 * rtvib_thrust_lb);
    // Its eq. (15) is what the hover-momentum option solves, to the Newton tolerance (1e-6 on
    // λ_i: 0.7 mm/s of 13 m/s).
    assert!((solution.induced_velocity_m_s - eq15).abs() < 1e-4 * eq15);
    // The notes' 43.3 ft/s is eq. (15) with RTVIB's thrust; ours has 3.4 % less, √ of it.
    assert!((vi_ft_s - 43.3).abs() < 0.02 * 43.3);

    let amp = |a: [f64; 2]| a[0].hypot(a[1]);
    let (fz_lb, mx_ftlb, my_ftlb) = (
        amp(four[0]) / LBF_N,
        amp(four[1]) / FT_LB_NM,
        amp(four[2]) / FT_LB_NM,
    );
    let rtvib_fz = 212.70f64.hypot(5.87);
    let rtvib_mx = 2485.99f64.hypot(1014.56);
    let rtvib_my = 1083.36f64.hypot(2611.93);
    let rule_g = (rule[0].norm_squared() + rule[1].norm_squared()).sqrt() / G0_M_S2;
    let full_g = vibration.resultant_g(4);
    println!("4/rev amplitude               ours      RTVIB (A-4)   ratio");
    println!(
        "vertical shear lb          {fz_lb:8.1}  {rtvib_fz:9.1}     {:.2}",
        fz_lb / rtvib_fz
    );
    println!(
        "rolling moment ft·lb       {mx_ftlb:8.0}  {rtvib_mx:9.0}     {:.2}",
        mx_ftlb / rtvib_mx
    );
    println!(
        "pitching moment ft·lb      {my_ftlb:8.0}  {rtvib_my:9.0}     {:.2}",
        my_ftlb / rtvib_my
    );
    println!(
        "cockpit, RTVIB's rule g    {rule_g:8.4}  {:9.4}     {:.2}",
        0.0727,
        rule_g / 0.0727
    );
    println!(
        "cockpit, full transfer g   {full_g:8.4}  {:9.4}     {:.2}",
        0.0727,
        full_g / 0.0727
    );

    // Tolerances, and why they are loose. The 4/rev loads are what is left after four blades'
    // loads cancel, so they move with every detail of the blade model, and RTVIB leaves
    // several out or does not state them: its eq. (6) has no radial-flow term (μβ cos ψ), its
    // eq. (24) F is the aerodynamic shaft force alone while our hub shear is that minus the
    // blade's flap inertia S_β β̈, its twist is not in its eq. (7), and it gives no equation
    // for its hub moments (ours are what an offset hinge passes, e × shear plus the lag-axis
    // moments; an ∫ r dF moment of a hingeless reading would be about 0.75 R/e = 11 times
    // more). The full transfer adds the heave, the in-plane forces at the hub's 63 in height
    // and the 4/rev torque, which RTVIB's rule leaves out. Measured: shear 0.69, moments 0.39
    // and 0.25 of RTVIB's, cockpit 0.51 (its rule) and 1.29 (full transfer) of its level. The
    // assertions hold the order of magnitude only: shear and cockpit within a factor 2, the
    // moments between 1/5 and 1 of RTVIB's — RTVIB's hub moments are not reproduced.
    assert!((0.5..2.0).contains(&(fz_lb / rtvib_fz)));
    assert!((0.2..1.0).contains(&(mx_ftlb / rtvib_mx)));
    assert!((0.2..1.0).contains(&(my_ftlb / rtvib_my)));
    assert!((0.5..2.0).contains(&(rule_g / 0.0727)));
    assert!((0.5..2.0).contains(&(full_g / 0.0727)));
    // Undamaged: nothing but the 4/rev family (8/rev is the next) reaches the cockpit.
    for n in [1, 2, 3, 5, 6, 7] {
        assert!(vibration.resultant_g(n) < 1e-9 * full_g);
    }
}

#[test]
fn tip_loss_sweep_rtvib_compatible_and_full_physics() {
    let dir = tempfile::tempdir().unwrap();
    let rtvib = rtvib_scenario(dir.path(), "", false);
    let rtvib_imbalance = rtvib_scenario(dir.path(), "", true);
    let full = full_physics_scenario(dir.path(), true);
    let full_balanced = full_physics_scenario(dir.path(), false);
    let cockpit = rtvib.vibration.unwrap().station_body_m;
    let full_cockpit = full.vibration.unwrap().station_body_m;
    println!(
        "resultant cockpit vibration, g, harmonic solution at the start (damage after the trim)"
    );
    println!(
        " loss | RTVIB-compatible 1/rev 2/rev 3/rev 4/rev 5/rev | + imbalance 1/rev | full physics 1/rev 2/rev 3/rev 4/rev 5/rev | no imbalance 1/rev"
    );
    let mut rtvib_one = Vec::new();
    for step in 0..=24 {
        let f = step as f64 * 0.02;
        let a = table(&rtvib, f, cockpit);
        let b = table(&rtvib_imbalance, f, cockpit);
        let c = table(&full, f, full_cockpit);
        let d = table(&full_balanced, f, full_cockpit);
        println!(
            " {:>3.0}% | {:>22.4} {:.4} {:.4} {:.4} {:.4} | {:>17.4} | {:>18.4} {:.4} {:.4} {:.4} {:.4} | {:>18.4}",
            100.0 * f,
            a.resultant_g(1),
            a.resultant_g(2),
            a.resultant_g(3),
            a.resultant_g(4),
            a.resultant_g(5),
            b.resultant_g(1),
            c.resultant_g(1),
            c.resultant_g(2),
            c.resultant_g(3),
            c.resultant_g(4),
            c.resultant_g(5),
            d.resultant_g(1),
        );
        rtvib_one.push(a.resultant_g(1));
        if step > 0 {
            // 2/rev … 5/rev are below 1/rev once there is damage, in both modes (RTVIB L331:
            // "reduced amounts of 2/REV, 3/REV, 4/REV, and 5/REV"), and 2/rev, 3/rev, 5/rev
            // are there (all harmonics pass, L471).
            for n in [2, 3, 5] {
                assert!(
                    a.resultant_g(n) < a.resultant_g(1) && a.resultant_g(n) > 0.0,
                    "{f} {n}"
                );
                assert!(
                    c.resultant_g(n) < c.resultant_g(1) && c.resultant_g(n) > 0.0,
                    "{f} {n}"
                );
            }
        }
        if step >= 5 {
            // From 10 % loss on the damage harmonics dominate the undamaged 4/rev (L378: "the
            // 1/REV, 2/REV, and 3/REV vibrations are all higher than the ambient 4/REV").
            assert!(a.resultant_g(1) > a.resultant_g(4) && c.resultant_g(1) > c.resultant_g(4));
        }
    }
    // RTVIB-compatible mode: the 1/rev level rises with the loss up to 40 % and is 0.85 g at
    // 48 % — not RTVIB's "2 Gs". With the centrifugal imbalance it is 5.5 g, and through
    // RTVIB's transfer rule (moments only) 0.16 g: no consistent reading of RTVIB's model
    // that we can build gives its 2 g (see the centrifugal test below for the imbalance
    // alone). The assertion holds the order of magnitude (a factor 3 of 2 g) and the rise.
    for w in rtvib_one[..=20].windows(2) {
        assert!(w[1] > w[0]);
    }
    let at_48 = rtvib_one[24];
    println!("RTVIB-compatible 1/rev at 48 %: {at_48:.3} g (RTVIB text: up to 2 g)");
    assert!((2.0 / 3.0..6.0).contains(&at_48));
}

#[test]
fn the_centrifugal_imbalance_at_48_percent_is_the_notes_estimate() {
    // notes/rtvib.md §8.3: the lost tip's first moment, ΔS_β Ω² = (87.90 − 23.76) lb·s² ×
    // 27.018² = 46 800 lb at 1/rev, is 2.9 g at the c.g. (46 800/504.97 slug/32.2), against
    // RTVIB's 2 g for everything. Here, with both switch settings on the same trim (the
    // switch changes only the centrifugal force, not the flapping): the c.g.'s in-plane 1/rev
    // difference is Ω²(e ΔM + ΔS_β ⟨cos β⟩)/m, the hinge's share e ΔM adding 9 % and ⟨cos β⟩
    // the blades' revolution-mean cos β ≈ 1 − a₀²/2 − (a₁² + b₁²)/4, weighted 3:1 between the
    // damaged blade and the others (the switch replaces every blade's S_β by the mean). The
    // damaged blade flaps 13° at 1/rev, so ⟨cos β⟩ is 1.6 % below 1; the 2/rev of cos β
    // mixes into the fixed 1/rev by at most (a₁² + b₁²)/8 = 0.8 %: tolerance 1 %.
    let dir = tempfile::tempdir().unwrap();
    let on = full_physics_scenario(dir.path(), true);
    let off = full_physics_scenario(dir.path(), false);
    let at_cg = Vector3::zeros();
    let (a, b) = (table(&on, 0.48, at_cg), table(&off, 0.48, at_cg));
    let inplane = |t: &VibrationTable| {
        let h = t.harmonic(1);
        (
            Vector3::new(h.cos_g.x, h.cos_g.y, 0.0),
            Vector3::new(h.sin_g.x, h.sin_g.y, 0.0),
        )
    };
    let ((ac, as_), (bc, bs)) = (inplane(&a), inplane(&b));
    // A rotating in-plane vector of magnitude F has x and y amplitudes F: the difference's x
    // amplitude is the imbalance force over m.
    let difference = (ac - bc).x.hypot((as_ - bs).x);
    let data = on
        .model
        .components
        .iter()
        .find_map(|c| c.as_main_rotor())
        .unwrap()
        .rotor()
        .data()
        .clone();
    let blade = &data.blades[0];
    let lost = helidyn::damage::tip_loss(blade, 0.48);
    let omega = data.rotor_speed_rad_s;
    let mean_cos = with_input(&on, 0.48, |m, i| {
        let main = m.components.iter().find_map(|c| c.as_main_rotor()).unwrap();
        let s = main.solution(i);
        let cos_of = |b: usize| {
            let f = main.rotor().blade_flap(&s, b).unwrap();
            1.0 - f.a0_rad().powi(2) / 2.0 - (f.a1_rad().powi(2) + f.b1_rad().powi(2)) / 4.0
        };
        (3.0 * cos_of(0) + cos_of(1)) / 4.0
    });
    let force = omega
        * omega
        * (blade.hinge_offset_m * (blade.mass_kg - lost.mass_kg)
            + (blade.flap_first_moment_kg_m - lost.flap_first_moment_kg_m) * mean_cos);
    let expected_g = force / on.model.mass.mass_kg / G0_M_S2;
    let notes_g = (87.90 - 23.76) * 27.018f64.powi(2) / (16_260.0 / 32.2) / 32.2;
    println!(
        "1/rev in-plane imbalance at the c.g.: {difference:.3} g; closed form {expected_g:.3} g; notes' ΔS_β-only estimate {notes_g:.2} g; RTVIB 2 g (all sources); with the imbalance the c.g. sees {:.3} g in-plane, {:.3} g resultant; the cockpit {:.3} g",
        ac.norm().hypot(as_.norm()) / std::f64::consts::SQRT_2,
        a.resultant_g(1),
        table(&on, 0.48, on.vibration.unwrap().station_body_m).resultant_g(1)
    );
    assert!((difference - expected_g).abs() < 0.01 * expected_g);
    // And the notes' figure is its ΔS_β part (the data: S_β 87.90 → 23.76 lb·s² by Table 1).
    assert!((notes_g - 2.88).abs() < 0.01);
}
