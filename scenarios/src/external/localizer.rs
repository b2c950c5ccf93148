//! [`ExternalLocalizer`]: a localizer process behind the [`Localizer`] trait, so the runner
//! replays a log into it exactly as into a built-in one.

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use localizers::{
    Diagnostics, Estimate, Initialization, LaserScan, Localizer, LocalizerError, OccupancyGrid,
    Pose2, SensorMount, WeightedPose,
};

use super::error::ExternalError;
use super::messages::{cloud_of, estimate_of, pose_msg, tick_message};
use super::process::LocalizerProcess;
use super::protocol::{FromLocalizer, InitMsg, MountMsg, PROTOCOL_VERSION, RunMsg, ToLocalizer};
use super::spec::ExternalSpec;

/// The map files written for one process, removed with it.
struct TempMapDir(PathBuf);

impl Drop for TempMapDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A localizer process speaking the external-localizer protocol.
pub struct ExternalLocalizer {
    name: String,
    /// The run, until the handshake sends it.
    run: Option<RunMsg>,
    /// The map files written for the process (YAML, PGM).
    map_files: (PathBuf, PathBuf),
    process: LocalizerProcess,
    tick_timeout: Duration,
    startup_timeout: Duration,
    /// The simulated time of each tick of the log (the trait's update carries no stamp).
    stamps: Vec<f64>,
    seq: u64,
    estimate: Option<Estimate>,
    /// The particles of the latest answer that carried any (for replays and bags).
    last_particles: Option<Vec<WeightedPose>>,
    /// The process's CPU time per update, milliseconds (wall time where `/proc` is missing).
    cpu_ms: Vec<f64>,
    /// The full reason of the first failure, with the phase and tick.
    failure: Option<String>,
    _map_dir: TempMapDir,
}

impl ExternalLocalizer {
    /// Writes `map` for the process as ROS `map_server` files and starts it. `stamps` are the
    /// tick times of the log it will be fed.
    pub fn spawn(
        spec: &ExternalSpec,
        run: RunMsg,
        map: &OccupancyGrid,
        stamps: Vec<f64>,
    ) -> Result<Self, String> {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let dir = std::env::temp_dir().join(format!(
            "locbench-map-{}-{}",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::Relaxed)
        ));
        let map_dir = TempMapDir(dir.clone());
        let (yaml, image) = crate::bridge::write_localizer_map(map, &dir, "map")
            .map_err(|e| ExternalError::MapFiles(e.to_string()).to_string())?;
        let process = LocalizerProcess::spawn(spec)
            .map_err(|e| format!("external localizer `{}`: {e}", run.localizer))?;
        Ok(Self {
            name: run.localizer.clone(),
            run: Some(run),
            map_files: (yaml, image),
            process,
            tick_timeout: Duration::from_secs_f64(spec.timeout_s),
            startup_timeout: Duration::from_secs_f64(spec.startup_timeout_s),
            stamps,
            seq: 0,
            estimate: None,
            last_particles: None,
            cpu_ms: Vec::new(),
            failure: None,
            _map_dir: map_dir,
        })
    }

    /// Exchanges `hello` (refusing another protocol version) and `map` with the process.
    pub fn handshake(
        &mut self,
        seed: u64,
        map: &OccupancyGrid,
        mount: SensorMount,
    ) -> Result<(), String> {
        let Some(run) = self.run.take() else {
            return Err(self.fail(
                "hello",
                ExternalError::Protocol {
                    expected: "one handshake".into(),
                    got: "a second one".into(),
                },
            ));
        };
        let hello = ToLocalizer::Hello {
            protocol_version: PROTOCOL_VERSION,
            run,
            seed,
        };
        match self.exchange(&hello, "hello", self.startup_timeout)? {
            FromLocalizer::Hello {
                protocol_version: PROTOCOL_VERSION,
                ..
            } => {}
            FromLocalizer::Hello {
                protocol_version, ..
            } => {
                return Err(self.fail(
                    "hello",
                    ExternalError::Protocol {
                        expected: format!(
                            "protocol version {PROTOCOL_VERSION} (the version this locbench speaks)"
                        ),
                        got: format!("protocol version {protocol_version}"),
                    },
                ));
            }
            other => return Err(self.fail("hello", unexpected("hello", &other))),
        }
        let (yaml, image) = &self.map_files;
        let map_msg = ToLocalizer::Map {
            yaml: yaml.display().to_string(),
            image: image.display().to_string(),
            resolution: map.resolution(),
            origin: [map.origin().x, map.origin().y, 0.0],
            width: map.width(),
            height: map.height(),
            laser_mount: MountMsg {
                x: mount.pose.x,
                y: mount.pose.y,
                yaw: mount.pose.theta,
                inverted: mount.inverted,
            },
        };
        self.expect_ready(&map_msg, "map")
    }

    /// The process's CPU milliseconds per update so far, one per `update` call.
    pub fn cpu_ms(&self) -> &[f64] {
        &self.cpu_ms
    }

    /// The reason of the first failure, with the phase and tick, if any.
    pub fn failure(&self) -> Option<&str> {
        self.failure.as_deref()
    }

    /// The process's last stderr lines.
    pub fn stderr_tail(&self) -> Vec<String> {
        self.process.stderr_tail()
    }

    /// The process's peak resident memory, bytes.
    pub fn peak_rss_bytes(&self) -> Option<u64> {
        self.process.peak_rss_bytes()
    }

    /// Sends `bye` and lets the process exit (killing it after a grace period).
    pub fn finish(&mut self) {
        if let Ok(line) = serde_json::to_vec(&ToLocalizer::Bye) {
            self.process.send_line(line);
        }
        self.process.shutdown(Duration::from_secs(2));
    }

    /// Records the first failure in full and returns its text.
    fn fail(&mut self, phase: &str, e: ExternalError) -> String {
        let text = format!(
            "external localizer `{}` ({}) at {phase}: {e}",
            self.name,
            self.process.command_line()
        );
        self.failure.get_or_insert(text).clone()
    }

    /// Sends a tick and waits for its answer, recording the process's CPU time for it (wall
    /// time where `/proc` is missing).
    fn timed_exchange(
        &mut self,
        msg: &ToLocalizer,
        phase: &str,
    ) -> Result<FromLocalizer, LocalizerError> {
        let cpu0 = self.process.cpu_ns();
        let wall = std::time::Instant::now();
        let answer = self
            .exchange(msg, phase, self.tick_timeout)
            .map_err(LocalizerError::Diverged)?;
        let wall_ms = wall.elapsed().as_secs_f64() * 1e3;
        let cpu_ms = match (cpu0, self.process.cpu_ns()) {
            (Some(a), Some(b)) => b.saturating_sub(a) as f64 / 1e6,
            _ => wall_ms,
        };
        self.cpu_ms.push(cpu_ms);
        Ok(answer)
    }

    fn exchange(
        &mut self,
        msg: &ToLocalizer,
        phase: &str,
        timeout: Duration,
    ) -> Result<FromLocalizer, String> {
        let line = serde_json::to_vec(msg).map_err(|e| format!("encoding {phase}: {e}"))?;
        self.process.send_line(line);
        self.receive(phase, timeout)
    }

    fn receive(&mut self, phase: &str, timeout: Duration) -> Result<FromLocalizer, String> {
        let line = match self.process.recv_line(timeout) {
            Ok(l) => l,
            Err(e) => return Err(self.fail(phase, e)),
        };
        match parse_answer(&line) {
            Ok(FromLocalizer::Error { message }) => {
                Err(self.fail(phase, ExternalError::Reported(message)))
            }
            Ok(m) => Ok(m),
            Err(e) => Err(self.fail(phase, e)),
        }
    }

    fn expect_ready(&mut self, msg: &ToLocalizer, phase: &str) -> Result<(), String> {
        match self.exchange(msg, phase, self.startup_timeout)? {
            FromLocalizer::Ready => Ok(()),
            other => Err(self.fail(phase, unexpected("ready", &other))),
        }
    }

    fn init(&mut self, init: InitMsg) -> Result<(), LocalizerError> {
        self.expect_ready(&ToLocalizer::Init(init), "init")
            .map_err(LocalizerError::Diverged)
    }
}

fn unexpected(expected: &str, got: &FromLocalizer) -> ExternalError {
    ExternalError::Protocol {
        expected: format!("`{expected}`"),
        got: format!("`{}`", got.tag()),
    }
}

/// Parses one answer line and checks that every number in it is usable.
fn parse_answer(line: &str) -> Result<FromLocalizer, ExternalError> {
    let msg: FromLocalizer = serde_json::from_str(line).map_err(|e| {
        let hint = if line.contains("NaN") || line.contains("Infinity") {
            " (NaN and Infinity are not JSON numbers)"
        } else {
            ""
        };
        ExternalError::malformed(line, format!("{e}{hint}"))
    })?;
    if let FromLocalizer::Estimate {
        pose,
        covariance,
        mass,
        particles,
        ..
    } = &msg
    {
        let finite = [pose.x, pose.y, pose.yaw]
            .iter()
            .chain(covariance.iter().flatten())
            .chain(particles.iter().flatten().flatten())
            .all(|v| v.is_finite());
        if !finite {
            return Err(ExternalError::malformed(line, "a non-finite number"));
        }
        if let Some(m) = mass
            && !(0.0..=1.0).contains(m)
        {
            return Err(ExternalError::malformed(
                line,
                format!("mass {m} outside [0, 1]"),
            ));
        }
    }
    Ok(msg)
}

impl Localizer for ExternalLocalizer {
    fn name(&self) -> &str {
        &self.name
    }

    fn initialize(&mut self, init: &Initialization) -> Result<(), LocalizerError> {
        let msg = match init {
            Initialization::Global => InitMsg::Global,
            Initialization::Tracking { mean, covariance } => InitMsg::Tracking {
                mean: pose_msg(mean),
                covariance: std::array::from_fn(|i| covariance[i / 3][i % 3]),
            },
        };
        self.init(msg)
    }

    fn initialize_particles(&mut self, poses: &[Pose2]) -> Result<(), LocalizerError> {
        self.init(InitMsg::Particles {
            poses: poses.iter().map(|p| [p.x, p.y, p.theta]).collect(),
        })
    }

    fn update(
        &mut self,
        odom_pose: &Pose2,
        scan: &LaserScan,
        want_particles: bool,
    ) -> Result<Diagnostics, LocalizerError> {
        let seq = self.seq;
        self.seq += 1;
        let Some(&stamp) = self.stamps.get(seq as usize) else {
            let e = ExternalError::Protocol {
                expected: format!("at most {} ticks", self.stamps.len()),
                got: format!("tick {seq}"),
            };
            return Err(LocalizerError::Diverged(
                self.fail(&format!("tick {seq}"), e),
            ));
        };
        let phase = format!("tick {seq} (t = {stamp:.2} s)");
        let msg = tick_message(seq, stamp, odom_pose, scan, want_particles);
        let answer = self.timed_exchange(&msg, &phase)?;
        match answer {
            FromLocalizer::None { seq: s } if s == seq => {
                self.estimate = None;
                Ok(Diagnostics::default())
            }
            FromLocalizer::Estimate {
                seq: s,
                pose,
                covariance,
                mass,
                lost,
                corrected,
                particle_count,
                particles,
            } if s == seq => {
                self.estimate = Some(estimate_of(&pose, covariance, mass));
                let cloud = particles.as_deref().map(cloud_of);
                if cloud.is_some() {
                    self.last_particles.clone_from(&cloud);
                }
                Ok(Diagnostics {
                    particle_count: particle_count.or(cloud.as_ref().map(Vec::len)).unwrap_or(0),
                    lost_signal: lost.unwrap_or(false),
                    corrected: corrected.unwrap_or(true),
                    particles: cloud.filter(|_| want_particles),
                    ..Diagnostics::default()
                })
            }
            FromLocalizer::Estimate { seq: s, .. } | FromLocalizer::None { seq: s } => {
                let e = ExternalError::Protocol {
                    expected: format!("the answer to tick {seq}"),
                    got: format!("an answer to tick {s}"),
                };
                Err(LocalizerError::Diverged(self.fail(&phase, e)))
            }
            other => {
                let e = unexpected("estimate` or `none", &other);
                Err(LocalizerError::Diverged(self.fail(&phase, e)))
            }
        }
    }

    /// What the process last sent (it sends particles when a tick asks for them, which the
    /// harness does only for scenarios with mode regions, so recording costs it nothing).
    fn particles(&self) -> Option<Vec<WeightedPose>> {
        self.last_particles.clone()
    }

    fn estimate(&self) -> Option<Estimate> {
        self.estimate
    }
}
