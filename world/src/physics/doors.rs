//! Doors: colliders enabled while closed and disabled while open, switched by id.

use rapier2d::prelude::*;

use super::world::World;
use crate::error::WorldError;

/// Run-time state of one door.
#[derive(Debug, Clone)]
pub(crate) struct DoorState {
    pub(crate) id: String,
    pub(crate) collider: ColliderHandle,
    pub(crate) open: bool,
}

impl World {
    /// Opens (`open = true`) or closes a door by id. Takes effect at once for the LiDAR and at
    /// the next step for contacts.
    pub fn set_door(&mut self, id: &str, open: bool) -> Result<(), WorldError> {
        let Some(door) = self.doors.iter_mut().find(|d| d.id == id) else {
            return Err(WorldError::UnknownDoor {
                id: id.to_string(),
                known: self
                    .doors
                    .iter()
                    .map(|d| d.id.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        };
        door.open = open;
        if let Some(c) = self.physics.colliders.get_mut(door.collider) {
            c.set_enabled(!open);
        }
        Ok(())
    }

    /// The state of a door, `None` for an unknown id.
    pub fn door_open(&self, id: &str) -> Option<bool> {
        self.doors.iter().find(|d| d.id == id).map(|d| d.open)
    }

    /// Every door's id and current state, in map order.
    pub fn doors(&self) -> Vec<(String, bool)> {
        self.doors.iter().map(|d| (d.id.clone(), d.open)).collect()
    }

    /// The current state of a door as an override function for rasterizing
    /// (`MapSpec::obstacles_with_doors`).
    pub fn current_door_state(&self, id: &str) -> Option<bool> {
        self.door_open(id)
    }
}

#[cfg(test)]
mod tests {
    use crate::World;

    #[test]
    fn set_door_by_id_and_unknown_id_is_an_error() {
        let mut w = World::apartment();
        assert_eq!(w.door_open("room_b"), Some(true));
        w.set_door("room_b", false).unwrap();
        assert_eq!(w.door_open("room_b"), Some(false));
        let err = w.set_door("room_x", true).unwrap_err().to_string();
        assert!(err.contains("room_x") && err.contains("room_b"), "{err}");
        assert_eq!(w.door_open("room_x"), None);
    }
}
