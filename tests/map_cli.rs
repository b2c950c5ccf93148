//! `locbench map export` / `map show` on ROS maps from the command line: an export at another
//! cell size says it resamples and names the files after the size; a YAML whose absolute image
//! path is missing is refused with where the image may be, and `--map-image-dir` reads it from
//! there only when asked.

use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-mapcli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A 4 x 2 map at 0.05 m (top row `#?..`, bottom row `....`) whose YAML names `image`.
fn write_map(dir: &Path, image: &str) -> PathBuf {
    let mut pgm = b"P5\n4 2\n255\n".to_vec();
    pgm.extend_from_slice(&[0, 205, 254, 254, 254, 254, 254, 254]);
    std::fs::write(dir.join("m.pgm"), pgm).unwrap();
    let yaml = dir.join("m.yaml");
    std::fs::write(
        &yaml,
        format!("image: {image}\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"),
    )
    .unwrap();
    yaml
}

fn locbench(args: &[&str]) -> (Option<i32>, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn export_at_another_cell_size_says_it_resamples() {
    let dir = tmp("resample");
    let yaml = write_map(&dir, "m.pgm");
    let out = dir.join("out");
    let (y, o) = (yaml.to_str().unwrap(), out.to_str().unwrap());
    let (code, stdout, stderr) = locbench(&[
        "map",
        "export",
        "--map",
        y,
        "--out",
        o,
        "--resolution",
        "0.1",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(stderr, "resampling from 0.05 m to 0.1 m\n");
    assert_eq!(
        stdout,
        format!(
            "{}\n{}\n",
            out.join("m_0.10m.yaml").display(),
            out.join("m_0.10m.pgm").display()
        )
    );
    // Its own cell size: the name and behaviour of before, nothing said.
    let (code, stdout, stderr) = locbench(&["map", "export", "--map", y, "--out", o]);
    assert_eq!((code, stderr.as_str()), (Some(0), ""));
    assert!(stdout.starts_with(&format!("{}\n", out.join("m.yaml").display())));
    let pgm = std::fs::read(out.join("m.pgm")).unwrap();
    assert_eq!(
        &pgm[pgm.len() - 8..],
        &[0, 205, 254, 254, 254, 254, 254, 254]
    );
}

#[test]
fn a_missing_absolute_image_is_refused_with_where_it_may_be() {
    let dir = tmp("abs");
    let yaml = write_map(&dir, "/home/robot/maps/m.pgm");
    let y = yaml.to_str().unwrap();
    let png = dir.join("m.png");
    let p = png.to_str().unwrap();
    let (code, _, stderr) = locbench(&["map", "show", "--map", y, "--out", p]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains(&format!(
            "found /home/robot/maps/m.pgm does not exist; the image may sit beside the YAML as m.pgm ({} exists); pass --map-image-dir {} to `locbench map` or `scan`, or fix the path in the YAML",
            dir.join("m.pgm").display(),
            dir.display()
        )),
        "{stderr}"
    );
    assert!(!png.exists(), "nothing drawn from a guessed image");
    let d = dir.to_str().unwrap();
    let (code, _, stderr) =
        locbench(&["map", "show", "--map", y, "--map-image-dir", d, "--out", p]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(png.is_file());
}
