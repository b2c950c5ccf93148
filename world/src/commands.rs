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

/// The map at `path` (locbench map file or ROS map_server YAML, its image read from
/// `image_dir` when one is given), or the Apartment.
pub fn load_map(path: Option<&Path>, image_dir: Option<&Path>) -> Result<MapSpec, WorldError> {
    path.map_or_else(
        || Ok(MapSpec::apartment()),
        |p| MapSpec::from_any_file_with(p, image_dir),
    )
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

/// What `locbench map export` asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportRequest {
    /// Map file, or `None` for the Apartment.
    pub map: Option<PathBuf>,
    /// Where a map_server YAML's image is read from instead of its `image` path.
    pub image_dir: Option<PathBuf>,
    /// Output directory.
    pub out_dir: PathBuf,
    /// Cell size, metres; `None`: the map's own (an imported map's), else 0.05.
    pub resolution: Option<f64>,
    /// Door overrides, `(id, open)`.
    pub doors: Vec<(String, bool)>,
}

/// What `locbench map export` wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// The map_server YAML.
    pub yaml: PathBuf,
    /// The PGM it names.
    pub pgm: PathBuf,
    /// The cell size written, metres.
    pub resolution: f64,
    /// The map's own cell size when the grid was resampled from it (`grid::resample`).
    pub resampled_from: Option<f64>,
}

/// `locbench map export`: rasterizes the map with the doors applied and writes
/// `out_dir/<map name>.yaml` and `.pgm`. A map imported at one cell size and exported at
/// another is rasterized at its own, then resampled by [`crate::grid::resample`]'s rule, and
/// the files are named after the size written (`<name>_0.10m.yaml`), so they are never taken
/// for the original.
pub fn map_export(req: &ExportRequest) -> Result<Exported, WorldError> {
    let spec = load_map(req.map.as_deref(), req.image_dir.as_deref())?;
    let w = world_with_doors(&spec, &req.doors, 0)?;
    let resolution = req.resolution.or(spec.cell_size).unwrap_or(0.05);
    let (grid, name, resampled_from) = match spec.cell_size {
        Some(own) if own != resolution => {
            let grid = crate::grid::resample(&w.rasterize(own, &[])?, resolution)?;
            let name = format!("{}_{}m", spec.name, resolution_label(resolution));
            (grid, name, Some(own))
        }
        _ => (w.rasterize(resolution, &[])?, spec.name.clone(), None),
    };
    let (yaml, pgm) = crate::ros_map::export(&grid, &req.out_dir, &name)?;
    Ok(Exported {
        yaml,
        pgm,
        resolution,
        resampled_from,
    })
}

/// A cell size for a file name: two decimals when they say it exactly (`0.10`), else every
/// digit it takes (`0.025`).
fn resolution_label(r: f64) -> String {
    let short = format!("{r:.2}");
    if short.parse::<f64>() == Ok(r) {
        short
    } else {
        r.to_string()
    }
}

/// What `locbench scan` asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanRequest {
    /// Map file, or `None` for the Apartment.
    pub map: Option<PathBuf>,
    /// Where a map_server YAML's image is read from instead of its `image` path.
    pub image_dir: Option<PathBuf>,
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
    let spec = load_map(req.map.as_deref(), req.image_dir.as_deref())?;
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

/// `locbench map show`: renders `map` (the Apartment when `None`, its image read from
/// `image_dir` when given) with `doors` applied to the PNG file `out`.
pub fn map_show(
    map: Option<&Path>,
    image_dir: Option<&Path>,
    out: &Path,
    doors: &[(String, bool)],
) -> Result<(), WorldError> {
    let spec = load_map(map, image_dir)?;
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
            image_dir: None,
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
