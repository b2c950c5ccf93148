//! The social-force model (Helbing & Molnár 1995, "Social force model for pedestrian
//! dynamics"; parameter names after pedsim). A person's acceleration is
//!
//! ```text
//! a = force_factor_desired * (v0 e - v) / relaxation_time
//!   + sum_j  w(phi_j) force_factor_social   exp((r_i + r_j - d_ij) / social_sigma)   n_ji
//!   + sum_k           force_factor_obstacle exp((r_i - d_ik) / obstacle_sigma)       n_ki
//!   + sum_m  w(phi_m) force_factor_mover    exp((r_i - d_im) / mover_sigma)          n_mi
//! ```
//!
//! with n pointing away from the other person / the nearest point of obstacle k / of moving
//! body m (a robot), and the anisotropy w(phi) = lambda + (1 - lambda)(1 + cos phi) / 2
//! weighting what is ahead more than what is behind. Walls and furniture are also avoided by
//! the planner; people and robots are not, and a purely radial push lets two walkers meeting
//! head-on stop nose to nose. So, as in later variants of the model (e.g. Moussaïd et al. 2009),
//! repulsion from people and moving bodies AHEAD gets a sideways part, `side_bias` times its size
//! times cos phi, to the walker's right: everyone passes on the right. Hard non-penetration is
//! rapier's job (people are dynamic bodies); the forces only make them keep their distance.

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

/// What a walker reacts to.
#[derive(Debug, Clone, Copy, Default)]
pub struct Surroundings<'a> {
    /// Other people nearby.
    pub neighbours: &'a [Neighbour],
    /// Nearest points of nearby walls, furniture and closed doors.
    pub obstacles: &'a [(f64, f64)],
    /// Nearest points of nearby moving bodies that are not people (robots).
    pub movers: &'a [(f64, f64)],
}

/// Euclidean length; `sqrt` of the sum rather than `f64::hypot` (several times slower in libm)
/// since no overflow is possible at map scale.
#[inline]
fn norm(dx: f64, dy: f64) -> f64 {
    (dx * dx + dy * dy).sqrt()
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
    around: &Surroundings,
) -> (f64, f64) {
    let mut ax = p.force_factor_desired * (desired.0 - vel.0) / p.relaxation_time;
    let mut ay = p.force_factor_desired * (desired.1 - vel.1) / p.relaxation_time;
    let speed = norm(desired.0, desired.1);
    let heading = if speed > 1e-9 {
        (desired.0 / speed, desired.1 / speed)
    } else {
        (0.0, 0.0)
    };
    let right = (heading.1, -heading.0);
    // Anisotropic repulsion from a point at offset (dx, dy) = me - it, with `gap` the sum of
    // radii that must fit in between, plus the sideways part for what is ahead.
    let mut social = |dx: f64, dy: f64, gap: f64, strength: f64, sigma: f64| {
        let d = norm(dx, dy);
        if d < 1e-9 {
            return; // coincident: no defined direction; rapier's contact separates them
        }
        let (nx, ny) = (dx / d, dy / d);
        // cos phi between my heading and the direction to the other (-n).
        let cos_phi = -(heading.0 * nx + heading.1 * ny);
        let w = p.lambda + (1.0 - p.lambda) * 0.5 * (1.0 + cos_phi);
        let f = w * strength * ((gap - d) / sigma).exp();
        let side = p.side_bias * f * cos_phi.max(0.0);
        ax += f * nx + side * right.0;
        ay += f * ny + side * right.1;
    };
    for n in around.neighbours {
        social(
            pos.0 - n.x,
            pos.1 - n.y,
            radius + n.radius,
            p.force_factor_social,
            p.social_sigma,
        );
    }
    for &(mx, my) in around.movers {
        social(
            pos.0 - mx,
            pos.1 - my,
            radius,
            p.force_factor_mover,
            p.mover_sigma,
        );
    }
    for &(ox, oy) in around.obstacles {
        let (dx, dy) = (pos.0 - ox, pos.1 - oy);
        let d = norm(dx, dy);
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
        let a = acceleration(
            &p,
            (0.0, 0.0),
            (0.0, 0.0),
            0.22,
            (1.0, 0.0),
            &Surroundings::default(),
        );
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
            &Surroundings {
                obstacles: &[(0.0, 0.0)],
                ..Surroundings::default()
            },
        );
        let far = acceleration(
            &p,
            (0.0, 0.6),
            (0.0, 0.0),
            0.22,
            (0.0, 0.0),
            &Surroundings {
                obstacles: &[(0.0, 0.0)],
                ..Surroundings::default()
            },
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
        let a = acceleration(
            &p,
            (0.0, 0.0),
            (1.0, 0.0),
            0.22,
            (1.0, 0.0),
            &Surroundings {
                neighbours: &ahead,
                ..Surroundings::default()
            },
        );
        let b = acceleration(
            &p,
            (0.0, 0.0),
            (1.0, 0.0),
            0.22,
            (1.0, 0.0),
            &Surroundings {
                neighbours: &behind,
                ..Surroundings::default()
            },
        );
        assert!(a.0 < 0.0 && b.0 > 0.0);
        assert!(a.0.abs() > b.0.abs());
        // Ahead: pushed to the right (-y when walking +x); behind: no sideways part.
        assert!(a.1 < 0.0 && b.1 == 0.0);
        // A robot straight ahead, same rule.
        let r = acceleration(
            &p,
            (0.0, 0.0),
            (1.0, 0.0),
            0.22,
            (1.0, 0.0),
            &Surroundings {
                movers: &[(0.5, 0.0)],
                ..Surroundings::default()
            },
        );
        assert!(r.0 < 0.0 && r.1 < 0.0);
    }
}
