//! Hand-written URDFs for the loader's tolerance and overrides: suspension joints, mesh-only
//! wheels, several lasers, leftover xacro where nothing reads it, non-URDF content, skid
//! steers, and the options that override the file. They run without the fixtures.

use robots::{Derived, DriveKind, FootprintShape, RobotModel, UrdfError, UrdfOptions};

const BASE: &str = r#"<link name="base_link">
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.2" length="0.1"/></geometry></collision>
    <inertial><mass value="2"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.04"/></inertial>
  </link>"#;

const LASER: &str = r#"<link name="laser"/><joint name="laser_joint" type="fixed"><parent link="base_link"/><child link="laser"/><origin xyz="0.05 0 0.2"/></joint>"#;

/// A wheel link (a cylinder of radius 0.05, or `geometry` given) on a continuous joint at
/// (x, y, z) of `parent`, axle along y.
fn wheel(name: &str, parent: &str, xyz: &str, geometry: &str) -> String {
    format!(
        r#"<link name="{name}"><collision><geometry>{geometry}</geometry></collision></link>
  <joint name="{name}_joint" type="continuous"><parent link="{parent}"/><child link="{name}"/><origin xyz="{xyz}"/><axis xyz="0 1 0"/></joint>"#
    )
}

const CYLINDER: &str = r#"<cylinder radius="0.05" length="0.02"/>"#;

fn robot(body: &str) -> String {
    format!("<robot name=\"t\">{BASE}{body}</robot>")
}

fn diff_pair() -> String {
    wheel("left", "base_link", "0 0.15 0", CYLINDER)
        + &wheel("right", "base_link", "0 -0.15 0", CYLINDER)
}

fn load(text: &str, options: &UrdfOptions) -> Result<RobotModel, UrdfError> {
    RobotModel::from_urdf_str(text, "t.urdf", options)
}

#[test]
fn four_axle_wheels_two_per_side_are_a_skid_steer() {
    let body = wheel("fl", "base_link", "0.1 0.15 0", CYLINDER)
        + &wheel("rl", "base_link", "-0.1 0.16 0", CYLINDER)
        + &wheel("fr", "base_link", "0.1 -0.15 0", CYLINDER)
        + &wheel("rr", "base_link", "-0.1 -0.16 0", CYLINDER)
        + LASER;
    let m = load(&robot(&body), &UrdfOptions::default()).unwrap();
    assert_eq!(m.drive, DriveKind::SkidSteer);
    // The geometric track: between the sides' mean lines.
    assert!(
        (m.wheel_separation - 0.31).abs() < 1e-12,
        "{}",
        m.wheel_separation
    );
    assert_eq!(
        (m.left_wheel.joint.as_str(), m.right_wheel.joint.as_str()),
        ("fl_joint", "fr_joint")
    );
    // Naming two makes a differential drive of them.
    let named = UrdfOptions {
        drive_joints: Some(["fl_joint".into(), "fr_joint".into()]),
        ..UrdfOptions::default()
    };
    let m = load(&robot(&body), &named).unwrap();
    assert_eq!((m.drive, m.wheels.len()), (DriveKind::Differential, 2));
    assert_eq!(m.provenance.drive_joints, Derived::Option);
}

#[test]
fn wheels_on_prismatic_suspension_are_followed_at_zero() {
    let drop = |side: &str, y: f64| {
        format!(
            r#"<link name="drop_{side}"/><joint name="drop_{side}_joint" type="prismatic"><parent link="base_link"/><child link="drop_{side}"/>
  <origin xyz="0 {y} 0.04" rpy="-1.5707963267948966 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.03" effort="1" velocity="1"/></joint>
  <link name="{side}_wheel"><collision><geometry><cylinder radius="0.035" length="0.02"/></geometry></collision></link>
  <joint name="{side}_wheel_joint" type="continuous"><parent link="drop_{side}"/><child link="{side}_wheel"/><axis xyz="0 0 1"/></joint>"#
        )
    };
    let text = robot(&(drop("left", 0.1165) + &drop("right", -0.1165) + LASER));
    let m = load(&text, &UrdfOptions::default()).unwrap();
    assert!((m.wheel_separation - 0.233).abs() < 1e-12);
    assert_eq!(m.wheel_radius, 0.035);
    assert_eq!(m.left_wheel.joint, "left_wheel_joint");
}

#[test]
fn mesh_wheels_fall_back_to_the_axle_height_and_the_option_overrides_it() {
    let mesh = r#"<mesh filename="package://r/wheel.stl"/>"#;
    let footprint = r#"<link name="base_footprint"/><joint name="fp" type="fixed"><parent link="base_link"/><child link="base_footprint"/><origin xyz="0 0 -0.06"/></joint>"#;
    let body = wheel("left", "base_link", "0 0.15 0", mesh)
        + &wheel("right", "base_link", "0 -0.15 0", mesh)
        + LASER
        + footprint;
    let m = load(&robot(&body), &UrdfOptions::default()).unwrap();
    assert!((m.wheel_radius - 0.06).abs() < 1e-12, "{}", m.wheel_radius);
    assert_eq!(m.provenance.wheel_radius, Derived::Fallback);
    let text = robot_inspect_text(&m);
    assert!(
        text.contains("wheel radius     0.0600 m (fallback)"),
        "{text}"
    );
    let given = UrdfOptions {
        wheel_radius: Some(0.055),
        ..UrdfOptions::default()
    };
    let m = load(&robot(&body), &given).unwrap();
    assert_eq!(
        (m.wheel_radius, m.provenance.wheel_radius),
        (0.055, Derived::Option)
    );
}

fn robot_inspect_text(m: &RobotModel) -> String {
    robots::inspect::report(m).to_string()
}

#[test]
fn two_lasers_need_a_choice_and_the_error_lists_their_poses() {
    let lasers = r#"<link name="front_laser_link"/><joint name="f" type="fixed"><parent link="base_link"/><child link="front_laser_link"/><origin xyz="0.3 0.2 0.19" rpy="0 0 0.7853981633974483"/></joint>
  <link name="back_laser_link"/><joint name="b" type="fixed"><parent link="base_link"/><child link="back_laser_link"/><origin xyz="-0.3 -0.2 0.19" rpy="0 0 -2.356194490192345"/></joint>"#;
    let text = robot(&(diff_pair() + lasers));
    let e = load(&text, &UrdfOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("front_laser_link at (x 0.3000, y 0.2000, z 0.1900, yaw 45.0 deg)"),
        "{msg}"
    );
    assert!(msg.contains("--laser-link NAME"), "{msg}");
    let chosen = UrdfOptions {
        laser_link: Some("back_laser_link".into()),
        ..UrdfOptions::default()
    };
    let m = load(&text, &chosen).unwrap();
    assert_eq!(
        (m.laser_mount.link.as_str(), m.provenance.laser_mount),
        ("back_laser_link", Derived::Option)
    );
}

#[test]
fn leftover_xacro_is_refused_only_where_it_is_read() {
    let unread = r#"<!-- ${comment} --><gazebo><plugin name="p"><parameters>$(find pkg)/c.yaml</parameters></plugin></gazebo>"#;
    let mesh_uri = r#"<link name="deco"><visual><geometry><mesh filename="$(find pkg)/m.stl"/></geometry></visual></link><joint name="d" type="fixed"><parent link="base_link"/><child link="deco"/></joint>"#;
    let m = load(
        &robot(&(diff_pair() + LASER + unread + mesh_uri)),
        &UrdfOptions::default(),
    )
    .unwrap();
    assert_eq!(m.warnings.len(), 2, "{:?}", m.warnings);
    assert!(
        m.warnings
            .iter()
            .all(|w| w.contains("ignored unexpanded xacro")),
        "{:?}",
        m.warnings
    );
    // In an origin the loader reads, it is fatal, with its line.
    let read = "\n<link name=\"x\"/><joint name=\"xj\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"x\"/><origin xyz=\"${dx} 0 0\"/></joint>";
    match load(
        &robot(&(diff_pair() + LASER + read)),
        &UrdfOptions::default(),
    )
    .unwrap_err()
    {
        UrdfError::UnexpandedXacro {
            line,
            snippet,
            place,
            ..
        } => {
            assert_eq!((line, snippet.as_str()), (7, "${dx}"));
            assert_eq!(place, "robot/joint/origin@xyz");
        }
        other => panic!("{other:?}"),
    }
    // A xacro element anywhere means the file was not expanded.
    let e = load(
        &robot(&(diff_pair() + LASER + "<gazebo><xacro:sensor/></gazebo>")),
        &UrdfOptions::default(),
    )
    .unwrap_err();
    assert!(matches!(e, UrdfError::UnexpandedXacro { .. }), "{e:?}");
}

#[test]
fn non_urdf_content_is_ignored_with_warnings_but_malformed_values_are_refused() {
    let odd = r#"<link name="extra"><pose>0 0 0.5 0 0 0</pose><collision><surface><friction/></surface><geometry>
        0
        <box size="0.01 0.01 0.01"/></geometry></collision></link>
  <joint name="e" type="fixed"><parent link="base_link"/><child link="extra"/><origin rpy=" 0 0 0" xyz="0 0 0.3"/><joint_properties damping="1"/></joint>"#;
    let m = load(
        &robot(&(diff_pair() + LASER + odd)),
        &UrdfOptions::default(),
    )
    .unwrap();
    assert_eq!(m.warnings.len(), 4, "{:?}", m.warnings);
    for needle in [
        "<pose> inside <link>",
        "<surface> inside <collision>",
        "stray text \"0\"",
        "<joint_properties> inside <joint>",
    ] {
        assert!(
            m.warnings.iter().any(|w| w.contains(needle)),
            "missing {needle:?}: {:?}",
            m.warnings
        );
    }
    let bad = "\n\n<link name=\"x\"/><joint name=\"xj\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"x\"/><origin xyz=\"0 0\"/></joint>";
    match load(
        &robot(&(diff_pair() + LASER + bad)),
        &UrdfOptions::default(),
    )
    .unwrap_err()
    {
        UrdfError::BadValue {
            line,
            attribute,
            expected,
            ..
        } => {
            assert_eq!(
                (line, attribute.as_str(), expected),
                (8, "xyz", "three finite numbers")
            );
        }
        other => panic!("{other:?}"),
    }
    let e = load(&robot("<link name=\"a\">"), &UrdfOptions::default()).unwrap_err();
    assert!(matches!(e, UrdfError::Xml { .. }), "{e:?}");
}

#[test]
fn options_override_and_bad_ones_are_refused_by_name() {
    let text = robot(&(diff_pair() + LASER));
    let o = UrdfOptions {
        wheel_separation: Some(0.4),
        footprint: Some(vec![FootprintShape::Polygon {
            points: vec![[0.2, 0.2], [-0.2, 0.2], [-0.2, -0.2], [0.2, -0.2]],
        }]),
        ..UrdfOptions::default()
    };
    let m = load(&text, &o).unwrap();
    assert_eq!(m.wheel_separation, 0.4);
    assert_eq!((m.left_wheel.y, m.right_wheel.y), (0.2, -0.2));
    assert_eq!(m.provenance.wheel_separation, Derived::Option);
    assert_eq!(m.provenance.footprint, Derived::Option);
    for bad in [
        UrdfOptions {
            wheel_radius: Some(0.0),
            ..UrdfOptions::default()
        },
        UrdfOptions {
            wheel_separation: Some(f64::NAN),
            ..UrdfOptions::default()
        },
        UrdfOptions {
            footprint: Some(vec![FootprintShape::Circle {
                x: 0.0,
                y: 0.0,
                radius: -1.0,
            }]),
            ..UrdfOptions::default()
        },
    ] {
        let e = load(&text, &bad).unwrap_err();
        assert!(matches!(e, UrdfError::BadOption { .. }), "{e:?}");
    }
    let unknown = UrdfOptions {
        drive_joints: Some(["left_joint".into(), "nope".into()]),
        ..UrdfOptions::default()
    };
    let msg = load(&text, &unknown).unwrap_err().to_string();
    assert!(msg.contains("\"nope\": no joint has this name"), "{msg}");
    assert!(
        msg.contains("left_joint at (0.0000, 0.1500), right_joint at (0.0000, -0.1500)"),
        "{msg}"
    );
}
