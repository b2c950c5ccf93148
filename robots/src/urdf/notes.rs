//! Warnings collected while reading a URDF: each kind once, with its first line and how often
//! it occurred, so a file with fifty Gazebo `<pose>` elements gives one line, not fifty.

/// The warnings of one file, in the order their kinds were first met.
#[derive(Debug, Default)]
pub struct Notes {
    entries: Vec<Entry>,
}

#[derive(Debug)]
struct Entry {
    key: String,
    message: String,
    line: usize,
    count: usize,
}

impl Notes {
    /// Records one occurrence of the warning kind `key` at `line`; `message` is kept from the
    /// first occurrence.
    pub fn warn(&mut self, key: String, line: usize, message: impl FnOnce() -> String) {
        match self.entries.iter_mut().find(|e| e.key == key) {
            Some(e) => e.count += 1,
            None => self.entries.push(Entry {
                key,
                message: message(),
                line,
                count: 1,
            }),
        }
    }

    /// One line per kind: `line N: message`, with `(N times)` when it occurred more than once.
    pub fn finish(self) -> Vec<String> {
        self.entries
            .into_iter()
            .map(|e| match e.count {
                1 => format!("line {}: {}", e.line, e.message),
                n => format!("line {}: {} ({n} times)", e.line, e.message),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_kind_is_reported_once_with_its_count() {
        let mut n = Notes::default();
        n.warn("pose".into(), 3, || "ignored <pose>".into());
        n.warn("pose".into(), 9, || "not used".into());
        n.warn("text".into(), 5, || "ignored text".into());
        assert_eq!(
            n.finish(),
            ["line 3: ignored <pose> (2 times)", "line 5: ignored text"]
        );
    }
}
