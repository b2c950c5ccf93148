//! Drawing a world to a PNG so a person can look at it: walls, furniture, doors, rooms,
//! friction zones, and optionally people, a robot and a scan.

mod canvas;
mod draw;

pub use canvas::Canvas;
pub use draw::{RenderOptions, render, render_png};
