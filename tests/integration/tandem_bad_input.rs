//! Bad tandem input: the handbook tandem's aircraft file (scenarios/aircraft/handbook-tandem.toml)
//! edited one mistake at a time, each refused with an error naming the file and the key; and
//! damage on a rotor the aircraft does not have, refused by the scenario.

use crate::common::aircraft_path;
use helidyn::aircraft::Model;
use helidyn::input::InputError;
use helidyn::scenario::Scenario;

fn tandem_text() -> String {
    std::fs::read_to_string(aircraft_path("handbook-tandem.toml")).unwrap()
}

/// The tandem file with `from` replaced by `to` (once; a test's failure if `from` is absent),
/// loaded as if from `edited.toml`: its error.
fn error_of_edit(from: &str, to: &str) -> InputError {
    let text = tandem_text();
    assert!(text.contains(from), "the tandem file has no `{from}`");
    let edited = text.replacen(from, to, 1);
    let path = std::path::Path::new("edited.toml");
    let err = Model::from_text(path, edited).expect_err("the edited file must be refused");
    assert_eq!(err.file, path, "{err}");
    println!("{err}");
    err
}

#[test]
fn the_shipped_tandem_loads_with_two_lifting_rotors() {
    let model =
        Model::load(&aircraft_path("handbook-tandem.toml")).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = model.rotors.iter().map(|r| r.name()).collect();
    assert_eq!(names, ["front", "rear"]);
    assert_eq!(model.interference.len(), 3);
}

#[test]
fn a_mixing_matrix_of_the_wrong_shape_is_refused() {
    // Two rows instead of three.
    let err = error_of_edit(
        "matrix = [[1, -1, 0, 0],        # θ₀ = collective − lon (front down for nose-down)\n          [0,  0, 0, 0],        # B₁ preset only\n",
        "matrix = [[1, -1, 0, 0],\n",
    );
    assert_eq!(err.key, "components[0].mixing.matrix");
    assert!(
        err.message.contains("2 rows") && err.message.contains("3"),
        "{err}"
    );
    // A row of three gains instead of four.
    let err = error_of_edit("[0,  0, 1, -1]]", "[0,  0, 1]]");
    assert_eq!(err.key, "components[1].mixing.matrix[2]");
    assert!(
        err.message.contains("3 gains") && err.message.contains("4"),
        "{err}"
    );
}

#[test]
fn a_control_mapped_to_no_rotor_is_refused() {
    // The pedal column zeroed on the front rotor; the rear rotor then carries it alone, which
    // is allowed ...
    let text = tandem_text()
        .replacen("[0,  0, 1, 1]]", "[0,  0, 1, 0]]", 1)
        .replacen("[0,  0, 1, -1]]", "[0,  0, 1, 0]]", 1);
    // ... but with it zeroed on both, the pilot's pedal moves nothing.
    let err = Model::from_text(std::path::Path::new("edited.toml"), text)
        .expect_err("a pedal that reaches no rotor must be refused");
    println!("{err}");
    assert_eq!(err.key, "components[0].mixing.matrix");
    assert!(err.message.contains("`pedal` reaches no rotor"), "{err}");
}

#[test]
fn two_rotors_with_the_same_name_are_refused() {
    let err = error_of_edit("name = \"rear\"", "name = \"front\"");
    assert_eq!(err.key, "components[1].name");
    assert!(
        err.message.contains("duplicate") && err.message.contains("front"),
        "{err}"
    );
}

#[test]
fn interference_naming_a_missing_part_is_refused() {
    let err = error_of_edit(
        "wake_of = \"front\"\non = \"rear\"",
        "wake_of = \"middle\"\non = \"rear\"",
    );
    assert_eq!(err.key, "interference[0].wake_of");
    assert!(
        err.message.contains("`middle`") && err.message.contains("`front`"),
        "{err}"
    );
    let err = error_of_edit("on = \"rear\"", "on = \"aft\"");
    assert_eq!(err.key, "interference[0].on");
    assert!(err.message.contains("`aft`"), "{err}");
    // A wake acting upstream of its own rotor's solution (the rear on the front) is refused too:
    // the front rotor is solved first.
    let err = error_of_edit(
        "wake_of = \"front\"\non = \"rear\"",
        "wake_of = \"rear\"\non = \"front\"",
    );
    assert_eq!(err.key, "interference[0].on");
    // A part with its own downwash factor is ambiguous with two lifting rotors.
    let err = error_of_edit("downwash = { factor = 0 }", "downwash = { factor = 1 }");
    assert_eq!(err.key, "interference");
    assert!(err.message.contains("`fuselage`"), "{err}");
}

#[test]
fn damage_on_a_rotor_that_does_not_exist_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("damage.toml");
    let text = format!(
        "aircraft = {:?}\ndt = \"1 ms\"\nduration = \"0.01 s\"\n[initial]\naltitude = \"0 ft\"\nu = \"207 ft/s\"\n[controls]\ncollective = \"7 deg\"\n[[damage]]\nrotor = \"middle\"\nblade = 1\ntip_loss = 0.1\n",
        aircraft_path("handbook-tandem.toml").display().to_string()
    );
    std::fs::write(&path, text).unwrap();
    let err = Scenario::load(&path).expect_err("damage on a missing rotor must be refused");
    println!("{err}");
    // The same damage on the rear rotor is accepted.
    let text = std::fs::read_to_string(&path).unwrap();
    let rear = dir.path().join("rear.toml");
    std::fs::write(
        &rear,
        text.replace("rotor = \"middle\"", "rotor = \"rear\""),
    )
    .unwrap();
    let scenario = Scenario::load(&rear).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scenario.damage_at_start.len(), 1);
    assert_eq!(scenario.damage_at_start[0].rotor, "rear");
    assert_eq!(err.file, path);
    assert_eq!(err.key, "damage[0].rotor");
    assert!(
        err.message.contains("`middle`") && err.message.contains("front"),
        "{err}"
    );
    // Without a rotor named, the tandem's damage is ambiguous.
    std::fs::write(
        &path,
        std::fs::read_to_string(&path)
            .unwrap()
            .replace("rotor = \"middle\"\n", ""),
    )
    .unwrap();
    let err =
        Scenario::load(&path).expect_err("damage without a rotor must be refused on a tandem");
    assert_eq!(err.key, "damage[0].rotor");
    assert!(err.message.contains("several main rotors"), "{err}");
}
