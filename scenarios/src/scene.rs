//! What the world looked like while a log was recorded, for pictures only: the doors' outlines
//! and states, the people, the robot's footprint. Replay pages draw it; scorers and localizers
//! never read it (a localizer sees odometry, scans and its map, nothing here).

use serde::{Deserialize, Serialize};

/// A door's outline in the map frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneDoor {
    /// Door id, as in the map file.
    pub id: String,
    /// Outline `[x0, y0, x1, y1]`, metres.
    pub rect: [f64; 4],
}

/// A person at one tick.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ScenePerson {
    /// Position, metres (map frame).
    pub x: f64,
    /// Position, metres (map frame).
    pub y: f64,
    /// Radius, metres.
    pub radius: f64,
}

/// The world at one tick of the log.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SceneFrame {
    /// Whether each door of [`Scene::doors`] is open, in the same order.
    pub doors_open: Vec<bool>,
    /// Everyone in the world at the tick.
    pub people: Vec<ScenePerson>,
}

/// The world over a log: static outlines once, one frame per tick.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// Every door of the world, in map order.
    pub doors: Vec<SceneDoor>,
    /// The robot's footprint in its base frame.
    pub footprint: Vec<robots::FootprintShape>,
    /// One per tick of the log (empty for a log recorded without a scene).
    pub frames: Vec<SceneFrame>,
}

impl Scene {
    /// The doors of `world` and the footprint of its robot, with no frames yet.
    pub fn of(world: &world::World, footprint: &robots::Footprint) -> Scene {
        Scene {
            doors: world
                .spec()
                .doors
                .iter()
                .map(|d| SceneDoor {
                    id: d.id.clone(),
                    rect: [d.rect.x0, d.rect.y0, d.rect.x1, d.rect.y1],
                })
                .collect(),
            footprint: footprint.shapes.clone(),
            frames: Vec::new(),
        }
    }

    /// Records the world as it is now as the next frame.
    pub fn capture(&mut self, world: &world::World) {
        let doors_open = self
            .doors
            .iter()
            .map(|d| world.door_open(&d.id).unwrap_or(true))
            .collect();
        let people = world
            .people()
            .iter()
            .map(|p| ScenePerson {
                x: p.x,
                y: p.y,
                radius: p.radius,
            })
            .collect();
        self.frames.push(SceneFrame { doors_open, people });
    }
}
