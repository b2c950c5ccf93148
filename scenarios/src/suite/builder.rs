//! [`Suite`]: locbench as a library. Load scenarios, add your own localizer (a Rust
//! [`Localizer`] or an external process), run, and get the same [`Summary`] and results
//! directory the command line produces.
//!
//! ```no_run
//! use scenarios::{LocalizerContext, Suite};
//! # fn mine(ctx: &LocalizerContext) -> Box<dyn localizers::Localizer> { unimplemented!() }
//! let summary = Suite::builtin()?
//!     .only(&["tracking"])
//!     .localizer("mine", |ctx| Ok(mine(ctx)))
//!     .out_dir("results/mine")
//!     .run()?;
//! println!("{}", scenarios::report::scorecard(&summary));
//! # Ok::<(), scenarios::SuiteError>(())
//! ```

use std::path::{Path, PathBuf};

use localizers::{Localizer, LocalizerError};

use super::custom::{CustomLocalizer, LocalizerContext};
use crate::events::{Reporter, Reporters, Silent};
use crate::external::ExternalSpec;
use crate::report::{ResultsDir, ResultsDirError, ResultsDirOptions};
use crate::results::Summary;
use crate::runner::{RunOptions, prepare, run};
use crate::spec::{
    LoadedScenario, LocalizerEntry, SpecError, SweepError, builtin_suite, expand_file_sweeps,
    is_valid_label, load_file,
};

/// Why a suite could not run.
#[derive(Debug, thiserror::Error)]
pub enum SuiteError {
    /// A scenario file is bad (located at its file, line and field).
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// A scenario's sweep or the built-in suite could not be expanded.
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// A localizer added from code cannot be added.
    #[error("localizer `{name}`: {why}")]
    Localizer {
        /// Its name.
        name: String,
        /// Why.
        why: String,
    },
    /// A filter left no scenario.
    #[error("no scenario matches {0:?}")]
    NoScenario(Vec<String>),
    /// Writing the results directory failed.
    #[error(transparent)]
    Results(#[from] ResultsDirError),
}

/// A set of scenarios and localizers to run, built step by step.
pub struct Suite {
    scenarios: Vec<LoadedScenario>,
    added: Vec<LocalizerEntry>,
    replace: bool,
    options: RunOptions,
    out_dir: Option<PathBuf>,
    error: Option<SuiteError>,
}

impl Suite {
    /// The built-in suite on the embedded Apartment.
    pub fn builtin() -> Result<Self, SuiteError> {
        Ok(Self::from_scenarios(builtin_suite()?))
    }

    /// Scenario files (each expanded by its own `sweep`).
    pub fn from_files<P: AsRef<Path>>(
        files: impl IntoIterator<Item = P>,
    ) -> Result<Self, SuiteError> {
        let mut all = Vec::new();
        for f in files {
            let sc = load_file(f.as_ref())?;
            all.extend(expand_file_sweeps(sc)?);
        }
        Ok(Self::from_scenarios(all))
    }

    /// Already loaded scenarios.
    pub fn from_scenarios(scenarios: Vec<LoadedScenario>) -> Self {
        Self {
            scenarios,
            added: Vec::new(),
            replace: false,
            options: RunOptions {
                master_seed: 1,
                ..RunOptions::default()
            },
            out_dir: None,
            error: None,
        }
    }

    /// Keeps only the scenarios whose name starts with one of `prefixes`.
    pub fn only(mut self, prefixes: &[&str]) -> Self {
        self.scenarios
            .retain(|s| prefixes.iter().any(|p| s.seed_name.starts_with(p)));
        if self.scenarios.is_empty() && self.error.is_none() {
            self.error = Some(SuiteError::NoScenario(
                prefixes.iter().map(|p| p.to_string()).collect(),
            ));
        }
        self
    }

    /// Overrides every scenario's trial count (at least 1).
    pub fn trials(mut self, n: u32) -> Self {
        for s in &mut self.scenarios {
            s.spec.set_trials(n.max(1));
        }
        self
    }

    /// The master seed every random stream derives from (default 1, as on the command line).
    pub fn seed(mut self, master_seed: u64) -> Self {
        self.options.master_seed = master_seed;
        self
    }

    /// Writes the results directory there, with every run's time series and TUM trajectories
    /// (default: results stay in memory).
    pub fn out_dir(mut self, dir: impl Into<PathBuf>) -> Self {
        self.out_dir = Some(dir.into());
        self
    }

    /// Runs only the localizers added with [`Suite::localizer`] / [`Suite::external`], not the
    /// scenarios' own.
    pub fn only_added_localizers(mut self) -> Self {
        self.replace = true;
        self
    }

    /// Adds a localizer built by `factory` to every scenario, under `name`. The factory is
    /// called once per run with the map, the mount and the run's seed.
    pub fn localizer<F>(self, name: &str, factory: F) -> Self
    where
        F: Fn(&LocalizerContext) -> Result<Box<dyn Localizer>, LocalizerError>
            + Send
            + Sync
            + 'static,
    {
        self.add(LocalizerEntry::custom(
            name,
            CustomLocalizer::new(name, factory),
        ))
    }

    /// Adds an external localizer process to every scenario, under `name`.
    pub fn external(self, name: &str, spec: ExternalSpec) -> Self {
        if let Err(why) = spec.resolve_program() {
            return self.fail(name, format!("external command: {why}"));
        }
        self.add(LocalizerEntry::external(name, spec))
    }

    fn fail(mut self, name: &str, why: String) -> Self {
        if self.error.is_none() {
            self.error = Some(SuiteError::Localizer {
                name: name.to_string(),
                why,
            });
        }
        self
    }

    fn add(mut self, entry: LocalizerEntry) -> Self {
        if !is_valid_label(&entry.name) {
            let name = entry.name.clone();
            return self.fail(
                &name,
                "expected a label of letters, digits, `_`, `-`, `.`".into(),
            );
        }
        if self.added.iter().any(|e| e.name == entry.name) {
            let name = entry.name.clone();
            return self.fail(&name, "added twice".into());
        }
        self.added.push(entry);
        self
    }

    /// The scenarios as they will run (with the added localizers).
    pub fn scenarios(&self) -> Result<Vec<LoadedScenario>, SuiteError> {
        let mut out = self.scenarios.clone();
        for s in &mut out {
            add_localizers(s, &self.added, self.replace)?;
        }
        Ok(out)
    }

    /// Runs everything quietly on the current rayon pool.
    pub fn run(self) -> Result<Summary, SuiteError> {
        self.run_with(&Silent)
    }

    /// Runs everything, reporting to `reporter` (e.g. a [`crate::report::ProgressReporter`]), and
    /// writes the results directory if one was asked for.
    pub fn run_with(mut self, reporter: &dyn Reporter) -> Result<Summary, SuiteError> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        let scenarios = self.scenarios()?;
        let prepared = scenarios
            .iter()
            .map(prepare)
            .collect::<Result<Vec<_>, _>>()?;
        let Some(out) = &self.out_dir else {
            return Ok(run(&prepared, &self.options, reporter));
        };
        let dir = ResultsDir::new(
            out,
            ResultsDirOptions {
                write_series: true,
                ..ResultsDirOptions::default()
            },
        );
        let summary = run(&prepared, &self.options, &Reporters(vec![reporter, &dir]));
        dir.finish()?;
        Ok(summary)
    }
}

/// Adds `added` to a scenario's localizers (or replaces them with it), refusing a name the
/// scenario already uses.
pub fn add_localizers(
    s: &mut LoadedScenario,
    added: &[LocalizerEntry],
    replace: bool,
) -> Result<(), SuiteError> {
    let list = s.spec.localizers.get_or_insert_with(Vec::new);
    if replace {
        list.clear();
    }
    for e in added {
        if list.iter().any(|o| o.name == e.name) {
            return Err(SuiteError::Localizer {
                name: e.name.clone(),
                why: format!(
                    "scenario `{}` already has a localizer of that name",
                    s.spec.name
                ),
            });
        }
        list.push(e.clone());
    }
    Ok(())
}
