//! Reading a results directory for the report: `summary.json` (required, of this schema
//! version) and, per run, the `timeseries.csv` and `replay.html` beside its `result.json`.
//! What is absent is listed, not fatal.

use std::path::{Path, PathBuf};

use super::error::ReportError;
use crate::report::{run_dir, trial_dir};
use crate::results::RunKey;
use crate::results::{SCHEMA_VERSION, Summary};
use crate::visual::REPLAY_FILE;

/// One run's time series, as `timeseries.csv` has it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    /// Scan times, seconds.
    pub t: Vec<f64>,
    /// Position error, metres (`None`: no estimate).
    pub position_m: Vec<Option<f64>>,
    /// Heading error, degrees.
    pub heading_deg: Vec<Option<f64>>,
    /// Update time, milliseconds.
    pub update_ms: Vec<f64>,
    /// Whether the update ran a correction.
    pub corrected: Vec<bool>,
    /// Events before each scan, `;`-separated descriptions.
    pub events: Vec<String>,
}

/// A results directory as the report sees it.
#[derive(Debug, Clone)]
pub struct ResultsDir {
    /// Where it is.
    pub path: PathBuf,
    /// Its summary.
    pub summary: Summary,
    /// Time series per run (index as `summary.runs`), `None` where the file is missing.
    pub series: Vec<Option<Series>>,
    /// Replay page per run's trial, relative to `path`, where one was written.
    pub replays: Vec<Option<String>>,
    /// What was expected and not found (paths relative to `path`), for the page to list.
    pub missing: Vec<String>,
    /// Prefix of links from the page to the directory's files: empty when the page is written
    /// into the results directory, else the relative path from the page's directory to it.
    pub link_prefix: String,
    /// The localized criterion (max position error m, max heading error deg) per
    /// (scenario, trial), from its `trial.json`.
    pub criteria: std::collections::BTreeMap<(String, u32), (f64, f64)>,
}

/// The criterion's thresholds in a `trial.json`.
fn trial_criterion(path: &Path) -> Option<(f64, f64)> {
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()?;
    let c = v.get("criterion")?;
    Some((
        c.get("max_position_error_m")?.as_f64()?,
        c.get("max_heading_error_deg")?.as_f64()?,
    ))
}

fn parse_opt(s: &str) -> Option<f64> {
    s.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Parses `timeseries.csv` (the columns `report::files::timeseries_csv` writes). `None`
/// when the header is not the one expected.
pub fn parse_series(text: &str) -> Option<Series> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next()?.split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (t, pe, he, ms, corr, ev) = (
        col("t_s")?,
        col("pos_err_m")?,
        col("heading_err_deg")?,
        col("update_ms")?,
        col("corrected")?,
        col("events")?,
    );
    let mut s = Series::default();
    for line in lines.filter(|l| !l.trim().is_empty()) {
        // The events column is last and may itself contain commas (a person's name).
        let f: Vec<&str> = line.splitn(header.len(), ',').collect();
        if f.len() < header.len() {
            return None;
        }
        s.t.push(parse_opt(f[t])?);
        s.position_m.push(parse_opt(f[pe]));
        s.heading_deg.push(parse_opt(f[he]));
        s.update_ms.push(parse_opt(f[ms]).unwrap_or(0.0));
        s.corrected
            .push(f[corr].trim() == "1" || f[corr].trim() == "true");
        s.events.push(f[ev].to_string());
    }
    Some(s)
}

/// The relative path from directory `from` to directory `to`, ending in `/` (empty when they
/// are the same); both are resolved first, and an absolute path is used when they share no
/// root.
pub fn relative_dir(from: &Path, to: &Path) -> String {
    let (Ok(f), Ok(t)) = (std::fs::canonicalize(from), std::fs::canonicalize(to)) else {
        return format!("{}/", to.display());
    };
    let fc: Vec<_> = f.components().collect();
    let tc: Vec<_> = t.components().collect();
    let common = fc.iter().zip(&tc).take_while(|(a, b)| a == b).count();
    if common == 0 {
        return format!("{}/", t.display());
    }
    let mut out = String::new();
    for _ in common..fc.len() {
        out.push_str("../");
    }
    for c in &tc[common..] {
        out.push_str(&c.as_os_str().to_string_lossy());
        out.push('/');
    }
    out
}

fn rel(root: &Path, p: &Path) -> String {
    p.strip_prefix(root)
        .unwrap_or(p)
        .to_string_lossy()
        .replace('\\', "/")
}

/// The `summary.json` of `dir`, refusing a directory without one and another schema version
/// (named as such rather than as a bad field).
fn read_summary(dir: &Path) -> Result<Summary, ReportError> {
    let summary_path = dir.join("summary.json");
    if !summary_path.is_file() {
        return Err(ReportError::NotResults {
            path: dir.to_path_buf(),
        });
    }
    let text = std::fs::read_to_string(&summary_path).map_err(|source| ReportError::Io {
        path: summary_path.clone(),
        source,
    })?;
    // The version first, so another schema is named as such rather than as a bad field.
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| ReportError::Invalid {
        path: summary_path.clone(),
        why: e.to_string(),
    })?;
    let found = v.get("schema_version").and_then(serde_json::Value::as_u64);
    if found != Some(u64::from(SCHEMA_VERSION)) {
        return Err(ReportError::Schema {
            path: summary_path,
            found: found.unwrap_or(0),
            expected: SCHEMA_VERSION,
        });
    }
    Summary::from_json(&text, &summary_path.to_string_lossy()).map_err(|why| ReportError::Invalid {
        path: summary_path.clone(),
        why: why.to_string(),
    })
}

impl ResultsDir {
    /// Loads `dir`.
    pub fn load(dir: &Path) -> Result<ResultsDir, ReportError> {
        let summary = read_summary(dir)?;
        let mut missing = Vec::new();
        let mut series = Vec::with_capacity(summary.runs.len());
        let mut replays = Vec::with_capacity(summary.runs.len());
        let mut criteria = std::collections::BTreeMap::new();
        for r in &summary.runs {
            if r.simulation_failure.is_some() {
                // Nothing was written for a trial that could not be simulated; the page lists
                // it as such, not as missing files.
                series.push(None);
                replays.push(None);
                continue;
            }
            let trial = (r.key.scenario.clone(), r.key.trial);
            if let std::collections::btree_map::Entry::Vacant(e) = criteria.entry(trial) {
                let tj = trial_dir(dir, &r.key.scenario, r.key.trial).join("trial.json");
                match trial_criterion(&tj) {
                    Some(c) => {
                        e.insert(c);
                    }
                    None => missing.push(rel(dir, &tj)),
                }
            }
            let rd = run_dir(dir, &r.key);
            let csv = rd.join("timeseries.csv");
            let s = std::fs::read_to_string(&csv)
                .ok()
                .and_then(|t| parse_series(&t));
            if s.is_none() {
                missing.push(rel(dir, &csv));
            }
            if !rd.join("result.json").is_file() {
                missing.push(rel(dir, &rd.join("result.json")));
            }
            series.push(s);
            let page = trial_dir(dir, &r.key.scenario, r.key.trial).join(REPLAY_FILE);
            replays.push(page.is_file().then(|| rel(dir, &page)));
        }
        missing.sort();
        missing.dedup();
        Ok(ResultsDir {
            path: dir.to_path_buf(),
            summary,
            series,
            replays,
            missing,
            link_prefix: String::new(),
            criteria,
        })
    }

    /// The criterion of a trial; the built-in default (0.5 m, 10 deg) when its `trial.json`
    /// is missing (then listed as missing).
    pub fn criterion(&self, scenario: &str, trial: u32) -> (f64, f64) {
        self.criteria
            .get(&(scenario.to_string(), trial))
            .copied()
            .unwrap_or((0.5, 10.0))
    }

    /// The runs of one (scenario, localizer), with their indices into `summary.runs`.
    pub fn runs_of<'a>(
        &'a self,
        scenario: &'a str,
        localizer: &'a str,
    ) -> impl Iterator<Item = usize> + 'a {
        self.summary
            .runs
            .iter()
            .enumerate()
            .filter(move |(_, r)| r.key.scenario == scenario && r.key.localizer == localizer)
            .map(|(i, _)| i)
    }

    /// The directory of a run, as the page links it.
    pub fn run_link(&self, key: &RunKey) -> String {
        self.link(&rel(&self.path, &run_dir(&self.path, key)))
    }

    /// A path relative to the results directory, as the page links it.
    pub fn link(&self, relative: &str) -> String {
        format!("{}{relative}", self.link_prefix)
    }

    /// Links from a page written into `out`: relative from `out` to the results directory.
    pub fn link_from(&mut self, out: &Path) {
        self.link_prefix = relative_dir(out, &self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_dirs_walk_up_and_down() {
        let base = std::env::temp_dir().join(format!("locbench-rel-{}", std::process::id()));
        let (a, b) = (base.join("x/results"), base.join("y/page"));
        std::fs::create_dir_all(&a).unwrap();
        std::fs::create_dir_all(&b).unwrap();
        assert_eq!(relative_dir(&b, &a), "../../x/results/");
        assert_eq!(relative_dir(&a, &a), "");
        assert_eq!(relative_dir(&base, &a), "x/results/");
        std::fs::remove_dir_all(&base).unwrap();
    }
}
