//! Reading a Nav2 parameter file (`nav2_params.yaml`, as `nav2_bringup` ships it) into the
//! AMCL localizer's configuration.
//!
//! ROS 2 parameter files map node names to `ros__parameters:`. The AMCL parameters are taken
//! from, in file order (later entries win):
//! - wildcard blocks (`/**:`, `/robot1/**:`), which every node reads: their AMCL keys apply,
//!   other keys are left to the other nodes (with a note);
//! - the `amcl` node, plain (`amcl:`), absolute (`/amcl:`), namespaced (`/robot1/amcl:`) or
//!   nested under its namespace (`robot1: {amcl: ...}`): every key must be an AMCL one.
//!
//! Nested parameter mappings are flattened with dots (`initial_pose: {x: 1}` is
//! `initial_pose.x`). The mapping of each name is `localizers::nav2::params`'s table.

use std::path::{Path, PathBuf};

use localizers::Nav2AmclConfig;
use localizers::{Nav2Note, Nav2ParamError, Nav2Value, apply_nav2_parameter, finish_nav2};
use thiserror::Error;

use super::yaml_tree::Node;

/// A Nav2 parameter file that cannot be used.
#[derive(Debug, Error)]
pub enum Nav2FileError {
    /// The file could not be read.
    #[error("{}: cannot read: {error}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The I/O error.
        error: std::io::Error,
    },
    /// Not YAML, or not a mapping of node names.
    #[error("{}: {message}", file.display())]
    Shape {
        /// The file.
        file: PathBuf,
        /// What is wrong, and where.
        message: String,
    },
    /// No AMCL section at all.
    #[error(
        "{}: no `amcl: ros__parameters:` section (nor a `/**: ros__parameters:` one)",
        file.display()
    )]
    NoAmcl {
        /// The file.
        file: PathBuf,
    },
    /// A parameter of the AMCL section is unknown or has a bad value.
    #[error("{}: `{path}`: {error}", file.display())]
    Param {
        /// The file.
        file: PathBuf,
        /// Where the key is, e.g. `amcl.ros__parameters.max_beams`.
        path: String,
        /// What is wrong with it.
        error: Nav2ParamError,
    },
}

/// The AMCL configuration a Nav2 parameter file describes, with its notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Nav2Params {
    /// The file read.
    pub file: PathBuf,
    /// `type: nav2_amcl`'s defaults with the file's parameters applied.
    pub config: Nav2AmclConfig,
    /// Parameters accepted without effect here (and why), in file order.
    pub notes: Vec<Nav2Note>,
}

impl Nav2Params {
    /// The notes as lines to print: `FILE: `key` has no effect here: ...`.
    pub fn note_lines(&self) -> Vec<String> {
        self.notes
            .iter()
            .map(|n| format!("{}: `{}` {}", self.file.display(), n.key, n.note))
            .collect()
    }
}

/// One `ros__parameters` block that applies to AMCL.
struct Block<'a> {
    /// Dotted path of the block's node entry, for messages.
    path: String,
    /// A wildcard block: keys that are not AMCL's belong to other nodes.
    wildcard: bool,
    params: &'a Node,
}

fn is_wildcard(name: &str) -> bool {
    name.trim_end_matches('/').ends_with("**") || name == "*" || name == "/*"
}

fn is_amcl(name: &str) -> bool {
    name.rsplit('/').next() == Some("amcl")
}

/// Collects the blocks that apply to AMCL from the node mapping `entries` (file order).
fn collect<'a>(entries: &'a [(String, Node)], prefix: &str, out: &mut Vec<Block<'a>>) {
    for (name, value) in entries {
        let Node::Map(inner) = value else { continue };
        let path = if prefix.is_empty() {
            name.clone()
        } else {
            format!("{prefix}.{name}")
        };
        match inner.iter().find(|(k, _)| k == "ros__parameters") {
            Some((_, params)) if is_wildcard(name) || is_amcl(name) => out.push(Block {
                path: format!("{path}.ros__parameters"),
                wildcard: is_wildcard(name),
                params,
            }),
            Some(_) => {}                       // another node's parameters
            None => collect(inner, &path, out), // a namespace: `robot1: {amcl: ...}`
        }
    }
}

/// Flattens nested parameter mappings into (`a.b`, leaf) pairs.
fn flatten<'a>(prefix: &str, node: &'a Node, out: &mut Vec<(String, &'a Node)>) {
    match node {
        Node::Map(entries) => {
            for (k, v) in entries {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, v, out);
            }
        }
        leaf => out.push((prefix.to_string(), leaf)),
    }
}

fn value_of(node: &Node) -> Option<Nav2Value> {
    Some(match node {
        Node::Bool(b) => Nav2Value::Bool(*b),
        Node::Int(i) => Nav2Value::Int(*i),
        Node::Float(f) => Nav2Value::Float(*f),
        Node::Str(s) => Nav2Value::Str(s.clone()),
        Node::Null | Node::Seq(_) | Node::Map(_) => return None,
    })
}

/// Reads the AMCL configuration from the Nav2 parameter file at `path`.
pub fn read_nav2_params(path: &Path) -> Result<Nav2Params, Nav2FileError> {
    let text = std::fs::read_to_string(path).map_err(|error| Nav2FileError::Io {
        file: path.to_path_buf(),
        error,
    })?;
    parse_nav2_params(&text, path)
}

/// [`read_nav2_params`] for text already read (`file` names it in messages).
pub fn parse_nav2_params(text: &str, file: &Path) -> Result<Nav2Params, Nav2FileError> {
    let shape = |message: String| Nav2FileError::Shape {
        file: file.to_path_buf(),
        message,
    };
    let root: Node = serde_saphyr::from_str(text).map_err(|e| shape(format!("not YAML: {e}")))?;
    let Node::Map(top) = &root else {
        return Err(shape(
            "expected a mapping of node names at the top level".into(),
        ));
    };
    let mut blocks = Vec::new();
    collect(top, "", &mut blocks);
    if blocks.is_empty() {
        return Err(Nav2FileError::NoAmcl {
            file: file.to_path_buf(),
        });
    }
    let mut config = Nav2AmclConfig::default();
    let mut notes = Vec::new();
    for b in &blocks {
        if !matches!(b.params, Node::Map(_)) {
            return Err(shape(format!(
                "`{}`: expected a mapping of parameters",
                b.path
            )));
        }
        let mut leaves = Vec::new();
        flatten("", b.params, &mut leaves);
        for (key, node) in leaves {
            let at = format!("{}.{key}", b.path);
            let Some(v) = value_of(node) else {
                return Err(Nav2FileError::Param {
                    file: file.to_path_buf(),
                    path: at,
                    error: Nav2ParamError::BadValue {
                        key,
                        expected: "a bool, number or string".into(),
                        found: node.describe(),
                    },
                });
            };
            match apply_nav2_parameter(&mut config, &key, &v) {
                Ok(Some(note)) => notes.push(note),
                Ok(None) => {}
                Err(Nav2ParamError::UnknownKey { .. }) if b.wildcard => notes.push(Nav2Note {
                    key,
                    note: format!(
                        "(in the wildcard block `{}`) is not an AMCL parameter",
                        b.path
                    ),
                }),
                Err(error) => {
                    return Err(Nav2FileError::Param {
                        file: file.to_path_buf(),
                        path: at,
                        error,
                    });
                }
            }
        }
    }
    notes.extend(finish_nav2(&mut config));
    Ok(Nav2Params {
        file: file.to_path_buf(),
        config,
        notes,
    })
}
