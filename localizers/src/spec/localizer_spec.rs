//! [`LocalizerSpec`]: the configuration of one localizer, internally tagged by `type`. Each
//! kind is named once, in the table below: that one line makes the enum variant, its `type`
//! tag, its entry in [`LocalizerSpec::KINDS`] and its arm in [`LocalizerSpec::kind`] and
//! [`LocalizerSpec::deserialize_kind`].

use serde::de::{Deserializer, Error as _};
use serde::{Deserialize, Serialize};

use crate::grid::GridConfig;

use super::configs::{AmclConfig, MclConfig, MixtureMclConfig, Nav2AmclConfig};

/// Declares [`LocalizerSpec`] and its per-kind methods from one table of
/// `Variant(Config) = "tag"` rows.
macro_rules! localizer_kinds {
    ($($(#[$doc:meta])* $variant:ident($config:ty) = $tag:literal,)*) => {
        /// The configuration of one localizer, tagged by `type`.
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        #[serde(tag = "type")]
        pub enum LocalizerSpec {
            $($(#[$doc])* #[serde(rename = $tag)] $variant($config),)*
        }

        impl LocalizerSpec {
            /// Every `type` tag, in declaration order: the one list of the kinds there are.
            pub const KINDS: &'static [&'static str] = &[$($tag),*];

            /// The `type` tag of this spec (`mcl`, `amcl`, ...), also the built localizer's
            /// name.
            pub fn kind(&self) -> &'static str {
                match self {
                    $(LocalizerSpec::$variant(_) => $tag,)*
                }
            }

            /// Reads the configuration of kind `kind` (one of [`Self::KINDS`]) from `d`, a
            /// mapping without the `type` key. Unlike the tagged enum, which serde buffers
            /// before it knows the variant, every value is read straight from `d`, so a
            /// deserializer that knows locations reports each error at its own value.
            pub fn deserialize_kind<'de, D: Deserializer<'de>>(
                kind: &str,
                d: D,
            ) -> Result<Self, D::Error> {
                match kind {
                    $($tag => <$config>::deserialize(d).map(LocalizerSpec::$variant),)*
                    other => Err(D::Error::unknown_variant(other, Self::KINDS)),
                }
            }
        }
    };
}

localizer_kinds! {
    /// Plain MCL.
    Mcl(MclConfig) = "mcl",
    /// Augmented MCL.
    Amcl(AmclConfig) = "amcl",
    /// Mixture-MCL.
    MixtureMcl(MixtureMclConfig) = "mixture_mcl",
    /// Augmented MCL with Nav2 AMCL's documented defaults (also what a Nav2 params file fills).
    Nav2Amcl(Nav2AmclConfig) = "nav2_amcl",
    /// Grid localization (Table 8.1); deterministic, so the seed is unused.
    Grid(GridConfig) = "grid",
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tag serde writes is the kind's name, and every kind reads back by that name.
    #[test]
    fn kinds_tags_and_readers_agree() {
        let specs = [
            LocalizerSpec::Mcl(MclConfig::default()),
            LocalizerSpec::Amcl(AmclConfig::default()),
            LocalizerSpec::MixtureMcl(MixtureMclConfig::default()),
            LocalizerSpec::Nav2Amcl(Nav2AmclConfig::default()),
            LocalizerSpec::Grid(GridConfig::default()),
        ];
        let kinds: Vec<&str> = specs.iter().map(LocalizerSpec::kind).collect();
        assert_eq!(kinds, LocalizerSpec::KINDS);
        for spec in specs {
            let mut json = serde_json::to_value(&spec).unwrap();
            assert_eq!(json["type"], spec.kind());
            json.as_object_mut().unwrap().remove("type");
            let back = LocalizerSpec::deserialize_kind(spec.kind(), json).unwrap();
            assert_eq!(back, spec);
        }
        let e = LocalizerSpec::deserialize_kind("ekf", serde_json::json!({})).unwrap_err();
        assert!(e.to_string().starts_with("unknown variant `ekf`"), "{e}");
    }
}
