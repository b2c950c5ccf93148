//! The filter as a [`Localizer`]: it forms its own odometry controls from consecutive
//! odometry poses and, like Nav2, corrects only after the robot moved `update_min_d` or
//! turned `update_min_a` since the last correction (the first update always corrects).
//! Between corrections its estimate is the last correction carried by the odometry since.

use crate::core::LaserScan;
use crate::core::LocalizerError;
use crate::core::{Diagnostics, Estimate, Initialization, Localizer};
use crate::core::{OdometryControl, Pose2, normalize_angle};
use crate::models::SensorModel;

use super::filter::ParticleFilter;
use super::recovery::Recovery;

impl<S: SensorModel + 'static, R: Recovery + 'static> Localizer for ParticleFilter<S, R> {
    fn name(&self) -> &str {
        &self.name
    }

    fn initialize(&mut self, init: &Initialization) -> Result<(), LocalizerError> {
        match init {
            Initialization::Global => {
                self.initialize_global();
                Ok(())
            }
            Initialization::Tracking { mean, covariance } => {
                self.initialize_tracking(mean, covariance)
            }
        }
    }

    fn update(
        &mut self,
        odom_pose: &Pose2,
        scan: &LaserScan,
        want_particles: bool,
    ) -> Result<Diagnostics, LocalizerError> {
        if !self.initialized {
            return Err(LocalizerError::Diverged("update before initialize".into()));
        }
        if !odom_pose.is_finite() {
            return Err(LocalizerError::invalid(
                "odom_pose",
                "a finite pose",
                format!("{odom_pose:?}"),
            ));
        }
        self.latest_odom = Some(*odom_pose);
        let u = match self.last_odom {
            None => OdometryControl::default(),
            Some(prev) => {
                let u = OdometryControl::between(&prev, odom_pose);
                let turned = normalize_angle(odom_pose.theta - prev.theta).abs();
                if u.trans.abs() < self.config.update_min_d && turned < self.config.update_min_a {
                    // Not moved enough: no prediction, no correction; odometry accumulates.
                    let mut d = Diagnostics {
                        particle_count: self.particles().len(),
                        corrected: false,
                        ..Diagnostics::default()
                    };
                    if want_particles {
                        d.particles = Localizer::particles(self);
                    }
                    return Ok(d);
                }
                u
            }
        };
        self.last_odom = Some(*odom_pose);
        self.step(&u, scan, want_particles)
    }

    fn particles(&self) -> Option<Vec<crate::WeightedPose>> {
        Some(
            ParticleFilter::particles(self)
                .iter()
                .zip(self.weights())
                .map(|(p, w)| crate::WeightedPose {
                    pose: *p,
                    weight: *w,
                })
                .collect(),
        )
    }

    /// The dominant cluster at the last correction, carried to the latest update's odometry
    /// pose by the odometry since (the trait's estimate contract).
    fn estimate(&self) -> Option<Estimate> {
        let mut e = ParticleFilter::estimate(self)?;
        if let (Some(at), Some(now)) = (self.last_odom, self.latest_odom) {
            e.pose = e.pose.carried_by_odometry(&at, &now);
        }
        Some(e)
    }

    fn initialize_particles(&mut self, poses: &[Pose2]) -> Result<(), LocalizerError> {
        self.set_particles(poses.to_vec(), vec![1.0; poses.len()])
    }

    fn memory_bytes(&self) -> Option<usize> {
        Some(ParticleFilter::memory_bytes(self))
    }
}
