//! The chassis as a rapier body: the URDF's mass, centre of mass and yaw inertia, and the
//! footprint as its colliders (zero density, so the mass is exactly the URDF's).

use rapier2d::prelude::*;
use world::{ColliderKind, Pose2, World};

use crate::urdf::{FootprintShape, RobotModel};

/// Inserts the chassis at `true_pose` (the base link's pose) and returns its handle.
///
/// CCD is on (a robot pushed hard into a thin wall must not tunnel), sleeping off (the tyre
/// solve drives the velocity every step), no damping (all resistance is in the tyre model).
pub fn insert_chassis(
    world: &mut World,
    model: &RobotModel,
    true_pose: Pose2,
    body_friction: f64,
) -> RigidBodyHandle {
    let [cx, cy] = model.center_of_mass;
    let props = MassProperties::new(
        Vector::new(cx as f32, cy as f32),
        model.mass as f32,
        model.yaw_inertia as f32,
    );
    let body = RigidBodyBuilder::dynamic()
        .pose(true_pose.to_physics())
        .additional_mass_properties(props)
        .ccd_enabled(true)
        .can_sleep(false)
        .build();
    let physics = world.physics_mut();
    let handle = physics.insert_body(body);
    for shape in &model.footprint.shapes {
        let builder = match *shape {
            FootprintShape::Circle { x, y, radius } => ColliderBuilder::ball(radius as f32)
                .position(Pose::new(Vector::new(x as f32, y as f32), 0.0)),
            FootprintShape::Rectangle {
                x,
                y,
                yaw,
                length,
                width,
            } => ColliderBuilder::cuboid((length / 2.0) as f32, (width / 2.0) as f32)
                .position(Pose::new(Vector::new(x as f32, y as f32), yaw as f32)),
            FootprintShape::Polygon { ref points } => {
                let points: Vec<Vector> = points
                    .iter()
                    .map(|p| Vector::new(p[0] as f32, p[1] as f32))
                    .collect();
                // Options are checked convex with three or more vertices, so the hull exists;
                // should f32 rounding collapse it, the robot keeps its other shapes.
                match ColliderBuilder::convex_hull(&points) {
                    Some(b) => b,
                    None => continue,
                }
            }
        };
        let collider = builder
            .density(0.0)
            .friction(body_friction as f32)
            .restitution(0.0)
            .user_data(ColliderKind::Other.to_user_data())
            .build();
        physics.insert_collider(collider, Some(handle));
    }
    handle
}
