//! Where a map_server YAML's image is: the `image` path resolved against the YAML's
//! directory, or, only when the user names one, the same file name in an image directory.
//!
//! map_saver writes whatever path it was given, often absolute; copied to another machine
//! such a YAML names a file that is not there while the image sits beside it. That is never
//! repaired silently: the error says so, and the user opts in with an image directory.

use std::path::{Path, PathBuf};

use crate::error::WorldError;

/// The image file the YAML at `yaml_path` (whose `image` key is `image`) names, or, with
/// `image_dir`, `image_dir/<file name of image>`. Refuses a file that does not exist, naming
/// it, and for an absolute path that is missing says whether the file sits beside the YAML.
pub fn resolve_image(
    yaml_path: &Path,
    image: &str,
    image_dir: Option<&Path>,
) -> Result<PathBuf, WorldError> {
    let file = yaml_path.display().to_string();
    let yaml_dir = yaml_path.parent().unwrap_or(Path::new("."));
    let named = Path::new(image);
    let name = named.file_name().map(PathBuf::from).ok_or_else(|| {
        WorldError::invalid(&file, "image", "a path ending in a file name", image)
    })?;
    if let Some(dir) = image_dir {
        let path = dir.join(&name);
        if !path.is_file() {
            return Err(WorldError::invalid(
                file,
                "image",
                format!(
                    "an existing image file {} in the image directory {}",
                    name.display(),
                    dir.display()
                ),
                format!("{} does not exist", path.display()),
            ));
        }
        return Ok(path);
    }
    let path = yaml_dir.join(named);
    if path.is_file() {
        return Ok(path);
    }
    let mut found = format!("{} does not exist", path.display());
    if named.is_absolute() {
        let beside = yaml_dir.join(&name);
        let there = if beside.is_file() {
            format!("{} exists", beside.display())
        } else {
            format!("{} does not exist either", beside.display())
        };
        found.push_str(&format!(
            "; the image may sit beside the YAML as {} ({there}); pass --map-image-dir {} to `locbench map` or `scan`, or fix the path in the YAML",
            name.display(),
            if yaml_dir.as_os_str().is_empty() {
                ".".to_string()
            } else {
                yaml_dir.display().to_string()
            }
        ));
    }
    Err(WorldError::invalid(
        file,
        "image",
        "an existing image file (relative to the YAML's directory)",
        found,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(test: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("locbench-imgpath-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn relative_paths_resolve_beside_the_yaml() {
        let d = scratch("relative");
        std::fs::write(d.join("m.pgm"), b"x").unwrap();
        let yaml = d.join("m.yaml");
        assert_eq!(
            resolve_image(&yaml, "m.pgm", None).unwrap(),
            d.join("m.pgm")
        );
        let e = resolve_image(&yaml, "other.pgm", None)
            .unwrap_err()
            .to_string();
        assert!(e.ends_with("other.pgm does not exist"), "{e}");
    }

    #[test]
    fn a_missing_absolute_path_says_whether_the_file_sits_beside_the_yaml() {
        let d = scratch("absolute");
        std::fs::write(d.join("m.pgm"), b"x").unwrap();
        let yaml = d.join("m.yaml");
        let e = resolve_image(&yaml, "/home/someone/maps/m.pgm", None)
            .unwrap_err()
            .to_string();
        let want = format!(
            "image: expected an existing image file (relative to the YAML's directory), found /home/someone/maps/m.pgm does not exist; the image may sit beside the YAML as m.pgm ({} exists); pass --map-image-dir {} to `locbench map` or `scan`, or fix the path in the YAML",
            d.join("m.pgm").display(),
            d.display()
        );
        assert!(e.ends_with(&want), "{e}");
        let e = resolve_image(&yaml, "/home/someone/maps/n.pgm", None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("n.pgm does not exist either"), "{e}");
        // Only when asked: the same file name in the image directory.
        assert_eq!(
            resolve_image(&yaml, "/home/someone/maps/m.pgm", Some(&d)).unwrap(),
            d.join("m.pgm")
        );
        let e = resolve_image(&yaml, "/x/n.pgm", Some(&d))
            .unwrap_err()
            .to_string();
        assert!(e.contains("in the image directory"), "{e}");
    }
}
