//! Writing a grid as map_server YAML + binary PGM, byte-compatible with `nav2_map_saver`'s
//! trinary output: free 254, occupied 0, unknown 205, thresholds 0.65 / 0.196.

use std::path::{Path, PathBuf};

use super::image::{Gray, write_pgm};
use crate::error::WorldError;
use crate::grid::{FREE, OCCUPIED, OccupancyGrid};

/// Pixel for a free cell (occupancy 1 - 254/255 = 0.004 < free_thresh).
pub const FREE_PIXEL: u8 = 254;
/// Pixel for an occupied cell (occupancy 1 > occupied_thresh).
pub const OCCUPIED_PIXEL: u8 = 0;
/// Pixel for an unknown cell (occupancy 0.196078..., just above free_thresh 0.196).
pub const UNKNOWN_PIXEL: u8 = 205;

/// Writes `dir/name.yaml` and `dir/name.pgm` (creating `dir`); returns the two paths. The
/// PGM's row 0 is the grid's TOP row, as map_server expects.
pub fn export(
    grid: &OccupancyGrid,
    dir: &Path,
    name: &str,
) -> Result<(PathBuf, PathBuf), WorldError> {
    if name.is_empty() || name.contains(['/', '\\']) {
        return Err(WorldError::invalid(
            "<export>",
            "name",
            "a file stem without slashes",
            format!("{name:?}"),
        ));
    }
    if !(grid.resolution.is_finite() && grid.resolution > 0.0) {
        return Err(WorldError::invalid(
            "<export>",
            "resolution",
            "a cell size > 0 metres",
            grid.resolution.to_string(),
        ));
    }
    std::fs::create_dir_all(dir).map_err(|e| WorldError::io(dir, "create directory", e))?;
    let mut pixels = Vec::with_capacity(grid.width * grid.height);
    for row in (0..grid.height).rev() {
        for col in 0..grid.width {
            pixels.push(match grid.data[row * grid.width + col] {
                FREE => FREE_PIXEL,
                OCCUPIED => OCCUPIED_PIXEL,
                _ => UNKNOWN_PIXEL,
            });
        }
    }
    let pgm = dir.join(format!("{name}.pgm"));
    write_pgm(
        &pgm,
        &Gray {
            width: grid.width,
            height: grid.height,
            pixels,
            alpha: None,
        },
    )?;
    // Written by hand rather than serialized: the exact key order and number style of
    // map_saver's files, with full round-trip precision for the floats.
    let yaml = format!(
        "image: {name}.pgm\nmode: trinary\nresolution: {}\norigin: [{}, {}, {}]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
        grid.resolution, grid.origin.x, grid.origin.y, grid.origin.yaw
    );
    let yaml_path = dir.join(format!("{name}.yaml"));
    std::fs::write(&yaml_path, yaml).map_err(|e| WorldError::io(&yaml_path, "write", e))?;
    Ok((yaml_path, pgm))
}
