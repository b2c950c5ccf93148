//! The results report: `index.html` with the scorecard, success rates, survival curves,
//! error over time and cost, from a results directory's files.

pub mod compare_page;
pub mod error;
pub mod figures;
pub mod load;
pub mod page;
pub mod write;

pub use compare_page::write_compare_page;
pub use error::ReportError;
pub use load::{ResultsDir, Series, parse_series};
pub use write::{REPORT_FILE, ReportOptions, ReportOutput, write_report};
