//! Turning map solids into rapier colliders, and the tag each collider carries in its
//! `user_data` so the LiDAR and the people know what they are looking at.

use rapier2d::prelude::*;

use crate::geometry::Obstacle;

/// What a collider belongs to, stored in the collider's `user_data`
/// (low 8 bits: kind; the rest: an index).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColliderKind {
    /// A wall, a box, or an imported map cell run (index into the static list).
    Static(u64),
    /// A door (index into the door list).
    Door(u64),
    /// A person (the person's id).
    Person(u64),
    /// A run of unknown space (index into the map's unknown list): solid to bodies, left out
    /// of the LiDAR's queries.
    Unknown(u64),
    /// Anything inserted by someone else (a robot's body, user obstacles).
    Other,
}

const KIND_STATIC: u128 = 1;
const KIND_DOOR: u128 = 2;
const KIND_PERSON: u128 = 3;
const KIND_UNKNOWN: u128 = 4;

impl ColliderKind {
    /// Encodes for `Collider::user_data`.
    pub fn to_user_data(self) -> u128 {
        match self {
            ColliderKind::Static(i) => KIND_STATIC | ((i as u128) << 8),
            ColliderKind::Door(i) => KIND_DOOR | ((i as u128) << 8),
            ColliderKind::Person(i) => KIND_PERSON | ((i as u128) << 8),
            ColliderKind::Unknown(i) => KIND_UNKNOWN | ((i as u128) << 8),
            ColliderKind::Other => 0,
        }
    }

    /// Decodes `Collider::user_data`; anything unknown (0 by default) is `Other`.
    pub fn from_user_data(data: u128) -> Self {
        let index = (data >> 8) as u64;
        match data & 0xff {
            KIND_STATIC => ColliderKind::Static(index),
            KIND_DOOR => ColliderKind::Door(index),
            KIND_PERSON => ColliderKind::Person(index),
            KIND_UNKNOWN => ColliderKind::Unknown(index),
            _ => ColliderKind::Other,
        }
    }

    /// The kind of a collider.
    pub fn of(collider: &Collider) -> Self {
        Self::from_user_data(collider.user_data)
    }
}

/// A parentless (static) cuboid collider for an obstacle. Friction 0.5 and no restitution:
/// walls stop a robot, they do not bounce it.
pub(super) fn obstacle_collider(o: &Obstacle, kind: ColliderKind) -> Collider {
    ColliderBuilder::cuboid(o.hx as f32, o.hy as f32)
        .position(Pose::new(
            Vector::new(o.cx as f32, o.cy as f32),
            o.angle as f32,
        ))
        .friction(0.5)
        .restitution(0.0)
        .user_data(kind.to_user_data())
        .build()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn user_data_round_trips() {
        for k in [
            ColliderKind::Static(0),
            ColliderKind::Static(123_456),
            ColliderKind::Door(2),
            ColliderKind::Person(99),
            ColliderKind::Unknown(7),
            ColliderKind::Other,
        ] {
            assert_eq!(ColliderKind::from_user_data(k.to_user_data()), k);
        }
    }
}
