//! Scoring trajectories produced elsewhere against a simulated trial: the trial record the
//! runner leaves beside each trial, putting an external trajectory on its ticks, and
//! `locbench score`.

pub mod sample;
pub mod score;
pub mod trial;

pub use score::{EXTERNAL_KIND, ScoreError, Scored, find_trial, score_external};
pub use trial::{TRIAL_FILE, TrialRecord, TrialTick};
