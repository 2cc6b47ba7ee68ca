//! Bad aircraft files give one clear error naming the file, the key and what is wrong, never
//! a panic; and a trim beyond the aircraft's limits says which control ran out.
//!
//! Each case edits one line of a shipped aircraft file, so the rest of the file is known good.

use crate::common::{aircraft_path, load_aircraft};
use helidyn::aircraft::Model;
use helidyn::dynamics::STANDARD_GRAVITY_M_S2 as G;
use helidyn::input::InputError;
use helidyn::trim::{TrimCondition, TrimError, trim, trim_from};
use helidyn::units::{FT_M, KT_M_S};
use std::path::Path;

fn shipped(file: &str) -> String {
    std::fs::read_to_string(aircraft_path(file)).unwrap()
}

/// Loads `text` as if it were the file `name`, expecting an error.
fn error_of(name: &str, text: String) -> InputError {
    match Model::from_text(Path::new(name), text) {
        Ok(_) => panic!("{name}: the edited file was accepted"),
        Err(e) => {
            println!("{e}");
            e
        }
    }
}

/// `text` with `from` replaced by `to` exactly once.
fn edit(text: &str, from: &str, to: &str) -> String {
    assert_eq!(text.matches(from).count(), 1, "`{from}` must occur once");
    text.replacen(from, to, 1)
}

fn assert_error(e: &InputError, file: &str, key: &str, words: &[&str]) {
    assert_eq!(e.file, Path::new(file), "{e}");
    assert_eq!(e.key, key, "{e}");
    for w in words {
        assert!(e.message.contains(w), "`{w}` missing from: {e}");
    }
    let shown = e.to_string();
    assert!(shown.contains(file) && shown.contains(key), "{shown}");
}

/// The UH-60A main rotor's blade table ends with its airfoil line; per-blade tables go after it.
const UH60A_BLADE_END: &str =
    "airfoil = { lift_slope = \"5.73 /rad\", profile_drag = [0.0087, -0.0216, 0.400] }\n\n# ---";

fn with_blade_tables(tables: usize) -> String {
    let list = "[[components.blades]]\n".repeat(tables);
    edit(
        &shipped("uh60a.toml"),
        UH60A_BLADE_END,
        &UH60A_BLADE_END.replace("\n\n# ---", &format!("\n{list}\n# ---")),
    )
}

#[test]
fn blade_list_shorter_than_the_blade_count() {
    let e = error_of("uh60a.toml", with_blade_tables(3));
    assert_error(
        &e,
        "uh60a.toml",
        "components[0].blades",
        &["3 blades", "blade_count is 4"],
    );
}

#[test]
fn a_blade_list_of_the_right_length_is_accepted() {
    Model::from_text(Path::new("uh60a.toml"), with_blade_tables(4)).unwrap();
}

#[test]
fn a_bad_value_in_one_blade_names_that_blade() {
    let text = with_blade_tables(4).replacen(
        "[[components.blades]]\n[[components.blades]]\n",
        "[[components.blades]]\n[[components.blades]]\nchord = \"-3 in\"\n",
        1,
    );
    let e = error_of("uh60a.toml", text);
    assert_error(
        &e,
        "uh60a.toml",
        "components[0].blades[1].chord",
        &["must be positive"],
    );
}

#[test]
fn negative_chord() {
    let text = edit(
        &shipped("uh60a.toml"),
        "chord = \"20.88 in\"",
        "chord = \"-20.88 in\"",
    );
    let e = error_of("uh60a.toml", text);
    assert_error(
        &e,
        "uh60a.toml",
        "components[0].blade.chord",
        &["must be positive", "-0.53"],
    );
}

#[test]
fn negative_radius() {
    let text = edit(
        &shipped("bo105.toml"),
        "radius = \"4.91 m\"",
        "radius = \"-4.91 m\"",
    );
    let e = error_of("bo105.toml", text);
    assert_error(
        &e,
        "bo105.toml",
        "components[0].blade.radius",
        &["must be positive"],
    );
}

#[test]
fn root_cutout_beyond_the_tip() {
    let text = edit(
        &shipped("uh60a.toml"),
        "root_cutout = \"0.83 ft\"",
        "root_cutout = \"5.6 ft\"",
    );
    let e = error_of("uh60a.toml", text);
    assert_error(
        &e,
        "uh60a.toml",
        "components[1].blade.root_cutout",
        &["beyond the lifting tip"],
    );
}

#[test]
fn non_monotonic_airfoil_table() {
    let table = "[components.blade.airfoil]\nalpha = [\"-10 deg\", \"0 deg\", \"-5 deg\", \"10 deg\"]\n\
                 lift = [[-1.0, 0.0, 0.5, 1.0]]\ndrag = [[0.02, 0.01, 0.015, 0.02]]\n";
    let text = edit(
        &shipped("bo105.toml"),
        "airfoil = { lift_slope = \"6.113 /rad\", profile_drag = [0.0074, 0.00961, 0.29395] }\n",
        "",
    );
    let text = edit(
        &text,
        "# tip_loss_factor: the 0.97 default (handbook); not in the data.\n",
        table,
    );
    let e = error_of("bo105.toml", text);
    assert_error(
        &e,
        "bo105.toml",
        "components[0].blade.airfoil.alpha[2]",
        &["strictly increasing"],
    );
}

#[test]
fn non_monotonic_fuselage_table() {
    let text = edit(
        &shipped("handbook-sample.toml"),
        "alpha = [\"-3.2 deg\", \"0 deg\"]",
        "alpha = [\"0 deg\", \"-3.2 deg\"]",
    );
    let e = error_of("handbook-sample.toml", text);
    assert!(e.key.starts_with("components[2].coefficients.alpha"), "{e}");
    assert!(e.message.contains("increas"), "{e}");
}

#[test]
fn position_given_both_ways() {
    let text = edit(
        &shipped("uh60a.toml"),
        "hub = { station = \"341.2 in\", butt_line = 0, water_line = \"315.0 in\" }",
        "hub = { x = \"19.2 in\", station = \"341.2 in\", butt_line = 0, water_line = \"315.0 in\" }",
    );
    let e = error_of("uh60a.toml", text);
    assert_error(&e, "uh60a.toml", "components[0].hub", &["both ways"]);
}

#[test]
fn station_position_without_a_cg() {
    let text = edit(
        &shipped("uh60a.toml"),
        "cg = { station = \"360.4 in\", butt_line = 0, water_line = \"247.2 in\" }",
        "",
    );
    let text = edit(&text, "[reference]\n", "");
    let e = error_of("uh60a.toml", text);
    assert_error(&e, "uh60a.toml", "components[0].hub", &["[reference] cg"]);
}

#[test]
fn unknown_component_type() {
    let text = edit(
        &shipped("bo105.toml"),
        "type = \"tail_rotor\"",
        "type = \"tail_rotr\"",
    );
    let e = error_of("bo105.toml", text);
    assert_eq!(e.file, Path::new("bo105.toml"));
    assert_eq!(e.key, "components[1].type", "{e}");
    assert!(
        e.message.contains("tail_rotr") && e.message.contains("tail_rotor"),
        "the message should quote the bad type and list the valid ones: {e}"
    );
}

#[test]
fn wrong_unit_inside_a_rotor_names_the_key_and_line() {
    let text = edit(
        &shipped("uh60a.toml"),
        "chord = \"20.88 in\"",
        "chord = \"20.88 kg\"",
    );
    let line = text[..text.find("chord = \"20.88 kg\"").unwrap()]
        .matches('\n')
        .count()
        + 1;
    let e = error_of("uh60a.toml", text);
    assert_error(
        &e,
        "uh60a.toml",
        "components[0].blade.chord",
        &["expected a length", "20.88 kg", &format!("(line {line})")],
    );
}

#[test]
fn type_written_last_still_loads_and_reports_errors() {
    // `type` is normally the first key; written after others, only those before it are
    // buffered, so an error after it is still named by its whole key path and line.
    let good = edit(
        &shipped("handbook-sample.toml"),
        "type = \"fuselage\"\nname = \"fuselage\"\n",
        "name = \"fuselage\"\ntype = \"fuselage\"\n",
    );
    Model::from_text(Path::new("handbook-sample.toml"), good.clone()).unwrap();
    let bad = edit(
        &good,
        "frontal_area = \"48 ft^2\"",
        "frontal_area = \"48 ft\"",
    );
    let e = error_of("handbook-sample.toml", bad);
    assert_eq!(e.key, "components[2].coefficients.frontal_area", "{e}");
    assert!(
        e.message.contains("an area") && e.message.contains("(line "),
        "{e}"
    );
}

#[test]
fn key_of_the_other_rotor_kind() {
    let text = edit(&shipped("bo105.toml"), "cant = 0 ", "shaft_tilt = 0 ");
    let e = error_of("bo105.toml", text);
    assert_error(
        &e,
        "bo105.toml",
        "components[1].shaft_tilt",
        &["main rotor setting"],
    );
}

#[test]
fn lock_number_and_flap_inertia_together() {
    let text = edit(
        &shipped("bo105.toml"),
        "flap_inertia = \"231.7 kg*m^2\"",
        "flap_inertia = \"231.7 kg*m^2\"\nlock_number = 5.07",
    );
    let e = error_of("bo105.toml", text);
    assert_error(
        &e,
        "bo105.toml",
        "components[0].blade.lock_number",
        &["give one"],
    );
}

#[test]
fn trim_beyond_the_collective_limit_is_saturated() {
    // The handbook sample needs θ₀ ≈ 8° at 207 ft/s; a 5° stop leaves no trim.
    let text = edit(
        &shipped("handbook-sample.toml"),
        "collective = [\"-2 deg\", \"20 deg\"]",
        "collective = [\"-2 deg\", \"5 deg\"]",
    );
    let model = Model::from_text(Path::new("handbook-sample.toml"), text).unwrap();
    match trim(&model, &TrimCondition::level(207.0 * FT_M, 0.0), G) {
        Err(TrimError::Saturated {
            control, limit_deg, ..
        }) => {
            println!("saturated: {control} at {limit_deg} deg");
            assert_eq!(control, "collective");
            assert!((limit_deg - 5.0).abs() < 1e-9);
        }
        other => panic!("expected the collective to saturate, got {other:?}"),
    }
}

#[test]
fn speed_sweep_ends_against_the_forward_cyclic_stop() {
    // The handbook sample's shaft is vertical (i_F ≈ 0), so all its propulsive tilt is forward
    // cyclic; with the file's 15° stop (B₁ is 7.05° at 207 ft/s = 123 kt, TR 67-63
    // §10.1.1 step (r), p. 10.1-17) a sweep towards 250 kt (μ = 0.61) must end with lon_cyclic
    // saturated, somewhere past 160 kt where B₁ is still below 12° on the way.
    let model = load_aircraft("handbook-sample.toml");
    let mut point = trim(&model, &TrimCondition::level(0.0, 0.0), G).unwrap();
    for kt in (10..=250).step_by(10) {
        let start = point.unknowns();
        match trim_from(
            &model,
            &TrimCondition::level(kt as f64 * KT_M_S, 0.0),
            G,
            start,
        ) {
            Ok(p) => point = p,
            Err(TrimError::Saturated {
                control, limit_deg, ..
            }) => {
                println!("{kt} kt: {control} saturated at its {limit_deg} deg stop");
                assert_eq!(control, "lon_cyclic");
                assert!((limit_deg - 15.0).abs() < 1e-9);
                assert!(kt > 160, "saturated already at {kt} kt");
                return;
            }
            Err(other) => panic!("{kt} kt: expected a saturated control, got {other}"),
        }
    }
    panic!("the handbook sample trimmed at 250 kt within its control limits");
}

#[test]
fn cold_trim_at_250_kt_is_refused() {
    // From the trim's generic start, Newton ends against some stop; the error names it.
    let model = load_aircraft("handbook-sample.toml");
    let result = trim(&model, &TrimCondition::level(250.0 * KT_M_S, 0.0), G);
    println!("{result:?}");
    assert!(
        matches!(result, Err(TrimError::Saturated { .. })),
        "expected a saturated control, got {result:?}"
    );
}

/// A mistyped blade count is refused before any blade is built: a count of 2⁶³ − 1 would
/// otherwise allocate that many blades (found by `fuzz_inputs`).
#[test]
fn a_blade_count_beyond_any_rotor_is_refused() {
    let text = edit(
        &shipped("uh60a.toml"),
        "blade_count = 4             # RTVIB N",
        "blade_count = 9223372036854775807 # RTVIB N",
    );
    let e = error_of("uh60a.toml", text);
    assert_error(
        &e,
        "uh60a.toml",
        "components[0].blade_count",
        &["2 … 24", "9223372036854775807"],
    );
}
