//! Why a localizer's run was stopped early, or why a trial's world could not be simulated:
//! typed reasons, stored in `result.json` as `{"kind": ..., ...}` so that tools can count
//! failures by kind without parsing messages. Their `Display` is the one-line text the
//! progress bar, the scorecard and the report print.

use std::fmt;

use serde::{Deserialize, Serialize};

/// A localizer's scored failure. Every tick from the failure on has no estimate; the run never
/// succeeds. (A world that could not be simulated is no localizer's failure: see
/// [`super::RunResult::simulation_failure`].)
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RunFailure {
    /// The localizer could not be built from its spec (the localizer's own error).
    BuildFailed {
        /// The error.
        message: String,
    },
    /// Building the localizer panicked.
    BuildPanicked {
        /// The panic's payload.
        message: String,
    },
    /// The localizer refused its initial belief.
    InitializeFailed {
        /// The error.
        message: String,
    },
    /// Initializing the localizer panicked.
    InitializePanicked {
        /// The panic's payload.
        message: String,
    },
    /// An update returned an error (the filter diverged or gave up).
    Diverged {
        /// Simulated time of the update, s.
        t_s: f64,
        /// The error.
        message: String,
    },
    /// An update panicked.
    Panicked {
        /// Simulated time of the update, s.
        t_s: f64,
        /// The panic's payload.
        message: String,
    },
    /// An update published a pose or a mass that is not finite.
    NonFiniteEstimate {
        /// Simulated time of the update, s.
        t_s: f64,
        /// The estimate as published, in Rust's debug form (JSON has no NaN or infinity).
        estimate: String,
    },
    /// An external localizer process failed (crash, timeout, malformed output, early exit);
    /// the message names the phase and the tick, the run's `stderr_tail` the process's last
    /// lines.
    External {
        /// The reason.
        message: String,
    },
    /// A failure recorded by an older build as bare text.
    Unclassified {
        /// The text.
        message: String,
    },
}

impl fmt::Display for RunFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunFailure::BuildFailed { message } => write!(f, "could not build: {message}"),
            RunFailure::BuildPanicked { message } => {
                write!(f, "panicked while building: {message}")
            }
            RunFailure::InitializeFailed { message } => {
                write!(f, "could not initialize: {message}")
            }
            RunFailure::InitializePanicked { message } => {
                write!(f, "panicked while initializing: {message}")
            }
            RunFailure::Diverged { t_s, message } => {
                write!(f, "diverged at t = {t_s:.2} s: {message}")
            }
            RunFailure::Panicked { t_s, message } => {
                write!(f, "panicked at t = {t_s:.2} s: {message}")
            }
            RunFailure::NonFiniteEstimate { t_s, estimate } => {
                write!(f, "non-finite estimate at t = {t_s:.2} s: {estimate}")
            }
            RunFailure::External { message } | RunFailure::Unclassified { message } => {
                f.write_str(message)
            }
        }
    }
}

/// Why a trial's world could not be simulated (then none of its runs is a localizer's
/// result). Stored as `{"kind": ..., "message": ...}`; printed as its message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationFailure {
    /// Which part refused.
    pub kind: SimulationFailureKind,
    /// What it said.
    pub message: String,
}

/// The part of the simulation that failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SimulationFailureKind {
    /// The world refused something (an event's door, a person's start...).
    World,
    /// The robot refused something (its spawn, a teleport...).
    Robot,
    /// No random tour could be drawn.
    Tour,
    /// No valid placement or plan was found (a kidnap target, a start).
    Setup,
    /// The world's map could not be given to the localizers.
    Bridge,
    /// Recorded by an older build as bare text.
    Unclassified,
}

impl fmt::Display for SimulationFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// A failure that an older build (schema 2) stored as bare text.
pub(super) trait FromText {
    /// The failure of that text, of its `unclassified` kind.
    fn from_text(message: String) -> Self;
}

impl FromText for RunFailure {
    fn from_text(message: String) -> Self {
        RunFailure::Unclassified { message }
    }
}

impl FromText for SimulationFailure {
    fn from_text(message: String) -> Self {
        SimulationFailure {
            kind: SimulationFailureKind::Unclassified,
            message,
        }
    }
}

/// `deserialize_with` for an optional failure field of `result.json`: null or absent, the
/// typed form this build writes, or schema 2's bare text (read as its `unclassified` kind).
pub(super) fn read_failure<'de, D, T>(d: D) -> Result<Option<T>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de> + FromText,
{
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Wire<T> {
        Typed(T),
        Text(String),
    }
    Ok(Option::<Wire<T>>::deserialize(d)?.map(|w| match w {
        Wire::Typed(t) => t,
        Wire::Text(m) => T::from_text(m),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A `result.json`'s failure fields as `RunResult` reads them.
    #[derive(Debug, Deserialize)]
    struct Fields {
        #[serde(default, deserialize_with = "read_failure")]
        failure: Option<RunFailure>,
        #[serde(default, deserialize_with = "read_failure")]
        simulation_failure: Option<SimulationFailure>,
    }

    fn failure_of(json: &str) -> Result<Option<RunFailure>, serde_json::Error> {
        serde_json::from_str::<Fields>(&format!("{{\"failure\": {json}}}")).map(|f| f.failure)
    }

    fn simulation_failure_of(json: &str) -> SimulationFailure {
        serde_json::from_str::<Fields>(&format!("{{\"simulation_failure\": {json}}}"))
            .unwrap()
            .simulation_failure
            .unwrap()
    }

    #[test]
    fn stored_tagged_and_read_back_with_the_text_the_reports_print() {
        let f = RunFailure::Diverged {
            t_s: 1.0,
            message: "no particle has weight".into(),
        };
        let json = serde_json::to_value(&f).unwrap();
        assert_eq!(
            json,
            serde_json::json!({"kind": "diverged", "t_s": 1.0, "message": "no particle has weight"})
        );
        assert_eq!(serde_json::from_value::<RunFailure>(json).unwrap(), f);
        assert_eq!(
            f.to_string(),
            "diverged at t = 1.00 s: no particle has weight"
        );
        // A NaN pose is kept as text: JSON would write it as null and fail to read it back.
        let nan = RunFailure::NonFiniteEstimate {
            t_s: 0.3,
            estimate: format!("{:?}", [f64::NAN, 1.0]),
        };
        let back: RunFailure = serde_json::from_str(&serde_json::to_string(&nan).unwrap()).unwrap();
        assert_eq!(back, nan);
        assert_eq!(
            nan.to_string(),
            "non-finite estimate at t = 0.30 s: [NaN, 1.0]"
        );
    }

    #[test]
    fn bare_text_of_an_older_build_reads_as_unclassified() {
        let f = failure_of("\"diverged at t = 1.00 s: test\"")
            .unwrap()
            .unwrap();
        assert_eq!(
            f,
            RunFailure::Unclassified {
                message: "diverged at t = 1.00 s: test".into()
            }
        );
        assert_eq!(f.to_string(), "diverged at t = 1.00 s: test");
        let sim = simulation_failure_of("\"no free kidnap target\"");
        assert_eq!(sim.kind, SimulationFailureKind::Unclassified);
        assert_eq!(sim.to_string(), "no free kidnap target");
        let typed = SimulationFailure {
            kind: SimulationFailureKind::Tour,
            message: "no free start pose for the random tour".into(),
        };
        let json = serde_json::to_string(&typed).unwrap();
        assert_eq!(
            json,
            r#"{"kind":"tour","message":"no free start pose for the random tour"}"#
        );
        assert_eq!(simulation_failure_of(&json), typed);
        // A kind this build does not know is refused, not guessed.
        assert!(failure_of(r#"{"kind": "melted", "message": "x"}"#).is_err());
    }
}
