//! Where a field is in a scenario's text, for errors found after parsing.
//!
//! Validation works on the parsed scenario, whose values (a localizer's `kappa`, say) no
//! longer know their line. [`locate`] reads the text a second time as a tree of spanned
//! nodes and walks a dotted path (`localizers[2].spec.kappa`) to the value's own line and
//! column, so a refusal points at the value, not at the file.

use std::fmt;

use serde::Deserialize;
use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde_saphyr::{Location, Spanned};

/// One YAML node with the locations of its children.
#[derive(Debug)]
enum Tree {
    Scalar,
    Seq(Vec<Spanned<Tree>>),
    Map(Vec<(String, Spanned<Tree>)>),
}

struct TreeVisitor;

impl<'de> Visitor<'de> for TreeVisitor {
    type Value = Tree;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any YAML value")
    }
    fn visit_unit<E: de::Error>(self) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_none<E: de::Error>(self) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_some<D: de::Deserializer<'de>>(self, d: D) -> Result<Tree, D::Error> {
        Tree::deserialize(d)
    }
    fn visit_bool<E: de::Error>(self, _: bool) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_i64<E: de::Error>(self, _: i64) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_u64<E: de::Error>(self, _: u64) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_i128<E: de::Error>(self, _: i128) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_u128<E: de::Error>(self, _: u128) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_f64<E: de::Error>(self, _: f64) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_str<E: de::Error>(self, _: &str) -> Result<Tree, E> {
        Ok(Tree::Scalar)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Tree, A::Error> {
        let mut out = Vec::new();
        while let Some(n) = seq.next_element()? {
            out.push(n);
        }
        Ok(Tree::Seq(out))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Tree, A::Error> {
        let mut out = Vec::new();
        while let Some(k) = map.next_key::<Key>()? {
            out.push((k.0, map.next_value()?));
        }
        Ok(Tree::Map(out))
    }
}

impl<'de> Deserialize<'de> for Tree {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Tree, D::Error> {
        d.deserialize_any(TreeVisitor)
    }
}

/// A mapping key as text (YAML allows scalars of any kind as keys).
struct Key(String);

impl<'de> Deserialize<'de> for Key {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Key, D::Error> {
        struct K;
        impl<'de> Visitor<'de> for K {
            type Value = Key;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a scalar key")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Key, E> {
                Ok(Key(v.to_string()))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Key, E> {
                Ok(Key(v.to_string()))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Key, E> {
                Ok(Key(v.to_string()))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Key, E> {
                Ok(Key(v.to_string()))
            }
            fn visit_bool<E: de::Error>(self, v: bool) -> Result<Key, E> {
                Ok(Key(v.to_string()))
            }
        }
        d.deserialize_any(K)
    }
}

/// One step of a dotted path: a mapping key or a sequence index.
#[derive(Debug, PartialEq)]
enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

/// `a.b[2].c` -> `a`, `b`, `2`, `c`; `None` for a path that is not of this form.
fn steps(path: &str) -> Option<Vec<Step<'_>>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        if key.is_empty() && out.is_empty() {
            return None;
        }
        if !key.is_empty() {
            out.push(Step::Key(key));
        }
        while let Some(r) = rest.strip_prefix('[') {
            let end = r.find(']')?;
            out.push(Step::Index(r[..end].parse().ok()?));
            rest = &r[end + 1..];
        }
        if !rest.is_empty() {
            return None;
        }
    }
    Some(out)
}

/// Where [`locate`] found a path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located {
    /// The value's location, or that of the deepest part of the path the text has.
    pub at: Location,
    /// Whether the text has the whole path (false: the value is a default, or came from
    /// elsewhere, e.g. a Nav2 parameter file, and `at` is the entry it belongs to).
    pub exact: bool,
}

/// The location of the value at `path` in the YAML `text`, or of the deepest part of the path
/// the text has. `None` when the text does not parse or has no part of the path.
pub fn locate(text: &str, path: &str) -> Option<Located> {
    let steps = steps(path)?;
    // `.nan` and `.inf` are values to point at too (typed fields accept them).
    let mut options = serde_saphyr::Options::default();
    options.non_finite_float_policy = serde_saphyr::NonFiniteFloatPolicy::PassThrough;
    let root: Tree = serde_saphyr::from_str_with_options(text, options).ok()?;
    let mut node = &root;
    let mut found = None;
    let (total, mut walked) = (steps.len(), 0);
    for s in steps {
        let next = match (node, s) {
            (Tree::Map(m), Step::Key(k)) => m.iter().rev().find(|(key, _)| key == k).map(|e| &e.1),
            (Tree::Seq(v), Step::Index(i)) => v.get(i),
            _ => None,
        };
        let Some(n) = next else { break };
        found = Some(n.referenced);
        node = &n.value;
        walked += 1;
    }
    found.filter(|l| l.line() > 0).map(|at| Located {
        at,
        exact: walked == total,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "name: x\nlocalizers:\n  - name: a\n    spec: {type: mcl, sigma_hit: .nan}\n  - name: b\n    spec:\n      type: amcl\n      kappa: 0.5\n";

    #[test]
    fn a_nested_value_is_found_at_its_line_and_column() {
        let l = locate(TEXT, "localizers[1].spec.kappa").unwrap();
        assert_eq!((l.at.line(), l.at.column(), l.exact), (8, 14, true));
        let l = locate(TEXT, "localizers[0].spec.type").unwrap();
        assert_eq!(l.at.line(), 4);
        let l = locate(TEXT, "localizers[0].spec.sigma_hit").unwrap();
        assert_eq!((l.at.line(), l.at.column(), l.exact), (4, 34, true));
    }

    #[test]
    fn a_missing_leaf_falls_back_to_the_deepest_part_present() {
        let l = locate(TEXT, "localizers[0].spec.max_particles").unwrap();
        assert_eq!((l.at.line(), l.exact), (4, false));
        assert!(locate(TEXT, "route.waypoints").is_none());
        assert!(locate(TEXT, "localizers[x]").is_none());
    }

    #[test]
    fn paths_split_into_keys_and_indices() {
        assert_eq!(
            steps("a.b[2][0].c").unwrap(),
            vec![
                Step::Key("a"),
                Step::Key("b"),
                Step::Index(2),
                Step::Index(0),
                Step::Key("c")
            ]
        );
        assert!(steps("[1]").is_none());
        assert!(steps("a[1").is_none());
    }
}
