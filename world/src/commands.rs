//! What the world-related commands of the command line do (`locbench map export`, `locbench
//! map show`, `locbench scan`), as plain functions of typed arguments: the command line parses
//! its flags into these and prints what they return.

use std::path::{Path, PathBuf};

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::World;
use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::lidar::{LaserScan, LidarNoise, LidarSpec};
use crate::map::MapSpec;
use crate::people::CrowdSpec;
use crate::physics::WorldConfig;
use crate::render::RenderOptions;

/// The map at `path` (locbench map file or ROS map_server YAML), or the Apartment.
pub fn load_map(path: Option<&Path>) -> Result<MapSpec, WorldError> {
    path.map_or_else(|| Ok(MapSpec::apartment()), MapSpec::from_any_file)
}

/// A world for `map` with `doors` applied.
pub fn world_with_doors(
    map: &MapSpec,
    doors: &[(String, bool)],
    seed: u64,
) -> Result<World, WorldError> {
    let mut w = World::new(
        map,
        WorldConfig {
            seed,
            ..WorldConfig::default()
        },
    )?;
    for (id, open) in doors {
        w.set_door(id, *open)?;
    }
    Ok(w)
}

/// `locbench map export`: rasterizes `map` (the Apartment when `None`) at `resolution` metres
/// per cell with `doors` (`(id, open)`) applied, and writes `out_dir/<map name>.yaml` and
/// `.pgm`; returns their paths.
pub fn map_export(
    map: Option<&Path>,
    out_dir: &Path,
    resolution: f64,
    doors: &[(String, bool)],
) -> Result<(PathBuf, PathBuf), WorldError> {
    let spec = load_map(map)?;
    let w = world_with_doors(&spec, doors, 0)?;
    let grid = w.rasterize(resolution, &[])?;
    crate::ros_map::export(&grid, out_dir, &spec.name)
}

/// What `locbench scan` asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanRequest {
    /// Map file, or `None` for the Apartment.
    pub map: Option<PathBuf>,
    /// Sensor pose in the world.
    pub pose: Pose2,
    /// True for `LidarNoise::typical()`, false for a noise-free scan.
    pub noise: bool,
    /// Door overrides, `(id, open)`.
    pub doors: Vec<(String, bool)>,
    /// Number of random-tour people placed at random free spots.
    pub people: usize,
    /// Seed for the people's placement and the noise.
    pub seed: u64,
}

/// `locbench scan`: the scan a default LiDAR (360 beams, 0.12-12 m) at the request's pose
/// would take. People keep 0.5 m
/// clear of the sensor so they never swallow it.
pub fn scan(req: &ScanRequest) -> Result<LaserScan, WorldError> {
    let spec = load_map(req.map.as_deref())?;
    let mut w = world_with_doors(&spec, &req.doors, req.seed)?;
    if req.people > 0 {
        w.add_crowd(&CrowdSpec {
            count: req.people,
            radius: 0.22,
            speed: 1.0,
            pause: [0.5, 3.0],
            keep_clear: vec![[req.pose.x, req.pose.y, 0.5]],
        })?;
    }
    let lidar = LidarSpec {
        noise: if req.noise {
            LidarNoise::typical()
        } else {
            LidarNoise::off()
        },
        ..LidarSpec::default()
    };
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(req.seed);
    w.scan(req.pose, false, &lidar, None, &mut rng)
}

/// `locbench map show`: renders `map` (the Apartment when `None`) with `doors` applied to the
/// PNG file `out`.
pub fn map_show(
    map: Option<&Path>,
    out: &Path,
    doors: &[(String, bool)],
) -> Result<(), WorldError> {
    let spec = load_map(map)?;
    // Validate door ids against the map before drawing.
    world_with_doors(&spec, doors, 0)?;
    let opts = RenderOptions {
        doors: doors.to_vec(),
        ..RenderOptions::default()
    };
    crate::render::render_png(&spec, &opts, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scan_command_closed_door_and_json() {
        let req = ScanRequest {
            map: None,
            pose: Pose2::new(6.0, 4.75, 0.0),
            noise: false,
            doors: vec![("room_b".into(), false)],
            people: 0,
            seed: 0,
        };
        let s = scan(&req).unwrap();
        assert!((s.ranges[270] as f64 - 0.7).abs() < 1e-4);
        let json = scan(&ScanRequest {
            doors: vec![],
            ..req.clone()
        })
        .unwrap()
        .to_json();
        assert!(json.starts_with("{\"angle_min\":-3.14159"), "{json}");
        assert!(json.contains("\"range_max\":12,") && json.matches(',').count() == 4 + 359);
        let unknown = scan(&ScanRequest {
            doors: vec![("room_q".into(), false)],
            ..req.clone()
        });
        assert!(unknown.is_err());
        // With people the scan changes but stays deterministic in the seed.
        let crowd = ScanRequest {
            people: 6,
            seed: 4,
            ..req
        };
        assert_eq!(scan(&crowd).unwrap(), scan(&crowd).unwrap());
    }
}
