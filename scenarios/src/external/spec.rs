//! `external:` in a scenario's localizer entry: the command of a localizer process and its
//! time limits.
//!
//! ```yaml
//! localizers:
//!   - name: mine
//!     external: {command: [python3, my_loc.py, --flag], timeout_s: 30}
//! ```

use super::command_error::CommandError;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

fn default_timeout() -> f64 {
    30.0
}

fn default_startup_timeout() -> f64 {
    60.0
}

/// How to start an external localizer process and how long to wait for it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExternalSpec {
    /// The program and its arguments (no shell). A program name without a `/` is looked up
    /// on `PATH`; a relative path is taken from `cwd`.
    pub command: Vec<String>,
    /// The longest wait for the answer to one tick, seconds (default 30: generous, so a slow
    /// prototype is slow rather than failed).
    #[serde(default = "default_timeout")]
    pub timeout_s: f64,
    /// The longest wait for the answers to `hello`, `map` and `init`, seconds (default 60:
    /// a localizer may build its tables then).
    #[serde(default = "default_startup_timeout")]
    pub startup_timeout_s: f64,
    /// Extra environment variables for the process.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub env: BTreeMap<String, String>,
    /// Working directory of the process; relative to the scenario file. Default: the
    /// scenario file's directory (the current directory for built-in scenarios and
    /// `--localizer-cmd`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cwd: Option<PathBuf>,
}

impl ExternalSpec {
    /// A spec for `command` with the default time limits.
    pub fn new(command: Vec<String>) -> Self {
        Self {
            command,
            timeout_s: default_timeout(),
            startup_timeout_s: default_startup_timeout(),
            env: BTreeMap::new(),
            cwd: None,
        }
    }

    /// The command line as one string, for messages.
    pub fn command_line(&self) -> String {
        self.command.join(" ")
    }

    /// Where the program is, or why it cannot be started: the check made before anything
    /// runs, so a typo in a command is refused rather than scored as a failure.
    pub fn resolve_program(&self) -> Result<PathBuf, CommandError> {
        let Some(program) = self.command.first().filter(|p| !p.is_empty()) else {
            return Err(CommandError::Empty);
        };
        let p = Path::new(program);
        if program.contains('/') {
            let full = match &self.cwd {
                Some(dir) if p.is_relative() => dir.join(p),
                _ => p.to_path_buf(),
            };
            return if full.is_file() {
                Ok(full)
            } else {
                Err(CommandError::NoSuchFile(full))
            };
        }
        let path = std::env::var_os("PATH").unwrap_or_default();
        std::env::split_paths(&path)
            .map(|d| d.join(p))
            .find(|c| c.is_file())
            .ok_or_else(|| CommandError::NotOnPath(program.clone()))
    }

    /// Splits a command line as a POSIX shell would for the simple cases a `--localizer-cmd`
    /// needs: words separated by blanks, `'...'` and `"..."` quoting, `\` escaping.
    pub fn split_command_line(line: &str) -> Result<Vec<String>, CommandError> {
        let mut words = Vec::new();
        let mut cur = String::new();
        let mut in_word = false;
        let mut chars = line.chars();
        while let Some(c) = chars.next() {
            match c {
                '\'' => {
                    in_word = true;
                    loop {
                        match chars.next() {
                            Some('\'') => break,
                            Some(ch) => cur.push(ch),
                            None => {
                                return Err(CommandError::Unterminated {
                                    line: line.into(),
                                    quote: '\'',
                                });
                            }
                        }
                    }
                }
                '"' => {
                    in_word = true;
                    loop {
                        match chars.next() {
                            Some('"') => break,
                            Some('\\') => match chars.next() {
                                Some(ch) => cur.push(ch),
                                None => {
                                    return Err(CommandError::TrailingBackslash {
                                        line: line.into(),
                                    });
                                }
                            },
                            Some(ch) => cur.push(ch),
                            None => {
                                return Err(CommandError::Unterminated {
                                    line: line.into(),
                                    quote: '"',
                                });
                            }
                        }
                    }
                }
                '\\' => {
                    in_word = true;
                    match chars.next() {
                        Some(ch) => cur.push(ch),
                        None => {
                            return Err(CommandError::TrailingBackslash { line: line.into() });
                        }
                    }
                }
                c if c.is_whitespace() => {
                    if in_word {
                        words.push(std::mem::take(&mut cur));
                        in_word = false;
                    }
                }
                c => {
                    in_word = true;
                    cur.push(c);
                }
            }
        }
        if in_word {
            words.push(cur);
        }
        if words.is_empty() {
            return Err(CommandError::Empty);
        }
        Ok(words)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn command_lines_split_like_a_shell() {
        let w = ExternalSpec::split_command_line(r#"python3 'my loc.py' --name "a \"b\"" x\ y"#)
            .unwrap();
        assert_eq!(w, ["python3", "my loc.py", "--name", "a \"b\"", "x y"]);
        assert_eq!(
            ExternalSpec::split_command_line("  "),
            Err(CommandError::Empty)
        );
        assert!(matches!(
            ExternalSpec::split_command_line("python3 'open"),
            Err(CommandError::Unterminated { quote: '\'', .. })
        ));
    }

    #[test]
    fn programs_are_found_on_path_or_refused_by_name() {
        let sh = ExternalSpec::new(vec!["sh".into(), "-c".into(), "true".into()]);
        assert!(sh.resolve_program().is_ok());
        let typo = ExternalSpec::new(vec!["no-such-program-locbench".into()]);
        let e = typo.resolve_program().unwrap_err();
        assert!(matches!(e, CommandError::NotOnPath(_)), "{e}");
        assert!(e.to_string().contains("not found on PATH"), "{e}");
        let mut rel = ExternalSpec::new(vec!["./missing.py".into()]);
        rel.cwd = Some(PathBuf::from("/nonexistent-dir"));
        let e = rel.resolve_program().unwrap_err().to_string();
        assert!(e.contains("/nonexistent-dir/./missing.py"), "{e}");
    }
}
