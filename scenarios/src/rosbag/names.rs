//! Localizer labels as ROS 2 topic names: `/locbench/<name>/pose` and `.../particles`. A sweep
//! label such as `amcl[max_particles=512]` holds characters a topic may not, so every character
//! outside `[A-Za-z0-9_]` becomes `_` (a token may not start with a digit either: such a name
//! gets a leading `_`). Two labels that map to the same topic are refused.

use std::path::Path;

use super::error::RosbagError;
use super::track::Track;

/// The topic token for a localizer label.
pub fn topic_token(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    s
}

/// `(pose topic, particles topic)` per track, in track order.
pub fn localizer_topics(
    dir: &Path,
    tracks: &[Track],
) -> Result<Vec<(String, String)>, RosbagError> {
    let mut out: Vec<(String, String)> = Vec::new();
    for (i, tr) in tracks.iter().enumerate() {
        if tr.name.is_empty() {
            return Err(RosbagError::TrackName {
                path: dir.to_path_buf(),
                name: tr.name.clone(),
                why: "an empty name has no topic".into(),
            });
        }
        let tok = topic_token(&tr.name);
        if let Some(j) = tracks[..i].iter().position(|o| topic_token(&o.name) == tok) {
            return Err(RosbagError::TrackName {
                path: dir.to_path_buf(),
                name: tr.name.clone(),
                why: format!("maps to /locbench/{tok} like {:?}", tracks[j].name),
            });
        }
        out.push((
            format!("/locbench/{tok}/pose"),
            format!("/locbench/{tok}/particles"),
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweep_labels_become_valid_tokens() {
        assert_eq!(
            topic_token("amcl[max_particles=512]"),
            "amcl_max_particles_512_"
        );
        assert_eq!(topic_token("2d"), "_2d");
        let t = |n: &str| Track {
            name: n.into(),
            steps: vec![],
        };
        let e = localizer_topics(Path::new("b"), &[t("a-b"), t("a.b")]).unwrap_err();
        assert!(e.to_string().contains("\"a.b\""), "{e}");
        let ok = localizer_topics(Path::new("b"), &[t("mcl")]).unwrap();
        assert_eq!(ok[0].0, "/locbench/mcl/pose");
    }
}
