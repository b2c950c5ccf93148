//! Loading a map_server map: YAML, then the image it names, then cell values exactly as
//! `nav2_map_server` computes them (occ = 1 - p/255, or p/255 when negated; occupied when
//! occ > occupied_thresh, free when occ < free_thresh, else unknown).

use std::path::{Path, PathBuf};

use super::boxes::merge_cells;
use super::image::read_image;
use super::yaml::{MapMode, RosMapYaml};
use crate::error::WorldError;
use crate::geometry::{Pose2, Rect};
use crate::grid::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
use crate::map::{BoxSpec, MapSpec, WallSpec};

/// What unknown cells (-1) of an imported map become in the world.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UnknownCells {
    /// Solid, like occupied cells: nothing drives, walks or is kidnapped into space the map
    /// does not know (usually outside the building; the LiDAR rarely sees it, being behind
    /// walls). The default.
    #[default]
    Solid,
    /// Open floor.
    Open,
}

/// A loaded map_server map.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMap {
    /// The YAML it came from.
    pub yaml_path: PathBuf,
    /// The image file, resolved against the YAML's directory.
    pub image_path: PathBuf,
    /// The parsed YAML.
    pub yaml: RosMapYaml,
    /// The grid (rows bottom first; origin and yaw from the YAML).
    pub grid: OccupancyGrid,
}

/// Loads `yaml_path` and the image it names. A missing image is an error naming that file.
pub fn load(yaml_path: impl AsRef<Path>) -> Result<RosMap, WorldError> {
    let yaml_path = yaml_path.as_ref();
    let file = yaml_path.display().to_string();
    let text =
        std::fs::read_to_string(yaml_path).map_err(|e| WorldError::io(yaml_path, "read", e))?;
    let yaml: RosMapYaml = serde_saphyr::from_str(&text).map_err(|e| WorldError::Yaml {
        file: file.clone(),
        what: "ROS map_server YAML",
        message: e.to_string(),
    })?;
    yaml.validate(&file)?;
    let image_path = yaml_path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&yaml.image);
    if !image_path.is_file() {
        return Err(WorldError::invalid(
            file,
            "image",
            "an existing image file (relative to the YAML's directory)",
            format!("{} does not exist", image_path.display()),
        ));
    }
    let img = read_image(&image_path)?;
    let mut grid = OccupancyGrid::filled(
        img.width,
        img.height,
        yaml.resolution,
        Pose2::new(yaml.origin[0], yaml.origin[1], yaml.origin[2]),
        UNKNOWN,
    );
    for r in 0..img.height {
        for c in 0..img.width {
            let i = r * img.width + c;
            let p = img.pixels[i];
            let shade = p as f64 / 255.0;
            let occ = if yaml.negated() { shade } else { 1.0 - shade };
            let opaque = img.alpha.as_ref().is_none_or(|a| a[i] == 255);
            let v = match yaml.mode {
                MapMode::Trinary | MapMode::Scale if occ > yaml.occupied_thresh => OCCUPIED,
                MapMode::Trinary | MapMode::Scale if occ < yaml.free_thresh => FREE,
                MapMode::Trinary => UNKNOWN,
                MapMode::Scale if !opaque => UNKNOWN,
                MapMode::Scale => {
                    (((occ - yaml.free_thresh) / (yaml.occupied_thresh - yaml.free_thresh)) * 100.0)
                        .round() as i8
                }
                MapMode::Raw if p <= 100 => p as i8,
                MapMode::Raw => UNKNOWN,
            };
            // Image row 0 is the top; grid row 0 the bottom.
            grid.set(c, img.height - 1 - r, v);
        }
    }
    Ok(RosMap {
        yaml_path: yaml_path.to_path_buf(),
        image_path,
        yaml,
        grid,
    })
}

impl RosMap {
    /// The map as a world: occupied cells (value 100, and unknown cells if `unknown` says so)
    /// become solids, merged into rectangles; the rest is open floor. Scale-mode values between
    /// 0 and 100 are open. With a yawed origin the rectangles are rotated about the origin
    /// (written as walls, whose solid may be rotated); without, they are axis-aligned boxes.
    pub fn to_map_spec(&self, name: &str, unknown: UnknownCells) -> MapSpec {
        let g = &self.grid;
        let res = g.resolution;
        let yawed = g.origin.yaw != 0.0;
        let mut walls = Vec::new();
        let mut boxes = Vec::new();
        for (k, (c0, r0, c1, r1)) in merge_cells(g, |v| {
            v == OCCUPIED || (v == UNKNOWN && unknown == UnknownCells::Solid)
        })
        .into_iter()
        .enumerate()
        {
            let (gx0, gy0) = (c0 as f64 * res, r0 as f64 * res);
            let (gx1, gy1) = ((c1 + 1) as f64 * res, (r1 + 1) as f64 * res);
            if yawed {
                let ym = 0.5 * (gy0 + gy1);
                let a = g.origin.transform_point(gx0, ym);
                let b = g.origin.transform_point(gx1, ym);
                walls.push(WallSpec {
                    id: Some(format!("cells_{k}")),
                    from: [a.0, a.1],
                    to: [b.0, b.1],
                    thickness: Some(gy1 - gy0),
                });
            } else {
                let (ox, oy) = (g.origin.x, g.origin.y);
                boxes.push(BoxSpec {
                    id: format!("cells_{k}"),
                    rect: Rect::new(ox + gx0, oy + gy0, ox + gx1, oy + gy1),
                });
            }
        }
        let (w, h) = (g.width as f64 * res, g.height as f64 * res);
        let corners =
            [(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)].map(|(x, y)| g.origin.transform_point(x, y));
        let bounds = corners.iter().skip(1).fold(
            Rect::new(corners[0].0, corners[0].1, corners[0].0, corners[0].1),
            |r, p| r.union(&Rect::new(p.0, p.1, p.0, p.1)),
        );
        MapSpec {
            name: name.to_string(),
            wall_thickness: res,
            default_friction: 0.8,
            bounds: Some(bounds),
            walls,
            boxes,
            doors: Vec::new(),
            friction_zones: Vec::new(),
            rooms: Vec::new(),
        }
    }
}

/// Loads a map_server map straight into a `MapSpec` named after the YAML's file stem, unknown
/// cells solid.
pub fn load_spec(yaml_path: impl AsRef<Path>) -> Result<MapSpec, WorldError> {
    let m = load(yaml_path.as_ref())?;
    let name = yaml_path
        .as_ref()
        .file_stem()
        .map_or("ros_map".to_string(), |s| s.to_string_lossy().into_owned());
    Ok(m.to_map_spec(&name, UnknownCells::Solid))
}
