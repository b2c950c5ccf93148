//! Detecting unexpanded xacro before the XML parser sees it.
//!
//! A xacro file is either rejected by the parser with an opaque message (`${base_length}` where
//! a number belongs) or, worse, parses "fine" with every name literally `${namespace}base_link`.
//! Both must be refused with a message that says "xacro", so the raw text is scanned first.
//! Comments are skipped: a flattened URDF may keep `<!-- <xacro:include ...> -->` and the
//! `xmlns:xacro` declaration, which are harmless.

use super::error::UrdfError;

/// The constructs that only exist before xacro has run.
const MARKERS: [&str; 3] = ["${", "$(", "<xacro:"];

/// Returns an error naming the first xacro construct outside comments, if any.
pub fn reject_unexpanded_xacro(text: &str, source_name: &str) -> Result<(), UrdfError> {
    let mut rest = text;
    let mut offset = 0;
    loop {
        let comment = rest.find("<!--");
        let marker = MARKERS
            .iter()
            .filter_map(|m| rest.find(m))
            .min()
            .filter(|&m| comment.is_none_or(|c| m < c));
        if let Some(at) = marker {
            let start = offset + at;
            let line = text[..start].matches('\n').count() + 1;
            let snippet: String = text[start..]
                .chars()
                .take_while(|c| !matches!(c, '"' | '\n' | '>' | ' '))
                .take(60)
                .collect();
            return Err(UrdfError::UnexpandedXacro {
                source_name: source_name.to_string(),
                line,
                snippet,
            });
        }
        let Some(c) = comment else { return Ok(()) };
        // Skip to the end of the comment; an unterminated comment hides nothing from the parser
        // either, so stop there.
        // The terminator is searched after the 4-byte opener: `<!-->` does not close itself
        // (the MP-400 file comments out xacro blocks that way).
        let Some(end) = rest[c + 4..].find("-->") else {
            return Ok(());
        };
        let skip = c + 4 + end + 3;
        offset += skip;
        rest = &rest[skip..];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_and_namespace_declaration_pass() {
        let text = "<robot xmlns:xacro=\"http://ros.org/wiki/xacro\">\n\
                    <!-- <xacro:include filename=\"$(find x)/a.urdf\"/> ${x} -->\n<link name=\"a\"/>";
        assert!(reject_unexpanded_xacro(text, "t").is_ok());
    }

    #[test]
    fn comment_opened_with_arrow_hides_its_body() {
        let text = "<robot>\n<!--><xacro:imu name=\"imu\"/><-->\n<link name=\"a\"/></robot>";
        assert!(reject_unexpanded_xacro(text, "t").is_ok());
    }

    #[test]
    fn substitution_is_found_with_its_line() {
        let text = "<robot>\n<!-- ok -->\n<link name=\"${namespace}base_link\"/>";
        match reject_unexpanded_xacro(text, "t.urdf") {
            Err(UrdfError::UnexpandedXacro { line, snippet, .. }) => {
                assert_eq!(line, 3);
                assert_eq!(snippet, "${namespace}base_link");
            }
            other => panic!("expected UnexpandedXacro, got {other:?}"),
        }
    }

    #[test]
    fn macro_element_is_found() {
        let text = "<robot>\n  <xacro:property name=\"r\" value=\"1\"/>\n</robot>";
        let err = reject_unexpanded_xacro(text, "t").unwrap_err();
        assert!(
            err.to_string().contains("expand it with xacro first"),
            "{err}"
        );
    }
}
