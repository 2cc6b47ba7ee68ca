//! Trim-and-linearize sweeps over airspeed, reported as a root-locus table (speed × modes) and,
//! in [`super::locus`], a root-locus picture (issue #5 item 6).
//!
//! `--speed 0kt..160kt:20kt` is START..END:STEP, each with a unit; END is included when a
//! whole number of steps reaches it (to a millionth of a step). Every speed is trimmed from
//! the trim solver's own initial guess, so one speed's failure cannot spoil the next; a speed
//! that does not trim (or linearize) keeps its row, with the reason, and the sweep goes on.
//!
//! Each speed is also linearized with every step halved ([`super::step_convergence`]'s
//! check): where the model is not smooth at the trim (an airframe surface whose flow angle
//! jumps as the flow through it reverses, as in a vertical rotor wake in hover) the
//! derivatives do not converge, and the table marks the row rather than print roots that
//! look as good as the others.
//!
//! The modes are followed from speed to speed ([`super::tracking`]): each keeps one name
//! along the sweep, and the picture joins a mode's roots into one line.

use super::modes::{Mode, ModeKind};
use super::tracking::track_modes;
use super::{LinearizeError, StepSizes, linearize, trim_and_linearize};
use crate::aircraft::Model;
use crate::trim::TrimCondition;
use crate::units::{KT_M_S, QuantityKind, parse_quantity};
use serde::Serialize;
use std::fmt;

/// A halved-step change above this (0.1 %, issue #5's convergence criterion) marks a row.
pub const STEP_CHANGE_LIMIT: f64 = 1e-3;

/// More points than this is a typo (a step in the wrong unit), not a sweep.
pub const MAX_SWEEP_POINTS: usize = 1000;

/// START..END:STEP, m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedRange {
    pub start_m_s: f64,
    pub end_m_s: f64,
    pub step_m_s: f64,
}

/// What is wrong with a `--speed` range.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SpeedRangeError(pub String);

impl fmt::Display for SpeedRangeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} (a sweep is START..END:STEP with units, e.g. 0kt..160kt:20kt)",
            self.0
        )
    }
}

impl std::error::Error for SpeedRangeError {}

impl SpeedRange {
    /// True when `text` is meant as a range (it contains `..`).
    pub fn is_range(text: &str) -> bool {
        text.contains("..")
    }

    /// Parses START..END:STEP.
    pub fn parse(text: &str) -> Result<Self, SpeedRangeError> {
        let err = |m: String| SpeedRangeError(format!("speed range `{text}`: {m}"));
        let Some((start, rest)) = text.split_once("..") else {
            return Err(err("no `..` between START and END".into()));
        };
        let Some((end, step)) = rest.split_once(':') else {
            return Err(err("no `:STEP` after END".into()));
        };
        let read = |what: &str, t: &str| {
            parse_quantity(t.trim(), QuantityKind::VELOCITY)
                .map_err(|e| err(format!("{what}: {e}")))
        };
        let range = Self {
            start_m_s: read("START", start)?,
            end_m_s: read("END", end)?,
            step_m_s: read("STEP", step)?,
        };
        if range.start_m_s < 0.0 {
            return Err(err("START must not be negative".into()));
        }
        if range.end_m_s < range.start_m_s {
            return Err(err("END is below START".into()));
        }
        if range.step_m_s.is_nan() || range.step_m_s <= 0.0 {
            return Err(err("STEP must be positive".into()));
        }
        let n = range.count();
        if n > MAX_SWEEP_POINTS {
            return Err(err(format!(
                "{n} speeds; at most {MAX_SWEEP_POINTS} (is STEP in the unit meant?)"
            )));
        }
        Ok(range)
    }

    fn count(&self) -> usize {
        ((self.end_m_s - self.start_m_s) / self.step_m_s + 1e-6).floor() as usize + 1
    }

    /// The speeds, START first, m/s.
    pub fn speeds(&self) -> Vec<f64> {
        (0..self.count())
            .map(|i| self.start_m_s + i as f64 * self.step_m_s)
            .collect()
    }
}

/// One speed of a sweep: its modes, or why there are none.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepPoint {
    pub airspeed_m_s: f64,
    pub airspeed_kt: f64,
    /// Why this speed has no modes (the trim's or the linearizer's error).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The derivative that changed most when every step was halved, and by how much
    /// (relative); above [`STEP_CHANGE_LIMIT`] the roots are not to be trusted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_check: Option<StepCheck>,
    /// Of the system swept (with the SAS closed when the sweep says so), [re, im].
    pub eigenvalues: Vec<[f64; 2]>,
    pub modes: Vec<Mode>,
}

/// The largest relative change of a derivative between the default and the halved steps.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepCheck {
    pub derivative: String,
    pub relative_change: f64,
}

impl StepCheck {
    pub fn converged(&self) -> bool {
        self.relative_change <= STEP_CHANGE_LIMIT
    }
}

/// A sweep's result, in speed order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sweep {
    pub aircraft: String,
    /// Whether the SAS channels were closed.
    pub sas: bool,
    pub points: Vec<SweepPoint>,
}

impl Sweep {
    /// Speeds that trimmed and linearized.
    pub fn succeeded(&self) -> usize {
        self.points.iter().filter(|p| p.error.is_none()).count()
    }
}

/// Trims and linearizes `model` at each of `speeds` (m/s) with the rest of `condition`, and
/// names the modes of the bare aircraft or, with `sas`, of the aircraft with its SAS closed.
pub fn sweep(
    model: &Model,
    condition: &TrimCondition,
    speeds: &[f64],
    gravity_m_s2: f64,
    steps: &StepSizes,
    sas: bool,
) -> Sweep {
    let mut points: Vec<SweepPoint> = speeds
        .iter()
        .map(|&v| {
            let at = TrimCondition {
                airspeed_m_s: v,
                ..*condition
            };
            let modes = trim_and_linearize(model, &at, gravity_m_s2, steps).and_then(|lin| {
                let half = linearize(model, &lin.trim, gravity_m_s2, &steps.scaled(0.5))?;
                let (derivative, relative_change) = half.largest_relative_change(&lin);
                let check = StepCheck {
                    derivative,
                    relative_change,
                };
                if sas {
                    let s = lin.analyse_with_sas(&model.sas)?;
                    Ok((s.equation.roots, s.modes, check))
                } else {
                    let a = lin.analyse()?;
                    Ok((a.coupled.roots, a.modes, check))
                }
            });
            let (error, eigenvalues, modes, step_check) = match modes {
                Ok((roots, modes, check)) => (
                    None,
                    roots.iter().map(|r| [r.re, r.im]).collect(),
                    modes,
                    Some(check),
                ),
                Err(e) => (Some(reason(&e)), Vec::new(), Vec::new(), None),
            };
            SweepPoint {
                airspeed_m_s: v,
                airspeed_kt: v / KT_M_S,
                error,
                step_check,
                eigenvalues,
                modes,
            }
        })
        .collect();
    let mut modes: Vec<Vec<Mode>> = points
        .iter_mut()
        .map(|p| std::mem::take(&mut p.modes))
        .collect();
    track_modes(&mut modes);
    for (p, m) in points.iter_mut().zip(modes) {
        p.modes = m;
    }
    Sweep {
        aircraft: model.name.clone(),
        sas,
        points,
    }
}

fn reason(e: &LinearizeError) -> String {
    match e {
        LinearizeError::Trim(t) => format!("trim: {t}"),
        other => other.to_string(),
    }
}

/// Column order of the root-locus table and the picture's legend.
pub const LOCUS_KINDS: [ModeKind; 12] = [
    ModeKind::Phugoid,
    ModeKind::ShortPeriod,
    ModeKind::Pitch,
    ModeKind::Heave,
    ModeKind::Roll,
    ModeKind::DutchRoll,
    ModeKind::Spiral,
    ModeKind::Yaw,
    ModeKind::Heading,
    ModeKind::Inflow,
    ModeKind::Sas,
    ModeKind::Other,
];

/// A column heading for a kind of mode.
pub fn kind_label(kind: ModeKind) -> &'static str {
    match kind {
        ModeKind::Phugoid => "phugoid",
        ModeKind::ShortPeriod => "pitch-heave",
        ModeKind::Pitch => "pitch",
        ModeKind::Heave => "heave",
        ModeKind::Roll => "roll",
        ModeKind::DutchRoll => "Dutch roll",
        ModeKind::Spiral => "spiral",
        ModeKind::Yaw => "yaw",
        ModeKind::Heading => "heading",
        ModeKind::Inflow => "inflow",
        ModeKind::Sas => "SAS",
        ModeKind::Other => "other",
    }
}

fn root(m: &Mode) -> String {
    if m.is_oscillatory() {
        format!("{:.4}±{:.4}i", m.real_per_s, m.imag_rad_s)
    } else {
        format!("{:.4}", m.real_per_s)
    }
}

impl fmt::Display for Sweep {
    /// The root-locus table: one row per speed, one column per kind of mode present (several
    /// roots of one kind share their cell, separated by spaces), in 1/s with pairs as re±im i.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kinds: Vec<ModeKind> = LOCUS_KINDS
            .into_iter()
            .filter(|k| *k != ModeKind::Heading)
            .filter(|k| {
                self.points
                    .iter()
                    .any(|p| p.modes.iter().any(|m| m.kind == *k))
            })
            .collect();
        let cells: Vec<Vec<String>> = self
            .points
            .iter()
            .map(|p| {
                kinds
                    .iter()
                    .map(|k| {
                        let roots: Vec<String> =
                            p.modes.iter().filter(|m| m.kind == *k).map(root).collect();
                        if roots.is_empty() {
                            "-".into()
                        } else {
                            roots.join(" ")
                        }
                    })
                    .collect()
            })
            .collect();
        let widths: Vec<usize> = kinds
            .iter()
            .enumerate()
            .map(|(j, k)| {
                cells
                    .iter()
                    .map(|row| row[j].chars().count())
                    .chain([kind_label(*k).len()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        writeln!(
            f,
            "Root locus of {}{} (roots in 1/s; pairs re±im i, +i root shown)",
            self.aircraft,
            if self.sas { ", SAS on" } else { "" }
        )?;
        write!(f, "{:>8} {:>8}", "V kt", "V m/s")?;
        for (k, w) in kinds.iter().zip(&widths) {
            write!(f, "  {:>w$}", kind_label(*k))?;
        }
        writeln!(f, "  steps halved")?;
        for (p, row) in self.points.iter().zip(&cells) {
            write!(f, "{:>8.1} {:>8.2}", p.airspeed_kt, p.airspeed_m_s)?;
            match &p.error {
                Some(e) => write!(f, "  {e}")?,
                None => {
                    for (c, w) in row.iter().zip(&widths) {
                        write!(f, "  {c:>w$}")?;
                    }
                    if let Some(c) = &p.step_check {
                        write!(f, "  {:.1e}", c.relative_change)?;
                        if !c.converged() {
                            write!(f, " NOT CONVERGED ({})", c.derivative)?;
                        }
                    }
                }
            }
            writeln!(f)?;
        }
        if self
            .points
            .iter()
            .any(|p| p.step_check.as_ref().is_some_and(|c| !c.converged()))
        {
            writeln!(
                f,
                "NOT CONVERGED: halving the finite-difference steps changed a derivative by more than {:.1} %; the model is not smooth there (typically an airframe surface in a reversing flow, e.g. the rotor wake in hover) and those roots are not reliable.",
                STEP_CHANGE_LIMIT * 100.0
            )?;
        }
        Ok(())
    }
}
