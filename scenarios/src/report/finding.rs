//! What a comparison found: one change of one (scenario, localizer), typed by the pair and
//! the quantity, with the figures in words. The CLI prints it; the compare page marks the
//! pair's row by it; a CI tool can filter by `what` without parsing text.

use std::fmt;

/// One change found by `compare` (a regression, an improvement or an undecided worsening).
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// The scenario (variant) name.
    pub scenario: String,
    /// The localizer's label.
    pub localizer: String,
    /// What changed, the same name whichever rule decided: a result field
    /// (`rmse_position_m`, `recovery_time_s`, `ms_per_update`, ...), `success`, `right mode`,
    /// `failed runs`, or `missing` (the pair is absent from the new results). A rule's
    /// qualifier (`(median)`, `(no held wrong mode)`) is in `text` only.
    pub what: String,
    /// The change with its figures, as printed after `scenario / localizer: `.
    pub text: String,
}

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} / {}: {}", self.scenario, self.localizer, self.text)
    }
}

/// The (scenario, localizer) being compared, which makes its findings.
#[derive(Debug, Clone, Copy)]
pub(super) struct Pair<'a> {
    pub scenario: &'a str,
    pub localizer: &'a str,
}

impl Pair<'_> {
    /// A finding about `what` of this pair.
    pub fn finding(&self, what: &str, text: String) -> Finding {
        Finding {
            scenario: self.scenario.to_string(),
            localizer: self.localizer.to_string(),
            what: what.to_string(),
            text,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prints_the_pair_then_the_change() {
        let p = Pair {
            scenario: "kidnapped",
            localizer: "amcl",
        };
        let f = p.finding("recovery_time_s", "recovery_time_s +5.900 s".into());
        assert_eq!(f.to_string(), "kidnapped / amcl: recovery_time_s +5.900 s");
        assert_eq!(f.what, "recovery_time_s");
    }
}
