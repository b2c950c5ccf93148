//! An external localizer in Rust, built on the `localizers` crate: Augmented MCL behind
//! locbench's external-localizer protocol (JSON Lines on stdin/stdout, version 1).
//!
//! ```sh
//! cargo build --release --example external_rust_mcl
//! locbench run my.yaml --localizer-cmd target/release/examples/external_rust_mcl
//! ```
//!
//! It reads the ROS map files the harness writes, builds `localizers`' AMCL, and answers every
//! tick with an estimate valid at that tick's odometry pose: the last correction composed with
//! the odometry since (as map->odom does in ROS), since the filter corrects only after
//! `update_min_d` / `update_min_a` of motion.

use std::io::{BufRead, Write};
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use localizers::{
    AmclConfig, CellState, Initialization, LaserScan, Localizer, LocalizerSpec, OccupancyGrid,
    Pose2, SensorMount,
};
use scenarios::external::protocol::{
    FromLocalizer, InitMsg, MountMsg, PROTOCOL_VERSION, PoseMsg, ToLocalizer,
};

/// A map_server YAML's `key: value` lines (enough for the files locbench writes).
fn yaml_value<'a>(text: &'a str, key: &str) -> Result<&'a str> {
    text.lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(':'))
        .map(str::trim)
        .with_context(|| format!("map YAML has no `{key}`"))
}

/// Reads the map files into the localizers' trinary grid (map_server's trinary rule).
fn read_map(yaml_path: &str, image_path: &str) -> Result<OccupancyGrid> {
    let yaml = std::fs::read_to_string(yaml_path).with_context(|| yaml_path.to_string())?;
    let resolution: f64 = yaml_value(&yaml, "resolution")?.parse()?;
    let occ_t: f64 = yaml_value(&yaml, "occupied_thresh")?.parse()?;
    let free_t: f64 = yaml_value(&yaml, "free_thresh")?.parse()?;
    let origin: Vec<f64> = yaml_value(&yaml, "origin")?
        .trim_matches(['[', ']'])
        .split(',')
        .map(|v| v.trim().parse())
        .collect::<Result<_, _>>()?;
    let data = std::fs::read(image_path).with_context(|| image_path.to_string())?;
    // P5 header: magic, width, height, maxval, one whitespace byte, then pixels.
    let mut fields = Vec::new();
    let mut pos = 0;
    while fields.len() < 4 {
        while data.get(pos).is_some_and(u8::is_ascii_whitespace) {
            pos += 1;
        }
        if data.get(pos) == Some(&b'#') {
            while data.get(pos).is_some_and(|&c| c != b'\n') {
                pos += 1;
            }
            continue;
        }
        let start = pos;
        while data.get(pos).is_some_and(|c| !c.is_ascii_whitespace()) {
            pos += 1;
        }
        fields.push(std::str::from_utf8(&data[start..pos])?.to_string());
    }
    if fields[0] != "P5" || fields[3] != "255" {
        bail!("{image_path}: not an 8-bit binary PGM");
    }
    let (w, h): (usize, usize) = (fields[1].parse()?, fields[2].parse()?);
    let pixels = data
        .get(pos + 1..pos + 1 + w * h)
        .with_context(|| format!("{image_path}: short pixel data"))?;
    let mut cells = Vec::with_capacity(w * h);
    for iy in 0..h {
        let row = h - 1 - iy; // image row 0 is the top of the map
        for ix in 0..w {
            let occ = (255.0 - f64::from(pixels[row * w + ix])) / 255.0;
            cells.push(if occ > occ_t {
                CellState::Occupied
            } else if occ < free_t {
                CellState::Free
            } else {
                CellState::Unknown
            });
        }
    }
    Ok(OccupancyGrid::new(
        w, h, resolution, origin[0], origin[1], cells,
    )?)
}

fn pose(p: &PoseMsg) -> Pose2 {
    Pose2::new(p.x, p.y, p.yaw)
}

fn send(out: &mut impl Write, msg: &FromLocalizer) -> Result<()> {
    serde_json::to_writer(&mut *out, msg)?;
    out.write_all(b"\n")?;
    Ok(out.flush()?)
}

fn main() -> Result<()> {
    let stdin = std::io::stdin();
    let mut out = std::io::stdout().lock();
    let mut seed = 0;
    let mut filter: Option<Box<dyn Localizer>> = None;
    // The last correction and the odometry pose it was made at.
    let mut anchor: Option<(Pose2, Pose2)> = None;
    for line in stdin.lock().lines() {
        let msg: ToLocalizer = serde_json::from_str(&line?)?;
        match msg {
            ToLocalizer::Hello {
                protocol_version,
                seed: s,
                ..
            } => {
                if protocol_version != PROTOCOL_VERSION {
                    eprintln!(
                        "rust_mcl speaks protocol {PROTOCOL_VERSION}, not {protocol_version}"
                    );
                }
                seed = s;
                send(
                    &mut out,
                    &FromLocalizer::Hello {
                        protocol_version: PROTOCOL_VERSION,
                        name: "rust_mcl".into(),
                        version: env!("CARGO_PKG_VERSION").into(),
                    },
                )?;
            }
            ToLocalizer::Map {
                yaml,
                image,
                laser_mount:
                    MountMsg {
                        x,
                        y,
                        yaw,
                        inverted,
                    },
                ..
            } => {
                let map = Arc::new(read_map(&yaml, &image)?);
                let mount = SensorMount {
                    pose: Pose2::new(x, y, yaw),
                    inverted,
                };
                let spec = LocalizerSpec::Amcl(AmclConfig {
                    max_particles: 1500,
                    min_particles: 300,
                    ..AmclConfig::default()
                });
                filter = Some(localizers::build(&spec, map, mount, seed)?);
                send(&mut out, &FromLocalizer::Ready)?;
            }
            ToLocalizer::Init(init) => {
                let f = filter.as_mut().context("init before map")?;
                let r = match init {
                    InitMsg::Global => f.initialize(&Initialization::Global),
                    InitMsg::Tracking { mean, covariance } => {
                        f.initialize(&Initialization::Tracking {
                            mean: pose(&mean),
                            covariance: std::array::from_fn(|r| {
                                std::array::from_fn(|c| covariance[r * 3 + c])
                            }),
                        })
                    }
                    InitMsg::Particles { poses } => f.initialize_particles(
                        &poses
                            .iter()
                            .map(|p| Pose2::new(p[0], p[1], p[2]))
                            .collect::<Vec<_>>(),
                    ),
                };
                anchor = None;
                match r {
                    Ok(()) => send(&mut out, &FromLocalizer::Ready)?,
                    Err(e) => send(
                        &mut out,
                        &FromLocalizer::Error {
                            message: e.to_string(),
                        },
                    )?,
                }
            }
            ToLocalizer::Tick {
                seq,
                odom,
                scan,
                want_particles,
                ..
            } => {
                let f = filter.as_mut().context("tick before map")?;
                let odom = pose(&odom);
                let scan = LaserScan {
                    angle_min: scan.angle_min,
                    angle_increment: scan.angle_increment,
                    range_min: scan.range_min,
                    range_max: scan.range_max,
                    ranges: scan
                        .ranges
                        .iter()
                        .map(|r| r.unwrap_or(f32::INFINITY))
                        .collect(),
                };
                let d = f.update(&odom, &scan, want_particles)?;
                let Some(e) = f.estimate() else {
                    send(&mut out, &FromLocalizer::None { seq })?;
                    continue;
                };
                if d.corrected || anchor.is_none() {
                    anchor = Some((e.pose, odom));
                }
                // The estimate at this tick's odometry pose: correction (+) odometry since.
                let (at, odom_at) = anchor.unwrap_or((e.pose, odom));
                let now = at.compose(&odom_at.inverse().compose(&odom));
                send(
                    &mut out,
                    &FromLocalizer::Estimate {
                        seq,
                        pose: PoseMsg {
                            x: now.x,
                            y: now.y,
                            yaw: now.theta,
                        },
                        covariance: Some(std::array::from_fn(|i| e.covariance[i / 3][i % 3])),
                        mass: Some(e.mass.clamp(0.0, 1.0)),
                        lost: Some(d.p_inject.is_some_and(|p| p > 0.0)),
                        corrected: Some(d.corrected),
                        particle_count: Some(d.particle_count),
                        particles: d.particles.map(|ps| {
                            ps.iter()
                                .step_by((ps.len() / 200).max(1))
                                .map(|p| [p.pose.x, p.pose.y, p.pose.theta, p.weight])
                                .collect()
                        }),
                    },
                )?;
            }
            ToLocalizer::Bye => break,
        }
    }
    Ok(())
}
