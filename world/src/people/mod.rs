//! People walking through the world.

mod crowd;

pub use crowd::Crowd;
