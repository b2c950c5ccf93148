//! The real-material matrix: a short tracking and a short kidnapped scenario for every
//! map_server map and every URDF of a fixtures folder (`maps/**/*.yaml`, `urdf/*.urdf`), so a
//! user can see how the localizers fare on real scanned maps with real robots, and CI can
//! hold them to it. A map or robot that does not load is listed with the loader's reason, not
//! run.

use std::path::{Path, PathBuf};

use crate::runner::prepare;
use crate::spec::{LoadedScenario, load_str};

use super::structure::{BeamReturns, beam_returns};

/// A map or robot of the folder that the matrix does not run, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Skipped {
    /// The file, as found.
    pub file: PathBuf,
    /// The loader's refusal.
    pub reason: String,
}

/// The matrix of one fixtures folder.
#[derive(Debug, Default)]
pub struct RealMaterial {
    /// Two scenarios per (map, robot): `MAP.ROBOT.tracking` and `MAP.ROBOT.kidnapped`.
    pub scenarios: Vec<LoadedScenario>,
    /// The maps that loaded, by stem, with how much structure each offers the default
    /// 12 m LiDAR.
    pub maps: Vec<(String, BeamReturns)>,
    /// The robots that loaded, by stem, with the laser the matrix chose where the URDF has
    /// several.
    pub robots: Vec<String>,
    /// What did not load.
    pub skipped: Vec<Skipped>,
}

/// The robot block the matrix gives a URDF, and the laser it named for a robot with several
/// (the first candidate); the loader's refusal when it loads neither with the loader's
/// defaults nor with that laser named.
fn robot_block(urdf: &Path) -> Result<(String, Option<String>), String> {
    let path = urdf.display().to_string();
    let defaults = robots::UrdfOptions::default();
    match robots::RobotModel::from_urdf_file(urdf, &defaults) {
        Ok(_) => Ok((format!("{{urdf: {}}}", quoted(&path)), None)),
        Err(robots::UrdfError::AmbiguousLaserLink { links, .. }) => {
            let first = links.first().cloned().ok_or("no laser candidate")?;
            let named = robots::UrdfOptions {
                laser_link: Some(first.clone()),
                ..defaults
            };
            robots::RobotModel::from_urdf_file(urdf, &named).map_err(|e| e.to_string())?;
            Ok((
                format!(
                    "{{urdf: {}, laser_link: {}}}",
                    quoted(&path),
                    quoted(&first)
                ),
                Some(first),
            ))
        }
        Err(e) => Err(e.to_string()),
    }
}

/// Loads a map_server map and measures its structure. Only trinary maps are localization
/// maps: `mode: scale` and `raw` files are Nav2's costmap filter masks (speed limits, keep-out
/// zones), whose grey levels are not occupancy.
fn load_map(f: &Path) -> Result<BeamReturns, String> {
    let m = world::ros_map::load(f).map_err(|e| e.to_string())?;
    if m.yaml.mode != world::ros_map::MapMode::Trinary {
        return Err(format!(
            "mode {:?}: a costmap filter mask, not an occupancy map",
            m.yaml.mode
        ));
    }
    // The world the scenarios will build from this file (as `load_spec` makes it).
    let spec = m.to_map_spec(&label(f), world::ros_map::UnknownCells::Solid);
    beam_returns(&spec, 12.0, 200, 72).map_err(|e| e.to_string())
}

/// A YAML double-quoted string.
fn quoted(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

/// Files under `dir` (recursively) whose name ends with `ext`, sorted.
fn files_with(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            files_with(&p, ext, out);
        } else if p.extension().is_some_and(|e| e == ext) {
            out.push(p);
        }
    }
}

/// The label of a file: its stem with anything outside `[A-Za-z0-9_-]` replaced by `_`.
fn label(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The two scenarios of one pair, as YAML. `trials` seeded trials each; the robot drives a
/// random tour of its start's region at 0.4 m/s (0.3 m clearance or the footprint's reach,
/// whichever is larger), the LiDAR is the suite's default 360-beam, 12 m one at the URDF's
/// laser mount, and the kidnap moves it at least 2 m at a seeded time in [12, 18] s.
fn pair_yaml(name: &str, map: &Path, robot: &str, trials: u32) -> [String; 2] {
    let common = format!(
        "trials: {trials}\nmap: {{ros: {}}}\nrobot: {robot}\n\
         lidar: {{noise: {{sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}}}\n\
         route:\n  random_tour: {{goals: 6, clearance_m: 0.3}}\n  max_speed_mps: 0.4\n",
        quoted(&map.display().to_string())
    );
    [
        format!(
            "name: {name}.tracking\ndescription: tracking on a real map with a real robot\n\
             duration_s: 25\n{common}\
             task: {{type: tracking, initial_sigma_xy_m: 0.1, initial_sigma_yaw_deg: 5}}\n"
        ),
        format!(
            "name: {name}.kidnapped\ndescription: a kidnap on a real map with a real robot\n\
             duration_s: 35\n{common}\
             task: {{type: kidnapped, kidnap_window_s: [12, 18], min_distance_m: 2.0}}\n"
        ),
    ]
}

/// The matrix of `fixtures` (a folder with `maps/` and `urdf/`), `trials` trials per
/// scenario. Maps are the map_server YAMLs that load; robots the URDFs that load.
pub fn real_material(fixtures: &Path, trials: u32) -> RealMaterial {
    let mut m = RealMaterial::default();
    let (mut map_files, mut urdf_files) = (Vec::new(), Vec::new());
    files_with(&fixtures.join("maps"), "yaml", &mut map_files);
    files_with(&fixtures.join("urdf"), "urdf", &mut urdf_files);
    let mut maps = Vec::new();
    for f in map_files {
        match load_map(&f) {
            Ok(returns) => {
                m.maps.push((label(&f), returns));
                maps.push((label(&f), f));
            }
            Err(reason) => m.skipped.push(Skipped { file: f, reason }),
        }
    }
    let mut robots_ok = Vec::new();
    for f in urdf_files {
        match robot_block(&f) {
            Ok((block, laser)) => {
                let l = label(&f);
                m.robots.push(match laser {
                    Some(link) => format!("{l} (laser {link})"),
                    None => l.clone(),
                });
                robots_ok.push((l, block));
            }
            Err(reason) => m.skipped.push(Skipped { file: f, reason }),
        }
    }
    for (ml, mf) in &maps {
        for (rl, block) in &robots_ok {
            for text in pair_yaml(&format!("{ml}.{rl}"), mf, block, trials) {
                // Prepared here so that a pair the map cannot host (a robot too wide for any
                // of its free space) is listed with the reason, not run into a failure.
                let loaded = load_str(&text, &format!("<real-material:{ml}.{rl}>"), None)
                    .map_err(|e| e.to_string())
                    .and_then(|sc| prepare(&sc).map(|_| sc).map_err(|e| e.to_string()));
                match loaded {
                    Ok(sc) => m.scenarios.push(sc),
                    Err(e) => {
                        m.skipped.push(Skipped {
                            file: mf.clone(),
                            reason: format!("with {rl}: {e}"),
                        });
                        break; // the kidnapped twin fails the same way
                    }
                }
            }
        }
    }
    m
}
