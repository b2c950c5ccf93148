//! External localizers: a process in any language that speaks a small JSON Lines protocol on
//! its stdin and stdout (`docs/EXTERNAL_PROTOCOL.md`), run once per run and scored exactly like
//! a built-in localizer.

mod command_error;
mod error;
mod localizer;
mod messages;
mod process;
pub mod protocol;
mod run;
mod spec;

pub use command_error::CommandError;
pub use error::ExternalError;
pub use localizer::ExternalLocalizer;
pub use process::{LocalizerProcess, STDERR_TAIL_LINES};
pub use protocol::PROTOCOL_VERSION;
pub use run::replay_external;
pub use spec::ExternalSpec;
