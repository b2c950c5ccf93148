//! Grid localization (Probabilistic Robotics Table 8.1): a histogram Bayes filter over
//! (x, y, yaw) that is honest about its cells (the coarsening correction) and fast (selective
//! updating, delayed motion updates, correction as a lookup).

mod belief;
mod config;
mod estimate;
mod initial;
mod layout;
mod localizer;
mod motion;
mod row_pool;
mod rows;
mod sensor;

pub use config::GridConfig;
pub use localizer::GridLocalizer;
