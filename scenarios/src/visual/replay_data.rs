//! The data of a replay page: one (scenario, trial) with every localizer that ran on it,
//! quantized to centimetres and milliradians (format `locbench-replay` version 1; the
//! page's script, `replay.html`, documents the arrays it reads).

use serde_json::{Value, json};

use super::blob::{Blob, NO_ESTIMATE, NO_RETURN, cm, mrad};
use crate::events::{TrialOutcome, TrialRun};
use crate::log::{LogEvent, SensorLog};
use crate::rosbag::track::thin;
use crate::scene::Scene;
use crate::scoring::LocalizedCriterion;

/// The version of the replay data format.
pub const REPLAY_FORMAT_VERSION: u32 = 1;

/// What a replay page carries: the JSON header and the encoded arrays.
#[derive(Debug)]
pub struct ReplayData {
    /// Header: names, geometry, events, localizers and the index of `blob`'s arrays.
    pub meta: Value,
    /// The arrays (see [`Blob`]).
    pub blob: Blob,
}

fn event_kind(e: &LogEvent) -> &'static str {
    match e {
        LogEvent::Kidnap { .. } => "kidnap",
        LogEvent::Door { .. } => "door",
        LogEvent::PersonAppeared { .. } => "person_appeared",
        LogEvent::PersonLeft { .. } => "person_left",
        LogEvent::LidarGlitch { .. } => "lidar_glitch",
    }
}

fn range_cm(r: f32, range_max: f64) -> u16 {
    if r.is_finite() && r >= 0.0 && f64::from(r) <= range_max {
        let c = (f64::from(r) * 100.0).round();
        if c < f64::from(NO_RETURN) {
            return c as u16;
        }
    }
    NO_RETURN
}

/// Builds the replay of a finished trial, keeping at most `particles_per_frame` particles of
/// each localizer per frame.
pub fn replay_data(
    trial: &TrialOutcome,
    log: &SensorLog,
    particles_per_frame: usize,
) -> ReplayData {
    let spec = &trial.scenario;
    let n = log.ticks.len();
    let mut blob = Blob::new();
    let beams = add_log_arrays(&mut blob, log);
    let map = &log.map;
    add_map(&mut blob, map);
    let scene = &log.scene;
    add_scene(&mut blob, scene, n);
    let c = &spec.criterion;
    let localizers: Vec<Value> = trial
        .runs
        .iter()
        .enumerate()
        .map(|(k, run)| add_localizer(&mut blob, k, run, n, c, particles_per_frame))
        .collect();
    let events = events_json(log);
    let first = log.ticks.first().map(|t| &t.scan);
    let meta = json!({
        "format": "locbench-replay",
        "version": REPLAY_FORMAT_VERSION,
        "scenario": log.scenario,
        "trial": log.trial,
        "task": spec.task.kind,
        "frames": n,
        "beams": beams,
        "scan": {
            "angle_min": first.map_or(0.0, |s| s.angle_min),
            "angle_increment": first.map_or(0.0, |s| s.angle_increment),
            "range_max": first.map_or(0.0, |s| s.range_max),
        },
        "mount": {
            "x": log.mount.pose.x,
            "y": log.mount.pose.y,
            "yaw": log.mount.pose.theta,
            "inverted": log.mount.inverted,
        },
        "map": {
            "width": map.width(),
            "height": map.height(),
            "resolution": map.resolution(),
            "origin": [map.origin().x, map.origin().y],
        },
        "footprint": scene.footprint,
        "doors": scene.doors,
        "events": events,
        "criterion": {
            "max_position_error_m": c.max_position_error_m,
            "max_heading_error_rad": c.max_heading_error_deg.to_radians(),
        },
        "localizers": localizers,
        "reused_runs": trial.reused.iter().map(|r| r.key.localizer.clone()).collect::<Vec<_>>(),
        "arrays": blob.index(),
        "compression": "gzip",
    });
    ReplayData { meta, blob }
}

/// The time, truth and scan arrays of every tick; returns the beam count.
fn add_log_arrays(blob: &mut Blob, log: &SensorLog) -> usize {
    blob.u32(
        "t_ms",
        &log.ticks
            .iter()
            .map(|t| (t.t * 1000.0).round() as u32)
            .collect::<Vec<_>>(),
    );
    blob.i32(
        "truth",
        &log.ticks
            .iter()
            .flat_map(|t| {
                [
                    cm(t.true_pose.x),
                    cm(t.true_pose.y),
                    mrad(t.true_pose.theta),
                ]
            })
            .collect::<Vec<_>>(),
    );
    let beams = log.ticks.first().map_or(0, |t| t.scan.ranges.len());
    let scan: Vec<u16> = log
        .ticks
        .iter()
        .flat_map(|t| {
            // Every scan of a log has the same beam count; a short one is padded, not shifted.
            (0..beams).map(move |b| {
                t.scan
                    .ranges
                    .get(b)
                    .map_or(NO_RETURN, |&r| range_cm(r, t.scan.range_max))
            })
        })
        .collect();
    blob.u16("scan", &scan);

    beams
}

/// The localizer's map, one byte per cell (0 free, 1 occupied, 2 unknown).
fn add_map(blob: &mut Blob, map: &localizers::OccupancyGrid) {
    let cells: Vec<u8> = map
        .cells()
        .iter()
        .map(|c| match c {
            localizers::CellState::Free => 0,
            localizers::CellState::Occupied => 1,
            localizers::CellState::Unknown => 2,
        })
        .collect();
    blob.u8("map_cells", &cells);
}

/// The doors' states and the people of every frame.
fn add_scene(blob: &mut Blob, scene: &Scene, n: usize) {
    let doors = scene.doors.len();
    let mut doors_open = Vec::with_capacity(n * doors);
    let mut people_count = Vec::with_capacity(n);
    let mut people = Vec::new();
    for i in 0..n {
        let f = scene.frames.get(i);
        for d in 0..doors {
            let open = f.and_then(|f| f.doors_open.get(d)).copied().unwrap_or(true);
            doors_open.push(u8::from(open));
        }
        let ps = f.map_or(&[][..], |f| &f.people[..]);
        people_count.push(ps.len().min(usize::from(u16::MAX)) as u16);
        for p in ps.iter().take(usize::from(u16::MAX)) {
            people.extend([cm(p.x), cm(p.y), cm(p.radius)]);
        }
    }
    blob.u8("doors_open", &doors_open);
    blob.u16("people_count", &people_count);
    blob.i32("people", &people);
}

/// One localizer's arrays (estimates, covariances, errors, localized flags, thinned
/// particles when it has any) and its entry in the page's metadata.
fn add_localizer(
    blob: &mut Blob,
    k: usize,
    run: &TrialRun,
    n: usize,
    c: &LocalizedCriterion,
    particles_per_frame: usize,
) -> Value {
    let mut est = Vec::with_capacity(n * 3);
    let mut cov = Vec::with_capacity(n * 3);
    let mut err = Vec::with_capacity(n * 2);
    let mut localized = Vec::with_capacity(n);
    let mut pcount = Vec::with_capacity(n);
    let mut pxy = Vec::new();
    let mut pyaw = Vec::new();
    let mut any_particles = false;
    for i in 0..n {
        let step = run.steps.get(i);
        match step.and_then(|s| s.estimate) {
            Some(e) => est.extend([cm(e.x), cm(e.y), mrad(e.theta)]),
            None => est.extend([NO_ESTIMATE, 0, 0]),
        }
        let tr = run.track.get(i);
        match tr.and_then(|t| t.estimate) {
            Some(e) => cov.extend([
                e.covariance[0][0] as f32,
                e.covariance[0][1] as f32,
                e.covariance[1][1] as f32,
            ]),
            None => cov.extend([f32::NAN; 3]),
        }
        let pe = step.and_then(|s| s.position_error());
        let he = step.and_then(|s| s.heading_error());
        err.push(pe.map_or(f32::NAN, |v| v as f32));
        err.push(he.map_or(f32::NAN, |v| v as f32));
        localized.push(u8::from(step.is_some_and(|s| c.is_localized(s))));
        let ps = tr
            .and_then(|t| t.particles.as_ref())
            .map(|ps| thin(ps, particles_per_frame))
            .unwrap_or_default();
        any_particles |= !ps.is_empty();
        pcount.push(ps.len().min(usize::from(u16::MAX)) as u16);
        for p in ps.iter().take(usize::from(u16::MAX)) {
            pxy.extend([cm(p.x), cm(p.y)]);
            pyaw.push(mrad(p.theta).clamp(-32768, 32767) as i16);
        }
    }
    blob.i32(&format!("L{k}_est"), &est);
    blob.f32(&format!("L{k}_cov"), &cov);
    blob.f32(&format!("L{k}_err"), &err);
    blob.u8(&format!("L{k}_localized"), &localized);
    if any_particles {
        blob.u16(&format!("L{k}_pcount"), &pcount);
        blob.i32(&format!("L{k}_pxy"), &pxy);
        blob.i16(&format!("L{k}_pyaw"), &pyaw);
    }
    let r = &run.result;
    json!({
        "name": r.key.localizer,
        "kind": r.localizer_kind,
        "success": r.success(),
        "failure": r.failure.as_ref().map(ToString::to_string),
        "particles": any_particles,
    })
}

/// Every event of the log with its time, frame, kind and text.
fn events_json(log: &SensorLog) -> Vec<Value> {
    log.ticks
        .iter()
        .enumerate()
        .flat_map(|(i, t)| {
            t.events.iter().map(
                move |e| json!({"t": t.t, "frame": i, "kind": event_kind(e), "text": e.describe()}),
            )
        })
        .collect()
}
