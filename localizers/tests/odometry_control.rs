//! The odometry control on the two motions real robots make that the book's decomposition
//! handles badly: a turn in place (micrometres of translation) and a reverse drive.
//!
//! Guards `OdometryControl::between`. Before, rot1 was 0 only below 1e-9 m of translation, so
//! the bearing of a turn's micrometre wobble became rot1 (about +-1.4 rad) and rot2 its
//! opposite; `alpha4 * (rot1^2 + rot2^2)` then spread every particle's translation by ~0.8 m in
//! one update, and a TurtleBot-sized robot on a small real map lost track at such a step.

use localizers::{
    OdometryControl, OdometryMotionParams, Pose2, filter_rng, normalize_angle,
    sample_motion_model_odometry,
};

/// Nav2's default noise (all alphas 0.2).
fn nav2_alphas() -> OdometryMotionParams {
    OdometryMotionParams {
        alpha1: 0.2,
        alpha2: 0.2,
        alpha3: 0.2,
        alpha4: 0.2,
    }
}

/// Sample standard deviation of the distance moved by `n` draws of control `u` from `x0`, and
/// the mean pose reached.
fn spread(u: &OdometryControl, x0: &Pose2, n: usize, seed: u64) -> (f64, Pose2) {
    let p = nav2_alphas();
    let mut rng = filter_rng(seed);
    let (mut sx, mut sy, mut ss, mut sc) = (0.0, 0.0, 0.0, 0.0);
    let mut sq = 0.0;
    for _ in 0..n {
        let x = sample_motion_model_odometry(u, x0, &p, &mut rng);
        sx += x.x;
        sy += x.y;
        ss += x.theta.sin();
        sc += x.theta.cos();
        sq += (x.x - x0.x).powi(2) + (x.y - x0.y).powi(2);
    }
    let nf = n as f64;
    let mean = Pose2::new(sx / nf, sy / nf, ss.atan2(sc));
    (sq.sqrt() / nf.sqrt(), mean)
}

#[test]
fn a_turn_in_place_with_micrometre_wobble_moves_particles_by_centimetres() {
    // A 0.2 rad turn (Nav2's update_min_a) whose odometry wobbled 4 um at 80 degrees off the
    // heading, as encoder quantisation and slip give.
    let prev = Pose2::new(1.0, 2.0, 0.3);
    let wobble = 0.3 + 80f64.to_radians();
    let next = Pose2::new(1.0 + 4e-6 * wobble.cos(), 2.0 + 4e-6 * wobble.sin(), 0.5);
    let u = OdometryControl::between(&prev, &next);
    assert_eq!(u.rot1, 0.0);
    assert!(u.trans.abs() < 1e-6, "{}", u.trans);
    assert!((u.rot2 - 0.2).abs() < 1e-12, "{}", u.rot2);
    // Translation noise is alpha4 * rot2^2 only: sd sqrt(0.2) * 0.2 = 0.0894 m. (The old
    // decomposition gave rot1 = 1.396, rot2 = -1.196: sd 0.822 m.)
    let sd_trans = nav2_alphas().std_devs(&u)[1];
    assert!((sd_trans - 0.2f64.sqrt() * 0.2).abs() < 1e-6, "{sd_trans}");
    // 20 000 seeded draws: the RMS distance moved is that sd (plus the 4 um); the standard
    // error of an RMS over 20 000 normal draws is 0.5 %, so 3 % is 6 s.e.
    let (rms, mean) = spread(&u, &prev, 20_000, 7);
    assert!(
        (rms - sd_trans).abs() < 0.03 * sd_trans,
        "rms {rms} vs {sd_trans}"
    );
    assert!(normalize_angle(mean.theta - 0.5).abs() < 0.01, "{mean:?}");
}

#[test]
fn a_reverse_drive_is_a_negative_translation_not_two_half_turns() {
    let prev = Pose2::new(-0.5, 1.0, 2.0);
    // 0.3 m straight back, then a 0.05 rad turn.
    let next = Pose2::new(-0.5 - 0.3 * 2f64.cos(), 1.0 - 0.3 * 2f64.sin(), 2.05);
    let u = OdometryControl::between(&prev, &next);
    assert!(u.rot1.abs() < 1e-12, "{}", u.rot1);
    assert!((u.trans + 0.3).abs() < 1e-12, "{}", u.trans);
    assert!((u.rot2 - 0.05).abs() < 1e-12, "{}", u.rot2);
    let back = u.apply(&prev);
    assert!((back.x - next.x).abs() < 1e-12 && (back.y - next.y).abs() < 1e-12);
    assert!(normalize_angle(back.theta - next.theta).abs() < 1e-12);
    // A curved reverse is still exact, with a small rot1.
    let curved = Pose2::new(
        prev.x - 0.3 * 2.1f64.cos(),
        prev.y - 0.3 * 2.1f64.sin(),
        2.2,
    );
    let v = OdometryControl::between(&prev, &curved);
    assert!(
        (v.rot1 - 0.1).abs() < 1e-12 && (v.trans + 0.3).abs() < 1e-12,
        "{v:?}"
    );
    let back = v.apply(&prev);
    assert!((back.x - curved.x).abs() < 1e-12 && (back.y - curved.y).abs() < 1e-12);
    // Noise: rot1's noise is alpha1 rot1^2 + alpha2 trans^2, not that of a half-turn, and
    // the samples land behind the robot, centred 0.3 m back.
    let sd = nav2_alphas().std_devs(&u);
    assert!((sd[0] - (0.2f64 * 0.09).sqrt()).abs() < 1e-9, "{sd:?}");
    let (_, mean) = spread(&u, &prev, 20_000, 8);
    // Mean of 20 000 draws with sd(trans) 0.137 m: s.e. 1 mm; heading noise shortens the
    // mean by cos: E[cos] = exp(-sd^2/2) ~ 0.991, so the mean sits ~3 mm short of 0.3 m.
    let moved = (mean.x - prev.x) * prev.theta.cos() + (mean.y - prev.y) * prev.theta.sin();
    assert!((moved + 0.3).abs() < 0.01, "moved {moved}");
}

#[test]
fn a_short_move_keeps_its_direction_along_the_heading() {
    // 8 mm forward and 8 mm back: below the 0.01 m threshold, signed by the heading.
    let prev = Pose2::new(0.0, 0.0, -1.0);
    let ahead = Pose2::new(0.008 * (-1f64).cos(), 0.008 * (-1f64).sin(), -1.0);
    let u = OdometryControl::between(&prev, &ahead);
    assert_eq!(u.rot1, 0.0);
    assert!(
        (u.trans - 0.008).abs() < 1e-15 && u.rot2.abs() < 1e-15,
        "{u:?}"
    );
    let behind = Pose2::new(-ahead.x, -ahead.y, -0.9);
    let v = OdometryControl::between(&prev, &behind);
    assert_eq!(v.rot1, 0.0);
    assert!(
        (v.trans + 0.008).abs() < 1e-15 && (v.rot2 - 0.1).abs() < 1e-12,
        "{v:?}"
    );
}
