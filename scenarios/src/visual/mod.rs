//! What a person looks at: replay pages of single trials, the results report (`index.html`)
//! and its charts. Everything here is written by reporters from the runner's events or from
//! a results directory; nothing here runs a simulation. Pages and images are self-contained:
//! no network, no system fonts at view time.

pub mod blob;
pub mod charts;
pub mod replay_data;
pub mod replay_page;
pub mod report;

pub use replay_data::{REPLAY_FORMAT_VERSION, ReplayData, replay_data};
pub use replay_page::{
    DEFAULT_REPLAY_PARTICLES, REPLAY_FILE, ReplayMode, ReplayWriter, replay_html,
};
