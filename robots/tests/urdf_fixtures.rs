//! The real-world URDFs in /work/shared/fixtures/urdf load with the numbers of its README, and
//! the broken ones are refused with messages that say what is wrong.

mod common;

use std::f64::consts::PI;

use common::fixture;
use robots::{FootprintShape, FootprintSource, RobotModel, UrdfError, UrdfOptions};

fn load(name: &str) -> Option<RobotModel> {
    let path = fixture(name)?;
    Some(
        RobotModel::from_urdf_file(&path, &UrdfOptions::default())
            .unwrap_or_else(|e| panic!("{name} must load: {e}")),
    )
}

fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} +- {tol}"
    );
}

#[test]
fn turtlebot3_burger_has_the_readme_numbers() {
    let Some(m) = load("turtlebot3_burger.urdf") else {
        return;
    };
    assert_eq!(m.left_wheel.joint, "wheel_left_joint");
    assert_eq!(m.right_wheel.joint, "wheel_right_joint");
    assert_close("separation", m.wheel_separation, 0.160, 1e-9);
    assert_close("radius", m.wheel_radius, 0.033, 1e-12);
    assert_eq!(m.laser_mount.link, "base_scan");
    assert_close("laser x", m.laser_mount.x, -0.032, 1e-12);
    assert_close("laser y", m.laser_mount.y, 0.0, 1e-12);
    assert_close("laser z", m.laser_mount.z, 0.172, 1e-12);
    assert!(!m.laser_mount.inverted());
    // Footprint: the base link's collision box, offset 3.2 cm back.
    assert_eq!(m.footprint.source, FootprintSource::BaseCollision);
    match m.footprint.shapes.as_slice() {
        [
            FootprintShape::Rectangle {
                x,
                y,
                length,
                width,
                ..
            },
        ] => {
            assert_close("box x", *x, -0.032, 1e-12);
            assert_close("box y", *y, 0.0, 1e-12);
            assert_close("box length", *length, 0.140, 1e-12);
            assert_close("box width", *width, 0.140, 1e-12);
        }
        other => panic!("expected one rectangle, got {other:?}"),
    }
    // Mass: base 0.82573504 + 2 wheels 0.02849894 + caster 0.005 + laser 0.114 kg.
    assert_close(
        "mass",
        m.mass,
        0.825_735_04 + 2.0 * 0.028_498_94 + 0.005 + 0.114,
        1e-9,
    );
}

#[test]
fn turtlebot3_waffle_pi_separation_comes_from_joint_origins() {
    let Some(m) = load("turtlebot3_waffle_pi.urdf") else {
        return;
    };
    // 0.288 from the joint origins (+-0.144); the robot's own yaml says 0.287, not used here.
    assert_close("separation", m.wheel_separation, 0.288, 1e-9);
    assert_close("radius", m.wheel_radius, 0.033, 1e-12);
    assert_eq!(m.laser_mount.link, "base_scan");
    assert_close("laser x", m.laser_mount.x, -0.064, 1e-12);
    assert_close("laser z", m.laser_mount.z, 0.122, 1e-12);
    assert_eq!(m.casters.len(), 2);
}

#[test]
fn sam_bot_with_base_footprint_below_base_link() {
    let Some(m) = load("sam_bot.urdf") else {
        return;
    };
    assert_eq!(m.base_link, "base_link");
    assert_eq!(
        [m.left_wheel.joint.as_str(), m.right_wheel.joint.as_str()],
        ["drivewhl_l_joint", "drivewhl_r_joint"]
    );
    assert_close("separation", m.wheel_separation, 0.36, 1e-12);
    assert_close("radius", m.wheel_radius, 0.10, 1e-12);
    assert_eq!(m.laser_mount.link, "lidar_link");
    assert_close("laser z", m.laser_mount.z, 0.12, 1e-12);
    // The base inertial is rotated by rpy (pi/2, 0, pi/2): its iyy (0.340625 = 15 (0.42^2 +
    // 0.31^2) / 12, the box's true yaw inertia) is the one that becomes the base's izz.
    // Whole robot about its centre of mass must therefore exceed the box alone.
    assert!(m.yaw_inertia > 0.340_625, "yaw inertia {}", m.yaw_inertia);
    assert!(
        m.yaw_inertia < 0.340_625 + 0.1,
        "yaw inertia {}",
        m.yaw_inertia
    );
}

#[test]
fn sam_bot_laser_in_the_footprint_frame_resolves_upwards_through_the_tree() {
    // Expressing the laser in base_footprint (a child of base_link at z = -0.15) needs the
    // chain walked up then down: the laser is 0.12 + 0.15 m above the footprint.
    let Some(path) = fixture("sam_bot.urdf") else {
        return;
    };
    let options = UrdfOptions {
        base_link: Some("base_footprint".to_string()),
        footprint: Some(vec![FootprintShape::Circle {
            x: 0.0,
            y: 0.0,
            radius: 0.3,
        }]),
        ..UrdfOptions::default()
    };
    let m = RobotModel::from_urdf_file(&path, &options).expect("loads");
    assert_close("laser z", m.laser_mount.z, 0.27, 1e-12);
    assert_close("left wheel z-independent y", m.left_wheel.y, 0.18, 1e-12);
}

#[test]
fn mp_400_revolute_sphere_wheels_and_inverted_laser() {
    let Some(m) = load("mp_400.urdf") else { return };
    assert_eq!(
        [m.left_wheel.joint.as_str(), m.right_wheel.joint.as_str()],
        [
            "mp_400_fixed_wheel_left_joint",
            "mp_400_fixed_wheel_right_joint"
        ]
    );
    assert_close("separation", m.wheel_separation, 0.52, 1e-12);
    assert_close("radius", m.wheel_radius, 0.0765, 1e-12);
    assert_eq!(m.laser_mount.link, "lidar_1_link");
    assert!(
        m.laser_mount.inverted(),
        "rpy (0, 3.14, 3.14) is upside down"
    );
    assert_close("|roll|", m.laser_mount.roll.abs(), PI, 0.01);
    assert_close("laser x", m.laser_mount.x, 0.230, 1e-12);
    // Its base collision is a mesh: the footprint is the enclosing rectangle, and says so.
    assert_eq!(m.footprint.source, FootprintSource::EnclosingLinks);
}

fn refused(name: &str) -> Option<UrdfError> {
    let path = fixture(name)?;
    match RobotModel::from_urdf_file(&path, &UrdfOptions::default()) {
        Ok(m) => panic!("{name} must be refused, loaded {m:?}"),
        Err(e) => Some(e),
    }
}

#[test]
fn namespace_xacro_is_refused_as_xacro() {
    let Some(e) = refused("turtlebot3_burger_ns_main.urdf") else {
        return;
    };
    assert!(matches!(e, UrdfError::UnexpandedXacro { .. }), "{e:?}");
    let msg = e.to_string();
    assert!(msg.contains("expand it with xacro first"), "{msg}");
    assert!(msg.contains("turtlebot3_burger_ns_main.urdf"), "{msg}");
}

#[test]
fn unflattened_sam_bot_is_refused_as_xacro() {
    let Some(e) = refused("sam_bot_xacro.urdf") else {
        return;
    };
    assert!(matches!(e, UrdfError::UnexpandedXacro { .. }), "{e:?}");
    assert!(e.to_string().contains("xacro"), "{e}");
}

#[test]
fn substitution_only_xacro_is_refused() {
    // No <xacro:...> element at all, only `${...}` names: still xacro.
    let text = r#"<robot name="r"><link name="${ns}base_link"/></robot>"#;
    let e = RobotModel::from_urdf_str(text, "ns.urdf", &UrdfOptions::default()).unwrap_err();
    match &e {
        UrdfError::UnexpandedXacro { snippet, line, .. } => {
            assert_eq!((snippet.as_str(), *line), ("${ns}base_link", 1));
        }
        other => panic!("{other:?}"),
    }
}
