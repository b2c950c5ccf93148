//! Recognising text that only exists before xacro has run.
//!
//! A xacro file is either rejected by the XML parser with an opaque message or, worse, parses
//! "fine" with every name literally `${namespace}base_link`. A correctly flattened file, on the
//! other hand, may still carry `${...}` or `$(find ...)` where nothing reads it: in comments
//! (the XML reader skips those), in a Gazebo plugin's `<parameters>`, in a mesh URI. So the
//! reader ([`super::reader`]) asks two questions of every element and value: is it xacro
//! ([`is_xacro_element`], [`leftover`]), and does the 2-D loader use it
//! ([`super::schema::used_attribute`])? Only xacro where it is used, or a xacro element
//! anywhere (an unexpanded macro may stand for whole links), refuses the file; the rest is a
//! warning on the model.

/// The substitutions that only exist before xacro has run.
const MARKERS: [&str; 2] = ["${", "$("];

/// The first xacro substitution in `value`, as a short snippet (up to the next blank or quote,
/// at most 60 characters), or `None`.
pub fn leftover(value: &str) -> Option<String> {
    let at = MARKERS.iter().filter_map(|m| value.find(m)).min()?;
    Some(
        value[at..]
            .chars()
            .take_while(|c| !matches!(c, '"' | '\n' | '<' | ' '))
            .take(60)
            .collect(),
    )
}

/// True for a xacro element (`<xacro:property>`, `<xacro:include>`, a macro call).
pub fn is_xacro_element(name: &str) -> bool {
    name.starts_with("xacro:")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substitutions_are_found_with_their_snippet() {
        assert_eq!(
            leftover("${namespace}base_link").as_deref(),
            Some("${namespace}base_link")
        );
        assert_eq!(
            leftover("$(find irobot_create_control)/config/control.yaml").as_deref(),
            Some("$(find")
        );
        assert_eq!(leftover("0.035750000000000004"), None);
        // A lone dollar is not xacro.
        assert_eq!(leftover("costs $5"), None);
    }

    #[test]
    fn xacro_elements_are_recognised_by_their_prefix() {
        assert!(is_xacro_element("xacro:property"));
        assert!(!is_xacro_element("link"));
    }
}
