//! The parts of a scenario file. Every struct refuses unknown keys; units are in the names
//! (`_s`, `_m`, `_deg`, `_mps`) except where a ROS message fixes them (LiDAR angles in rad).

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};
use serde_saphyr::Spanned;

use crate::results::TaskKind;

/// A planar pose in a scenario file: metres and degrees (counter-clockwise, REP-103).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, degrees.
    #[serde(default)]
    pub yaw_deg: f64,
    /// Each trial starts at a position drawn uniformly within this distance of `(x, y)`,
    /// metres (seeded by `route`; 0: every trial starts exactly here). A fixed start with
    /// a fixed route makes trials that differ by sensor noise only, which are not
    /// independent samples of the task.
    #[serde(default)]
    pub jitter_xy_m: f64,
    /// Each trial's heading is drawn uniformly within this many degrees of `yaw_deg`.
    #[serde(default)]
    pub jitter_yaw_deg: f64,
}

impl PoseSpec {
    /// The pose of one trial, `(x, y, yaw in radians)`: the given pose moved within the
    /// jitter by three uniform draws in `[0, 1)`: the radius (by its square root, so uniform
    /// over the disc), the direction and the heading.
    pub fn jittered(&self, u: [f64; 3]) -> (f64, f64, f64) {
        let r = self.jitter_xy_m * u[0].sqrt();
        let a = std::f64::consts::TAU * u[1];
        let yaw = self.yaw_deg + self.jitter_yaw_deg * (2.0 * u[2] - 1.0);
        (self.x + r * a.cos(), self.y + r * a.sin(), yaw.to_radians())
    }
}

/// Which world the robot lives in.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum MapSource {
    /// The built-in Apartment (`map: apartment`).
    #[default]
    Apartment,
    /// A world file in the `world` crate's map format (`map: {file: flat.yaml}`).
    File(PathBuf),
    /// A ROS `map_server` YAML + image; occupied cells become walls (`map: {ros: map.yaml}`).
    Ros(PathBuf),
}

/// The physics simulation's settings a scenario may change.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PhysicsSpec {
    /// Physics step, seconds (default 0.02, `world::WorldConfig::dt`). How much wheels spin
    /// on a slippery floor depends on it (the wet-tiles slip ratio is 0.0180 at 0.02 s,
    /// 0.0123 at 0.01 s, 0.0114 at 0.005 s): a slip study may want 0.01 or less, at 1.3x the
    /// simulation cost per halving.
    pub dt_s: Spanned<f64>,
}

impl Default for PhysicsSpec {
    fn default() -> Self {
        Self {
            dt_s: Spanned::new(
                world::WorldConfig::default().dt,
                serde_saphyr::Location::UNKNOWN,
                serde_saphyr::Location::UNKNOWN,
            ),
        }
    }
}

/// A random tour between free goals, planned with A* on the inflated grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomTourSpec {
    /// Number of goals.
    pub goals: u32,
    /// Clearance of goals and paths from obstacles, metres.
    #[serde(default = "default_clearance")]
    pub clearance_m: f64,
}

fn default_clearance() -> f64 {
    0.3
}

/// Where and how the robot drives.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteSpec {
    /// Waypoints `[x, y]` in metres, driven in order (exclusive with `random_tour`).
    #[serde(default)]
    pub waypoints: Option<Spanned<Vec<[f64; 2]>>>,
    /// A seeded random tour (exclusive with `waypoints`).
    #[serde(default)]
    pub random_tour: Option<RandomTourSpec>,
    /// Drive the waypoints again from the first when done.
    #[serde(default, rename = "loop")]
    pub looped: bool,
    /// Speed limit, m/s.
    #[serde(default = "default_speed")]
    pub max_speed_mps: Spanned<f64>,
    /// Acceleration limit, m/s^2 (aggressive driving: several m/s^2).
    #[serde(default = "default_accel")]
    pub max_accel_mps2: Spanned<f64>,
    /// Turn-rate limit, rad/s.
    #[serde(default = "default_omega")]
    pub max_omega_radps: Spanned<f64>,
}

fn spanned<T>(v: T) -> Spanned<T> {
    Spanned::new(
        v,
        serde_saphyr::Location::UNKNOWN,
        serde_saphyr::Location::UNKNOWN,
    )
}
fn default_speed() -> Spanned<f64> {
    spanned(0.5)
}
fn default_accel() -> Spanned<f64> {
    spanned(0.5)
}
fn default_omega() -> Spanned<f64> {
    spanned(1.5)
}

/// How a global run's initial belief is seeded.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Seeding {
    /// The localizer's own uniform initialization.
    #[default]
    Uniform,
    /// Particles in exactly mirrored pairs about the vertical line `x = axis_x` (the twin
    /// rooms: (x, y, th) and (2 axis_x - x, y, pi - th)), drawn uniformly over free space.
    MirroredPairs {
        /// The mirror line, metres (6.0 for the Apartment).
        axis_x: f64,
        /// Number of particles (pairs x 2).
        particles: u32,
    },
    /// Particles in exactly translated pairs (x, y, th) and (x + dx, y + dy, th), drawn
    /// uniformly over the free space where both are free. The Apartment's rooms A and C are
    /// translates by (8, 0) but for the doorway, so a translated twin sees the same scan: the
    /// chapter's ambiguity (a mirrored twin sees the mirror image of the scan).
    TranslatedPairs {
        /// Shift in x, metres (8.0 for the Apartment's A -> C).
        dx: f64,
        /// Shift in y, metres.
        #[serde(default)]
        dy: f64,
        /// Number of particles (pairs x 2).
        particles: u32,
    },
}

/// The task block.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskSpec {
    /// tracking, global or kidnapped.
    #[serde(rename = "type")]
    pub kind: TaskKind,
    /// Initial standard deviation in x and y for tracking/kidnapped, metres.
    #[serde(default = "default_sigma_xy")]
    pub initial_sigma_xy_m: f64,
    /// Initial heading standard deviation, degrees.
    #[serde(default = "default_sigma_yaw")]
    pub initial_sigma_yaw_deg: f64,
    /// Global seeding (global only).
    #[serde(default)]
    pub seeding: Option<Spanned<Seeding>>,
    /// Kidnap time, seconds (kidnapped only; exclusive with `kidnap_window_s`).
    #[serde(default)]
    pub kidnap_at_s: Option<Spanned<f64>>,
    /// Kidnap at a seeded uniform time in `[a, b]` seconds (kidnapped only).
    #[serde(default)]
    pub kidnap_window_s: Option<Spanned<[f64; 2]>>,
    /// The kidnap target is at least this far from the robot, metres.
    #[serde(default)]
    pub min_distance_m: Option<Spanned<f64>>,
}

fn default_sigma_xy() -> f64 {
    0.1
}
fn default_sigma_yaw() -> f64 {
    5.0
}

/// Open or closed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DoorState {
    /// The doorway is passable and invisible to the LiDAR.
    Open,
    /// The door fills the doorway.
    Closed,
}

impl DoorState {
    /// True for `Open`.
    pub fn is_open(self) -> bool {
        self == DoorState::Open
    }
}

/// A person that appears during the run and walks a looping route.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonSpec {
    /// Name, for `person_leaves`.
    pub name: String,
    /// Waypoints `[x, y]`, metres; the person appears at the first.
    pub route: Vec<[f64; 2]>,
    /// Walking speed, m/s.
    #[serde(default = "default_walk")]
    pub speed_mps: f64,
}

fn default_walk() -> f64 {
    1.0
}

/// Something that happens at a time. Exactly one of `door`, `person_appears`,
/// `person_leaves` and `lidar_glitch` is given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventSpec {
    /// When, seconds since the start.
    pub at_s: Spanned<f64>,
    /// Door id (with `state`).
    #[serde(default)]
    pub door: Option<String>,
    /// The door's new state.
    #[serde(default)]
    pub state: Option<DoorState>,
    /// A person enters.
    #[serde(default)]
    pub person_appears: Option<PersonSpec>,
    /// A person (by name) leaves.
    #[serde(default)]
    pub person_leaves: Option<String>,
    /// The LiDAR returns garbage for a while: every range of every scan in
    /// `[at_s, at_s + duration_s)` is drawn uniformly in `[range_min, range_max]` (a seeded
    /// stream of its own, so the other scans are those of the run without the glitch). The
    /// chapter's "single glitched reading": Augmented MCL's `w_avg` collapses for one step.
    #[serde(default)]
    pub lidar_glitch: Option<GlitchSpec>,
}

/// How long a LiDAR glitch lasts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GlitchSpec {
    /// Duration, seconds (> 0; one scan at 10 Hz is 0.1).
    pub duration_s: f64,
}

/// The crowd: people on seeded random tours between free goals.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CrowdSpec {
    /// Number of people.
    pub people: u32,
    /// Walking speed, m/s.
    pub speed_mps: f64,
}

impl Default for CrowdSpec {
    fn default() -> Self {
        Self {
            people: 0,
            speed_mps: 1.0,
        }
    }
}

/// An extra friction zone laid over the map's own.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionZoneSpec {
    /// `[x0, y0, x1, y1]`, metres.
    pub rect: [f64; 4],
    /// Coulomb friction coefficient.
    pub friction: f64,
}

/// The map the localizers get: a rasterization of the static world.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LocalizerMapSpec {
    /// Cell size, metres.
    #[serde(default = "default_resolution")]
    pub resolution_m: f64,
    /// Door states as drawn in the localizer's map, overriding the world's initial states
    /// (the door-change scenarios).
    #[serde(default)]
    pub doors: BTreeMap<String, DoorState>,
}

fn default_resolution() -> f64 {
    0.05
}

impl Default for LocalizerMapSpec {
    fn default() -> Self {
        Self {
            resolution_m: default_resolution(),
            doors: BTreeMap::new(),
        }
    }
}

/// A named region of the map for mode analysis (the twin rooms' A and C).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionSpec {
    /// Name, for reports.
    pub name: String,
    /// `[x0, y0, x1, y1]`, metres.
    pub rect: [f64; 4],
}

impl RegionSpec {
    /// True when `(x, y)` lies in the region (closed on the low edges, open on the high).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let [x0, y0, x1, y1] = self.rect;
        x >= x0 && x < x1 && y >= y0 && y < y1
    }
}
