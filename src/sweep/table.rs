//! Running a plan into its summary CSV (parallel, resumable, sharded) and merging shards.

use super::case::{CaseRow, metric_columns, run_case};
use super::plan::SweepPlan;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// How to run a plan.
#[derive(Debug, Clone, Default)]
pub struct SweepOptions {
    /// The summary CSV. If it exists with the same columns, its finished cases are skipped.
    pub output: PathBuf,
    /// `(i, n)`: run only the cases whose number is i modulo n.
    pub shard: Option<(usize, usize)>,
    /// Write each case's MCAP log here (`case-00007.mcap`).
    pub log_dir: Option<PathBuf>,
    /// Worker threads (default: one per core).
    pub threads: Option<usize>,
    /// Draw a progress bar on stderr.
    pub progress: bool,
}

/// What a run of a plan did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SweepSummary {
    pub cases: usize,
    pub in_shard: usize,
    pub skipped: usize,
    pub ran: usize,
    pub failed: usize,
}

/// The CSV header of a plan: `case`, `status`, the parameters, the metrics.
pub fn columns(plan: &SweepPlan) -> Vec<String> {
    let mut c = vec!["case".to_string(), "status".to_string()];
    c.extend(plan.parameters.iter().map(|p| p.name.clone()));
    c.extend(metric_columns());
    c
}

fn io(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

/// Rows of a summary CSV by case number, each row all its cells.
type Rows = BTreeMap<usize, Vec<String>>;

/// Reads a summary CSV: its header and rows.
fn read_rows(path: &Path) -> Result<(Vec<String>, Rows), String> {
    let mut reader = csv::Reader::from_path(path).map_err(|e| io(path, e))?;
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| io(path, e))?
        .iter()
        .map(String::from)
        .collect();
    if header.first().map(String::as_str) != Some("case") {
        return Err(io(
            path,
            "not a helidyn sweep summary (no `case` column first)",
        ));
    }
    let mut rows = BTreeMap::new();
    for (line, record) in reader.records().enumerate() {
        // A row cut short by an interrupted write is dropped.
        let Ok(record) = record else { continue };
        if record.len() != header.len() {
            continue;
        }
        let case = record[0].parse::<usize>().map_err(|_| {
            io(
                path,
                format!("row {}: case `{}` is not a number", line + 2, &record[0]),
            )
        })?;
        rows.insert(case, record.iter().map(String::from).collect());
    }
    Ok((header, rows))
}

/// Writes `rows` sorted by case to `path`, through a temporary file and a rename, so a reader
/// never sees half a file.
fn write_sorted(
    path: &Path,
    header: &[String],
    rows: &BTreeMap<usize, Vec<String>>,
) -> Result<(), String> {
    let tmp = path.with_extension("csv.tmp");
    {
        let mut w = csv::Writer::from_path(&tmp).map_err(|e| io(&tmp, e))?;
        w.write_record(header).map_err(|e| io(&tmp, e))?;
        for row in rows.values() {
            w.write_record(row).map_err(|e| io(&tmp, e))?;
        }
        w.flush().map_err(|e| io(&tmp, e))?;
    }
    std::fs::rename(&tmp, path).map_err(|e| io(path, e))
}

fn row_cells(row: &CaseRow) -> Vec<String> {
    let mut cells = vec![row.case.to_string(), row.status.clone()];
    cells.extend(row.parameters.iter().cloned());
    cells.extend(row.metrics.iter().cloned());
    cells
}

/// Runs the plan's cases (those of the shard, less those already in the output), appending each
/// row to the output as it finishes, then rewrites the output sorted by case.
pub fn run_sweep(plan: &SweepPlan, options: &SweepOptions) -> Result<SweepSummary, String> {
    let header = columns(plan);
    let out = &options.output;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    }
    if let Some(dir) = &options.log_dir {
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    }
    let mut finished = BTreeMap::new();
    if out.is_file() {
        let (existing, rows) = read_rows(out)?;
        if existing != header {
            return Err(io(
                out,
                "exists with other columns (another sweep?); remove it or choose another output",
            ));
        }
        finished = rows;
    }
    // Rewritten before appending: drops a row cut short by a killed run (its case runs again).
    write_sorted(out, &header, &finished)?;
    let in_shard: Vec<_> = plan
        .cases
        .iter()
        .filter(|c| options.shard.is_none_or(|(i, n)| c.index % n == i))
        .collect();
    let todo: Vec<_> = in_shard
        .iter()
        .filter(|c| !finished.contains_key(&c.index))
        .copied()
        .collect();
    let file = OpenOptions::new()
        .append(true)
        .open(out)
        .map_err(|e| io(out, e))?;
    let writer: Mutex<csv::Writer<File>> = Mutex::new(csv::Writer::from_writer(file));
    let bar = if options.progress {
        indicatif::ProgressBar::new(todo.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} cases, {elapsed} elapsed, ETA {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads.unwrap_or(0))
        .build()
        .map_err(|e| e.to_string())?;
    let log_dir = options.log_dir.as_deref();
    let results: Vec<Result<bool, String>> = pool.install(|| {
        todo.par_iter()
            .map(|case| {
                let row = run_case(plan, case, log_dir);
                let failed = row.status != "ok";
                let mut w = writer.lock().map_err(|_| "a worker panicked".to_string())?;
                w.write_record(row_cells(&row)).map_err(|e| io(out, e))?;
                w.flush().map_err(|e| io(out, e))?;
                bar.inc(1);
                Ok(failed)
            })
            .collect()
    });
    bar.finish_and_clear();
    drop(writer);
    let mut failed = 0;
    for r in results {
        failed += usize::from(r?);
    }
    let (_, rows) = read_rows(out)?;
    write_sorted(out, &header, &rows)?;
    Ok(SweepSummary {
        cases: plan.cases.len(),
        in_shard: in_shard.len(),
        skipped: in_shard.len() - todo.len(),
        ran: todo.len(),
        failed,
    })
}

/// Joins shard summaries into one, sorted by case. The inputs must have the same columns; a
/// case in several inputs must have the same row in each. Returns the number of rows.
pub fn merge(inputs: &[PathBuf], output: &Path) -> Result<usize, String> {
    let mut header: Option<(PathBuf, Vec<String>)> = None;
    let mut rows: BTreeMap<usize, (PathBuf, Vec<String>)> = BTreeMap::new();
    for path in inputs {
        let (h, r) = read_rows(path)?;
        match &header {
            None => header = Some((path.clone(), h)),
            Some((first, expected)) if *expected != h => {
                return Err(format!(
                    "{} and {} have different columns: not shards of one sweep",
                    first.display(),
                    path.display()
                ));
            }
            Some(_) => {}
        }
        for (case, row) in r {
            if let Some((other, existing)) = rows.get(&case) {
                if *existing != row {
                    return Err(format!(
                        "case {case} differs between {} and {}",
                        other.display(),
                        path.display()
                    ));
                }
            } else {
                rows.insert(case, (path.clone(), row));
            }
        }
    }
    let Some((_, header)) = header else {
        return Err("no input files to merge".into());
    };
    let rows: Rows = rows.into_iter().map(|(k, (_, r))| (k, r)).collect();
    write_sorted(output, &header, &rows)?;
    Ok(rows.len())
}
