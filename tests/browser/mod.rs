//! Headless Chromium for the page tests: found, never downloaded. `.ci/run` installs Debian's
//! `chromium`; elsewhere the tests print why they skip. Every start uses a fresh profile,
//! no background networking, and host resolution and proxy pointed at nothing, so a page
//! that tried to load anything from the network would fail to.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The browser binary: `LOCBENCH_CHROMIUM`, else the first of Debian's names on `PATH`.
pub fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("LOCBENCH_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    for name in ["chromium", "chromium-headless-shell", "chromium-browser"] {
        for dir in std::env::split_paths(&path) {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// What one headless run printed.
pub struct Run {
    /// stdout (the DOM with `--dump-dom`).
    pub stdout: String,
    /// stderr (console messages with `--enable-logging=stderr`).
    pub stderr: String,
}

fn base_args(profile: &Path) -> Vec<String> {
    [
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-extensions",
        "--force-device-scale-factor=1",
        "--hide-scrollbars",
        // Networking off: nothing resolves and every proxy connection is refused.
        "--host-resolver-rules=MAP * ~NOTFOUND",
        "--proxy-server=127.0.0.1:9",
        "--virtual-time-budget=8000",
        "--window-size=1280,900",
        "--enable-logging=stderr",
        "--v=0",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([format!("--user-data-dir={}", profile.display())])
    .collect()
}

/// Runs Chromium on `url` with `extra` arguments (`--dump-dom`, `--screenshot=...`).
pub fn run(browser: &Path, url: &str, extra: &[String]) -> Run {
    let profile = std::env::temp_dir().join(format!(
        "locbench-chromium-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos())
    ));
    std::fs::create_dir_all(&profile).expect("profile dir");
    let out = Command::new(browser)
        .args(base_args(&profile))
        .args(extra)
        .arg(url)
        .output()
        .expect("chromium starts");
    let _ = std::fs::remove_dir_all(&profile);
    Run {
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The page's `<pre id="locbench-state">` JSON from a dumped DOM.
pub fn state(dom: &str) -> serde_json::Value {
    let start = dom.find("id=\"locbench-state\"").unwrap_or_else(|| {
        panic!(
            "no state element in the DOM:\n{}",
            &dom[..dom.len().min(2000)]
        )
    });
    let open = start + dom[start..].find('>').expect("tag ends") + 1;
    let close = open + dom[open..].find("</pre>").expect("pre closes");
    let text = dom[open..close]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("state is not JSON ({e}): {text}"))
}

/// Console lines that report a page error.
pub fn console_errors(stderr: &str) -> Vec<String> {
    stderr
        .lines()
        .filter(|l| l.contains("CONSOLE") || l.contains("Uncaught"))
        .map(str::to_string)
        .collect()
}

/// A `file://` URL of `path` with `fragment`.
pub fn file_url(path: &Path, fragment: &str) -> String {
    let abs = std::fs::canonicalize(path).expect("page exists");
    format!("file://{}{fragment}", abs.display())
}

/// Decodes an RGB(A) PNG: (width, height, channels, pixels).
pub fn read_png(path: &Path) -> (u32, u32, usize, Vec<u8>) {
    let dec = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(path).expect("screenshot written"),
    ));
    let mut reader = dec.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png frame");
    let ch = info.color_type.samples();
    buf.truncate(info.buffer_size());
    (info.width, info.height, ch, buf)
}
