//! [`RobotModel`]: everything the simulation needs, derived from one URDF.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::error::UrdfError;
use super::footprint::{Footprint, FootprintSource, derive_footprint};
use super::inertia::planar_mass;
use super::laser::{LaserMount, derive_laser};
use super::options::UrdfOptions;
use super::provenance::{Derived, DriveKind, Provenance};
use super::reader::read_urdf_xml;
use super::tree::LinkTree;
use super::wheel_set::derive_wheel_set;
use super::wheels::{Side, WheelSpec, caster_points};

/// The embedded default robot, Rusty (`robots/urdf/rusty.urdf`).
pub const RUSTY_URDF: &str = include_str!("../../urdf/rusty.urdf");

/// A wheeled robot (differential drive or skid steer) as the simulation sees it, all in the base frame
/// (REP-103: x forward, y left, z up; metres, kilograms, radians).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotModel {
    /// The URDF's `<robot name>`.
    pub name: String,
    /// Where it was read from (a path, or `<embedded rusty.urdf>`).
    pub source: String,
    /// The chassis link whose frame is the base frame.
    pub base_link: String,
    /// The chassis outline the rapier body collides with.
    pub footprint: Footprint,
    /// Total mass of all links, kg.
    pub mass: f64,
    /// Centre of mass in the base frame (x, y), m.
    pub center_of_mass: [f64; 2],
    /// Yaw moment of inertia about the centre of mass, kg m^2.
    pub yaw_inertia: f64,
    /// Differential drive or skid steer.
    pub drive: DriveKind,
    /// Every driven wheel, left side first, each side front first (two for a differential
    /// drive, four for the usual skid steer).
    pub wheels: Vec<WheelSpec>,
    /// The left drive wheel (a skid steer's front left one).
    pub left_wheel: WheelSpec,
    /// The right drive wheel (a skid steer's front right one).
    pub right_wheel: WheelSpec,
    /// Distance between the two wheel centres (a skid steer: between its sides' mean lines,
    /// the geometric track), m.
    pub wheel_separation: f64,
    /// Mean of the drive wheels' radii, m.
    pub wheel_radius: f64,
    /// Ground points (x, y) of the casters (links named like `caster`), m.
    pub casters: Vec<[f64; 2]>,
    /// The LiDAR mount.
    pub laser_mount: LaserMount,
    /// Where each derived value came from.
    pub provenance: Provenance,
    /// What the loader ignored or assumed (content urdfdom ignores too, leftover xacro in
    /// places nothing reads, joints taken at zero), one line each.
    pub warnings: Vec<String>,
}

impl RobotModel {
    /// The default robot, Rusty, from the embedded `robots/urdf/rusty.urdf`.
    pub fn rusty() -> RobotModel {
        RobotModel::from_urdf_str(RUSTY_URDF, "<embedded rusty.urdf>", &UrdfOptions::default())
            .expect("the embedded rusty.urdf is valid (pinned by the urdf tests)")
    }

    /// Reads and derives a model from a URDF file.
    pub fn from_urdf_file(
        path: impl AsRef<Path>,
        options: &UrdfOptions,
    ) -> Result<RobotModel, UrdfError> {
        let path = path.as_ref();
        let source_name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|io| UrdfError::Io {
            source_name: source_name.clone(),
            io,
        })?;
        RobotModel::from_urdf_str(&text, &source_name, options)
    }

    /// Derives a model from URDF text; `source_name` labels errors.
    pub fn from_urdf_str(
        text: &str,
        source_name: &str,
        options: &UrdfOptions,
    ) -> Result<RobotModel, UrdfError> {
        options.validate(source_name)?;
        let xml = read_urdf_xml(text, source_name)?;
        let robot = urdf_rs::read_from_string(&xml.text).map_err(|e| UrdfError::Parse {
            source_name: source_name.to_string(),
            message: e.to_string(),
        })?;
        let mut warnings = xml.warnings;
        let tree = LinkTree::new(&robot, source_name)?;
        let base = match &options.base_link {
            Some(name) => tree.link(name).ok_or_else(|| UrdfError::UnknownLink {
                source_name: source_name.to_string(),
                name: name.clone(),
                role: "base link",
                known: tree.link_names(),
            })?,
            None => tree.link("base_link").unwrap_or_else(|| tree.root()),
        };
        let footprint = match &options.footprint {
            Some(shapes) => Footprint {
                shapes: shapes.clone(),
                source: FootprintSource::Options,
            },
            None => derive_footprint(&tree, base, source_name)?,
        };
        let planar = planar_mass(&tree, base);
        if !(planar.mass > 0.0 && planar.yaw_inertia > 0.0) {
            return Err(UrdfError::NoMass {
                source_name: source_name.to_string(),
                mass: planar.mass,
                yaw_inertia: planar.yaw_inertia,
            });
        }
        let set = derive_wheel_set(&tree, base, options, source_name)?;
        let laser = derive_laser(&tree, base, options.laser_link.as_deref(), source_name)?;
        warnings.extend(laser.warning);
        let side = |s: Side| {
            set.wheels
                .iter()
                .find(|w| w.side == s)
                .cloned()
                .expect("every drive has a wheel on each side")
        };
        Ok(RobotModel {
            name: robot.name.clone(),
            source: source_name.to_string(),
            base_link: robot.links[base].name.clone(),
            provenance: Provenance {
                drive_joints: set.joints_from,
                wheel_radius: set.radius_from,
                wheel_separation: set.separation_from,
                footprint: footprint.source.derived(),
                laser_mount: if options.laser_link.is_some() {
                    Derived::Option
                } else {
                    Derived::Urdf
                },
            },
            footprint,
            mass: planar.mass,
            center_of_mass: planar.center_of_mass,
            yaw_inertia: planar.yaw_inertia,
            casters: caster_points(&tree, base),
            drive: set.kind,
            left_wheel: side(Side::Left),
            right_wheel: side(Side::Right),
            wheels: set.wheels,
            wheel_separation: set.separation,
            wheel_radius: set.radius,
            laser_mount: laser.mount,
            warnings,
        })
    }

    /// Fraction of the robot's weight carried by the drive wheels together (0..=1).
    ///
    /// Lever rule along x between the wheel axle and the casters' mean x (statics of a beam on
    /// two supports); with no casters, or the centre of mass outside the supports, the wheels
    /// carry everything they can (clamped to [0.05, 1]).
    pub fn drive_load_fraction(&self) -> f64 {
        if self.casters.is_empty() {
            return 1.0;
        }
        let axle_x = (self.left_wheel.x + self.right_wheel.x) / 2.0;
        let caster_x = self.casters.iter().map(|c| c[0]).sum::<f64>() / self.casters.len() as f64;
        if (caster_x - axle_x).abs() < 1e-9 {
            return 1.0;
        }
        ((caster_x - self.center_of_mass[0]) / (caster_x - axle_x)).clamp(0.05, 1.0)
    }
}
