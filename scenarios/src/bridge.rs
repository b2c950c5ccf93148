//! The one place where simulator types meet localizer types. A localizer never sees the
//! simulator: everything it is given (poses, scans, the sensor mount, the map it knows) is
//! converted here from the world's and the robot's types into the `localizers` crate's own,
//! and no other file of this crate names both sides. What is converted is exactly what a
//! real robot would publish: the odometry and true poses as plain poses, the scan in
//! `sensor_msgs/LaserScan` conventions, the laser's mount from the URDF, and the map with its
//! three cell states.

use localizers::{CellState, LaserScan, OccupancyGrid, Pose2, SensorMount};

/// Why the world's rasterized map cannot be handed to a localizer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BridgeError {
    /// The grid's origin is rotated; the localizers' grid is axis-aligned.
    #[error("a rasterized grid with a yawed origin")]
    YawedOrigin,
    /// The localizers' grid refused the dimensions or the resolution.
    #[error("localizer map: {0}")]
    Grid(String),
}

/// A world pose (map frame, or the odometry frame for `odom_pose`) as a localizer pose.
pub fn pose(p: world::Pose2) -> Pose2 {
    Pose2::new(p.x, p.y, p.yaw)
}

/// A world LiDAR scan as the `LaserScan` a localizer reads (same conventions: bearings in
/// the sensor frame, `+inf` for no return).
pub fn laser_scan(scan: world::LaserScan) -> LaserScan {
    LaserScan {
        angle_min: scan.angle_min,
        angle_increment: scan.angle_increment,
        range_min: scan.range_min,
        range_max: scan.range_max,
        ranges: scan.ranges,
    }
}

/// The laser's mount on the base, as the URDF states it (planar pose, and whether it is
/// mounted upside down, which reverses its bearings).
pub fn sensor_mount(m: &robots::LaserMount) -> SensorMount {
    let (x, y, yaw) = m.planar();
    SensorMount {
        pose: Pose2::new(x, y, yaw),
        inverted: m.inverted(),
    }
}

/// Converts the world's rasterized grid to the localizers' grid (0 free, 100 occupied,
/// -1 unknown; anything else by map_server's 0.65 / 0.196 thresholds on a 0..100 scale).
pub fn localizer_map(g: &world::OccupancyGrid) -> Result<OccupancyGrid, BridgeError> {
    if g.origin.yaw.abs() > 1e-12 {
        return Err(BridgeError::YawedOrigin);
    }
    let cells = g
        .data
        .iter()
        .map(|&v| match v {
            v if v < 0 => CellState::Unknown,
            v if v >= 65 => CellState::Occupied,
            v if v <= 19 => CellState::Free,
            _ => CellState::Unknown,
        })
        .collect();
    OccupancyGrid::new(
        g.width,
        g.height,
        g.resolution,
        g.origin.x,
        g.origin.y,
        cells,
    )
    .map_err(|e| BridgeError::Grid(e.to_string()))
}

/// Writes the localizers' grid as ROS `map_server` files `dir/name.yaml` + `dir/name.pgm`
/// (the inverse of [`localizer_map`]: free 254, occupied 0, unknown 205), for localizers
/// that read ROS maps (external processes).
pub fn write_localizer_map(
    g: &OccupancyGrid,
    dir: &std::path::Path,
    name: &str,
) -> Result<(std::path::PathBuf, std::path::PathBuf), world::WorldError> {
    let data = g
        .cells()
        .iter()
        .map(|c| match c {
            CellState::Free => world::grid::FREE,
            CellState::Occupied => world::grid::OCCUPIED,
            CellState::Unknown => world::grid::UNKNOWN,
        })
        .collect();
    let wg = world::OccupancyGrid {
        width: g.width(),
        height: g.height(),
        resolution: g.resolution(),
        origin: world::Pose2::new(g.origin().x, g.origin().y, 0.0),
        data,
    };
    world::ros_map::export(&wg, dir, name)
}
