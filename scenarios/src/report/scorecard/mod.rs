//! The terminal scorecard: one table per task, a row per (scenario, localizer), the COST
//! table per localizer, and the trials that could not be simulated. It reads the summary's
//! aggregates and cost figures only; it computes no statistic of its own.

mod cost;
mod failures;
mod format;
mod printer;
mod tasks;
#[cfg(test)]
mod tests;

pub use cost::cost_table;
pub use failures::simulation_failures;
pub use format::table;
pub use printer::ScorecardPrinter;
pub use tasks::scorecard;
