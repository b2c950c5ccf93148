//! Your own localizer in the suite, from Rust: implement `Localizer`, register a factory with
//! `Suite::localizer`, run. Here the localizer is odometry dead reckoning from the initial
//! pose (what every real localizer must beat), run beside the scenario's own localizers.
//!
//! ```sh
//! cargo run --release --example custom_localizer            # tracking scenario, 2 trials
//! cargo run --release --example custom_localizer -- kidnap  # another scenario prefix
//! ```

use locbench::localizers::{
    Diagnostics, Estimate, Initialization, LaserScan, Localizer, LocalizerError, Pose2,
};
use locbench::{LocalizerContext, Suite};

/// Dead reckoning: the initial mean composed with the odometry since the first update.
struct DeadReckoning {
    start: Option<Pose2>,
    first_odom: Option<Pose2>,
    now: Option<Pose2>,
}

impl DeadReckoning {
    fn new(_ctx: &LocalizerContext) -> Self {
        Self {
            start: None,
            first_odom: None,
            now: None,
        }
    }
}

impl Localizer for DeadReckoning {
    fn name(&self) -> &str {
        "dead_reckoning"
    }

    fn initialize(&mut self, init: &Initialization) -> Result<(), LocalizerError> {
        self.start = match init {
            Initialization::Tracking { mean, .. } => Some(*mean),
            // With no idea where it is, dead reckoning has no estimate at all.
            Initialization::Global => None,
        };
        self.first_odom = None;
        self.now = None;
        Ok(())
    }

    fn update(
        &mut self,
        odom_pose: &Pose2,
        _scan: &LaserScan,
        _want_particles: bool,
    ) -> Result<Diagnostics, LocalizerError> {
        let first = *self.first_odom.get_or_insert(*odom_pose);
        self.now = self
            .start
            .map(|s| s.compose(&first.inverse().compose(odom_pose)));
        Ok(Diagnostics {
            particle_count: 1,
            corrected: true,
            ..Diagnostics::default()
        })
    }

    fn estimate(&self) -> Option<Estimate> {
        self.now.map(|pose| Estimate {
            pose,
            covariance: [[0.0; 3]; 3],
            mass: 1.0,
        })
    }
}

/// Runs the example: the scenarios whose name starts with `prefix`, `trials` trials each, with
/// dead reckoning added; returns the summary (the tests call this).
pub fn run_example(
    prefix: &str,
    trials: u32,
) -> anyhow::Result<locbench::scenarios::report::Summary> {
    Ok(Suite::builtin()?
        .only(&[prefix])
        .trials(trials)
        .localizer("dead_reckoning", |ctx| {
            Ok(Box::new(DeadReckoning::new(ctx)))
        })
        .run()?)
}

#[allow(dead_code)] // the tests include this file as a module and call `run_example`
fn main() -> anyhow::Result<()> {
    let prefix = std::env::args().nth(1).unwrap_or_else(|| "tracking".into());
    let summary = run_example(&prefix, 2)?;
    print!("{}", locbench::scenarios::report::scorecard(&summary));
    Ok(())
}
