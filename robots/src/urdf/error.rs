//! Typed errors for loading a robot description.
//!
//! Every variant names the source (a file path, or `<string>` / `<embedded rusty.urdf>`), the
//! link or joint concerned, and what was expected, so `locbench robot inspect` can print it as is.

use thiserror::Error;

/// Why a URDF could not be turned into a [`crate::RobotModel`].
#[derive(Debug, Error)]
pub enum UrdfError {
    /// The file could not be read.
    #[error("{source_name}: cannot read the URDF file: {io}")]
    Io {
        /// The path that was opened.
        source_name: String,
        /// The operating-system error.
        io: std::io::Error,
    },
    /// Xacro text where the loader reads it (a name, an origin, a dimension, a joint type), or
    /// a xacro element anywhere: the file was not expanded.
    #[error(
        "{source_name}: line {line}: unexpanded xacro ({snippet:?} in {place}); this is a xacro \
         file, not a plain URDF: expand it with xacro first (`xacro {source_name} > robot.urdf`)"
    )]
    UnexpandedXacro {
        /// Where the text came from.
        source_name: String,
        /// 1-based line of the first xacro construct.
        line: usize,
        /// The offending text, e.g. `${namespace}base_link`.
        snippet: String,
        /// The element (and attribute) it stands in, e.g. `robot/link@name`.
        place: String,
    },
    /// The text is not well-formed XML.
    #[error("{source_name}: line {line}: not well-formed XML: {message}")]
    Xml {
        /// Where the text came from.
        source_name: String,
        /// 1-based line where the XML reader stopped.
        line: usize,
        /// The XML reader's message.
        message: String,
    },
    /// A value the loader uses is malformed.
    #[error("{source_name}: line {line}: <{element}> {attribute}={found:?}: expected {expected}")]
    BadValue {
        /// Where the text came from.
        source_name: String,
        /// 1-based line of the element.
        line: usize,
        /// Path of the element, e.g. `robot/joint/origin`.
        element: String,
        /// The attribute.
        attribute: String,
        /// What a valid value looks like.
        expected: &'static str,
        /// The value in the file.
        found: String,
    },
    /// The URDF elements do not form a URDF that urdf-rs can read.
    #[error("{source_name}: not a parseable URDF: {message}")]
    Parse {
        /// Where the text came from.
        source_name: String,
        /// The parser's message.
        message: String,
    },
    /// A caller override is out of range or names nothing in the file.
    #[error("{source_name}: option {field} = {found}: expected {expected}")]
    BadOption {
        /// Where the text came from.
        source_name: String,
        /// The option (`wheel_radius`, `footprint`, ...).
        field: &'static str,
        /// What a valid value looks like.
        expected: String,
        /// The value given.
        found: String,
    },
    /// The `<robot>` element has no `<link>`.
    #[error("{source_name}: the robot has no <link> elements; expected at least a base link")]
    NoLinks {
        /// Where the text came from.
        source_name: String,
    },
    /// Links and joints do not form a single tree.
    #[error("{source_name}: the links do not form a tree: {detail}")]
    NotATree {
        /// Where the text came from.
        source_name: String,
        /// What is wrong (unknown link, two parents, several roots).
        detail: String,
    },
    /// A link the options name does not exist.
    #[error("{source_name}: no link named {name:?} (wanted as the {role}); links are: {known}")]
    UnknownLink {
        /// Where the text came from.
        source_name: String,
        /// The requested link name.
        name: String,
        /// What the link was wanted for ("base link", "laser link").
        role: &'static str,
        /// Comma-separated list of the file's links.
        known: String,
    },
    /// No pair of wheel joints was found.
    #[error(
        "{source_name}: no drive joints: expected two continuous or revolute joints whose axis \
         is the wheel axle (the base's y axis), one on each side; found {found}"
    )]
    NoDriveJoints {
        /// Where the text came from.
        source_name: String,
        /// The candidates that were found (maybe fewer than two, maybe on one side).
        found: String,
    },
    /// More than one pair of wheel-axle joints; the caller must name them.
    #[error(
        "{source_name}: ambiguous drive joints: {candidates} all turn about the wheel axle, and \
         they are neither one wheel per side (differential) nor two per side (skid steer); name \
         the two drive joints: `drive_joints: [LEFT, RIGHT]` under `robot:` in a scenario, \
         `--drive-joints LEFT,RIGHT` on the command line"
    )]
    AmbiguousDriveJoints {
        /// Where the text came from.
        source_name: String,
        /// The candidate joints with their positions in the base frame.
        candidates: String,
    },
    /// A named drive joint is missing or cannot drive.
    #[error(
        "{source_name}: drive joint {joint:?}: {problem}; candidates (rotary joints about the \
         wheel axle): {candidates}"
    )]
    BadDriveJoint {
        /// Where the text came from.
        source_name: String,
        /// The joint name.
        joint: String,
        /// What is wrong with it.
        problem: String,
        /// The joints that could drive, with their positions, or `none`.
        candidates: String,
    },
    /// A wheel link has no cylinder or sphere to take the radius from.
    #[error(
        "{source_name}: wheel link {link:?} has no cylinder or sphere geometry (collision or \
         visual) and {why}, so its radius is unknown; give it: `wheel_radius_m: R` under \
         `robot:` in a scenario, `--wheel-radius R` on the command line"
    )]
    NoWheelRadius {
        /// Where the text came from.
        source_name: String,
        /// The wheel link.
        link: String,
        /// Why the fallback (the axle's height above the ground) did not apply either.
        why: String,
    },
    /// No link could be identified as the laser.
    #[error(
        "{source_name}: no laser link: none of the links is named like a laser ({tried}); \
         name it: `laser_link: NAME` under `robot:` in a scenario, `--laser-link NAME` on the \
         command line"
    )]
    NoLaserLink {
        /// Where the text came from.
        source_name: String,
        /// The names that were looked for.
        tried: String,
    },
    /// Several links look like a laser.
    #[error(
        "{source_name}: ambiguous laser link: {candidates}; choose one: `laser_link: NAME` under \
         `robot:` in a scenario, `--laser-link NAME` on the command line"
    )]
    AmbiguousLaserLink {
        /// Where the text came from.
        source_name: String,
        /// The candidates with their poses in the base frame (x, y, z, yaw).
        candidates: String,
        /// The candidates' link names, in the order listed.
        links: Vec<String>,
    },
    /// A link that must be rigidly attached to the base hangs on a moving joint.
    #[error(
        "{source_name}: link {link:?} is attached to the base through the moving joint \
         {joint:?}; expected a chain of fixed joints (prismatic or revolute ones are taken at \
         their zero position)"
    )]
    NotRigid {
        /// Where the text came from.
        source_name: String,
        /// The link (laser, or a wheel joint's parent).
        link: String,
        /// The first non-fixed joint on the chain.
        joint: String,
    },
    /// The base link gives no usable 2-D footprint.
    #[error("{source_name}: base link {link:?}: {problem}")]
    BadFootprint {
        /// Where the text came from.
        source_name: String,
        /// The base link.
        link: String,
        /// What is wrong.
        problem: String,
    },
    /// The robot's total mass or yaw inertia is not positive.
    #[error(
        "{source_name}: total mass {mass} kg, yaw inertia {yaw_inertia} kg m^2: expected both \
         positive (give the base link an <inertial>)"
    )]
    NoMass {
        /// Where the text came from.
        source_name: String,
        /// Sum of the links' masses, kg.
        mass: f64,
        /// Yaw inertia about the centre of mass, kg m^2.
        yaw_inertia: f64,
    },
}

impl UrdfError {
    /// The variant as a snake_case word (`ambiguous_laser_link`), for machine-readable output.
    pub fn kind(&self) -> &'static str {
        match self {
            UrdfError::Io { .. } => "io",
            UrdfError::UnexpandedXacro { .. } => "unexpanded_xacro",
            UrdfError::Xml { .. } => "xml",
            UrdfError::BadValue { .. } => "bad_value",
            UrdfError::Parse { .. } => "parse",
            UrdfError::BadOption { .. } => "bad_option",
            UrdfError::NoLinks { .. } => "no_links",
            UrdfError::NotATree { .. } => "not_a_tree",
            UrdfError::UnknownLink { .. } => "unknown_link",
            UrdfError::NoDriveJoints { .. } => "no_drive_joints",
            UrdfError::AmbiguousDriveJoints { .. } => "ambiguous_drive_joints",
            UrdfError::BadDriveJoint { .. } => "bad_drive_joint",
            UrdfError::NoWheelRadius { .. } => "no_wheel_radius",
            UrdfError::NoLaserLink { .. } => "no_laser_link",
            UrdfError::AmbiguousLaserLink { .. } => "ambiguous_laser_link",
            UrdfError::NotRigid { .. } => "not_rigid",
            UrdfError::BadFootprint { .. } => "bad_footprint",
            UrdfError::NoMass { .. } => "no_mass",
        }
    }
}
