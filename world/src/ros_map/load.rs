//! Loading a map_server map: YAML, then the image it names, then cell values exactly as
//! `nav2_map_server` computes them (occ = 1 - p/255, or p/255 when negated; occupied when
//! occ > occupied_thresh, free when occ < free_thresh, else unknown).

use std::path::{Path, PathBuf};

use super::image::read_image;
use super::image_path::resolve_image;
use super::to_spec::UnknownCells;
use super::yaml::{MapMode, RosMapYaml};
use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::grid::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
use crate::map::MapSpec;

/// A loaded map_server map.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMap {
    /// The YAML it came from.
    pub yaml_path: PathBuf,
    /// The image file, resolved against the YAML's directory (or found in the image
    /// directory the caller named).
    pub image_path: PathBuf,
    /// The parsed YAML.
    pub yaml: RosMapYaml,
    /// The grid (rows bottom first; origin and yaw from the YAML).
    pub grid: OccupancyGrid,
}

/// Loads `yaml_path` and the image it names. A missing image is an error naming that file.
pub fn load(yaml_path: impl AsRef<Path>) -> Result<RosMap, WorldError> {
    load_with(yaml_path, None)
}

/// [`load`], reading the image from `image_dir` (its file name there) when one is given
/// ([`resolve_image`](super::resolve_image)).
pub fn load_with(
    yaml_path: impl AsRef<Path>,
    image_dir: Option<&Path>,
) -> Result<RosMap, WorldError> {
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
    let image_path = resolve_image(yaml_path, &yaml.image, image_dir)?;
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

/// Loads a map_server map straight into a `MapSpec` named after the YAML's file stem, unknown
/// cells unknown space ([`UnknownCells::Solid`]).
pub fn load_spec(yaml_path: impl AsRef<Path>) -> Result<MapSpec, WorldError> {
    load_spec_with(yaml_path, None)
}

/// [`load_spec`] with the image read from `image_dir` when one is given.
pub fn load_spec_with(
    yaml_path: impl AsRef<Path>,
    image_dir: Option<&Path>,
) -> Result<MapSpec, WorldError> {
    let m = load_with(yaml_path.as_ref(), image_dir)?;
    let name = yaml_path
        .as_ref()
        .file_stem()
        .map_or("ros_map".to_string(), |s| s.to_string_lossy().into_owned());
    Ok(m.to_map_spec(&name, UnknownCells::Solid))
}
