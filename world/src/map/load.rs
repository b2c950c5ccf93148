//! Reading and writing map files, and the embedded Apartment.

use std::path::Path;

use super::spec::MapSpec;
use crate::error::WorldError;

/// The Apartment's map file, compiled into the crate (its exact geometry).
const APARTMENT_YAML: &str = include_str!("../../maps/apartment.yaml");

impl MapSpec {
    /// Parses and validates a map document; `source` names it in errors (a path or a label).
    pub fn from_yaml_str(text: &str, source: &str) -> Result<MapSpec, WorldError> {
        let spec: MapSpec = serde_saphyr::from_str(text).map_err(|e| WorldError::Yaml {
            file: source.to_string(),
            what: "map file",
            message: e.to_string(),
        })?;
        spec.validate(source)?;
        Ok(spec)
    }

    /// Reads, parses and validates a map file.
    pub fn from_yaml_file(path: impl AsRef<Path>) -> Result<MapSpec, WorldError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| WorldError::io(path, "read", e))?;
        MapSpec::from_yaml_str(&text, &path.display().to_string())
    }

    /// The Apartment: three bedrooms A | B | C over a corridor, a living room and a
    /// kitchen with wet tiles; rooms A and C are mirror images about x = 6.
    pub fn apartment() -> MapSpec {
        // The embedded file is checked by the test suite; failing here is a build defect.
        MapSpec::from_yaml_str(APARTMENT_YAML, "<embedded world/maps/apartment.yaml>")
            .expect("the embedded Apartment map is valid")
    }

    /// The embedded Apartment file's text (for `locbench map show` or to start a new map).
    pub fn apartment_yaml() -> &'static str {
        APARTMENT_YAML
    }

    /// Serializes to YAML in the same format `from_yaml_str` reads.
    pub fn to_yaml_string(&self) -> Result<String, WorldError> {
        serde_saphyr::to_string(self).map_err(|e| WorldError::Yaml {
            file: format!("<map {}>", self.name),
            what: "map file (serializing)",
            message: e.to_string(),
        })
    }
}

impl MapSpec {
    /// Reads either a locbench map file or a ROS map_server YAML (recognised by its `image`
    /// key), so the CLI's `--map FILE.yaml` accepts both.
    pub fn from_any_file(path: impl AsRef<Path>) -> Result<MapSpec, WorldError> {
        MapSpec::from_any_file_with(path, None)
    }

    /// [`MapSpec::from_any_file`]; a map_server image is read from `image_dir` (its file name
    /// there) when one is given, as `--map-image-dir` asks.
    pub fn from_any_file_with(
        path: impl AsRef<Path>,
        image_dir: Option<&Path>,
    ) -> Result<MapSpec, WorldError> {
        #[derive(serde::Deserialize)]
        struct Probe {
            #[serde(default)]
            image: Option<serde::de::IgnoredAny>,
        }
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| WorldError::io(path, "read", e))?;
        let is_ros = serde_saphyr::from_str::<Probe>(&text).is_ok_and(|p| p.image.is_some());
        if is_ros {
            crate::ros_map::load_spec_with(path, image_dir)
        } else {
            MapSpec::from_yaml_str(&text, &path.display().to_string())
        }
    }
}
