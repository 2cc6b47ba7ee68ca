//! Support code shared by the integration tests, one module per concern; the files of the
//! repository the tests read are named here.

pub mod airframe;
pub mod cli;
pub mod linearize;
pub mod rotor;
pub mod study;
pub mod toy;
pub mod units;
pub mod validation;

use helidyn::aircraft::Model;
use helidyn::rotor::{RotorComponent, RotorRole};
use helidyn::scenario::{Scenario, StartPoint};
use std::path::{Path, PathBuf};

/// A file or folder of the repository, from its path relative to the root.
pub fn repo_path(relative: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(relative)
}

/// A shipped aircraft file, `scenarios/aircraft/<file>`.
pub fn aircraft_path(file: &str) -> PathBuf {
    repo_path("scenarios/aircraft").join(file)
}

/// A shipped aircraft, loaded (a load error is the test's failure, with its message).
pub fn load_aircraft(file: &str) -> Model {
    Model::load(&aircraft_path(file)).unwrap_or_else(|e| panic!("{e}"))
}

/// The one lifting rotor of a single-rotor aircraft (a test's failure if there is none, or
/// several).
pub fn lifting_rotor(model: &Model) -> &RotorComponent {
    let mut lifting = model.rotors_with(RotorRole::Lifting);
    let rotor = lifting.next().expect("the aircraft has a lifting rotor");
    assert!(
        lifting.next().is_none(),
        "the aircraft has one lifting rotor"
    );
    rotor
}

/// The text of the shipped aircraft `file` with `keys` added to its main rotor's table (after
/// its `type` line): `flapping = "dynamic"`, say.
pub fn with_main_rotor_keys(file: &str, keys: &str) -> String {
    let text = std::fs::read_to_string(aircraft_path(file)).unwrap();
    let marker = "type = \"main_rotor\"\n";
    assert!(text.contains(marker), "{file} has a main rotor");
    text.replacen(marker, &format!("{marker}{keys}\n"), 1)
}

/// Where `scenario` starts (its trim found, for a trimmed start; a failure is the test's).
pub fn start_of(scenario: &Scenario) -> StartPoint {
    scenario.start().unwrap_or_else(|e| panic!("{e}"))
}

/// Writes `aircraft` (an aircraft file's text) and a scenario flying it trimmed at 207 ft/s
/// at sea level (the handbook sample's condition, TR 67-63 §10.1.4) for `duration`, at
/// dt = 1 ms, with `extra` appended, into `dir`; the scenario's path.
pub fn write_trimmed_scenario(dir: &Path, aircraft: &str, duration: &str, extra: &str) -> PathBuf {
    std::fs::write(dir.join("aircraft.toml"), aircraft).unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(
        &path,
        format!(
            "aircraft = \"aircraft.toml\"\ndt = \"1 ms\"\nduration = \"{duration}\"\n\
             [initial]\naltitude = \"0 ft\"\ntrim = {{ speed = \"207 ft/s\" }}\n{extra}"
        ),
    )
    .unwrap();
    path
}

/// Flies `scenario` from its start, logging it to `log` (a failure is the test's).
pub fn record(scenario: &Scenario, log: &Path) {
    helidyn::record::record_run(scenario, &start_of(scenario), log, &mut |_| {})
        .unwrap_or_else(|(_, e)| panic!("{e}"));
}
