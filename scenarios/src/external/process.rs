//! A localizer process: its stdin fed by a writer thread and its stdout and stderr drained by
//! reader threads, so that a process that stops reading or answering can only ever make the
//! harness wait for the time limit, never forever.

use std::collections::VecDeque;
use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use super::error::ExternalError;
use super::spec::ExternalSpec;

/// How many of the process's last stderr lines are kept for the failure report.
pub const STDERR_TAIL_LINES: usize = 20;
/// Longest kept stderr line, characters.
const STDERR_LINE_MAX: usize = 400;
/// Longest accepted stdout line, bytes (10 000 particles with full precision need ~1 MB).
const STDOUT_LINE_MAX: u64 = 64 << 20;

/// One running localizer process.
pub struct LocalizerProcess {
    child: Child,
    to_stdin: Option<Sender<Vec<u8>>>,
    from_stdout: Receiver<Result<String, String>>,
    stderr_tail: Arc<Mutex<VecDeque<String>>>,
    command_line: String,
}

impl LocalizerProcess {
    /// Starts `spec`'s command (no shell) with piped stdin, stdout and stderr.
    pub fn spawn(spec: &ExternalSpec) -> Result<Self, ExternalError> {
        let command_line = spec.command_line();
        let (program, args) = spec
            .command
            .split_first()
            .ok_or_else(|| ExternalError::Start {
                command: command_line.clone(),
                why: "an empty command".into(),
            })?;
        let mut cmd = Command::new(program);
        cmd.args(args)
            .envs(&spec.env)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        if let Some(dir) = &spec.cwd {
            cmd.current_dir(dir);
        }
        let mut child = cmd.spawn().map_err(|e| ExternalError::Start {
            command: command_line.clone(),
            why: e.to_string(),
        })?;
        let (Some(stdin), Some(stdout), Some(stderr)) =
            (child.stdin.take(), child.stdout.take(), child.stderr.take())
        else {
            let _ = child.kill();
            return Err(ExternalError::Start {
                command: command_line,
                why: "no pipes to the process".into(),
            });
        };
        let (to_stdin, stdin_rx) = mpsc::channel::<Vec<u8>>();
        std::thread::spawn(move || {
            let mut w = std::io::BufWriter::new(stdin);
            for line in stdin_rx {
                if w.write_all(&line).and_then(|_| w.flush()).is_err() {
                    break; // the process closed its stdin or exited: its answers will say so
                }
            }
        });
        let (stdout_tx, from_stdout) = mpsc::channel();
        std::thread::spawn(move || read_lines(stdout, stdout_tx));
        let stderr_tail = Arc::new(Mutex::new(VecDeque::new()));
        let tail = stderr_tail.clone();
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines() {
                let Ok(line) = line else { break };
                let line: String = line.chars().take(STDERR_LINE_MAX).collect();
                if let Ok(mut t) = tail.lock() {
                    if t.len() == STDERR_TAIL_LINES {
                        t.pop_front();
                    }
                    t.push_back(line);
                }
            }
        });
        Ok(Self {
            child,
            to_stdin: Some(to_stdin),
            from_stdout,
            stderr_tail,
            command_line,
        })
    }

    /// The command line, for messages.
    pub fn command_line(&self) -> &str {
        &self.command_line
    }

    /// Queues one line for the process's stdin (never blocks).
    pub fn send_line(&self, mut line: Vec<u8>) {
        line.push(b'\n');
        if let Some(tx) = &self.to_stdin {
            let _ = tx.send(line);
        }
    }

    /// The next line of the process's stdout, waiting at most `timeout`.
    pub fn recv_line(&mut self, timeout: Duration) -> Result<String, ExternalError> {
        match self.from_stdout.recv_timeout(timeout) {
            Ok(Ok(line)) => Ok(line),
            Ok(Err(why)) => Err(ExternalError::Malformed { line: None, why }),
            Err(RecvTimeoutError::Timeout) => Err(ExternalError::Timeout {
                seconds: timeout.as_secs_f64(),
            }),
            Err(RecvTimeoutError::Disconnected) => Err(ExternalError::Exited {
                status: self.exit_status(Duration::from_millis(500)),
            }),
        }
    }

    /// The exit status once the process has exited (waiting at most `grace`), as text.
    fn exit_status(&mut self, grace: Duration) -> String {
        let deadline = std::time::Instant::now() + grace;
        loop {
            match self.child.try_wait() {
                Ok(Some(s)) => return s.to_string(),
                Ok(None) if std::time::Instant::now() < deadline => {
                    std::thread::sleep(Duration::from_millis(10))
                }
                Ok(None) => return "closed its stdout but is still running".into(),
                Err(e) => return format!("unknown ({e})"),
            }
        }
    }

    /// The last lines the process wrote to stderr (at most [`STDERR_TAIL_LINES`]).
    pub fn stderr_tail(&self) -> Vec<String> {
        // The reader thread may still be draining a process that just died: give it a moment.
        std::thread::sleep(Duration::from_millis(20));
        self.stderr_tail
            .lock()
            .map(|t| t.iter().cloned().collect())
            .unwrap_or_default()
    }

    /// CPU time the process has used so far (all its threads), nanoseconds, from the
    /// scheduler's own accounting (`/proc/PID/task/*/schedstat`); `None` where there is no
    /// `/proc`.
    pub fn cpu_ns(&self) -> Option<u64> {
        let dir = std::fs::read_dir(format!("/proc/{}/task", self.child.id())).ok()?;
        let mut total = 0u64;
        for t in dir.flatten() {
            let s = std::fs::read_to_string(t.path().join("schedstat")).ok()?;
            total += s.split_whitespace().next()?.parse::<u64>().ok()?;
        }
        Some(total)
    }

    /// The process's peak resident memory (`VmHWM`), bytes, where `/proc` has it.
    pub fn peak_rss_bytes(&self) -> Option<u64> {
        let s = std::fs::read_to_string(format!("/proc/{}/status", self.child.id())).ok()?;
        let kb = s.lines().find_map(|l| l.strip_prefix("VmHWM:"))?;
        Some(
            kb.trim()
                .trim_end_matches("kB")
                .trim()
                .parse::<u64>()
                .ok()?
                * 1024,
        )
    }

    /// Closes stdin, gives the process `grace` to exit, then kills it.
    pub fn shutdown(&mut self, grace: Duration) {
        self.to_stdin = None;
        let deadline = std::time::Instant::now() + grace;
        while std::time::Instant::now() < deadline {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(5));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for LocalizerProcess {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
    }
}

/// Forwards stdout lines (without their newline) until EOF; a line that is too long or not
/// UTF-8 is reported once and ends the stream.
fn read_lines(stdout: std::process::ChildStdout, tx: Sender<Result<String, String>>) {
    let mut r = BufReader::new(stdout);
    loop {
        let mut buf = Vec::new();
        match (&mut r).take(STDOUT_LINE_MAX).read_until(b'\n', &mut buf) {
            Ok(0) => return,
            Ok(n) => {
                if buf.last() != Some(&b'\n') && n as u64 == STDOUT_LINE_MAX {
                    let _ = tx.send(Err(format!(
                        "a line longer than {STDOUT_LINE_MAX} bytes on stdout"
                    )));
                    return;
                }
                if buf.last() == Some(&b'\n') {
                    buf.pop();
                }
                let line = match String::from_utf8(buf) {
                    Ok(s) => Ok(s),
                    Err(_) => Err("a stdout line that is not UTF-8".to_string()),
                };
                let stop = line.is_err();
                if tx.send(line).is_err() || stop {
                    return;
                }
            }
            Err(e) => {
                let _ = tx.send(Err(format!("reading stdout: {e}")));
                return;
            }
        }
    }
}
