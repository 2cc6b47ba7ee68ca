//! The `helidyn` command line: `run`, `inspect`, `plot`, `export`, `vibration`, `trim`,
//! `linearize`, `sweep`.

use crate::aircraft::Model;
use crate::atmosphere::{AtmosphereError, TemperatureSpec};
use crate::dynamics::STANDARD_GRAVITY_M_S2;
use crate::export::ExportError;
use crate::input::InputError;
use crate::linearize::LinearizeError;
use crate::log::LogError;
use crate::plot::PlotError;
use crate::scenario::Scenario;
use crate::sim::RunError;
use crate::sweep::{SweepError, SweepPlotError};
use crate::trim::{TrimCondition, TrimError, TrimReport};
use crate::units::{QuantityKind, Temperature, TemperatureDelta, parse_quantity};
use crate::vibration::VibrationError;
use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// The scenario a bare `helidyn run` (and `cargo run --release`) flies.
pub const DEFAULT_SCENARIO: &str = "scenarios/handbook-b1c-pulse.toml";

#[derive(Debug, Parser)]
#[command(
    name = "helidyn",
    version,
    about = "Time-domain nonlinear helicopter flight simulator"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Fly a scenario and write its MCAP log.
    Run {
        /// Scenario file (default: the shipped default scenario).
        scenario: Option<PathBuf>,
        /// Output MCAP file (default: the scenario's `log.path`, or logs/<scenario>.mcap).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Also draw the handbook-style time histories beside the log (<log>.png).
        #[arg(long)]
        plot: bool,
    },
    /// Draw time histories from a log: by default θ, φ, ψ, u, v, w and the control input.
    Plot {
        file: PathBuf,
        /// `topic:field` series to draw instead, e.g. `/components/main_rotor:a1_deg`.
        #[arg(long, num_args = 1.., value_delimiter = ',')]
        channels: Vec<String>,
        /// Output figure, `.png` or `.svg`.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Print the channels, schemas, message counts, time range and metadata of an MCAP log.
    Inspect { file: PathBuf },
    /// Write channels of a log to a CSV file: `time_s`, then one `topic:field` column per
    /// field; one row per distinct log time, a cell empty where its channel has no message at
    /// that time.
    Export {
        file: PathBuf,
        /// Output CSV file.
        #[arg(long)]
        csv: PathBuf,
        /// Topics (all their fields) or `topic:field` items; default every helidyn channel.
        #[arg(long, num_args = 1.., value_delimiter = ',')]
        channels: Vec<String>,
    },
    /// Print a run's vibration per n/rev (1 … 8) in x, y, z and resultant, in g, from its
    /// `/vibration` channel over whole revolutions.
    Vibration {
        file: PathBuf,
        /// Station in body axes from the c.g. (x forward, y right, z down), e.g.
        /// `153in,-20in,32in` (default: the station the run logged).
        #[arg(long, allow_hyphen_values = true)]
        station: Option<String>,
        /// Whole revolutions analysed.
        #[arg(long, default_value_t = 4)]
        revolutions: usize,
        /// Start of the analysis, e.g. `6s` (default: the last revolutions of the run).
        #[arg(long, allow_hyphen_values = true)]
        start: Option<String>,
    },
    /// Trim an aircraft at a flight condition and print controls, attitudes, flapping, inflow,
    /// rotor forces, torque and power.
    Trim {
        aircraft: PathBuf,
        #[command(flatten)]
        condition: ConditionArgs,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Trim, then linearize about the trim: A and B, stability and control derivatives,
    /// characteristic equations with Routh's criteria, roots and modes.
    Linearize {
        aircraft: PathBuf,
        #[command(flatten)]
        condition: ConditionArgs,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
        /// Also linearize with every finite-difference step halved and report the largest
        /// relative change of a derivative.
        #[arg(long)]
        check_steps: bool,
        /// `on`: also close the aircraft's [sas] channels and report the augmented system.
        #[arg(long, value_enum, default_value = "off")]
        sas: OnOff,
        /// Also report each component's share (main rotor, tail rotor, fuselage, tailplane,
        /// fin, interference, other) of every derivative.
        #[arg(long)]
        by_component: bool,
        /// Draw the roots in the complex plane (a root locus for a speed sweep), `.png` or
        /// `.svg`.
        #[arg(long)]
        plot: Option<PathBuf>,
    },
    /// Fly every case of a sweep file in parallel, one summary CSV row per case; finished
    /// cases in an existing output of the same plan are skipped. `helidyn sweep merge` joins
    /// shard outputs.
    Sweep(SweepArgs),
}

#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    /// Sweep file.
    file: Option<PathBuf>,
    /// Summary CSV (default: logs/sweeps/<sweep>.csv, or <sweep>.shard-<i>-of-<n>.csv).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Run only cases i, i + n, i + 2n, … (0 ≤ i < n), for array jobs: `--shard 3/16`.
    #[arg(long)]
    shard: Option<String>,
    /// Also write each case's MCAP log, into <output>-logs/.
    #[arg(long)]
    logs: bool,
    /// Worker threads (default: one per core).
    #[arg(long)]
    threads: Option<usize>,
    /// Also draw vibration per harmonic against the first numeric parameter (RTVIB Figure 2
    /// style) beside the CSV (<output>.png).
    #[arg(long)]
    plot: bool,
    /// Start over: replace an existing output (and its plan record) instead of resuming it.
    #[arg(long)]
    restart: bool,
    /// Exit with code 1 when a case of the shard failed (default: 0, the failures counted in
    /// the summary line and written in their rows).
    #[arg(long)]
    fail_on_case_error: bool,
}

#[derive(Debug, Subcommand)]
enum SweepCommand {
    /// Join shard summaries into one CSV sorted by case.
    Merge {
        inputs: Vec<PathBuf>,
        #[arg(short, long)]
        output: PathBuf,
    },
}

/// A switch on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OnOff {
    On,
    Off,
}

/// A flight condition on the command line; every value takes a unit (`160kt`, `4000ft`).
#[derive(Debug, clap::Args)]
pub struct ConditionArgs {
    /// True airspeed, e.g. `160kt`, `207ft/s`; for `linearize` also a sweep START..END:STEP,
    /// e.g. `0kt..160kt:20kt`.
    #[arg(long, allow_hyphen_values = true)]
    speed: String,
    /// Pressure altitude.
    #[arg(long, default_value = "0 m", allow_hyphen_values = true)]
    altitude: String,
    /// Outside air temperature (absolute), e.g. `95degF`; default ISA.
    #[arg(long, conflicts_with = "isa_offset", allow_hyphen_values = true)]
    temperature: Option<String>,
    /// Temperature offset from ISA, e.g. `20K`.
    #[arg(long, allow_hyphen_values = true)]
    isa_offset: Option<String>,
    /// Rate of climb, e.g. `500ft/min`.
    #[arg(long, default_value = "0 m/s", allow_hyphen_values = true)]
    climb: String,
    /// Sideslip angle, positive with the wind from the right.
    #[arg(long, default_value = "0 deg", allow_hyphen_values = true)]
    sideslip: String,
    /// Turn rate, positive to the right, e.g. `3deg/s`.
    #[arg(long, default_value = "0 deg/s", allow_hyphen_values = true)]
    turn_rate: String,
}

/// Parses one command-line quantity, naming the option on error.
fn quantity(option: &str, text: &str, kind: QuantityKind) -> Result<f64, CliError> {
    parse_quantity(text, kind).map_err(|e| CliError::Usage(format!("--{option}: {e}")))
}

impl ConditionArgs {
    pub fn condition(&self) -> Result<TrimCondition, CliError> {
        let speed = quantity("speed", &self.speed, QuantityKind::VELOCITY)?;
        self.condition_at(speed)
    }

    /// The condition with the airspeed given (for a sweep, whose `--speed` is a range).
    pub fn condition_at(&self, airspeed_m_s: f64) -> Result<TrimCondition, CliError> {
        let temperature = match (&self.temperature, &self.isa_offset) {
            (Some(t), _) => TemperatureSpec::Absolute(Temperature::from_si(quantity(
                "temperature",
                t,
                QuantityKind::TEMPERATURE,
            )?)),
            (None, Some(d)) => TemperatureSpec::IsaOffset(TemperatureDelta::from_si(quantity(
                "isa-offset",
                d,
                QuantityKind::TEMPERATURE_DELTA,
            )?)),
            (None, None) => TemperatureSpec::Standard,
        };
        let pressure_altitude_m = quantity("altitude", &self.altitude, QuantityKind::LENGTH)?;
        // Air that the atmosphere model has is part of a valid condition.
        crate::atmosphere::isa(pressure_altitude_m, temperature).map_err(|e| {
            let option = match (&e, temperature) {
                (AtmosphereError::PressureAltitudeOutOfRange { .. }, _)
                | (_, TemperatureSpec::Standard) => "altitude",
                (_, TemperatureSpec::Absolute(_)) => "temperature",
                (_, TemperatureSpec::IsaOffset(_)) => "isa-offset",
            };
            CliError::Usage(format!("--{option}: {e}"))
        })?;
        Ok(TrimCondition {
            airspeed_m_s,
            pressure_altitude_m,
            temperature,
            climb_rate_m_s: quantity("climb", &self.climb, QuantityKind::VELOCITY)?,
            sideslip_rad: quantity("sideslip", &self.sideslip, QuantityKind::ANGLE)?,
            turn_rate_rad_s: quantity(
                "turn-rate",
                &self.turn_rate,
                QuantityKind::ANGULAR_VELOCITY,
            )?,
        })
    }
}

/// What went wrong in a command. The exit code follows the kind ([`CliError::is_input`]), the
/// same rule for every command: 2 for bad input (a file that is missing, malformed, empty or
/// not MCAP, a bad key, value or option, air outside the atmosphere model, an output path that
/// is a folder or an input file, a sweep output of another plan or being written by another
/// sweep), 1 for a run that diverged or an analysis that failed or found nothing (no trim, no
/// periodic forcing in a log), for an output that could not be written, and for
/// `sweep --fail-on-case-error` with failed cases.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// An input file (aircraft, scenario, sweep, or a file it includes) is missing or wrong.
    #[error(transparent)]
    Input(#[from] InputError),
    /// A bad command-line value.
    #[error("{0}")]
    Usage(String),
    /// The run stopped early; its log is finalized up to there.
    #[error("{error}; the log up to that point is in {}", log.display())]
    Run { error: RunError, log: PathBuf },
    #[error(transparent)]
    Log(#[from] LogError),
    #[error(transparent)]
    Plot(#[from] PlotError),
    #[error(transparent)]
    Export(#[from] ExportError),
    /// The log given to `vibration` cannot be read.
    #[error("{}: {source}", path.display())]
    VibrationLog {
        path: PathBuf,
        source: Box<LogError>,
    },
    #[error(transparent)]
    Vibration(#[from] VibrationError),
    /// No trim at the condition, for `trim` or before a linearization.
    #[error("{}: {command} at {speed}: {source}", aircraft.display())]
    Trim {
        aircraft: PathBuf,
        command: &'static str,
        speed: String,
        source: TrimError,
    },
    #[error("{}: linearize at {speed}: {source}", aircraft.display())]
    Linearize {
        aircraft: PathBuf,
        speed: String,
        source: LinearizeError,
    },
    #[error("{}: no speed of the sweep trimmed", aircraft.display())]
    NoSpeedTrimmed { aircraft: PathBuf },
    #[error(transparent)]
    Sweep(#[from] SweepError),
    #[error(transparent)]
    SweepPlot(#[from] SweepPlotError),
    #[error(transparent)]
    Json(#[from] serde_json::Error),
    /// An output path that is a folder or one of the command's input files.
    #[error("{option} {}: {reason}", path.display())]
    OutputPath {
        option: &'static str,
        path: PathBuf,
        reason: String,
    },
    /// `sweep --fail-on-case-error` with failed cases.
    #[error("{failed} of the shard's {cases} cases failed (their rows in {} say why)", output.display())]
    CasesFailed {
        failed: usize,
        cases: usize,
        output: PathBuf,
    },
}

impl CliError {
    /// Whether the error is bad input (exit code 2) rather than a run, analysis or output
    /// that failed (exit code 1). Each error type answers for its own variants; the matches
    /// on the others' enums list every variant, so that a new one gets its kind decided.
    pub fn is_input(&self) -> bool {
        match self {
            CliError::Input(_) | CliError::Usage(_) | CliError::OutputPath { .. } => true,
            CliError::CasesFailed { .. } => false,
            CliError::Run { error, .. } => match error {
                // The scenario, not the flight, was at fault.
                RunError::Invalid { .. } => true,
                RunError::Diverged { .. } | RunError::Sink(_) => false,
            },
            CliError::Log(e) => e.is_input(),
            CliError::VibrationLog { source, .. } => source.is_input(),
            CliError::Plot(e) => e.is_input(),
            CliError::Export(e) => e.is_input(),
            // The log was opened before the analysis ([`vibration`]); what is left is an
            // analysis that found nothing: too short, no forcing, no rotor.
            CliError::Vibration(e) => match e {
                VibrationError::TooShort(_) | VibrationError::Log(_) | VibrationError::NoRotor => {
                    false
                }
            },
            CliError::Trim { source, .. } => match source {
                // Air outside the atmosphere model, an aircraft without what a control moves.
                TrimError::Atmosphere(_) | TrimError::NoEffect { .. } => true,
                // A condition no attitude can fly (a climb faster than the airspeed) is a trim
                // that has no solution.
                TrimError::InvalidCondition(_)
                | TrimError::Saturated { .. }
                | TrimError::NotConverged { .. } => false,
            },
            CliError::Linearize { .. } | CliError::NoSpeedTrimmed { .. } | CliError::Json(_) => {
                false
            }
            CliError::Sweep(e) => e.is_input(),
            CliError::SweepPlot(e) => e.is_input(),
        }
    }

    pub fn exit_code(&self) -> ExitCode {
        ExitCode::from(if self.is_input() { 2 } else { 1 })
    }
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => run(None, None, false),
        Some(Command::Run {
            scenario,
            output,
            plot,
        }) => run(scenario, output, plot),
        Some(Command::Plot {
            file,
            channels,
            output,
        }) => draw(&file, &channels, &output),
        Some(Command::Inspect { file }) => inspect(&file),
        Some(Command::Export {
            file,
            csv,
            channels,
        }) => export(&file, &channels, &csv),
        Some(Command::Vibration {
            file,
            station,
            revolutions,
            start,
        }) => vibration(&file, station.as_deref(), revolutions, start.as_deref()),
        Some(Command::Trim {
            aircraft,
            condition,
            json,
        }) => trim(&aircraft, &condition, json),
        Some(Command::Linearize {
            aircraft,
            condition,
            json,
            check_steps,
            sas,
            by_component,
            plot,
        }) => linearize(
            &aircraft,
            &condition,
            LinearizeOutputs {
                json,
                check_steps,
                sas: sas == OnOff::On,
                by_component,
            },
            plot.as_deref(),
        ),
        Some(Command::Sweep(args)) => sweep(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}

/// Refuses to write `output` (given by `option`) where it would replace a folder or one of
/// the command's `inputs`: the same file however it is named (`./`, `..`, a symbolic or hard
/// link). An output that does not exist yet cannot be an input.
fn check_output(option: &'static str, output: &Path, inputs: &[&Path]) -> Result<(), CliError> {
    let refuse = |reason: String| CliError::OutputPath {
        option,
        path: output.to_path_buf(),
        reason,
    };
    if output.is_dir() {
        return Err(refuse("is a folder: give a file name".into()));
    }
    if let Some(input) = inputs
        .iter()
        .find(|input| same_file::is_same_file(output, input).unwrap_or(false))
    {
        return Err(refuse(format!(
            "is the input {}: an output never replaces an input; give another name",
            input.display()
        )));
    }
    Ok(())
}

/// The default scenario, found from the working directory or, failing that, from the source
/// tree the binary was built from (so `cargo run` works from anywhere in the repository).
fn default_scenario() -> PathBuf {
    let here = PathBuf::from(DEFAULT_SCENARIO);
    if here.is_file() {
        return here;
    }
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_SCENARIO);
    if built.is_file() { built } else { here }
}

fn run(scenario: Option<PathBuf>, output: Option<PathBuf>, plot: bool) -> Result<(), CliError> {
    let path = scenario.unwrap_or_else(default_scenario);
    let scenario = Scenario::load(&path)?;
    let start = scenario.start().map_err(|source| CliError::Trim {
        aircraft: path.clone(),
        command: "initial.trim",
        speed: scenario.trim_condition().map_or_else(String::new, |c| {
            format!("{:.1} kt", c.airspeed_m_s / crate::units::KT_M_S)
        }),
        source,
    })?;
    let option = if output.is_some() { "-o" } else { "log.path" };
    let out = output.unwrap_or_else(|| scenario.log_path.clone());
    let inputs = [path.as_path(), scenario.model.source_path.as_path()];
    check_output(option, &out, &inputs)?;
    let figure = out.with_extension("png");
    if plot {
        check_output("--plot", &figure, &inputs)?;
    }
    let started = Instant::now();
    let progress = indicatif::ProgressBar::hidden();
    let mut shown = false;
    let mut on_progress = |fraction: f64| {
        // Only runs longer than about a second get a bar.
        if !shown && started.elapsed().as_secs_f64() > 0.7 && fraction < 0.8 {
            progress.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            progress.set_length(1000);
            shown = true;
        }
        progress.set_position((fraction * 1000.0) as u64);
    };
    let outcome = crate::record::record_run(&scenario, &start, &out, &mut on_progress);
    progress.finish_and_clear();
    let wall_s = started.elapsed().as_secs_f64();
    let (stats, failure) = match outcome {
        Ok(stats) => (stats, None),
        Err((stats, e)) => (stats, Some(e)),
    };
    let us_per_step = if stats.steps > 0 {
        wall_s * 1e6 / stats.steps as f64
    } else {
        0.0
    };
    let cost = &stats.rotor_cost;
    print_stdout(format_args!(
        "simulated {:.3} s in {} steps, {:.3} s wall, {:.2} µs/step, {:.2} ms per simulated \
         second, {:.1}× real time; rotor: {} solves, {:.2} iterations and {:.2} sweeps per \
         solve, {} warm starts fell back -> {}\n",
        stats.simulated_s,
        stats.steps,
        wall_s,
        us_per_step,
        wall_s * 1e3 / stats.simulated_s.max(1e-9),
        stats.simulated_s / wall_s.max(1e-9),
        cost.solves,
        cost.iterations_per_solve(),
        cost.sweeps as f64 / (cost.solves + cost.sensitivity_solves).max(1) as f64,
        cost.fallbacks,
        out.display()
    ));
    if plot {
        draw(&out, &[], &figure)?;
    }
    match failure {
        None => Ok(()),
        Some(error) => Err(CliError::Run { error, log: out }),
    }
}

fn inspect(file: &Path) -> Result<(), CliError> {
    let summary = crate::log::summarize(file)?;
    print_stdout(format_args!("{summary}"));
    Ok(())
}

fn export(log: &Path, channels: &[String], out: &Path) -> Result<(), CliError> {
    check_output("--csv", out, &[log])?;
    let summary = crate::export::export_csv(log, channels, out)?;
    eprintln!("{summary}");
    Ok(())
}

fn vibration(
    file: &Path,
    station: Option<&str>,
    revolutions: usize,
    start: Option<&str>,
) -> Result<(), CliError> {
    let station = match station {
        None => None,
        Some(text) => {
            let parts: Vec<&str> = text.split(',').collect();
            if parts.len() != 3 {
                return Err(CliError::Usage(format!(
                    "--station: give x,y,z with units, e.g. 153in,-20in,32in; got {text:?}"
                )));
            }
            let mut r = nalgebra::Vector3::zeros();
            for (i, p) in parts.iter().enumerate() {
                r[i] = quantity("station", p.trim(), QuantityKind::LENGTH)?;
            }
            Some(r)
        }
    };
    let start_s = match start {
        Some(t) => Some(quantity("start", t, QuantityKind::TIME)?),
        None => None,
    };
    let window = crate::vibration::AnalysisWindow {
        revolutions,
        start_s,
    };
    // Opened first, up to its first vibration message, so that a missing, empty or non-MCAP
    // file, or one damaged before any vibration message could be read, is told apart, as bad
    // input, from a log that holds no vibration.
    let log_error = |source| CliError::VibrationLog {
        path: file.to_path_buf(),
        source: Box::new(source),
    };
    let mut messages =
        crate::log::read_topic(file, crate::vibration::VIBRATION_TOPIC).map_err(log_error)?;
    if let Some(Err(defect)) = messages.next() {
        return Err(log_error(defect));
    }
    let table = crate::vibration::from_log(file, station, window)?;
    print_stdout(format_args!("{table}"));
    Ok(())
}

fn trim(aircraft: &Path, args: &ConditionArgs, json: bool) -> Result<(), CliError> {
    let model = Model::load(aircraft)?;
    let condition = args.condition()?;
    let point = crate::trim::trim(&model, &condition, STANDARD_GRAVITY_M_S2).map_err(|source| {
        CliError::Trim {
            aircraft: aircraft.to_path_buf(),
            command: "trim",
            speed: args.speed.clone(),
            source,
        }
    })?;
    let report = TrimReport::new(&model, &point, STANDARD_GRAVITY_M_S2);
    emit(&report, json)?;
    Ok(())
}

/// What `helidyn linearize` reports besides the linearization itself.
struct LinearizeOutputs {
    json: bool,
    /// Linearize again with every step halved and report the largest change.
    check_steps: bool,
    /// Close the aircraft's SAS and report the augmented system.
    sas: bool,
    /// Report each component's share of every derivative.
    by_component: bool,
}

fn linearize(
    aircraft: &Path,
    args: &ConditionArgs,
    outputs: LinearizeOutputs,
    plot: Option<&Path>,
) -> Result<(), CliError> {
    use crate::linearize::{
        LinearizationReport, SasReport, SpeedRange, StepSizes, derivatives_by_component, linearize,
        step_convergence, sweep,
    };
    let LinearizeOutputs {
        json,
        check_steps,
        sas,
        by_component,
    } = outputs;
    let model = Model::load(aircraft)?;
    let failed = |source| CliError::Linearize {
        aircraft: aircraft.to_path_buf(),
        speed: args.speed.clone(),
        source,
    };
    if sas && model.sas.channels().is_empty() {
        return Err(CliError::Usage(format!(
            "--sas on: {} has no [sas] channels",
            aircraft.display()
        )));
    }
    if let Some(out) = plot {
        check_output("--plot", out, &[aircraft])?;
        crate::plot::PlotFormat::from_path(out)?;
    }
    let range = SpeedRange::is_range(&args.speed)
        .then(|| SpeedRange::parse(&args.speed))
        .transpose()
        .map_err(|e| CliError::Usage(format!("--speed: {e}")))?;
    let steps = StepSizes::default();
    let speeds = match range {
        Some(r) => r.speeds(),
        None => vec![quantity("speed", &args.speed, QuantityKind::VELOCITY)?],
    };
    let condition = args.condition_at(speeds[0])?;
    let draw = |result: &crate::linearize::Sweep| -> Result<(), CliError> {
        if let Some(out) = plot {
            crate::plot::draw_root_locus(result, out)?;
            eprintln!("roots -> {}", out.display());
        }
        Ok(())
    };
    let swept = || {
        sweep(
            &model,
            &condition,
            &speeds,
            STANDARD_GRAVITY_M_S2,
            &steps,
            sas,
        )
    };
    if range.is_some() {
        if check_steps || by_component {
            return Err(CliError::Usage(format!(
                "{} applies to one speed, not a sweep",
                if check_steps {
                    "--check-steps"
                } else {
                    "--by-component"
                }
            )));
        }
        let result = swept();
        emit(&result, json)?;
        draw(&result)?;
        return if result.succeeded() == 0 {
            Err(CliError::NoSpeedTrimmed {
                aircraft: aircraft.to_path_buf(),
            })
        } else {
            Ok(())
        };
    }
    let point = crate::trim::trim(&model, &condition, STANDARD_GRAVITY_M_S2).map_err(|source| {
        CliError::Trim {
            aircraft: aircraft.to_path_buf(),
            command: "linearize",
            speed: args.speed.clone(),
            source,
        }
    })?;
    let lin = linearize(&model, &point, STANDARD_GRAVITY_M_S2, &steps).map_err(failed)?;
    let analysis = lin.analyse().map_err(failed)?;
    let mut report = LinearizationReport::new(&model, &lin, &analysis);
    if sas {
        let closed = lin.analyse_with_sas(&model.sas).map_err(failed)?;
        report.sas = Some(SasReport::new(&closed));
    }
    if by_component {
        let shares = derivatives_by_component(&model, &lin).map_err(failed)?;
        report = report.with_components(&shares);
    }
    emit(&report, json)?;
    if check_steps {
        let (name, change) =
            step_convergence(&model, &point, STANDARD_GRAVITY_M_S2, &steps).map_err(failed)?;
        eprintln!(
            "halving every step changes the derivatives by at most {:.3e} (relative, {name})",
            change
        );
    }
    if plot.is_some() {
        draw(&swept())?;
    }
    Ok(())
}

/// Prints `value` as pretty JSON or as its text form, each ending in one newline.
fn emit<T: serde::Serialize + std::fmt::Display>(value: &T, json: bool) -> Result<(), CliError> {
    let text = if json {
        serde_json::to_string_pretty(value)?
    } else {
        value.to_string()
    };
    print_stdout(format_args!("{}\n", text.trim_end_matches('\n')));
    Ok(())
}

/// Writes to standard output; a closed pipe (`helidyn ... | head`) ends the output quietly
/// instead of panicking as `println!` does.
fn print_stdout(text: std::fmt::Arguments) {
    use std::io::Write;
    let _ = std::io::stdout().lock().write_fmt(text);
}

fn draw(log: &Path, channels: &[String], output: &Path) -> Result<(), CliError> {
    check_output("-o", output, &[log])?;
    let summary = crate::plot::plot_log(log, channels, output)?;
    eprintln!("{summary}");
    Ok(())
}

/// Reads `--shard i/n`.
fn shard(text: &str) -> Result<(usize, usize), CliError> {
    let bad = || {
        CliError::Usage(format!(
            "--shard {text}: expected i/n with 0 ≤ i < n, e.g. 3/16"
        ))
    };
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n) = (i.trim().parse::<usize>(), n.trim().parse::<usize>());
    match (i, n) {
        (Ok(i), Ok(n)) if i < n => Ok((i, n)),
        _ => Err(bad()),
    }
}

fn sweep(args: SweepArgs) -> Result<(), CliError> {
    use crate::sweep::{SweepOptions, SweepPlan, merge, run_sweep};
    if let Some(SweepCommand::Merge { inputs, output }) = args.command {
        let given: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
        check_output("-o", &output, &given)?;
        check_output("-o", &crate::sweep::record_path(&output), &given)?;
        let rows = merge(&inputs, &output)?;
        print_stdout(format_args!("{rows} cases -> {}\n", output.display()));
        return Ok(());
    }
    let file = args
        .file
        .ok_or_else(|| CliError::Usage("sweep: give a sweep file (or `sweep merge`)".into()))?;
    let shard = args.shard.as_deref().map(shard).transpose()?;
    let plan = SweepPlan::load(&file)?;
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "sweep".into());
    let output = args.output.unwrap_or_else(|| {
        let name = match shard {
            Some((i, n)) => format!("{stem}.shard-{i}-of-{n}.csv"),
            None => format!("{stem}.csv"),
        };
        PathBuf::from("logs/sweeps").join(name)
    });
    let log_dir = args.logs.then(|| {
        let mut name = output.file_stem().unwrap_or_default().to_os_string();
        name.push("-logs");
        output.with_file_name(name)
    });
    let inputs = [
        file.as_path(),
        plan.scenario_path.as_path(),
        plan.aircraft_path.as_path(),
    ];
    check_output("-o", &output, &inputs)?;
    check_output("-o", &crate::sweep::record_path(&output), &inputs)?;
    let figure = output.with_extension("png");
    if args.plot {
        check_output("--plot", &figure, &inputs)?;
    }
    if let Some(dir) = &log_dir
        && dir.is_file()
    {
        return Err(CliError::OutputPath {
            option: "--logs",
            path: dir.clone(),
            reason: "is a file, not a folder".into(),
        });
    }
    // The case logs go into the folder under names of their own; an input kept there could
    // be one of them, so none may be.
    if let Some(dir) = &log_dir
        && let Some(input) = inputs.iter().find(|input| {
            input
                .parent()
                .is_some_and(|p| same_file::is_same_file(p, dir).unwrap_or(false))
        })
    {
        return Err(CliError::OutputPath {
            option: "--logs",
            path: dir.clone(),
            reason: format!(
                "holds the input {}: the case logs written there could replace it; move the \
                 input or give another -o",
                input.display()
            ),
        });
    }
    let options = SweepOptions {
        output: output.clone(),
        restart: args.restart,
        shard,
        log_dir,
        threads: args.threads,
        progress: std::io::IsTerminal::is_terminal(&std::io::stderr()),
    };
    let started = Instant::now();
    let summary = run_sweep(&plan, &options)?;
    let wall_s = started.elapsed().as_secs_f64();
    if args.plot {
        crate::sweep::plot_summary(&output, &figure, plan.parameters.len())?;
        eprintln!("vibration figure -> {}", figure.display());
    }
    let discarded = if summary.discarded > 0 {
        format!(
            ", discarded {} rows not of this plan (their cases ran again)",
            summary.discarded
        )
    } else {
        String::new()
    };
    print_stdout(format_args!(
        "{} cases ({} in this shard): ran {}, skipped {} already done{discarded}; {} failed; {:.1} s wall, {:.2} cases/s -> {}\n",
        summary.cases,
        summary.in_shard,
        summary.ran,
        summary.skipped,
        summary.failed,
        wall_s,
        summary.ran as f64 / wall_s.max(1e-9),
        output.display()
    ));
    if args.fail_on_case_error && summary.failed > 0 {
        return Err(CliError::CasesFailed {
            failed: summary.failed,
            cases: summary.in_shard,
            output,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    //! The exit-code rule on errors made by the library calls the commands make.
    use super::*;

    fn code(error: impl Into<CliError>) -> u8 {
        if error.into().is_input() { 2 } else { 1 }
    }

    #[test]
    fn unreadable_logs_and_wrong_requests_are_input() {
        let dir = tempfile::tempdir().unwrap();
        let missing = dir.path().join("missing.mcap");
        let empty = dir.path().join("empty.mcap");
        std::fs::write(&empty, b"").unwrap();
        for log in [&missing, &empty] {
            assert_eq!(code(crate::log::summarize(log).unwrap_err()), 2);
            let figure = dir.path().join("figure.svg");
            assert_eq!(
                code(crate::plot::plot_log(log, &[], &figure).unwrap_err()),
                2
            );
            let table = dir.path().join("table.csv");
            assert_eq!(
                code(crate::export::export_csv(log, &[], &table).unwrap_err()),
                2
            );
        }
        let figure = dir.path().join("figure.jpg");
        assert_eq!(
            code(crate::plot::plot_log(&empty, &[], &figure).unwrap_err()),
            2
        );
    }

    #[test]
    fn foreign_sweep_summaries_are_input_and_unwritable_outputs_are_not() {
        let dir = tempfile::tempdir().unwrap();
        let foreign = dir.path().join("foreign.csv");
        std::fs::write(&foreign, "a,b\n1,2\n").unwrap();
        let out = dir.path().join("merged.csv");
        let merge = crate::sweep::merge;
        assert_eq!(code(merge(&[foreign], &out).unwrap_err()), 2);
        assert_eq!(code(merge(&[], &out).unwrap_err()), 2);
        // No file can be written under a file: the output, not the input, is at fault.
        let file = dir.path().join("file");
        std::fs::write(&file, "").unwrap();
        let first = dir.path().join("first.csv");
        std::fs::write(&first, "case,status\n0,ok\n").unwrap();
        let inputs = crate::sweep::Fingerprint::of("sweep", "scenario", "aircraft");
        let record = crate::sweep::PlanRecord::new(&inputs, 1, None);
        crate::sweep::write_record(&first, &record).unwrap();
        let error = merge(&[first], &file.join("merged.csv")).unwrap_err();
        assert!(matches!(error, SweepError::WriteCsv { .. }), "{error}");
        assert_eq!(code(error), 1);
    }

    #[test]
    fn failed_runs_and_trims_are_not_input() {
        let run = CliError::Run {
            error: RunError::Diverged {
                time_s: 1.0,
                reason: "NaN".into(),
            },
            log: PathBuf::from("run.mcap"),
        };
        assert_eq!(code(run), 1);
        let aircraft =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/aircraft/rigid-body.toml");
        let model = Model::load(&aircraft).unwrap();
        // Climbing faster than the airspeed: no trim exists.
        let condition = TrimCondition {
            climb_rate_m_s: 25.0,
            ..TrimCondition::level(5.0, 0.0)
        };
        let error = crate::trim::trim(&model, &condition, STANDARD_GRAVITY_M_S2).unwrap_err();
        let trim = CliError::Trim {
            aircraft,
            command: "trim",
            speed: "5 m/s".into(),
            source: error,
        };
        assert_eq!(code(trim), 1);
    }
}
