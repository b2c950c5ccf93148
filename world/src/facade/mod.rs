//! `World`, the one type users hold: the rapier state ([`crate::physics`]), the LiDAR's grid
//! of its static solids ([`crate::lidar`]) and the crowd ([`crate::people`]) composed, as
//! rapier's pipeline composes its stages. Each stage sees only what it is handed; the
//! convenience methods here hand it over.

mod maps;
mod people;
mod sensing;
mod world;

pub use world::World;
