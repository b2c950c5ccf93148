//! Nav2 AMCL's omnidirectional motion model (`robot_model_type: nav2_amcl::OmniMotionModel`,
//! `nav2_amcl/src/motion_model/omni_motion_model.cpp`), for holonomic bases that strafe.
//!
//! The odometry increment is a translation `trans` in direction `rot1` (relative to the old
//! odometry heading) and a rotation `rot = rot1 + rot2`. Each particle moves by a noisy
//! translation along that direction *in its own frame*, a noisy sideways strafe, and a noisy
//! rotation, with Nav2's standard deviations (note which alpha goes where; it is not the
//! differential model's pattern, and `alpha4` appears twice, as in Nav2):
//! - translation: `sqrt(alpha3 trans^2 + alpha4 rot^2)`
//! - rotation:    `sqrt(alpha1 rot^2 + alpha2 trans^2)`
//! - strafe:      `sqrt(alpha4 rot^2 + alpha5 trans^2)`

use crate::core::FilterRng;
use crate::core::{OdometryControl, Pose2, normalize_angle};

use super::motion_odometry::OdometryMotionParams;
use super::normal::sample_standard_normal_pair;

/// Nav2's default strafe noise `alpha5` (the same 0.2 as its `alpha1..alpha4`).
pub const DEFAULT_ALPHA5: f64 = 0.2;

/// Standard deviations (translation, rotation, strafe) of the omni model for control `u`.
pub fn omni_std_devs(params: &OdometryMotionParams, alpha5: f64, u: &OdometryControl) -> [f64; 3] {
    let t2 = u.trans * u.trans;
    let rot = normalize_angle(u.rot1 + u.rot2);
    let r2 = rot * rot;
    [
        (params.alpha3 * t2 + params.alpha4 * r2).sqrt(),
        (params.alpha1 * r2 + params.alpha2 * t2).sqrt(),
        (params.alpha4 * r2 + alpha5 * t2).sqrt(),
    ]
}

/// A sample of the pose after control `u` from pose `x`, with the standard deviations of
/// [`omni_std_devs`]. Draws two polar-method pairs of normals from `rng` (translation and
/// rotation from the first, strafe from the second), like the differential sampler.
pub fn sample_omni(u: &OdometryControl, sd: &[f64; 3], x: &Pose2, rng: &mut FilterRng) -> Pose2 {
    let (n1, n2) = sample_standard_normal_pair(rng);
    let (n3, _) = sample_standard_normal_pair(rng);
    let trans = u.trans + sd[0] * n1;
    let rot = normalize_angle(u.rot1 + u.rot2) + sd[1] * n2;
    let strafe = sd[2] * n3;
    let bearing = x.theta + u.rot1;
    let (s, c) = bearing.sin_cos();
    Pose2 {
        // Nav2: x += trans cos + strafe sin, y += trans sin - strafe cos.
        x: x.x + trans * c + strafe * s,
        y: x.y + trans * s - strafe * c,
        theta: normalize_angle(x.theta + rot),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::filter_rng;

    #[test]
    fn std_devs_follow_nav2s_alpha_pattern() {
        let p = OdometryMotionParams {
            alpha1: 0.1,
            alpha2: 0.2,
            alpha3: 0.3,
            alpha4: 0.4,
        };
        let u = OdometryControl {
            rot1: 0.5,
            trans: 2.0,
            rot2: -0.25,
        };
        let sd = omni_std_devs(&p, 0.5, &u);
        let r2 = 0.25f64 * 0.25;
        assert_eq!(sd[0], (0.3 * 4.0 + 0.4 * r2).sqrt());
        assert_eq!(sd[1], (0.1 * r2 + 0.2 * 4.0).sqrt());
        assert_eq!(sd[2], (0.4 * r2 + 0.5 * 4.0).sqrt());
    }

    #[test]
    fn noise_free_sample_moves_along_the_odometry_direction_in_the_particle_frame() {
        let u = OdometryControl {
            rot1: std::f64::consts::FRAC_PI_2,
            trans: 1.0,
            rot2: -std::f64::consts::FRAC_PI_2,
        };
        // A particle heading +y: "left" of it is -x.
        let x = Pose2::new(1.0, 2.0, std::f64::consts::FRAC_PI_2);
        let p = sample_omni(&u, &[0.0; 3], &x, &mut filter_rng(3));
        assert!(
            (p.x - 0.0).abs() < 1e-12 && (p.y - 2.0).abs() < 1e-12,
            "{p:?}"
        );
        assert!((p.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn strafe_noise_spreads_sideways_with_alpha5() {
        let p = OdometryMotionParams {
            alpha1: 0.0,
            alpha2: 0.0,
            alpha3: 0.0,
            alpha4: 0.0,
        };
        let u = OdometryControl {
            rot1: 0.0,
            trans: 1.0,
            rot2: 0.0,
        };
        let sd = omni_std_devs(&p, 0.04, &u);
        let mut rng = filter_rng(11);
        let n = 20_000;
        let ys: Vec<f64> = (0..n)
            .map(|_| sample_omni(&u, &sd, &Pose2::new(0.0, 0.0, 0.0), &mut rng).y)
            .collect();
        let var = ys.iter().map(|y| y * y).sum::<f64>() / n as f64;
        // Var(y) = alpha5 * trans^2 = 0.04; 20k samples: standard error of the variance
        // 0.04 * sqrt(2 / n) = 0.0004, so 5 of them is 0.002.
        assert!((var - 0.04).abs() < 0.002, "{var}");
    }
}
