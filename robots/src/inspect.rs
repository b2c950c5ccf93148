//! `locbench robot inspect FILE.urdf [--json]`: what was derived from a robot description.

use std::fmt;

use serde::Serialize;

use crate::urdf::{DriveKind, FootprintShape, FootprintSource, Provenance, RobotModel, Side};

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
    /// `[left, right]` drive joint names (a skid steer's front wheels).
    pub drive_joints: [String; 2],
    /// `differential` or `skid_steer`.
    pub drive: DriveKind,
    /// Every driven wheel.
    pub wheels: Vec<WheelReport>,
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
    /// Where each derived value came from: `urdf`, `option` or `fallback`.
    pub derived_from: Provenance,
    /// What the loader ignored or assumed, one line each.
    pub warnings: Vec<String>,
}

/// One driven wheel in the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WheelReport {
    /// Its joint.
    pub joint: String,
    /// `left` or `right`.
    pub side: Side,
    /// Centre (x, y) in the base frame, m.
    pub position: [f64; 2],
    /// Rolling radius, m.
    pub radius: f64,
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
        drive: model.drive,
        wheels: model
            .wheels
            .iter()
            .map(|w| WheelReport {
                joint: w.joint.clone(),
                side: w.side,
                position: [w.x, w.y],
                radius: w.radius,
            })
            .collect(),
        derived_from: model.provenance,
        warnings: model.warnings.clone(),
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
        let d = &self.derived_from;
        writeln!(f, "base link        {}", self.base_link)?;
        writeln!(f, "drive            {}", self.drive.label())?;
        let side = |s: Side| {
            let j: Vec<&str> = self
                .wheels
                .iter()
                .filter(|w| w.side == s)
                .map(|w| w.joint.as_str())
                .collect();
            j.join(" + ")
        };
        writeln!(
            f,
            "drive joints     left {}, right {} ({})",
            side(Side::Left),
            side(Side::Right),
            d.drive_joints.label()
        )?;
        writeln!(
            f,
            "wheel separation {:.4} m ({})",
            self.wheel_separation,
            d.wheel_separation.label()
        )?;
        writeln!(
            f,
            "wheel radius     {:.4} m ({})",
            self.wheel_radius,
            d.wheel_radius.label()
        )?;
        let source = match self.footprint_source {
            FootprintSource::BaseCollision => "base link collision",
            FootprintSource::BaseVisual => "base link visual (no collision primitive)",
            FootprintSource::EnclosingLinks => {
                "rectangle enclosing the other links (base link has no primitive geometry)"
            }
            FootprintSource::Options => "given in the options",
        };
        writeln!(
            f,
            "footprint        from {source} ({})",
            d.footprint.label()
        )?;
        for shape in &self.footprint {
            write_shape(f, shape)?;
        }
        writeln!(f, "mass             {:.4} kg", self.mass)?;
        writeln!(
            f,
            "centre of mass   ({:.4}, {:.4}) m",
            self.center_of_mass[0], self.center_of_mass[1]
        )?;
        writeln!(f, "yaw inertia      {:.6} kg m^2", self.yaw_inertia)?;
        self.write_laser(f)
    }
}

impl InspectReport {
    /// The laser's lines and the warnings.
    fn write_laser(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = &self.derived_from;
        let [x, y, z, roll, pitch, yaw] = self.laser_mount;
        writeln!(
            f,
            "laser link       {} ({})",
            self.laser_link,
            d.laser_mount.label()
        )?;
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
        )?;
        for w in &self.warnings {
            write!(f, "\nwarning          {w}")?;
        }
        Ok(())
    }
}

/// One footprint primitive's line.
fn write_shape(f: &mut fmt::Formatter<'_>, shape: &FootprintShape) -> fmt::Result {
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
        FootprintShape::Polygon { ref points } => {
            let p: Vec<String> = points
                .iter()
                .map(|p| format!("({:.4}, {:.4})", p[0], p[1]))
                .collect();
            writeln!(f, "  polygon        {}", p.join(" "))?
        }
    }
    Ok(())
}
