//! Temporary bit-identity fingerprint (not committed).
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::io::Write;
use std::sync::Arc;

use localizers::{
    CellState, Initialization, LaserScan, LocalizerSpec, OccupancyGrid, Pose2, SensorMount,
};

const SOLIDS: &[(f64, f64, f64, f64)] = &[
    (0.0, 0.0, 10.0, 0.1),
    (0.0, 6.9, 10.0, 7.0),
    (0.0, 0.0, 0.1, 7.0),
    (9.9, 0.0, 10.0, 7.0),
    (3.95, 0.0, 4.05, 4.5),
    (3.95, 5.5, 4.05, 7.0),
    (6.5, 3.45, 10.0, 3.55),
    (1.0, 5.0, 2.0, 6.0),
    (7.5, 0.5, 8.0, 1.6),
    (2.5, 0.8, 3.0, 1.2),
    (8.6, 4.6, 9.4, 5.2),
];

fn map(res: f64) -> OccupancyGrid {
    let (w, h) = ((10.0 / res).round() as usize, (7.0 / res).round() as usize);
    let mut cells = vec![CellState::Free; w * h];
    for iy in 0..h {
        for ix in 0..w {
            let x = (ix as f64 + 0.5) * res;
            let y = (iy as f64 + 0.5) * res;
            if SOLIDS
                .iter()
                .any(|&(x0, y0, x1, y1)| x >= x0 && x <= x1 && y >= y0 && y <= y1)
            {
                cells[iy * w + ix] = CellState::Occupied;
            }
        }
    }
    OccupancyGrid::new(w, h, res, 0.0, 0.0, cells).unwrap()
}

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
    fn normal(&mut self) -> f64 {
        let u = self.next().max(1e-300);
        let v = self.next();
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

fn solid(x: f64, y: f64) -> bool {
    !(0.0..10.0).contains(&x)
        || !(0.0..7.0).contains(&y)
        || SOLIDS
            .iter()
            .any(|&(x0, y0, x1, y1)| x >= x0 && x <= x1 && y >= y0 && y <= y1)
}

fn scan(base: &Pose2, mount: &SensorMount, rng: &mut Lcg, person: bool) -> LaserScan {
    let n = 90;
    let inc = 2.0 * std::f64::consts::PI / n as f64;
    let rmax = 8.0;
    let s = mount.sensor_pose(base);
    let ranges = (0..n)
        .map(|i| {
            let a = s.theta + (-std::f64::consts::PI + i as f64 * inc);
            if person && (10..16).contains(&i) {
                return 0.6 + 0.01 * i as f32;
            }
            let mut r = 0.0;
            let step = 0.01;
            while r < rmax {
                if solid(s.x + r * a.cos(), s.y + r * a.sin()) {
                    break;
                }
                r += step;
            }
            if r >= rmax || i % 17 == 0 {
                f32::INFINITY
            } else {
                (r + 0.02 * rng.normal()) as f32
            }
        })
        .collect();
    LaserScan {
        angle_min: -std::f64::consts::PI,
        angle_increment: inc,
        range_min: 0.05,
        range_max: rmax,
        ranges,
    }
}

fn h<T: std::fmt::Debug>(t: &T) -> u64 {
    let mut s = DefaultHasher::new();
    format!("{t:?}").hash(&mut s);
    s.finish()
}

#[test]
fn fingerprint() {
    let m = Arc::new(map(0.05));
    let mount = SensorMount {
        pose: Pose2::new(0.1, 0.0, 0.0),
        inverted: false,
    };
    let specs: Vec<(&str, serde_json::Value)> = vec![
        (
            "mcl",
            serde_json::json!({"type": "mcl", "max_particles": 600, "update_min_d": 0.0, "update_min_a": 0.0}),
        ),
        (
            "mcl_serial_ess",
            serde_json::json!({"type": "mcl", "max_particles": 700, "parallel": false, "resample_ess_ratio": 0.5, "kappa": 2.0}),
        ),
        (
            "mcl_beam_rt",
            serde_json::json!({"type": "mcl", "max_particles": 300, "update_min_d": 0.0, "update_min_a": 0.0, "laser_model_type": "beam", "chi_rej": 0.5, "z_hit": 0.8, "z_short": 0.1, "z_max": 0.05, "z_rand": 0.05}),
        ),
        (
            "mcl_lf_rt_skip",
            serde_json::json!({"type": "mcl", "max_particles": 400, "update_min_d": 0.0, "update_min_a": 0.0, "chi_rej": 0.6, "do_beamskip": true, "resample_interval": 2}),
        ),
        (
            "mcl_nav2cubed_omni",
            serde_json::json!({"type": "mcl", "max_particles": 400, "laser_model_type": "likelihood_field", "robot_model_type": "omni", "laser_max_range": -1.0}),
        ),
        (
            "amcl",
            serde_json::json!({"type": "amcl", "max_particles": 1500, "update_min_d": 0.0, "update_min_a": 0.0, "min_particles": 200}),
        ),
        (
            "amcl_fast",
            serde_json::json!({"type": "amcl", "max_particles": 800, "update_min_d": 0.0, "update_min_a": 0.0, "kld": false, "recovery_alpha_fast": 0.5, "recovery_alpha_slow": 0.05}),
        ),
        (
            "amcl_fs",
            serde_json::json!({"type": "amcl", "max_particles": 1000, "update_min_d": 0.0, "update_min_a": 0.0, "min_particles": 100, "injector": "from_sensor", "recovery_alpha_fast": 0.5, "recovery_alpha_slow": 0.05}),
        ),
        ("nav2", serde_json::json!({"type": "nav2_amcl"})),
        (
            "nav2_rec",
            serde_json::json!({"type": "nav2_amcl", "recovery_alpha_fast": 0.1, "recovery_alpha_slow": 0.001, "pf_z_kind": "z_value", "pf_z": 3.0}),
        ),
        (
            "mixture",
            serde_json::json!({"type": "mixture_mcl", "max_particles": 500, "update_min_d": 0.0, "update_min_a": 0.0, "phi": 0.1}),
        ),
        (
            "grid",
            serde_json::json!({"type": "grid", "xy_resolution": 0.3, "yaw_resolution": 0.2617993877991494}),
        ),
        (
            "grid_fine",
            serde_json::json!({"type": "grid", "xy_resolution": 0.15, "update_min_d": 0.0, "floor_sweep_stride": 3}),
        ),
    ];
    let mut out =
        std::fs::File::create(std::env::var("FP_OUT").unwrap_or("/tmp/loctools/fp.txt".into()))
            .unwrap();
    for (label, j) in specs {
        let spec: LocalizerSpec = serde_json::from_value(j).unwrap();
        writeln!(
            out,
            "{label} validate {:?} notes {:?} kind {}",
            spec.validate(),
            spec.notes(),
            spec.kind()
        )
        .unwrap();
        for (init_name, init) in [
            ("global", Initialization::Global),
            (
                "track",
                Initialization::Tracking {
                    mean: Pose2::new(2.0, 2.0, 0.3),
                    covariance: [[0.04, 0.01, 0.0], [0.01, 0.04, 0.0], [0.0, 0.0, 0.02]],
                },
            ),
            ("pairs", Initialization::Global),
        ] {
            let mut loc = localizers::build(&spec, m.clone(), mount, 42).unwrap();
            loc.initialize(&init).unwrap();
            if init_name == "pairs" {
                let r = loc.initialize_particles(&[
                    Pose2::new(2.0, 2.0, 0.3),
                    Pose2::new(8.0, 2.0, 0.3),
                    Pose2::new(2.0, 2.0, 0.3),
                ]);
                writeln!(out, "{label} pairs {:?}", r).unwrap();
            }
            writeln!(
                out,
                "{label} {init_name} mem {:?} est {:?}",
                loc.memory_bytes(),
                loc.estimate()
            )
            .unwrap();
            let mut rng = Lcg(7);
            let mut truth = Pose2::new(2.0, 2.0, 0.3);
            let mut odom = Pose2::new(0.0, 0.0, 0.0);
            for k in 0..40 {
                let (v, w) = if k % 10 < 7 {
                    (0.12, 0.05)
                } else {
                    (0.0, 0.35)
                };
                let d = Pose2::new(v, 0.0, w);
                let nt = truth.compose(&d);
                if !solid(nt.x, nt.y)
                    && !solid(nt.x + 0.3 * nt.theta.cos(), nt.y + 0.3 * nt.theta.sin())
                {
                    truth = nt;
                } else {
                    truth = truth.compose(&Pose2::new(0.0, 0.0, 0.6));
                }
                odom = odom.compose(&Pose2::new(d.x * 1.02, 0.0, d.theta * 0.98));
                if k == 25 {
                    truth = Pose2::new(6.0, 5.5, -1.0);
                }
                let sc = scan(&truth, &mount, &mut rng, k % 7 == 3);
                let want = k % 9 == 0;
                let r = loc.update(&odom, &sc, want);
                let line = match &r {
                    Ok(dg) => format!("{:?} p{:x}", Diagnostics2(dg), h(&dg.particles)),
                    Err(e) => format!("ERR {e}"),
                };
                writeln!(
                    out,
                    "{label} {init_name} {k} {line} est {:?} parts {:x}",
                    loc.estimate(),
                    h(&loc.particles())
                )
                .unwrap();
            }
        }
    }
    // Error surface
    let bad: Vec<serde_json::Value> = vec![
        serde_json::json!({"type": "mcl", "kappa": 0.5}),
        serde_json::json!({"type": "mcl", "do_beamskip": true, "laser_model_type": "beam"}),
        serde_json::json!({"type": "amcl", "recovery_alpha_fast": 0.001, "recovery_alpha_slow": 0.1}),
        serde_json::json!({"type": "amcl", "injector": "from_sensor", "laser_max_range": -1.0}),
        serde_json::json!({"type": "mixture_mcl", "phi": 1.5}),
        serde_json::json!({"type": "mixture_mcl", "robot_model_type": "omni"}),
        serde_json::json!({"type": "mixture_mcl", "kde": {"min_bandwidth_xy": -1.0}}),
        serde_json::json!({"type": "grid", "yaw_resolution": 0.3}),
        serde_json::json!({"type": "mcl", "z_hit": 0.9}),
        serde_json::json!({"type": "mcl", "min_particles": 5000, "kld": true}),
        serde_json::json!({"type": "amcl", "from_sensor": {"band_cells": -1.0}, "injector": "from_sensor"}),
    ];
    for j in bad {
        let r: Result<LocalizerSpec, _> = serde_json::from_value(j.clone());
        match r {
            Ok(s) => writeln!(
                out,
                "bad {j} -> {:?} / build {:?}",
                s.validate(),
                localizers::build(&s, m.clone(), mount, 1).err()
            )
            .unwrap(),
            Err(e) => writeln!(out, "bad {j} -> serde {e}").unwrap(),
        }
    }
    for spec in [
        localizers::LocalizerSpec::Mcl(Default::default()),
        localizers::LocalizerSpec::Amcl(Default::default()),
        localizers::LocalizerSpec::Nav2Amcl(Default::default()),
        localizers::LocalizerSpec::MixtureMcl(Default::default()),
        localizers::LocalizerSpec::Grid(Default::default()),
    ] {
        writeln!(out, "default {}", serde_json::to_string(&spec).unwrap()).unwrap();
    }
}

struct Diagnostics2<'a>(&'a localizers::Diagnostics);
impl std::fmt::Debug for Diagnostics2<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let d = self.0;
        write!(
            f,
            "n{} ess{:?} w{:?} f{:?} s{:?} p{:?} inj{} rej{} lost{} corr{}",
            d.particle_count,
            d.ess,
            d.w_avg,
            d.w_fast,
            d.w_slow,
            d.p_inject,
            d.injected,
            d.rejected_beams,
            d.lost_signal,
            d.corrected
        )
    }
}
