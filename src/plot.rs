//! Time-history plots of a run's MCAP log, laid out like the step and pulse responses of the
//! USAAVLABS *Stability and Control Handbook for Helicopters* (1967, §10.1.4, Figures 5 and 6):
//! one panel per series, stacked, sharing one time axis in seconds.
//!
//! # What is drawn
//! [`plot_log`] reads the log once ([`crate::log::read_messages`]) and keeps only the requested
//! fields. With no channels requested it draws the handbook layout: θ, φ, ψ (`/derived`), u, v,
//! w (`/state`) and the pilot's control input: the `/pilot_demand` fields that vary during the
//! run, or all four when none does (a trim run), so the figure always shows what was applied.
//!
//! # Formats
//! The figure is always drawn once, as SVG, by plotters' SVG backend. A `.svg` output is that
//! text. A `.png` output is the same SVG rasterized by resvg, with text set in DejaVu Sans that is
//! compiled into the binary (the `dejavu` crate): no system font, fontconfig or network is
//! consulted, so the PNG is the same on every machine, CI included. DejaVu Sans is under the
//! Bitstream Vera fonts licence (DejaVu's changes are public domain), which allows embedding and
//! redistribution but asks that its notice travel with copies of the font: a binary release
//! should ship the `LICENSE` from the `dejavu` crate's `assets/dejavu-fonts-ttf-2.37/`.
//!
//! # Long runs
//! A 15-s run logged at 1 kHz has 15 001 samples per series, far more than a panel has pixel
//! columns. A series with more than [`POINTS_PER_COLUMN`] points per pixel column of its panel is
//! decimated before drawing: each column keeps its first, lowest, highest and last sample, in time
//! order (the "M4" reduction). The drawn line then covers exactly the pixels the full series would,
//! so peaks and pulse edges survive, and the SVG stays small. [`SeriesSummary::drawn_points`]
//! tells how many points were drawn.
//!
//! # Damaged logs
//! A truncated log (a run that was killed) is plotted up to the last complete message, and
//! [`PlotSummary::truncated`] says why it ended; an empty, non-MCAP or unreadable file is an
//! error, as is a requested channel that is missing or has no messages.

use std::{
    collections::{BTreeMap, HashMap},
    fmt,
    path::{Path, PathBuf},
    sync::{Arc, OnceLock},
};

use plotters::{
    coord::Shift,
    prelude::*,
    style::text_anchor::{HPos, Pos, VPos},
};
use resvg::{tiny_skia, usvg};

use crate::log::{LogError, read_messages, summarize};

/// Default figure width in pixels (SVG user units; the PNG has the same size).
pub const DEFAULT_WIDTH_PX: u32 = 1000;
/// Default height of one panel's plotting area plus its margins, in pixels.
pub const DEFAULT_PANEL_HEIGHT_PX: u32 = 130;
/// A series with more points than this per pixel column of its panel is decimated (see the
/// module documentation): four is what the first/min/max/last reduction keeps.
pub const POINTS_PER_COLUMN: usize = 4;

/// Figure sizes outside these bounds are rejected: smaller cannot hold the labels, larger is a
/// typo that would allocate gigabytes for the PNG.
const WIDTH_RANGE_PX: std::ops::RangeInclusive<u32> = 300..=8000;
const PANEL_HEIGHT_RANGE_PX: std::ops::RangeInclusive<u32> = 60..=2000;
const MAX_HEIGHT_PX: u32 = 32_000;

/// Layout, in pixels.
const TITLE_HEIGHT_PX: u32 = 34;
const X_AXIS_HEIGHT_PX: u32 = 46;
const Y_LABEL_AREA_PX: u32 = 100;
const RIGHT_MARGIN_PX: u32 = 28;
/// Space between panels: a y tick label on a frame's edge sticks out by half its height (about
/// 6 px), so two of them on either side of a gap must still fit.
const PANEL_GAP_PX: u32 = 14;
const FONT: &str = "sans-serif";
/// Plotters font sizes; its SVG backend writes `font-size` as this divided by 1.24.
const TITLE_FONT: f64 = 19.0;
const TICK_FONT: f64 = 15.0;
const DESC_FONT: f64 = 16.0;

/// The colour of every data line (a dark blue that prints well in greyscale too).
pub const LINE_RGB: (u8, u8, u8) = (0x1f, 0x4e, 0xa8);
const LINE_COLOUR: RGBColor = RGBColor(LINE_RGB.0, LINE_RGB.1, LINE_RGB.2);
const LINE_WIDTH_PX: u32 = 2;
const GRID_COLOUR: RGBColor = RGBColor(0xd4, 0xd4, 0xd4);
const FRAME_COLOUR: RGBColor = RGBColor(0x40, 0x40, 0x40);

/// Values larger in magnitude than this are left out of the drawing (and counted in
/// [`SeriesSummary::unplotted`]): they only appear in diverged runs, and an axis spanning them
/// would flatten everything else and overflow the tick arithmetic.
const VALUE_LIMIT: f64 = 1e100;

/// The family name of the embedded font, which usvg resolves `sans-serif` to.
const EMBEDDED_FAMILY: &str = "DejaVu Sans";

/// The handbook Figure 5/6 attitude and velocity channels, in panel order.
const DEFAULT_CHANNELS: [(&str, &str); 6] = [
    ("/derived", "theta_deg"),
    ("/derived", "phi_deg"),
    ("/derived", "psi_deg"),
    ("/state", "u_m_s"),
    ("/state", "v_m_s"),
    ("/state", "w_m_s"),
];
/// Where the pilot's control input is logged, and its fields in panel order.
const CONTROL_TOPIC: &str = "/pilot_demand";
const CONTROL_FIELDS: [&str; 4] = [
    "collective_deg",
    "lon_cyclic_deg",
    "lat_cyclic_deg",
    "pedal_deg",
];

/// The image format, chosen by the output file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotFormat {
    Svg,
    Png,
}

impl PlotFormat {
    /// `.svg` or `.png` (any case); anything else is [`PlotError::UnsupportedFormat`].
    pub fn from_path(path: &Path) -> Result<Self, PlotError> {
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match extension.as_str() {
            "svg" => Ok(Self::Svg),
            "png" => Ok(Self::Png),
            _ => Err(PlotError::UnsupportedFormat {
                path: path.to_path_buf(),
                extension,
            }),
        }
    }
}

impl fmt::Display for PlotFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Svg => "SVG",
            Self::Png => "PNG",
        })
    }
}

/// One plotted series: a numeric field of the messages on a topic.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ChannelSpec {
    pub topic: String,
    /// As listed by [`crate::log::TopicMessage::scalar_field_names`]: nested fields are dotted.
    pub field: String,
}

impl ChannelSpec {
    pub fn new(topic: impl Into<String>, field: impl Into<String>) -> Self {
        Self {
            topic: topic.into(),
            field: field.into(),
        }
    }

    /// Parses `topic:field`, e.g. `/components/main_rotor:a1_deg`. The split is at the last
    /// colon because field names never hold one, while a topic might.
    pub fn parse(spec: &str) -> Result<Self, PlotError> {
        match spec.trim().rsplit_once(':') {
            Some((topic, field)) if !topic.is_empty() && !field.is_empty() => {
                Ok(Self::new(topic, field))
            }
            _ => Err(PlotError::BadChannel {
                spec: spec.to_owned(),
            }),
        }
    }
}

impl fmt::Display for ChannelSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.topic, self.field)
    }
}

/// Figure size and title; [`Default`] is what [`plot_log`] uses.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotOptions {
    pub width_px: u32,
    /// Height given to each panel; the figure adds a title strip and the time-axis labels.
    pub panel_height_px: u32,
    /// Text above the panels; `None` for the log's file name.
    pub title: Option<String>,
}

impl Default for PlotOptions {
    fn default() -> Self {
        Self {
            width_px: DEFAULT_WIDTH_PX,
            panel_height_px: DEFAULT_PANEL_HEIGHT_PX,
            title: None,
        }
    }
}

/// A rectangle of the figure in pixels, `left..right` × `top..bottom` (right and bottom
/// exclusive), with the origin at the top-left corner as in the PNG.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelRect {
    pub left: u32,
    pub top: u32,
    pub right: u32,
    pub bottom: u32,
}

impl PixelRect {
    pub fn width(&self) -> u32 {
        self.right.saturating_sub(self.left)
    }

    pub fn height(&self) -> u32 {
        self.bottom.saturating_sub(self.top)
    }
}

/// What was drawn for one series.
#[derive(Debug, Clone, PartialEq)]
pub struct SeriesSummary {
    pub channel: ChannelSpec,
    /// Messages read on the channel.
    pub samples: usize,
    /// Points in the drawn line: `samples - unplotted` unless the series was decimated.
    pub drawn_points: usize,
    /// Samples left out because they are NaN, infinite or beyond ±1e100.
    pub unplotted: usize,
    /// Range of the plotted values (`NaN` if there were none).
    pub min: f64,
    pub max: f64,
    /// The panel's plotting area (inside the frame, without the axis labels).
    pub plot_area: PixelRect,
}

/// What [`plot_log`] wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotSummary {
    pub output: PathBuf,
    pub format: PlotFormat,
    pub width_px: u32,
    pub height_px: u32,
    /// The shared time axis, in seconds of log time.
    pub time_range_s: (f64, f64),
    /// In panel order, top to bottom.
    pub series: Vec<SeriesSummary>,
    /// `Some(why)` if the log is truncated or damaged: the panels hold every complete message
    /// before the defect.
    pub truncated: Option<String>,
}

impl fmt::Display for PlotSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}: {} {}×{} px, {} panels, {:.3} s to {:.3} s",
            self.output.display(),
            self.format,
            self.width_px,
            self.height_px,
            self.series.len(),
            self.time_range_s.0,
            self.time_range_s.1
        )?;
        for s in &self.series {
            write!(f, "  {}: {} samples", s.channel, s.samples)?;
            if s.drawn_points != s.samples - s.unplotted {
                write!(f, ", {} points drawn (min/max per pixel)", s.drawn_points)?;
            }
            if s.unplotted > 0 {
                write!(f, ", {} non-finite or out-of-range left out", s.unplotted)?;
            }
            writeln!(f)?;
        }
        if let Some(reason) = &self.truncated {
            writeln!(
                f,
                "WARNING: the log is truncated or damaged; plotted everything before the defect \
                 ({reason})"
            )?;
        }
        Ok(())
    }
}

/// Why a plot could not be made. Every variant names the file or channel at fault.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error(
        "plot output {}: unsupported file extension {extension:?}; use .svg or .png",
        path.display()
    )]
    UnsupportedFormat { path: PathBuf, extension: String },

    #[error("channel {spec:?} is not of the form topic:field (e.g. /derived:theta_deg)")]
    BadChannel { spec: String },

    #[error("plot options: {reason}")]
    BadOptions { reason: String },

    /// The log could not be opened or read (missing, empty, not MCAP, undecodable message).
    #[error(transparent)]
    Log(#[from] LogError),

    #[error(
        "MCAP log {}: no topic {topic:?}; its topics are: {}",
        path.display(),
        list(available)
    )]
    UnknownTopic {
        path: PathBuf,
        topic: String,
        available: Vec<String>,
    },

    #[error(
        "MCAP log {}: topic {topic:?} has no numeric field {field:?}; its fields are: {}",
        path.display(),
        list(available)
    )]
    UnknownField {
        path: PathBuf,
        topic: String,
        field: String,
        available: Vec<String>,
    },

    #[error(
        "MCAP log {}: channel {channel} has no messages{}",
        path.display(),
        truncated.as_ref().map(|r| format!(" (the log is truncated: {r})")).unwrap_or_default()
    )]
    NoMessages {
        path: PathBuf,
        channel: String,
        truncated: Option<String>,
    },

    #[error("plot output {}: drawing failed: {reason}", path.display())]
    Draw { path: PathBuf, reason: String },

    #[error("plot output {}: cannot rasterize the figure: {reason}", path.display())]
    Render { path: PathBuf, reason: String },

    #[error("plot output {}: {action}: {source}", path.display())]
    Io {
        path: PathBuf,
        action: &'static str,
        #[source]
        source: std::io::Error,
    },
}

fn list(items: &[String]) -> String {
    if items.is_empty() {
        "(none)".to_owned()
    } else {
        items.join(", ")
    }
}

/// Plots `channels` (`topic:field` strings; empty for the handbook layout) of the MCAP log `log`
/// into `out`, an `.svg` or `.png` file, at the default size.
pub fn plot_log(log: &Path, channels: &[String], out: &Path) -> Result<PlotSummary, PlotError> {
    let specs = channels
        .iter()
        .map(|c| ChannelSpec::parse(c))
        .collect::<Result<Vec<_>, _>>()?;
    plot_log_with(log, &specs, out, &PlotOptions::default())
}

/// [`plot_log`] with parsed channels and explicit options.
pub fn plot_log_with(
    log: &Path,
    channels: &[ChannelSpec],
    out: &Path,
    options: &PlotOptions,
) -> Result<PlotSummary, PlotError> {
    // Checked before the log is read: a bad extension should not cost a scan of a large file.
    let format = PlotFormat::from_path(out)?;
    check_options(
        options,
        channels
            .len()
            .max(DEFAULT_CHANNELS.len() + CONTROL_FIELDS.len()),
    )?;
    let loaded = if channels.is_empty() {
        load_default(log)?
    } else {
        load(log, channels)?
    };
    let title = options.title.clone().unwrap_or_else(|| {
        log.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| log.display().to_string())
    });
    let title = match &loaded.truncated {
        Some(_) => format!("{title} (truncated log)"),
        None => title,
    };
    let figure = draw_svg(&loaded.columns, options, &title).map_err(|reason| PlotError::Draw {
        path: out.to_path_buf(),
        reason,
    })?;
    write_figure(out, format, figure.svg, figure.width_px, figure.height_px)?;
    Ok(PlotSummary {
        output: out.to_path_buf(),
        format,
        width_px: figure.width_px,
        height_px: figure.height_px,
        time_range_s: figure.time_range_s,
        series: figure.series,
        truncated: loaded.truncated,
    })
}

/// Writes an SVG figure to `out` as `format` (rasterized for PNG, see the module notes),
/// creating the folder. Also used by the linearizer's root-locus picture.
pub(crate) fn write_figure(
    out: &Path,
    format: PlotFormat,
    svg: String,
    width_px: u32,
    height_px: u32,
) -> Result<(), PlotError> {
    let bytes = match format {
        PlotFormat::Svg => svg.into_bytes(),
        PlotFormat::Png => {
            svg_to_png(&svg, width_px, height_px).map_err(|reason| PlotError::Render {
                path: out.to_path_buf(),
                reason,
            })?
        }
    };
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io {
            path: dir.to_path_buf(),
            action: "cannot create the output folder",
            source,
        })?;
    }
    std::fs::write(out, bytes).map_err(|source| PlotError::Io {
        path: out.to_path_buf(),
        action: "cannot write file",
        source,
    })?;
    Ok(())
}

fn check_options(options: &PlotOptions, panels: usize) -> Result<(), PlotError> {
    let bad = |reason: String| Err(PlotError::BadOptions { reason });
    if !WIDTH_RANGE_PX.contains(&options.width_px) {
        return bad(format!(
            "width {} px is outside {}..={} px",
            options.width_px,
            WIDTH_RANGE_PX.start(),
            WIDTH_RANGE_PX.end()
        ));
    }
    if !PANEL_HEIGHT_RANGE_PX.contains(&options.panel_height_px) {
        return bad(format!(
            "panel height {} px is outside {}..={} px",
            options.panel_height_px,
            PANEL_HEIGHT_RANGE_PX.start(),
            PANEL_HEIGHT_RANGE_PX.end()
        ));
    }
    let height = figure_height(panels, options.panel_height_px);
    if height > u64::from(MAX_HEIGHT_PX) {
        return bad(format!(
            "{panels} panels of {} px make a figure {height} px tall, more than {MAX_HEIGHT_PX} px",
            options.panel_height_px
        ));
    }
    Ok(())
}

fn figure_height(panels: usize, panel_height_px: u32) -> u64 {
    u64::from(TITLE_HEIGHT_PX)
        + panels as u64 * u64::from(panel_height_px)
        + u64::from(X_AXIS_HEIGHT_PX)
}

/// One series as read from the log.
#[derive(Debug, Clone)]
struct Column {
    spec: ChannelSpec,
    times_s: Vec<f64>,
    values: Vec<f64>,
}

struct Loaded {
    columns: Vec<Column>,
    truncated: Option<String>,
}

/// The handbook layout: attitudes, velocities, and the control input that moved.
fn load_default(log: &Path) -> Result<Loaded, PlotError> {
    let mut specs: Vec<ChannelSpec> = DEFAULT_CHANNELS
        .iter()
        .map(|(t, f)| ChannelSpec::new(*t, *f))
        .collect();
    specs.extend(
        CONTROL_FIELDS
            .iter()
            .map(|f| ChannelSpec::new(CONTROL_TOPIC, *f)),
    );
    let mut loaded = load(log, &specs)?;
    let varies = |c: &Column| {
        c.spec.topic == CONTROL_TOPIC && {
            let (lo, hi) = finite_range(&c.values);
            // Pilot demands are scripted, so a held input is exactly constant; the tolerance
            // only absorbs round-off from degree conversion.
            hi - lo > 1e-9 * hi.abs().max(lo.abs()).max(1.0)
        }
    };
    if loaded.columns.iter().any(varies) {
        loaded
            .columns
            .retain(|c| c.spec.topic != CONTROL_TOPIC || varies(c));
    }
    Ok(loaded)
}

/// How to pick the wanted fields out of the messages of one schema on one topic.
struct FieldLookup {
    /// Per wanted column on this topic: (column index, index into `scalar_values`).
    picks: Vec<(usize, usize)>,
}

/// Reads every requested channel in one pass over the log.
fn load(log: &Path, specs: &[ChannelSpec]) -> Result<Loaded, PlotError> {
    let mut columns: Vec<Column> = specs
        .iter()
        .map(|spec| Column {
            spec: spec.clone(),
            times_s: Vec::new(),
            values: Vec::new(),
        })
        .collect();
    let mut by_topic: HashMap<&str, Vec<usize>> = HashMap::new();
    for (i, spec) in specs.iter().enumerate() {
        by_topic.entry(spec.topic.as_str()).or_default().push(i);
    }
    // Keyed by (topic, schema name): a topic could in principle carry two schemas.
    let mut lookups: HashMap<(String, String), FieldLookup> = HashMap::new();
    let mut truncated = None;

    for message in read_messages(log)? {
        let message = match message {
            Ok(m) => m,
            Err(error @ LogError::Truncated { .. }) => {
                truncated = Some(error.to_string());
                break;
            }
            Err(error) => return Err(error.into()),
        };
        let Some(wanted) = by_topic.get(message.topic()) else {
            continue;
        };
        let key = (message.topic().to_owned(), message.schema_name().to_owned());
        if !lookups.contains_key(&key) {
            let names = message.scalar_field_names()?;
            let mut picks = Vec::with_capacity(wanted.len());
            for &column in wanted {
                let field = &specs[column].field;
                match names.iter().position(|n| n == field) {
                    Some(index) => picks.push((column, index)),
                    None => {
                        return Err(PlotError::UnknownField {
                            path: log.to_path_buf(),
                            topic: specs[column].topic.clone(),
                            field: field.clone(),
                            available: names,
                        });
                    }
                }
            }
            lookups.insert(key.clone(), FieldLookup { picks });
        }
        let values = message.scalar_values()?;
        let time_s = message.log_time_s();
        for &(column, index) in &lookups[&key].picks {
            // The names and values come from the same descriptor, so the index is in range;
            // a mismatch would be a reader bug, reported as a missing value rather than a panic.
            let value = values.get(index).copied().unwrap_or(f64::NAN);
            columns[column].times_s.push(time_s);
            columns[column].values.push(value);
        }
    }

    if let Some(empty) = columns.iter().find(|c| c.values.is_empty()) {
        return Err(missing_channel_error(log, &empty.spec, truncated));
    }
    Ok(Loaded { columns, truncated })
}

/// Tells a topic that is not in the log from one that is but carried no message; needs a second
/// scan, which only the error path pays for.
fn missing_channel_error(log: &Path, spec: &ChannelSpec, truncated: Option<String>) -> PlotError {
    let summary = match summarize(log) {
        Ok(summary) => summary,
        Err(error) => return error.into(),
    };
    if summary.channel(&spec.topic).is_some() {
        PlotError::NoMessages {
            path: log.to_path_buf(),
            channel: spec.to_string(),
            truncated,
        }
    } else {
        let mut available: Vec<String> = summary.channels.iter().map(|c| c.topic.clone()).collect();
        available.sort();
        available.dedup();
        PlotError::UnknownTopic {
            path: log.to_path_buf(),
            topic: spec.topic.clone(),
            available,
        }
    }
}

/// Whether a value can be drawn (see [`VALUE_LIMIT`]).
fn plottable(v: f64) -> bool {
    v.is_finite() && v.abs() <= VALUE_LIMIT
}

/// (min, max) of the plottable values; (NaN, NaN) if there are none.
fn finite_range(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .copied()
        .filter(|v| plottable(*v))
        .fold((f64::NAN, f64::NAN), |(lo, hi), v| (lo.min(v), hi.max(v)))
}

/// The y axis of a panel: the data range with 8 % margins, so that extremes (a pulse's top)
/// stand clear of the frame; a constant series is centred.
fn y_axis(lo: f64, hi: f64) -> (f64, f64) {
    if lo.is_nan() || hi.is_nan() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let scale = hi.abs().max(lo.abs());
    if span <= 1e-12 * scale.max(f64::MIN_POSITIVE) || span == 0.0 {
        let pad = if scale > 0.0 { 0.05 * scale } else { 1.0 };
        return (lo - pad, hi + pad);
    }
    (lo - 0.08 * span, hi + 0.08 * span)
}

/// Reduces `points` (time-sorted) to at most [`POINTS_PER_COLUMN`] per pixel column: the
/// first, lowest, highest and last point of each column, in time order. Series short enough to
/// draw whole are returned unchanged.
fn decimate(points: Vec<(f64, f64)>, t0: f64, t1: f64, columns: usize) -> Vec<(f64, f64)> {
    let columns = columns.max(1);
    if points.len() <= POINTS_PER_COLUMN * columns || t1 <= t0 {
        return points;
    }
    let column_of = |t: f64| {
        let x = (t - t0) / (t1 - t0) * columns as f64;
        // `as` saturates, and NaN maps to 0: out-of-range times land in the edge columns.
        (x.floor() as usize).min(columns - 1)
    };
    let mut out = Vec::with_capacity(POINTS_PER_COLUMN * columns);
    let mut start = 0;
    while start < points.len() {
        let column = column_of(points[start].0);
        let mut end = start + 1;
        while end < points.len() && column_of(points[end].0) == column {
            end += 1;
        }
        let bucket = &points[start..end];
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in bucket.iter().enumerate() {
            if p.1 < bucket[lo].1 {
                lo = i;
            }
            if p.1 > bucket[hi].1 {
                hi = i;
            }
        }
        let mut keep = [0, lo.min(hi), lo.max(hi), bucket.len() - 1];
        keep.sort_unstable();
        let mut previous = None;
        for k in keep {
            if previous != Some(k) {
                out.push(bucket[k]);
                previous = Some(k);
            }
        }
        start = end;
    }
    out
}

/// Number of decimals that tell apart ticks `step` apart.
fn decimals_for(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 2;
    }
    (-step.log10().floor()).clamp(0.0, 9.0) as usize
}

/// Tick label text: fixed-point for everyday magnitudes, exponent form for very large or small
/// ones, and never "-0".
fn tick_label(value: f64, decimals: usize, span: f64) -> String {
    let magnitude = value.abs().max(span.abs());
    let text = if magnitude >= 1e6 || (magnitude > 0.0 && magnitude < 1e-4) {
        format!("{value:.2e}")
    } else {
        format!("{value:.decimals$}")
    };
    let is_zero = text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if is_zero && text.starts_with('-') {
        text[1..].to_owned()
    } else {
        text
    }
}

struct Figure {
    svg: String,
    width_px: u32,
    height_px: u32,
    time_range_s: (f64, f64),
    series: Vec<SeriesSummary>,
}

type DrawResult<T> = Result<T, String>;

fn draw_error<E: std::error::Error + Send + Sync>(
    error: plotters::drawing::DrawingAreaErrorKind<E>,
) -> String {
    error.to_string()
}

/// Draws every column into one SVG document.
fn draw_svg(columns: &[Column], options: &PlotOptions, title: &str) -> DrawResult<Figure> {
    let width_px = options.width_px;
    let height = figure_height(columns.len(), options.panel_height_px);
    let height_px = u32::try_from(height).map_err(|_| format!("figure height {height} px"))?;

    let (mut t0, mut t1) = columns
        .iter()
        .flat_map(|c| c.times_s.iter().copied())
        .filter(|t| t.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| {
            (lo.min(t), hi.max(t))
        });
    if !(t0.is_finite() && t1.is_finite()) {
        (t0, t1) = (0.0, 1.0);
    }
    let time_range_s = (t0, t1);
    if t1 <= t0 {
        t1 = t0 + 1.0;
    }
    let t_decimals = decimals_for((t1 - t0) / 10.0);
    let t_span = t1 - t0;

    let mut svg = String::new();
    let mut series = Vec::with_capacity(columns.len());
    {
        let root = SVGBackend::with_string(&mut svg, (width_px, height_px)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (title_area, mut rest) = root.split_vertically(TITLE_HEIGHT_PX);
        title_area
            .draw_text(
                title,
                &(FONT, TITLE_FONT)
                    .into_font()
                    .color(&BLACK)
                    .pos(Pos::new(HPos::Left, VPos::Center)),
                (Y_LABEL_AREA_PX as i32, TITLE_HEIGHT_PX as i32 / 2 + 2),
            )
            .map_err(draw_error)?;

        for (i, column) in columns.iter().enumerate() {
            let last = i + 1 == columns.len();
            let panel_height = options.panel_height_px + if last { X_AXIS_HEIGHT_PX } else { 0 };
            let (panel, below) = rest.split_vertically(panel_height);
            rest = below;
            series.push(draw_panel(&panel, column, (t0, t1), last, |t| {
                tick_label(*t, t_decimals, t_span)
            })?);
        }
        root.present().map_err(draw_error)?;
    }
    Ok(Figure {
        svg,
        width_px,
        height_px,
        time_range_s,
        series,
    })
}

/// One panel: frame, grid, tick labels, the field name as the y-axis label, and the line.
fn draw_panel(
    panel: &DrawingArea<SVGBackend<'_>, Shift>,
    column: &Column,
    (t0, t1): (f64, f64),
    with_time_axis: bool,
    time_label: impl Fn(&f64) -> String,
) -> DrawResult<SeriesSummary> {
    let (lo, hi) = finite_range(&column.values);
    let (y0, y1) = y_axis(lo, hi);
    let y_decimals = decimals_for((y1 - y0) / 4.0);
    let y_span = y1 - y0;

    let mut chart = ChartBuilder::on(panel)
        .margin_top(PANEL_GAP_PX)
        .margin_right(RIGHT_MARGIN_PX)
        .x_label_area_size(if with_time_axis { X_AXIS_HEIGHT_PX } else { 0 })
        .y_label_area_size(Y_LABEL_AREA_PX)
        .build_cartesian_2d(t0..t1, y0..y1)
        .map_err(draw_error)?;
    let y_label = |v: &f64| tick_label(*v, y_decimals, y_span);
    let mut mesh = chart.configure_mesh();
    mesh.y_desc(column.spec.field.as_str())
        .x_labels(11)
        .y_labels(5)
        .max_light_lines(0)
        .bold_line_style(GRID_COLOUR.stroke_width(1))
        .axis_style(FRAME_COLOUR.stroke_width(1))
        .label_style((FONT, TICK_FONT).into_font().color(&BLACK))
        .axis_desc_style((FONT, DESC_FONT).into_font().color(&BLACK))
        .x_label_formatter(&time_label)
        .y_label_formatter(&y_label);
    if with_time_axis {
        mesh.x_desc("time_s");
    }
    mesh.draw().map_err(draw_error)?;

    let (x_pixels, y_pixels) = chart.plotting_area().get_pixel_range();
    chart
        .plotting_area()
        .draw(&Rectangle::new(
            [(t0, y0), (t1, y1)],
            FRAME_COLOUR.stroke_width(1),
        ))
        .map_err(draw_error)?;

    let mut points: Vec<(f64, f64)> = column
        .times_s
        .iter()
        .copied()
        .zip(column.values.iter().copied())
        .filter(|(t, v)| t.is_finite() && plottable(*v))
        .collect();
    let unplotted = column.values.len() - points.len();
    if !points.is_sorted_by(|a, b| a.0 <= b.0) {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    let columns = usize::try_from(x_pixels.end - x_pixels.start).unwrap_or(1);
    let points = decimate(points, t0, t1, columns);
    let drawn_points = points.len();
    let line = LINE_COLOUR.stroke_width(LINE_WIDTH_PX);
    if drawn_points == 1 {
        chart
            .draw_series(std::iter::once(Circle::new(points[0], 2, line.filled())))
            .map_err(draw_error)?;
    } else if drawn_points > 1 {
        chart
            .draw_series(LineSeries::new(points, line))
            .map_err(draw_error)?;
    }

    let to_u32 = |v: i32| u32::try_from(v).unwrap_or(0);
    Ok(SeriesSummary {
        channel: column.spec.clone(),
        samples: column.values.len(),
        drawn_points,
        unplotted,
        min: lo,
        max: hi,
        plot_area: PixelRect {
            left: to_u32(x_pixels.start),
            top: to_u32(y_pixels.start),
            right: to_u32(x_pixels.end),
            bottom: to_u32(y_pixels.end),
        },
    })
}

/// The embedded font, parsed once per process: `sans-serif` (what the SVG asks for) and the
/// default family both resolve to it, so text never depends on the machine's fonts.
fn font_database() -> Arc<usvg::fontdb::Database> {
    static DATABASE: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DATABASE
        .get_or_init(|| {
            let mut database = usvg::fontdb::Database::new();
            database.load_font_data(dejavu::sans::regular().to_vec());
            database.set_sans_serif_family(EMBEDDED_FAMILY);
            Arc::new(database)
        })
        .clone()
}

/// Rasterizes the SVG at one pixel per user unit.
fn svg_to_png(svg: &str, width_px: u32, height_px: u32) -> Result<Vec<u8>, String> {
    let options = usvg::Options {
        font_family: EMBEDDED_FAMILY.to_owned(),
        fontdb: font_database(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| e.to_string())?;
    let mut pixmap = tiny_skia::Pixmap::new(width_px, height_px)
        .ok_or_else(|| format!("cannot allocate a {width_px}×{height_px} px image"))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    // Plotters puts 1-px grid lines and frames on integer coordinates; shifting by half a pixel
    // centres them on pixel rows instead of smearing each over two.
    resvg::render(
        &tree,
        tiny_skia::Transform::from_translate(0.5, 0.5),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| e.to_string())
}

/// Topics and fields in a log, for listing what can be plotted.
pub fn plottable_channels(log: &Path) -> Result<BTreeMap<String, Vec<String>>, PlotError> {
    let mut channels: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for message in read_messages(log)? {
        let message = match message {
            Ok(m) => m,
            Err(LogError::Truncated { .. }) => break,
            Err(error) => return Err(error.into()),
        };
        if !channels.contains_key(message.topic()) {
            let names = message.scalar_field_names().unwrap_or_default();
            channels.insert(message.topic().to_owned(), names);
        }
    }
    Ok(channels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_order() {
        let n = 10_000;
        let mut points: Vec<(f64, f64)> = (0..n).map(|i| (i as f64, 0.0)).collect();
        points[1234].1 = 5.0;
        points[7777].1 = -3.0;
        let out = decimate(points, 0.0, (n - 1) as f64, 100);
        assert!(out.len() <= 400);
        assert!(out.contains(&(1234.0, 5.0)));
        assert!(out.contains(&(7777.0, -3.0)));
        assert!(out.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!(out.first().unwrap().0, 0.0);
        assert_eq!(out.last().unwrap().0, (n - 1) as f64);
    }

    #[test]
    fn short_series_are_not_decimated() {
        let points: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, i as f64)).collect();
        assert_eq!(decimate(points.clone(), 0.0, 49.0, 100), points);
    }

    #[test]
    fn tick_labels_are_readable() {
        assert_eq!(tick_label(-0.0001, 2, 1.0), "0.00");
        assert_eq!(tick_label(2.5, 1, 10.0), "2.5");
        assert_eq!(tick_label(3e7, 0, 1e7), "3.00e7");
        assert_eq!(decimals_for(0.25), 1);
        assert_eq!(decimals_for(2.0), 0);
    }

    #[test]
    fn constant_and_empty_series_get_a_usable_axis() {
        assert_eq!(y_axis(f64::NAN, f64::NAN), (-1.0, 1.0));
        assert_eq!(y_axis(0.0, 0.0), (-1.0, 1.0));
        let (lo, hi) = y_axis(10.0, 10.0);
        assert!(lo < 10.0 && hi > 10.0);
    }

    #[test]
    fn channel_specs_split_at_the_last_colon() {
        let spec = ChannelSpec::parse("/components/main_rotor:a1_deg").unwrap();
        assert_eq!(spec.topic, "/components/main_rotor");
        assert_eq!(spec.field, "a1_deg");
        for bad in ["theta_deg", ":theta_deg", "/derived:", ""] {
            assert!(matches!(
                ChannelSpec::parse(bad),
                Err(PlotError::BadChannel { .. })
            ));
        }
    }
}
