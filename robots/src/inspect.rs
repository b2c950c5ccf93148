//! `locbench robot inspect FILE.urdf [--json]`: what was derived from a robot description.

use std::fmt;

use serde::Serialize;

use crate::urdf::{FootprintShape, FootprintSource, RobotModel};

/// The derived numbers of a [`RobotModel`], printable as text (Display) or JSON (Serialize).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InspectReport {
    /// `<robot name>`.
    pub name: String,
    /// The file (or embedded source) read.
    pub source: String,
    /// The chassis link / base frame.
    pub base_link: String,
    /// Distance between the wheel centres, m.
    pub wheel_separation: f64,
    /// Wheel radius, m.
    pub wheel_radius: f64,
    /// `[left, right]` drive joint names.
    pub drive_joints: [String; 2],
    /// Footprint primitives in the base frame.
    pub footprint: Vec<FootprintShape>,
    /// Which rule gave the footprint.
    pub footprint_source: FootprintSource,
    /// Total mass, kg.
    pub mass: f64,
    /// Yaw inertia about the centre of mass, kg m^2.
    pub yaw_inertia: f64,
    /// Centre of mass (x, y) in the base frame, m.
    pub center_of_mass: [f64; 2],
    /// The laser link name.
    pub laser_link: String,
    /// Laser mount `[x, y, z, roll, pitch, yaw]` in the base frame (m, rad).
    pub laser_mount: [f64; 6],
    /// Whether the laser is upside down (scan runs clockwise).
    pub laser_inverted: bool,
}

/// Builds the report for `model`.
pub fn report(model: &RobotModel) -> InspectReport {
    let l = &model.laser_mount;
    InspectReport {
        name: model.name.clone(),
        source: model.source.clone(),
        base_link: model.base_link.clone(),
        wheel_separation: model.wheel_separation,
        wheel_radius: model.wheel_radius,
        drive_joints: [
            model.left_wheel.joint.clone(),
            model.right_wheel.joint.clone(),
        ],
        footprint: model.footprint.shapes.clone(),
        footprint_source: model.footprint.source,
        mass: model.mass,
        yaw_inertia: model.yaw_inertia,
        center_of_mass: model.center_of_mass,
        laser_link: l.link.clone(),
        laser_mount: [l.x, l.y, l.z, l.roll, l.pitch, l.yaw],
        laser_inverted: l.inverted(),
    }
}

impl fmt::Display for InspectReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "robot            {} ({})", self.name, self.source)?;
        writeln!(f, "base link        {}", self.base_link)?;
        writeln!(
            f,
            "drive joints     left {}, right {}",
            self.drive_joints[0], self.drive_joints[1]
        )?;
        writeln!(f, "wheel separation {:.4} m", self.wheel_separation)?;
        writeln!(f, "wheel radius     {:.4} m", self.wheel_radius)?;
        let source = match self.footprint_source {
            FootprintSource::BaseCollision => "base link collision",
            FootprintSource::BaseVisual => "base link visual (no collision primitive)",
            FootprintSource::EnclosingLinks => {
                "rectangle enclosing the other links (base link has no primitive geometry)"
            }
            FootprintSource::Options => "given in the options",
        };
        writeln!(f, "footprint        from {source}")?;
        for shape in &self.footprint {
            match *shape {
                FootprintShape::Circle { x, y, radius } => {
                    writeln!(f, "  circle         r {radius:.4} m at ({x:.4}, {y:.4})")?
                }
                FootprintShape::Rectangle {
                    x,
                    y,
                    yaw,
                    length,
                    width,
                } => writeln!(
                    f,
                    "  rectangle      {length:.4} x {width:.4} m at ({x:.4}, {y:.4}) yaw {yaw:.4}"
                )?,
            }
        }
        writeln!(f, "mass             {:.4} kg", self.mass)?;
        writeln!(
            f,
            "centre of mass   ({:.4}, {:.4}) m",
            self.center_of_mass[0], self.center_of_mass[1]
        )?;
        writeln!(f, "yaw inertia      {:.6} kg m^2", self.yaw_inertia)?;
        let [x, y, z, roll, pitch, yaw] = self.laser_mount;
        writeln!(f, "laser link       {}", self.laser_link)?;
        writeln!(
            f,
            "laser mount      x {x:.4} y {y:.4} z {z:.4} roll {roll:.4} pitch {pitch:.4} yaw {yaw:.4}"
        )?;
        write!(
            f,
            "laser scan       {}",
            if self.laser_inverted {
                "inverted (mounted upside down: angles run clockwise)"
            } else {
                "upright (angles run counter-clockwise)"
            }
        )
    }
}
