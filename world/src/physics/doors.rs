//! Doors: colliders enabled while closed and disabled while open, switched by id.

use rapier2d::prelude::*;

use super::colliders::{ColliderKind, obstacle_collider};
use super::state::Physics;
use crate::error::WorldError;
use crate::geometry::Obstacle;
use crate::map::DoorSpec;

/// Run-time state of one door.
#[derive(Debug, Clone)]
pub(crate) struct DoorState {
    pub(crate) id: String,
    pub(crate) collider: ColliderHandle,
    pub(crate) open: bool,
}

/// The doors of a world, in map order.
pub(crate) type DoorStates = [DoorState];

impl DoorState {
    /// Inserts door number `index` of the map into `rapier` as a parentless collider, enabled
    /// only while the door is closed.
    pub(super) fn insert(rapier: &mut PhysicsWorld, index: usize, door: &DoorSpec) -> DoorState {
        let mut c = obstacle_collider(
            &Obstacle::from_rect(&door.rect),
            ColliderKind::Door(index as u64),
        );
        c.set_enabled(!door.open);
        DoorState {
            id: door.id.clone(),
            collider: rapier.insert_collider(c, None),
            open: door.open,
        }
    }
}

impl Physics {
    /// Opens (`open = true`) or closes a door by id. Takes effect at once for ray casts and at
    /// the next step for contacts.
    pub(crate) fn set_door(&mut self, id: &str, open: bool) -> Result<(), WorldError> {
        let (doors, colliders) = self.door_states_mut();
        let Some(door) = doors.iter_mut().find(|d| d.id == id) else {
            return Err(WorldError::UnknownDoor {
                id: id.to_string(),
                known: doors
                    .iter()
                    .map(|d| d.id.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        };
        door.open = open;
        if let Some(c) = colliders.get_mut(door.collider) {
            c.set_enabled(!open);
        }
        Ok(())
    }

    /// The state of a door, `None` for an unknown id.
    pub(crate) fn door_open(&self, id: &str) -> Option<bool> {
        self.door_states()
            .iter()
            .find(|d| d.id == id)
            .map(|d| d.open)
    }

    /// Every door's id and current state, in map order.
    pub(crate) fn doors(&self) -> Vec<(String, bool)> {
        self.door_states()
            .iter()
            .map(|d| (d.id.clone(), d.open))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use crate::map::MapSpec;
    use crate::physics::{Physics, WorldConfig};

    #[test]
    fn set_door_by_id_and_unknown_id_is_an_error() {
        let mut p = Physics::new(&MapSpec::apartment(), WorldConfig::default()).unwrap();
        assert_eq!(p.door_open("room_b"), Some(true));
        p.set_door("room_b", false).unwrap();
        assert_eq!(p.door_open("room_b"), Some(false));
        let err = p.set_door("room_x", true).unwrap_err().to_string();
        assert!(err.contains("room_x") && err.contains("room_b"), "{err}");
        assert_eq!(p.door_open("room_x"), None);
        assert_eq!(
            p.doors().iter().find(|d| d.0 == "room_b"),
            Some(&("room_b".to_string(), false))
        );
    }
}
