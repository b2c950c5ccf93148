//! The odometry motion model, Probabilistic Robotics Tables 5.5 (density) and 5.6 (sampling),
//! with Nav2 AMCL's `alpha1..alpha4` meanings and its treatment of driving backwards.
//!
//! Nav2's meanings (identical to the book's variance form):
//! `alpha1` rotation noise from rotation, `alpha2` rotation noise from translation,
//! `alpha3` translation noise from translation, `alpha4` translation noise from rotation.
//!
//! Two deliberate choices, both Nav2's:
//! - A rotation enters the noise as `min(|rot|, |pi - |rot||)`, so reversing (rot1 close to
//!   pi) is not treated as a half-turn with enormous rotational noise.
//! - The variances are those of the *odometry* control `u` in both the sampler and the density
//!   (the book's density uses the hypothesised control instead). That makes
//!   [`motion_model_odometry`] exactly the density of [`sample_motion_model_odometry`] in
//!   control coordinates (rot1, trans, rot2), which is what Mixture-MCL's weights need.

use crate::core::FilterRng;
use crate::core::{LocalizerError, check_non_negative};
use crate::core::{OdometryControl, Pose2, normalize_angle};

use super::normal::sample_standard_normal_pair;

/// Noise parameters of the odometry motion model (dimensionless; variance per squared unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdometryMotionParams {
    /// Rotation noise from rotation, rad^2/rad^2.
    pub alpha1: f64,
    /// Rotation noise from translation, rad^2/m^2.
    pub alpha2: f64,
    /// Translation noise from translation, m^2/m^2.
    pub alpha3: f64,
    /// Translation noise from rotation, m^2/rad^2.
    pub alpha4: f64,
}

impl Default for OdometryMotionParams {
    /// Nav2 AMCL's defaults, 0.2 each.
    fn default() -> Self {
        Self {
            alpha1: 0.2,
            alpha2: 0.2,
            alpha3: 0.2,
            alpha4: 0.2,
        }
    }
}

impl OdometryMotionParams {
    /// Refuses a negative or non-finite alpha, naming it.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        for (name, v) in [
            ("alpha1", self.alpha1),
            ("alpha2", self.alpha2),
            ("alpha3", self.alpha3),
            ("alpha4", self.alpha4),
        ] {
            check_non_negative(name, v)?;
        }
        Ok(())
    }

    /// Standard deviations (rot1, trans, rot2) of the control noise for odometry control `u`.
    pub fn std_devs(&self, u: &OdometryControl) -> [f64; 3] {
        self.variances(u).map(f64::sqrt)
    }

    /// Variances (rot1, trans, rot2) of the control noise for odometry control `u`.
    pub fn variances(&self, u: &OdometryControl) -> [f64; 3] {
        let r1 = rotation_magnitude(u.rot1);
        let r2 = rotation_magnitude(u.rot2);
        let t2 = u.trans * u.trans;
        [
            self.alpha1 * r1 * r1 + self.alpha2 * t2,
            self.alpha3 * t2 + self.alpha4 * (r1 * r1 + r2 * r2),
            self.alpha1 * r2 * r2 + self.alpha2 * t2,
        ]
    }
}

/// Nav2's rotation magnitude for the noise: the smaller of the rotation forward and the
/// rotation to drive backwards.
fn rotation_magnitude(rot: f64) -> f64 {
    let a = normalize_angle(rot).abs();
    a.min(std::f64::consts::PI - a)
}

/// Table 5.6: a sample of x_t given odometry control `u` and previous pose `x`.
///
/// Draws two polar-method pairs of normals from `rng` (rot1 and trans from the first, rot2
/// from the second).
pub fn sample_motion_model_odometry(
    u: &OdometryControl,
    x: &Pose2,
    params: &OdometryMotionParams,
    rng: &mut FilterRng,
) -> Pose2 {
    sample_with_std_devs(u, &params.std_devs(u), x, rng)
}

/// [`sample_motion_model_odometry`] with the noise standard deviations (rot1, trans, rot2)
/// already computed by [`OdometryMotionParams::std_devs`] (the filter computes them once per
/// update, not once per particle). Identical results.
pub fn sample_with_std_devs(
    u: &OdometryControl,
    sd: &[f64; 3],
    x: &Pose2,
    rng: &mut FilterRng,
) -> Pose2 {
    let (n1, n2) = sample_standard_normal_pair(rng);
    let (n3, _) = sample_standard_normal_pair(rng);
    let rot1 = u.rot1 - sd[0] * n1;
    let trans = u.trans - sd[1] * n2;
    let rot2 = u.rot2 - sd[2] * n3;
    let heading = x.theta + rot1;
    let (s, c) = heading.sin_cos();
    Pose2 {
        x: x.x + trans * c,
        y: x.y + trans * s,
        theta: wrap(heading + rot2),
    }
}

/// Wraps to (-pi, pi] without a division for the usual case of one turn at most.
fn wrap(a: f64) -> f64 {
    use std::f64::consts::PI;
    if a > -PI && a <= PI {
        a
    } else if a > PI && a <= 3.0 * PI {
        a - 2.0 * PI
    } else if a <= -PI && a > -3.0 * PI {
        a + 2.0 * PI
    } else {
        normalize_angle(a)
    }
}

/// The control (rot1, trans, rot2) that takes `x_prev` to `x_t`, Table 5.5 lines 5-7.
pub fn control_between(x_prev: &Pose2, x_t: &Pose2) -> OdometryControl {
    OdometryControl::between(x_prev, x_t)
}

/// log p(x_t | u, x_prev), Table 5.5 in log space: the product of three zero-mean normal
/// densities of the control deviations, with the variances of [`OdometryMotionParams::variances`].
/// A zero variance makes that factor a Dirac: the log density is then `+inf` for an exact match
/// and `-inf` otherwise. The hypothesis is decomposed forwards or as a reverse, whichever
/// form's rot1 is nearer the odometry's (see [`OdometryControl::flipped`]).
pub fn log_motion_model_odometry(
    x_t: &Pose2,
    u: &OdometryControl,
    x_prev: &Pose2,
    params: &OdometryMotionParams,
) -> f64 {
    let hat = control_between(x_prev, x_t);
    let alt = hat.flipped();
    let hat = if normalize_angle(u.rot1 - alt.rot1).abs() < normalize_angle(u.rot1 - hat.rot1).abs()
    {
        alt
    } else {
        hat
    };
    let [v1, vt, v2] = params.variances(u);
    let d1 = normalize_angle(u.rot1 - hat.rot1);
    let dt = u.trans - hat.trans;
    let d2 = normalize_angle(u.rot2 - hat.rot2);
    log_normal(d1, v1) + log_normal(dt, vt) + log_normal(d2, v2)
}

/// p(x_t | u, x_prev), Table 5.5 (see [`log_motion_model_odometry`]).
pub fn motion_model_odometry(
    x_t: &Pose2,
    u: &OdometryControl,
    x_prev: &Pose2,
    params: &OdometryMotionParams,
) -> f64 {
    log_motion_model_odometry(x_t, u, x_prev, params).exp()
}

fn log_normal(x: f64, variance: f64) -> f64 {
    if variance <= 0.0 {
        return if x == 0.0 {
            f64::INFINITY
        } else {
            f64::NEG_INFINITY
        };
    }
    -0.5 * x * x / variance - 0.5 * (2.0 * std::f64::consts::PI * variance).ln()
}
