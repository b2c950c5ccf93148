//! Which URDF elements and attributes exist, and which of them this loader uses.
//!
//! ROS's own parser (urdfdom, on TinyXML) reads the elements of the URDF specification and
//! ignores everything else: Gazebo's `<pose>` inside a `<link>`, `<surface>` inside a
//! `<collision>`, stray text inside a `<geometry>`, whole `<gazebo>` and `<transmission>`
//! blocks. Real robots' files carry all of these, so the reader ([`super::reader`]) keeps what
//! this table names and drops the rest, warning about what is not a known extension. The second
//! table, the attributes the 2-D loader actually derives numbers or structure from, decides
//! whether leftover xacro text is fatal ([`super::xacro`]).

/// How the reader treats a child element of a kept element.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChildRole {
    /// A URDF element: kept and passed on to the URDF parser.
    Keep,
    /// A known extension urdfdom skips (`<gazebo>`, `<transmission>`, `<ros2_control>`):
    /// dropped without a warning, its content only scanned for leftover xacro.
    Extension,
    /// Not URDF at all: dropped with a warning, as urdfdom drops it silently.
    Foreign,
}

/// The role of element `child` inside the kept element `parent` (`""` for the document).
pub fn child_role(parent: &str, child: &str) -> ChildRole {
    let keep: &[&str] = match parent {
        "" => &["robot"],
        "robot" => &["link", "joint", "material"],
        "link" => &["inertial", "visual", "collision"],
        "inertial" => &["origin", "mass", "inertia"],
        "visual" => &["origin", "geometry", "material"],
        "collision" => &["origin", "geometry"],
        "geometry" => &["box", "cylinder", "sphere", "mesh", "capsule"],
        "material" => &["color", "texture"],
        "joint" => &[
            "origin",
            "parent",
            "child",
            "axis",
            "limit",
            "dynamics",
            "mimic",
            "safety_controller",
            "calibration",
        ],
        _ => &[],
    };
    if keep.contains(&child) {
        ChildRole::Keep
    } else if parent == "robot" && EXTENSIONS.contains(&child) {
        ChildRole::Extension
    } else {
        ChildRole::Foreign
    }
}

/// Top-level elements other tools define and urdfdom skips by design.
const EXTENSIONS: [&str; 3] = ["gazebo", "transmission", "ros2_control"];

/// What a used attribute's value must be, checked with the file's line before the URDF parser
/// sees it (so a malformed value is refused by its line, never read as a default).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueKind {
    /// Free text (a name).
    Name,
    /// Three finite numbers separated by whitespace.
    Vector3,
    /// Three finite numbers, each > 0 (a box's size).
    PositiveVector3,
    /// One finite number > 0 (a radius, a length).
    Positive,
    /// One finite number >= 0 (a mass).
    NonNegative,
    /// One finite number (an inertia entry).
    Finite,
    /// One of URDF's joint types.
    JointType,
}

/// The joint types of the URDF specification.
pub const JOINT_TYPES: [&str; 6] = [
    "fixed",
    "continuous",
    "revolute",
    "prismatic",
    "floating",
    "planar",
];

/// The kind of value attribute `attribute` of element `element` holds, when this loader uses
/// it (names, structure, poses, dimensions, mass); `None` for everything the 2-D loader never
/// reads (mesh file names, materials, limits, dynamics).
pub fn used_attribute(element: &str, attribute: &str) -> Option<ValueKind> {
    use ValueKind::*;
    Some(match (element, attribute) {
        ("robot" | "link" | "joint", "name") => Name,
        ("parent" | "child", "link") => Name,
        ("joint", "type") => JointType,
        ("origin", "xyz" | "rpy") => Vector3,
        ("axis", "xyz") => Vector3,
        ("box", "size") => PositiveVector3,
        ("cylinder" | "capsule", "radius" | "length") => Positive,
        ("sphere", "radius") => Positive,
        ("mass", "value") => NonNegative,
        ("inertia", "ixx" | "ixy" | "ixz" | "iyy" | "iyz" | "izz") => Finite,
        _ => return None,
    })
}

/// Checks `value` against `kind`; `Err` says what was expected.
pub fn check_value(kind: ValueKind, value: &str) -> Result<(), &'static str> {
    let numbers = || -> Option<Vec<f64>> {
        value
            .split_whitespace()
            .map(|v| v.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect()
    };
    let ok = match kind {
        ValueKind::Name => !value.trim().is_empty(),
        ValueKind::Vector3 => numbers().is_some_and(|n| n.len() == 3),
        ValueKind::PositiveVector3 => {
            numbers().is_some_and(|n| n.len() == 3 && n.iter().all(|&x| x > 0.0))
        }
        ValueKind::Positive => numbers().is_some_and(|n| n.len() == 1 && n[0] > 0.0),
        ValueKind::NonNegative => numbers().is_some_and(|n| n.len() == 1 && n[0] >= 0.0),
        ValueKind::Finite => numbers().is_some_and(|n| n.len() == 1),
        ValueKind::JointType => JOINT_TYPES.contains(&value.trim()),
    };
    if ok {
        return Ok(());
    }
    Err(match kind {
        ValueKind::Name => "a non-empty name",
        ValueKind::Vector3 => "three finite numbers",
        ValueKind::PositiveVector3 => "three finite numbers > 0",
        ValueKind::Positive => "a finite number > 0",
        ValueKind::NonNegative => "a finite number >= 0",
        ValueKind::Finite => "a finite number",
        ValueKind::JointType => {
            "a URDF joint type (fixed, continuous, revolute, prismatic, floating, planar)"
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_read_as_urdfdom_splits_them() {
        // Leading blanks are whitespace to a split, as in ROSbot 2's `rpy=" 0 0 0"`.
        assert!(check_value(ValueKind::Vector3, " 0 0 0").is_ok());
        assert!(check_value(ValueKind::Vector3, "0 0").is_err());
        assert!(check_value(ValueKind::Vector3, "0 nan 0").is_err());
        assert!(check_value(ValueKind::Positive, "0").is_err());
        assert!(check_value(ValueKind::JointType, "hinge").is_err());
    }

    #[test]
    fn gazebo_content_is_an_extension_and_pose_is_foreign() {
        assert_eq!(child_role("robot", "gazebo"), ChildRole::Extension);
        assert_eq!(child_role("link", "pose"), ChildRole::Foreign);
        assert_eq!(child_role("collision", "surface"), ChildRole::Foreign);
        assert_eq!(child_role("geometry", "cylinder"), ChildRole::Keep);
        assert_eq!(used_attribute("mesh", "filename"), None);
    }
}
