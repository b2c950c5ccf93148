//! The social-force model (Helbing & Molnár 1995, "Social force model for pedestrian
//! dynamics"; parameter names after pedsim). A person's acceleration is
//!
//!   a = force_factor_desired * (v0 e - v) / relaxation_time
//!     + sum_j  w(phi_j) force_factor_social   exp((r_i + r_j - d_ij) / social_sigma)   n_ji
//!     + sum_k           force_factor_obstacle exp((r_i - d_ik) / obstacle_sigma)       n_ki
//!
//! with n pointing away from the other person / the nearest point of obstacle k, and the
//! anisotropy w(phi) = lambda + (1 - lambda)(1 + cos phi) / 2 weighting people ahead more than
//! people behind. Hard non-penetration is rapier's job (people are dynamic bodies); the forces
//! only make them keep their distance, so they do not pile up in doorways.

use super::spec::SocialForceParams;

/// Another person near the one being steered.
#[derive(Debug, Clone, Copy)]
pub struct Neighbour {
    /// Position, metres.
    pub x: f64,
    /// Position, metres.
    pub y: f64,
    /// Radius, metres.
    pub radius: f64,
}

/// The acceleration (m/s²) of a person at `pos` with velocity `vel` and radius `radius` who wants
/// to move at `desired` (m/s, a vector), given nearby people and the nearest points of nearby
/// obstacles (walls, furniture, closed doors, robots).
pub fn acceleration(
    p: &SocialForceParams,
    pos: (f64, f64),
    vel: (f64, f64),
    radius: f64,
    desired: (f64, f64),
    neighbours: &[Neighbour],
    obstacle_points: &[(f64, f64)],
) -> (f64, f64) {
    let mut ax = p.force_factor_desired * (desired.0 - vel.0) / p.relaxation_time;
    let mut ay = p.force_factor_desired * (desired.1 - vel.1) / p.relaxation_time;
    let speed = desired.0.hypot(desired.1);
    let heading = if speed > 1e-9 {
        (desired.0 / speed, desired.1 / speed)
    } else {
        (0.0, 0.0)
    };
    for n in neighbours {
        let (dx, dy) = (pos.0 - n.x, pos.1 - n.y);
        let d = dx.hypot(dy);
        if d < 1e-9 {
            continue; // coincident: no defined direction; rapier's contact separates them
        }
        let (nx, ny) = (dx / d, dy / d);
        // cos phi between my heading and the direction to the other person (-n).
        let cos_phi = -(heading.0 * nx + heading.1 * ny);
        let w = p.lambda + (1.0 - p.lambda) * 0.5 * (1.0 + cos_phi);
        let f = w * p.force_factor_social * ((radius + n.radius - d) / p.social_sigma).exp();
        ax += f * nx;
        ay += f * ny;
    }
    for &(ox, oy) in obstacle_points {
        let (dx, dy) = (pos.0 - ox, pos.1 - oy);
        let d = dx.hypot(dy);
        if d < 1e-9 {
            continue;
        }
        let f = p.force_factor_obstacle * ((radius - d) / p.obstacle_sigma).exp();
        ax += f * dx / d;
        ay += f * dy / d;
    }
    (ax, ay)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_walker_relaxes_to_desired_velocity() {
        let p = SocialForceParams::default();
        let a = acceleration(&p, (0.0, 0.0), (0.0, 0.0), 0.22, (1.0, 0.0), &[], &[]);
        assert!((a.0 - 1.0 / 0.5).abs() < 1e-12 && a.1 == 0.0);
    }

    #[test]
    fn wall_pushes_away_and_decays_with_distance() {
        let p = SocialForceParams::default();
        let near = acceleration(
            &p,
            (0.0, 0.3),
            (0.0, 0.0),
            0.22,
            (0.0, 0.0),
            &[],
            &[(0.0, 0.0)],
        );
        let far = acceleration(
            &p,
            (0.0, 0.6),
            (0.0, 0.0),
            0.22,
            (0.0, 0.0),
            &[],
            &[(0.0, 0.0)],
        );
        assert!(near.1 > far.1 && far.1 > 0.0);
        let expected = 6.0 * ((0.22f64 - 0.3) / 0.15).exp();
        assert!((near.1 - expected).abs() < 1e-12);
    }

    #[test]
    fn person_ahead_repels_more_than_person_behind() {
        let p = SocialForceParams::default();
        let ahead = [Neighbour {
            x: 1.0,
            y: 0.0,
            radius: 0.22,
        }];
        let behind = [Neighbour {
            x: -1.0,
            y: 0.0,
            radius: 0.22,
        }];
        let a = acceleration(&p, (0.0, 0.0), (1.0, 0.0), 0.22, (1.0, 0.0), &ahead, &[]);
        let b = acceleration(&p, (0.0, 0.0), (1.0, 0.0), 0.22, (1.0, 0.0), &behind, &[]);
        assert!(a.0 < 0.0 && b.0 > 0.0);
        assert!(a.0.abs() > b.0.abs());
    }
}
