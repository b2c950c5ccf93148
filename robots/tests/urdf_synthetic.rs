//! Hand-written URDFs pin the derivation rules and every refusal.

use robots::inspect::report;
use robots::{FootprintShape, RobotModel, UrdfError, UrdfOptions};

const BASE: &str = r#"<link name="base_link">
    <collision><origin xyz="0.01 0 0.1"/><geometry><cylinder radius="0.2" length="0.1"/></geometry></collision>
    <inertial><mass value="2"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.04"/></inertial>
  </link>"#;

fn wheel(side: &str, y: f64, kind: &str, rpy: &str, axis: &str) -> String {
    format!(
        r#"<link name="{side}_wheel"><collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
  <joint name="{side}_joint" type="{kind}"><parent link="base_link"/><child link="{side}_wheel"/>
    <origin xyz="0.02 {y} 0" rpy="{rpy}"/><axis xyz="{axis}"/><limit effort="1" velocity="1" lower="-1" upper="1"/></joint>"#
    )
}

fn laser_chain() -> &'static str {
    r#"<link name="mast"/><joint name="mast_joint" type="fixed"><parent link="base_link"/><child link="mast"/><origin xyz="0.1 0 0.2" rpy="0 0 0.5"/></joint>
  <link name="bracket"/><joint name="bracket_joint" type="fixed"><parent link="mast"/><child link="bracket"/><origin xyz="0.1 0 0" rpy="0 0 0"/></joint>
  <link name="laser"/><joint name="laser_joint" type="fixed"><parent link="bracket"/><child link="laser"/><origin xyz="0 0 0.05" rpy="3.141592653589793 0 0"/></joint>"#
}

fn robot(body: &str) -> String {
    format!("<robot name=\"t\">{body}</robot>")
}

fn two_wheels() -> String {
    wheel("left", 0.15, "continuous", "0 0 0", "0 1 0")
        + &wheel("right", -0.15, "continuous", "0 0 0", "0 -1 0")
}

fn load(text: &str) -> Result<RobotModel, UrdfError> {
    RobotModel::from_urdf_str(text, "test.urdf", &UrdfOptions::default())
}

#[test]
fn deep_fixed_chain_and_roll_pi_mount() {
    let m = load(&robot(&format!("{BASE}{}{}", two_wheels(), laser_chain()))).expect("loads");
    // mast at (0.1, 0, 0.2) yawed 0.5; bracket 0.1 along the mast's x; laser 0.05 above.
    let l = &m.laser_mount;
    assert!(
        (l.x - (0.1 + 0.1 * 0.5f64.cos())).abs() < 1e-12,
        "x {}",
        l.x
    );
    assert!((l.y - 0.1 * 0.5f64.sin()).abs() < 1e-12, "y {}", l.y);
    assert!((l.z - 0.25).abs() < 1e-12, "z {}", l.z);
    assert!((l.yaw - 0.5).abs() < 1e-12, "yaw {}", l.yaw);
    assert!((l.roll.abs() - std::f64::consts::PI).abs() < 1e-12);
    assert!(l.inverted());
    // Wheels: separation from origins, radius from the cylinder.
    assert!((m.wheel_separation - 0.30).abs() < 1e-12);
    assert_eq!(m.wheel_radius, 0.05);
    assert_eq!(m.left_wheel.joint, "left_joint");
    // Footprint: the base cylinder at its collision origin.
    assert_eq!(
        m.footprint.shapes,
        vec![FootprintShape::Circle {
            x: 0.01,
            y: 0.0,
            radius: 0.2
        }]
    );
    assert_eq!(m.mass, 2.0);
    assert!((m.yaw_inertia - 0.04).abs() < 1e-15);
}

#[test]
fn wheel_axle_found_through_joint_rotation_and_sides_swapped() {
    // TurtleBot style: axis z turned onto y by roll -pi/2, and the right wheel listed first.
    let text = robot(&format!(
        "{BASE}{}{}<link name=\"base_scan\"/><joint name=\"s\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"base_scan\"/></joint>",
        wheel("right", -0.1, "revolute", "-1.5707963 0 0", "0 0 1"),
        wheel("left", 0.1, "revolute", "-1.5707963 0 0", "0 0 1"),
    ));
    let m = load(&text).expect("loads");
    assert_eq!(m.left_wheel.joint, "left_joint");
    assert_eq!(m.right_wheel.joint, "right_joint");
    assert!((m.wheel_separation - 0.2).abs() < 1e-12);
}

#[test]
fn no_links_is_refused() {
    let e = load("<robot name=\"empty\"></robot>").unwrap_err();
    assert!(matches!(e, UrdfError::NoLinks { .. }), "{e:?}");
    assert!(e.to_string().contains("no <link>"), "{e}");
}

#[test]
fn no_drive_joints_is_refused() {
    // One wheel only, plus a steering joint about z: nothing to pair.
    let text = robot(&format!(
        "{BASE}{}{}{}",
        wheel("left", 0.15, "continuous", "0 0 0", "0 1 0"),
        wheel("steer", -0.15, "continuous", "0 0 0", "0 0 1"),
        laser_chain()
    ));
    let e = load(&text).unwrap_err();
    match &e {
        UrdfError::NoDriveJoints { found, .. } => assert_eq!(found, "left_joint"),
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("no drive joints"), "{e}");
}

#[test]
fn wheels_on_one_side_are_refused() {
    let text = robot(&format!(
        "{BASE}{}{}{}",
        wheel("a", 0.15, "continuous", "0 0 0", "0 1 0"),
        wheel("b", 0.05, "continuous", "0 0 0", "0 1 0"),
        laser_chain()
    ));
    assert!(matches!(
        load(&text).unwrap_err(),
        UrdfError::NoDriveJoints { .. }
    ));
}

#[test]
fn three_axle_joints_are_ambiguous_until_named() {
    let body = format!(
        "{BASE}{}{}{}",
        two_wheels(),
        wheel("middle", 0.0, "continuous", "0 0 0", "0 1 0"),
        laser_chain()
    );
    let text = robot(&body);
    assert!(matches!(
        load(&text).unwrap_err(),
        UrdfError::AmbiguousDriveJoints { .. }
    ));
    let named = UrdfOptions {
        drive_joints: Some(["left_joint".into(), "right_joint".into()]),
        ..UrdfOptions::default()
    };
    let m = RobotModel::from_urdf_str(&text, "t", &named).expect("named joints load");
    assert!((m.wheel_separation - 0.3).abs() < 1e-12);
    // Naming them the wrong way round is an error, not a silent swap.
    let swapped = UrdfOptions {
        drive_joints: Some(["right_joint".into(), "left_joint".into()]),
        ..UrdfOptions::default()
    };
    let e = RobotModel::from_urdf_str(&text, "t", &swapped).unwrap_err();
    assert!(matches!(e, UrdfError::BadDriveJoint { .. }), "{e:?}");
}

#[test]
fn no_laser_link_is_refused_and_a_named_one_must_exist() {
    let text = robot(&format!("{BASE}{}", two_wheels()));
    let e = load(&text).unwrap_err();
    assert!(matches!(e, UrdfError::NoLaserLink { .. }), "{e:?}");
    assert!(e.to_string().contains("no laser link"), "{e}");
    let opts = UrdfOptions {
        laser_link: Some("hokuyo".into()),
        ..UrdfOptions::default()
    };
    let e = RobotModel::from_urdf_str(&text, "t", &opts).unwrap_err();
    assert!(
        matches!(
            e,
            UrdfError::UnknownLink {
                role: "laser link",
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn laser_on_a_moving_joint_is_refused() {
    let text = robot(&format!(
        "{BASE}{}<link name=\"laser\"/><joint name=\"pan\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"laser\"/><axis xyz=\"0 0 1\"/></joint>",
        two_wheels()
    ));
    match load(&text).unwrap_err() {
        UrdfError::NotRigid { link, joint, .. } => {
            assert_eq!((link.as_str(), joint.as_str()), ("laser", "pan"))
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn massless_robot_is_refused() {
    let text = robot(&format!(
        "<link name=\"base_link\"><collision><geometry><box size=\"0.3 0.2 0.1\"/></geometry></collision></link>{}{}",
        two_wheels(),
        laser_chain()
    ));
    assert!(matches!(load(&text).unwrap_err(), UrdfError::NoMass { .. }));
}

#[test]
fn rusty_derives_its_documented_numbers() {
    let m = RobotModel::rusty();
    assert_eq!(m.name, "rusty");
    assert!((m.wheel_separation - 0.28).abs() < 1e-12);
    assert_eq!(m.wheel_radius, 0.04);
    assert_eq!(
        m.footprint.shapes,
        vec![FootprintShape::Circle {
            x: 0.0,
            y: 0.0,
            radius: 0.18
        }]
    );
    // 4.0 base + 2 x 0.2 wheels + 0.05 caster + 0.17 laser.
    assert!((m.mass - 4.62).abs() < 1e-12);
    // Through the two-level chain: mount at (0.06, 0, 0.12), laser 0.03 above it.
    let l = &m.laser_mount;
    assert_eq!((l.link.as_str(), l.x, l.y), ("laser", 0.06, 0.0));
    assert!((l.z - 0.15).abs() < 1e-12 && !l.inverted());
    assert_eq!(m.casters, vec![[-0.13, 0.0]]);
    // Centre of mass 2.5 cm behind the axle: the wheels carry (0.13 - 0.0252) / 0.13 of it.
    let f = m.drive_load_fraction();
    assert!(
        (f - (0.13 + m.center_of_mass[0]) / 0.13).abs() < 1e-12 && f > 0.75 && f < 0.85,
        "{f}"
    );
}

#[test]
fn inspect_report_prints_text_and_json() {
    let r = report(&RobotModel::rusty());
    let text = r.to_string();
    for needle in [
        "wheel separation 0.2800 m",
        "wheel radius     0.0400 m",
        "circle         r 0.1800 m",
        "laser mount      x 0.0600 y 0.0000 z 0.1500",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
    let json: serde_json::Value = serde_json::to_value(&r).expect("serializes");
    assert_eq!(json["wheel_separation"], 0.28);
    assert_eq!(json["drive_joints"][0], "wheel_left_joint");
    assert_eq!(json["footprint"][0]["shape"], "circle");
    assert_eq!(json["laser_inverted"], false);
    assert_eq!(json["laser_mount"].as_array().map(Vec::len), Some(6));
}
