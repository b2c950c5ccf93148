//! Files of a results directory, all written atomically (a temp file in the same directory,
//! then a rename), so an interrupted run never leaves a half-written file that looks done.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

use crate::scoring::{LocalizedCriterion, StepRecord};

/// Writes `contents` to `path` atomically, creating parent directories.
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

fn quat_z(yaw: f64) -> (f64, f64) {
    ((yaw / 2.0).sin(), (yaw / 2.0).cos())
}

/// TUM trajectory lines `t x y z qx qy qz qw` (what `evo_ape tum truth.tum estimate.tum`
/// reads): the truth of every step, and the estimate of every step that had one.
pub fn tum(steps: &[StepRecord]) -> (String, String) {
    let mut truth = String::new();
    let mut est = String::new();
    for s in steps {
        let p = s.true_pose;
        let (qz, qw) = quat_z(p.theta);
        let _ = writeln!(
            truth,
            "{:.6} {:.6} {:.6} 0 0 0 {:.9} {:.9}",
            s.t, p.x, p.y, qz, qw
        );
        if let Some(e) = s.estimate {
            let (qz, qw) = quat_z(e.theta);
            let _ = writeln!(
                est,
                "{:.6} {:.6} {:.6} 0 0 0 {:.9} {:.9}",
                s.t, e.x, e.y, qz, qw
            );
        }
    }
    (truth, est)
}

/// The per-step CSV time series of a run. `events[i]` describes what happened in the world
/// just before step `i` (kidnap, door, people), `;`-separated; missing entries are empty.
pub fn timeseries_csv(steps: &[StepRecord], c: &LocalizedCriterion, events: &[String]) -> String {
    let mut out = String::from(
        "t_s,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,pos_err_m,heading_err_deg,mass,localized,p_inject,lost_signal,particles,update_ms,corrected,ess,w_fast,w_slow,injected,rejected_beams,region_mass,events\n",
    );
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6}"));
    // The likelihood averages are per-beam geometric means, often far below 1e-6: keep their
    // significant digits.
    let sci = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6e}"));
    for (i, s) in steps.iter().enumerate() {
        let regions = s.region_mass.as_ref().map_or(String::new(), |m| {
            m.iter()
                .map(|x| format!("{x:.4}"))
                .collect::<Vec<_>>()
                .join(";")
        });
        let ev = events.get(i).map_or("", String::as_str);
        let _ = writeln!(
            out,
            "{:.3},{:.6},{:.6},{:.6},{},{},{},{},{},{:.4},{},{},{},{},{:.4},{},{},{},{},{},{},{},{}",
            s.t,
            s.true_pose.x,
            s.true_pose.y,
            s.true_pose.theta,
            opt(s.estimate.map(|e| e.x)),
            opt(s.estimate.map(|e| e.y)),
            opt(s.estimate.map(|e| e.theta)),
            opt(s.position_error()),
            opt(s.heading_error().map(f64::to_degrees)),
            s.mass,
            u8::from(c.is_localized(s)),
            opt(s.p_inject),
            u8::from(s.lost_signal),
            s.particle_count,
            s.update_ms,
            u8::from(s.corrected),
            opt(s.telemetry.ess),
            sci(s.telemetry.w_fast),
            sci(s.telemetry.w_slow),
            s.telemetry.injected,
            s.telemetry.rejected_beams,
            regions,
            ev
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use localizers::Pose2;

    /// Guards the columns the chapter's exercises watch: the CSV had p_inject but not the
    /// averages behind it, the ESS, the injected particles or the rejected beams.
    #[test]
    fn the_series_carries_the_filter_s_own_figures() {
        use crate::scoring::FilterTelemetry;
        let s = StepRecord {
            telemetry: FilterTelemetry {
                ess: Some(812.5),
                w_fast: Some(3.25e-7),
                w_slow: Some(4.5e-7),
                injected: 17,
                rejected_beams: 9,
            },
            ..StepRecord::without_estimate(0.1, Pose2::new(1.0, 2.0, 0.0))
        };
        let csv = timeseries_csv(&[s], &LocalizedCriterion::default(), &[]);
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let row: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
        assert_eq!(col("ess"), "812.500000");
        assert_eq!(col("w_fast"), "3.250000e-7");
        assert_eq!(col("w_slow"), "4.500000e-7");
        assert_eq!(col("injected"), "17");
        assert_eq!(col("rejected_beams"), "9");
        assert_eq!(header.last(), Some(&"events"));
    }

    #[test]
    fn tum_quaternion_of_a_quarter_turn() {
        let s =
            StepRecord::without_estimate(1.5, Pose2::new(1.0, 2.0, std::f64::consts::FRAC_PI_2));
        let (truth, est) = tum(&[s]);
        // yaw pi/2: qz = sin(pi/4) = 0.707106781, qw = cos(pi/4).
        assert_eq!(
            truth,
            "1.500000 1.000000 2.000000 0 0 0 0.707106781 0.707106781\n"
        );
        assert!(est.is_empty());
    }

    #[test]
    fn atomic_write_leaves_only_the_final_file() {
        let dir = std::env::temp_dir().join(format!("locbench-atomic-{}", std::process::id()));
        let p = dir.join("a/b.json");
        write_atomic(&p, b"{}").unwrap();
        write_atomic(&p, b"[1]").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "[1]");
        let names: Vec<_> = std::fs::read_dir(dir.join("a"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
