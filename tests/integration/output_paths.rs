//! Outputs never replace inputs (issue 18, item 3): every command refuses an output path that
//! is one of its input files, however it is named (the same name, `./`, a symbolic link, a hard
//! link), or a folder, with exit code 2, one line naming the output, and the input untouched.

use crate::common::aircraft_path;
use crate::common::study::Study;

/// The command is refused with exit code 2, names `output` and `why`, and leaves every file of
/// `untouched` as it was.
fn refused(study: &Study, args: &[&str], output: &str, why: &str, untouched: &[&str]) {
    let before: Vec<Vec<u8>> = untouched
        .iter()
        .map(|f| std::fs::read(study.path(f)).unwrap())
        .collect();
    let (code, _, stderr) = study.helidyn(args);
    assert_eq!(code, 2, "{args:?}: {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    assert!(
        stderr.contains(output) && stderr.contains(why),
        "{args:?}: names {output} and {why:?}: {stderr}"
    );
    for (file, bytes) in untouched.iter().zip(before) {
        assert_eq!(
            std::fs::read(study.path(file)).unwrap(),
            bytes,
            "{args:?}: {file}"
        );
    }
}

const INPUT: &str = "is the input";

#[test]
fn run_refuses_its_scenario_and_aircraft_as_its_log_and_a_folder() {
    let study = Study::new();
    let inputs = ["scenario.toml", "aircraft.toml"];
    // The case, and the aircraft.
    refused(
        &study,
        &["run", "scenario.toml", "-o", "scenario.toml"],
        "scenario.toml",
        INPUT,
        &inputs,
    );
    refused(
        &study,
        &["run", "scenario.toml", "-o", "./aircraft.toml"],
        "aircraft.toml",
        INPUT,
        &inputs,
    );
    // The scenario's own `log.path` naming the scenario.
    study.write(
        "self.toml",
        &crate::common::study::SCENARIO.replace("run.mcap", "self.toml"),
    );
    refused(
        &study,
        &["run", "self.toml"],
        "self.toml",
        INPUT,
        &["self.toml"],
    );
    // A symbolic and a hard link to the scenario.
    std::os::unix::fs::symlink(study.path("scenario.toml"), study.path("link.mcap")).unwrap();
    refused(
        &study,
        &["run", "scenario.toml", "-o", "link.mcap"],
        "link.mcap",
        INPUT,
        &inputs,
    );
    std::fs::hard_link(study.path("aircraft.toml"), study.path("hard.mcap")).unwrap();
    refused(
        &study,
        &["run", "scenario.toml", "-o", "hard.mcap"],
        "hard.mcap",
        INPUT,
        &inputs,
    );
    // `--plot` draws `<log>.png`: a scenario of that name is an input too.
    std::fs::copy(study.path("scenario.toml"), study.path("s.png")).unwrap();
    refused(
        &study,
        &["run", "s.png", "-o", "s.mcap", "--plot"],
        "s.png",
        INPUT,
        &["s.png"],
    );
    // A folder: refused before anything flies (today exit 1 and "the log up to that point is
    // in …").
    std::fs::create_dir(study.path("folder")).unwrap();
    refused(
        &study,
        &["run", "scenario.toml", "-o", "folder"],
        "folder",
        "is a folder",
        &inputs,
    );
    let (_, _, stderr) = study.helidyn(&["run", "scenario.toml", "-o", "folder"]);
    assert!(!stderr.contains("up to that point"), "{stderr}");
}

#[test]
fn the_log_commands_refuse_their_log_as_output() {
    let study = Study::new();
    let (code, _, stderr) = study.helidyn(&["run", "scenario.toml"]);
    assert_eq!(code, 0, "{stderr}");
    let log = ["run.mcap"];
    // The case.
    refused(
        &study,
        &["export", "run.mcap", "--csv", "run.mcap"],
        "run.mcap",
        INPUT,
        &log,
    );
    refused(
        &study,
        &["export", "run.mcap", "--csv", "./run.mcap"],
        "run.mcap",
        INPUT,
        &log,
    );
    refused(
        &study,
        &["plot", "run.mcap", "-o", "run.mcap"],
        "run.mcap",
        INPUT,
        &log,
    );
    std::os::unix::fs::symlink(study.path("run.mcap"), study.path("run.svg")).unwrap();
    refused(
        &study,
        &["plot", "run.mcap", "-o", "run.svg"],
        "run.svg",
        INPUT,
        &log,
    );
    std::fs::create_dir(study.path("folder")).unwrap();
    refused(
        &study,
        &["export", "run.mcap", "--csv", "folder"],
        "folder",
        "is a folder",
        &log,
    );
    refused(
        &study,
        &["plot", "run.mcap", "-o", "folder"],
        "folder",
        "is a folder",
        &log,
    );
}

#[test]
fn linearize_refuses_its_aircraft_as_its_figure() {
    let study = Study::new();
    std::fs::copy(
        aircraft_path("handbook-sample.toml"),
        study.path("sample.svg"),
    )
    .unwrap();
    refused(
        &study,
        &[
            "linearize",
            "sample.svg",
            "--speed",
            "100kt",
            "--plot",
            "sample.svg",
        ],
        "sample.svg",
        INPUT,
        &["sample.svg"],
    );
}

#[test]
fn sweep_and_merge_refuse_their_inputs_as_outputs() {
    let study = Study::new();
    let inputs = ["sweep.toml", "scenario.toml", "aircraft.toml"];
    for output in inputs {
        refused(
            &study,
            &["sweep", "sweep.toml", "-o", output],
            output,
            INPUT,
            &inputs,
        );
    }
    std::fs::create_dir(study.path("folder")).unwrap();
    refused(
        &study,
        &["sweep", "sweep.toml", "-o", "folder"],
        "folder",
        "is a folder",
        &inputs,
    );
    let (code, _, stderr) =
        study.helidyn(&["sweep", "sweep.toml", "--shard", "0/2", "-o", "a.csv"]);
    assert_eq!(code, 0, "{stderr}");
    let (code, _, stderr) =
        study.helidyn(&["sweep", "sweep.toml", "--shard", "1/2", "-o", "b.csv"]);
    assert_eq!(code, 0, "{stderr}");
    refused(
        &study,
        &["sweep", "merge", "a.csv", "b.csv", "-o", "b.csv"],
        "b.csv",
        INPUT,
        &["a.csv", "b.csv"],
    );
    let (code, stdout, stderr) =
        study.helidyn(&["sweep", "merge", "a.csv", "b.csv", "-o", "all.csv"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("3 cases"), "{stdout}");
}

#[test]
fn sweep_logs_refuse_a_folder_that_holds_an_input() {
    // `-o out.csv --logs` writes the case logs into `out-logs/`: a sweep file kept there
    // could be replaced by one of them, so the sweep is refused before any case runs.
    let study = Study::new();
    std::fs::create_dir(study.path("out-logs")).unwrap();
    study.write(
        "out-logs/sweep.toml",
        &crate::common::study::SWEEP.replace("\"scenario.toml\"", "\"../scenario.toml\""),
    );
    refused(
        &study,
        &["sweep", "out-logs/sweep.toml", "-o", "out.csv", "--logs"],
        "out-logs",
        "holds the input",
        &["out-logs/sweep.toml", "scenario.toml", "aircraft.toml"],
    );
    assert!(!study.path("out.csv").exists());
}
