//! `GridLocalizer`: the histogram Bayes filter over (x, y, yaw) of Table 8.1, as a
//! [`Localizer`] with the same inputs and diagnostics as the particle filters.

use std::sync::Arc;

use crate::core::LocalizerError;
use crate::core::OccupancyGrid;
use crate::core::{Diagnostics, Estimate, Initialization, Localizer, WeightedPose};
use crate::core::{LaserScan, SensorMount};
use crate::core::{OdometryControl, Pose2, normalize_angle};

use super::belief::Belief;
use super::config::GridConfig;
use super::estimate::{dominant_mode, marginal_xy};
use super::layout::GridLayout;
use super::motion::Predictor;
use super::sensor::LikelihoodLookup;
use crate::pf::SurpriseDetector;

/// Grid localization (Probabilistic Robotics Table 8.1) over a map's free space: a histogram
/// of f32 masses, one per (x, y, heading) cell whose planar centre is free, updated with a
/// bounded-kernel scatter (selective updating), delayed motion updates, a likelihood field
/// looked up from per-map tables, the chapter's coarsening correction, and a kidnap floor.
///
/// Memory ([`Localizer::memory_bytes`]): 4 bytes of belief and 8 of correction scratch
/// per stored pose cell, up to 8 bytes of prediction scratch per pose cell a prediction
/// touches (two f32 rows per planar cell, so mass can cross a wall cell between the x and y
/// passes: the free cells and a rim), 8 bytes of row slots per planar cell of the bounding
/// box, and the per-map lookup (one byte per map cell, padded by the sensor's reach: 0.5 MB
/// for 12 m on a 12 x 9 m map at 0.05 m). So on a large scanned map, mostly walls, unknown
/// and outside, memory follows the free area. On the Apartment with a 12 m LiDAR, after a
/// prediction from a uniform belief: 0.57 MB at 0.8 m x 45 deg, 1.10 MB at 0.3 m x 15 deg,
/// 6.7 MB at 0.15 m x 5 deg (274 032 free of 345 600 pose cells; the belief itself is
/// 1.1 MB).
///
/// Cost per update: the prediction is about (x taps + y taps + heading taps) x bins
/// multiply-adds per live planar cell, the correction `max_beams` gathers per live pose cell,
/// and the kidnap floor adds `max_beams` gathers for one in `floor_sweep_stride` of the dead
/// pose cells (about N / 8 x 8 lookups, 0.3 ms at 0.15 m x 5 deg, whether lost or not).
#[derive(Debug, Clone)]
pub struct GridLocalizer {
    name: String,
    map: Arc<OccupancyGrid>,
    mount: SensorMount,
    cfg: GridConfig,
    layout: GridLayout,
    lookup: LikelihoodLookup,
    predictor: Predictor,
    belief: Belief,
    initialized: bool,
    /// Odometry pose (odom frame) at the last prediction, or `None` before the first update.
    last_odom: Option<Pose2>,
    /// Odometry pose of the latest update, gated or not.
    latest_odom: Option<Pose2>,
    /// The dominant mode at the last filter update.
    estimate: Option<Estimate>,
    /// The averages of the per-beam evidence the lost signal needs (Table 8.3's detector).
    surprise: SurpriseDetector,
    /// Whether the belief has had one clear mode since a global initialization (or was given
    /// a prior): until then an ambiguous belief is lost without further evidence.
    localized_once: bool,
}

impl GridLocalizer {
    /// A grid localizer for `map` with the LiDAR at `mount`. Validates `config`; refuses a map
    /// whose free space holds no grid cell centre. The likelihood lookup is built here, once
    /// per map.
    pub fn new(
        map: Arc<OccupancyGrid>,
        mount: SensorMount,
        config: GridConfig,
    ) -> Result<Self, LocalizerError> {
        config.validate()?;
        if !mount.pose.is_finite() {
            return Err(LocalizerError::invalid(
                "mount",
                "a finite sensor mount pose",
                format!("{:?}", mount.pose),
            ));
        }
        let layout = GridLayout::new(&map, config.xy_resolution, config.yaw_bins())?;
        let lookup = LikelihoodLookup::new(&map, &layout, &config);
        let predictor = Predictor::new(&layout);
        let belief = Belief::new(&layout);
        Ok(Self {
            name: "grid".into(),
            map,
            mount,
            layout,
            lookup,
            predictor,
            belief,
            initialized: false,
            last_odom: None,
            latest_odom: None,
            estimate: None,
            surprise: SurpriseDetector::new(config.surprise_alpha_fast, config.surprise_alpha_slow),
            localized_once: false,
            cfg: config,
        })
    }

    /// The configuration in use.
    pub fn config(&self) -> &GridConfig {
        &self.cfg
    }

    /// The map the grid was built over.
    pub fn map(&self) -> &Arc<OccupancyGrid> {
        &self.map
    }

    /// Number of pose cells with state, |G| (free (x, y) cells times heading bins).
    pub fn pose_cell_count(&self) -> usize {
        self.layout.pose_count()
    }

    /// Number of (x, y) cells with state.
    pub fn xy_cell_count(&self) -> usize {
        self.layout.xy_count()
    }

    /// Number of live (x, y) cells, the ones an update iterates.
    pub fn live_xy_cell_count(&self) -> usize {
        self.belief.active.len()
    }

    /// Heading bins per (x, y) cell.
    pub fn yaw_bins(&self) -> usize {
        self.layout.yaw_bins
    }

    /// Planar cell edge (metres) and the world coordinates of the lower-left corner of the
    /// marginal's cell (0, 0), for plotting [`GridLocalizer::marginal_xy`].
    pub fn marginal_geometry(&self) -> (f64, (f64, f64)) {
        (self.layout.resolution, self.layout.origin)
    }

    /// The belief marginalized over heading on the dense (x, y) grid: `(width, height,
    /// masses)`, row-major with the bottom row first (like the map), cells without state 0.
    pub fn marginal_xy(&self) -> (usize, usize, Vec<f32>) {
        let m = marginal_xy(&self.layout, &self.belief.values, &self.belief.active);
        (self.layout.width, self.layout.height, m)
    }

    /// Probability mass of the pose cell containing `pose` (0 for a pose in a cell without
    /// state), for tests and plots.
    pub fn mass_at(&self, pose: &Pose2) -> f64 {
        match self.layout.cell_at(pose.x, pose.y) {
            Some(c) => {
                self.belief.values[c * self.layout.yaw_bins + self.layout.bin_of(pose.theta)] as f64
            }
            None => 0.0,
        }
    }

    /// Runs one prediction with control `u` and one correction with `scan`, bypassing the
    /// delayed-update gate (for benchmarks and tests that drive the filter step by step).
    pub fn step(
        &mut self,
        u: &OdometryControl,
        scan: &LaserScan,
    ) -> Result<Diagnostics, LocalizerError> {
        self.require_initialized()?;
        self.belief
            .predict(&mut self.predictor, &self.layout, &self.cfg, u)?;
        self.correct_and_report(scan, false)
    }

    fn require_initialized(&self) -> Result<(), LocalizerError> {
        if self.initialized {
            Ok(())
        } else {
            Err(LocalizerError::invalid(
                "initialization",
                "initialize() before update()",
                "update() on an uninitialized grid",
            ))
        }
    }

    fn refresh_estimate(&mut self) {
        self.estimate = dominant_mode(
            &self.layout,
            &self.belief.values,
            &self.belief.active,
            self.cfg.mode_threshold,
        );
    }

    /// No mode, a light one or a wide one (see `lost_mode_mass`, `lost_mode_spread`).
    fn ambiguous(&self) -> bool {
        self.estimate.is_none_or(|e| {
            e.mass < self.cfg.lost_mode_mass
                || (e.covariance[0][0] + e.covariance[1][1]).sqrt() > self.cfg.lost_mode_spread
        })
    }

    /// The base diagnostics of the current belief. Lost is an ambiguous belief with evidence:
    /// the scans fit worse than they used to (`1 - w_fast / w_slow` above
    /// `lost_evidence_drop`), or no clear mode yet since a global initialization.
    fn diagnostics(&self, want_particles: bool) -> Diagnostics {
        let floor = self.cfg.kidnap_floor / self.layout.pose_count() as f64;
        let surprised = self.surprise.p_inject() > self.cfg.lost_evidence_drop;
        Diagnostics {
            particle_count: self.belief.count_above(&self.layout, floor),
            lost_signal: self.ambiguous() && (surprised || !self.localized_once),
            w_fast: self.surprise.is_seeded().then_some(self.surprise.w_fast),
            w_slow: self.surprise.is_seeded().then_some(self.surprise.w_slow),
            particles: want_particles.then(|| self.belief.particles(&self.layout)),
            ..Diagnostics::default()
        }
    }

    fn correct_and_report(
        &mut self,
        scan: &LaserScan,
        want_particles: bool,
    ) -> Result<Diagnostics, LocalizerError> {
        let prepared = self
            .lookup
            .prepare(scan, &self.mount, &self.layout, &self.cfg)?;
        if prepared.beams == 0 {
            self.refresh_estimate();
            return Ok(self.diagnostics(want_particles));
        }
        let report = self.belief.correct(&self.layout, &self.lookup, &self.cfg)?;
        self.refresh_estimate();
        self.localized_once |= !self.ambiguous();
        // Per-beam geometric mean of the evidence, comparable across beam counts.
        let w_avg = report.evidence.powf(1.0 / prepared.beams as f64);
        self.surprise.update(w_avg);
        let mut d = self.diagnostics(want_particles);
        d.particle_count = report.above_floor;
        d.corrected = true;
        d.injected = report.reactivated;
        d.w_avg = Some(w_avg);
        Ok(d)
    }
}

impl Localizer for GridLocalizer {
    fn name(&self) -> &str {
        &self.name
    }

    fn initialize(&mut self, init: &Initialization) -> Result<(), LocalizerError> {
        match init {
            Initialization::Global => self.belief.set_uniform(&self.layout),
            Initialization::Tracking { mean, covariance } => {
                self.belief.set_gaussian(&self.layout, mean, covariance)?
            }
        }
        self.initialized = true;
        self.surprise.reset();
        self.localized_once = !matches!(init, Initialization::Global);
        self.last_odom = None;
        self.latest_odom = None;
        self.refresh_estimate();
        Ok(())
    }

    /// Delayed motion update: the control accumulates from the odometry pose of the last
    /// prediction; only when it exceeds `update_min_d` or `update_min_a` does the filter
    /// predict once with the whole control and correct (as Nav2 gates both). The first update
    /// after `initialize` corrects without predicting.
    fn update(
        &mut self,
        odom_pose: &Pose2,
        scan: &LaserScan,
        want_particles: bool,
    ) -> Result<Diagnostics, LocalizerError> {
        self.require_initialized()?;
        if !odom_pose.is_finite() {
            return Err(LocalizerError::invalid(
                "odom_pose",
                "a finite odometry pose",
                format!("{odom_pose:?}"),
            ));
        }
        self.latest_odom = Some(*odom_pose);
        if let Some(prev) = self.last_odom {
            let moved = prev.distance(odom_pose);
            let turned = normalize_angle(odom_pose.theta - prev.theta).abs();
            if moved < self.cfg.effective_update_min_d()
                && turned < self.cfg.effective_update_min_a()
            {
                return Ok(self.diagnostics(want_particles));
            }
            let u = OdometryControl::between(&prev, odom_pose);
            self.belief
                .predict(&mut self.predictor, &self.layout, &self.cfg, &u)?;
        }
        self.last_odom = Some(*odom_pose);
        self.correct_and_report(scan, want_particles)
    }

    /// Equal mass on the pose cell containing each pose (a cell named twice gets twice the
    /// mass); refuses a pose in a cell without state. The poses are a given prior, so an
    /// ambiguous belief among them is lost only with evidence.
    fn initialize_particles(&mut self, poses: &[Pose2]) -> Result<(), LocalizerError> {
        self.belief.set_cells(&self.layout, poses)?;
        self.initialized = true;
        self.surprise.reset();
        self.localized_once = true;
        self.last_odom = None;
        self.latest_odom = None;
        self.refresh_estimate();
        Ok(())
    }

    /// The cells with mass, as weighted poses at their centres and yaw bins.
    fn particles(&self) -> Option<Vec<WeightedPose>> {
        self.initialized
            .then(|| self.belief.particles(&self.layout))
    }

    /// Heap bytes held by the localizer: belief, scratch, layout and the likelihood lookup
    /// (the map itself is shared and not counted).
    fn memory_bytes(&self) -> Option<usize> {
        Some(
            self.layout.memory_bytes()
                + self.lookup.memory_bytes()
                + self.predictor.memory_bytes()
                + self.belief.memory_bytes(),
        )
    }

    /// The dominant mode at the last filter update, carried forward by the odometry
    /// accumulated since (as Nav2 publishes map -> odom, so a delayed update does not make
    /// the published pose lag the robot by up to `update_min_d`).
    fn estimate(&self) -> Option<Estimate> {
        let mut e = self.estimate?;
        if let (Some(at), Some(now)) = (self.last_odom, self.latest_odom) {
            e.pose = e.pose.carried_by_odometry(&at, &now);
        }
        Some(e)
    }
}
