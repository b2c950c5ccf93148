//! Plain f64 geometry used by the map format, the rasterizer and the renderer. Physics (rapier,
//! f32) sees the same shapes through `physics::colliders`.

mod obstacle;
mod pose;
mod rect;

pub use obstacle::Obstacle;
pub use pose::{Pose2, normalize_angle};
pub use rect::Rect;
