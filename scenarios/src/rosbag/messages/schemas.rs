//! The `ros2msg` schema texts of the messages the bag carries, as rosbag2's MCAP storage
//! writes them: the top-level definition, then each dependency after a line of 80 `=` and a
//! `MSG: pkg/Name` line. Field names, types and order are those of ROS 2 Humble, so that
//! `ros2 bag play`, Foxglove, `mcap-ros2-support` and `rosbags` decode the CDR payloads.

const SEP: &str =
    "================================================================================\n";

const TIME: &str = "int32 sec\nuint32 nanosec\n";
const DURATION: &str = "int32 sec\nuint32 nanosec\n";
const HEADER: &str = "builtin_interfaces/Time stamp\nstring frame_id\n";
const POINT: &str = "float64 x\nfloat64 y\nfloat64 z\n";
const VECTOR3: &str = "float64 x\nfloat64 y\nfloat64 z\n";
const QUATERNION: &str = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
const POSE: &str = "Point position\nQuaternion orientation\n";
const POSE_WITH_COVARIANCE: &str = "Pose pose\nfloat64[36] covariance\n";
const TWIST: &str = "Vector3 linear\nVector3 angular\n";
const TWIST_WITH_COVARIANCE: &str = "Twist twist\nfloat64[36] covariance\n";
const TRANSFORM: &str = "Vector3 translation\nQuaternion rotation\n";
const TRANSFORM_STAMPED: &str =
    "std_msgs/Header header\nstring child_frame_id\nTransform transform\n";
const COLOR_RGBA: &str = "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n";
const COMPRESSED_IMAGE: &str = "std_msgs/Header header\nstring format\nuint8[] data\n";
const UV_COORDINATE: &str = "float32 u\nfloat32 v\n";
const MESH_FILE: &str = "string filename\nuint8[] data\n";
const MAP_META_DATA: &str = "builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\nuint32 height\ngeometry_msgs/Pose origin\n";
const MARKER: &str = "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\nint32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\nstd_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\nbool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\nsensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\nMeshFile mesh_file\nbool mesh_use_embedded_materials\n";

/// A dependency of a message definition: its full name (`pkg/Name`) and its text.
type Dependency = (&'static str, &'static str);

/// Joins a top-level definition with its dependencies (`(full name, text)`), rosbag2 style.
fn join(top: &str, deps: &[Dependency]) -> String {
    let mut s = top.to_string();
    for (name, text) in deps {
        s.push_str(SEP);
        s.push_str("MSG: ");
        s.push_str(name);
        s.push('\n');
        s.push_str(text);
    }
    s
}

const D_TIME: (&str, &str) = ("builtin_interfaces/Time", TIME);
const D_HEADER: (&str, &str) = ("std_msgs/Header", HEADER);
const D_POINT: (&str, &str) = ("geometry_msgs/Point", POINT);
const D_QUAT: (&str, &str) = ("geometry_msgs/Quaternion", QUATERNION);
const D_POSE: (&str, &str) = ("geometry_msgs/Pose", POSE);
const D_VEC3: (&str, &str) = ("geometry_msgs/Vector3", VECTOR3);

/// Each message type the bag carries: its schema name (`pkg/msg/Name`), its top-level
/// definition and its dependencies in rosbag2's order.
const SCHEMAS: &[(&str, &str, &[Dependency])] = &[
    ("builtin_interfaces/msg/Time", TIME, &[]),
    (
        "rosgraph_msgs/msg/Clock",
        "builtin_interfaces/Time clock\n",
        &[D_TIME],
    ),
    (
        "sensor_msgs/msg/LaserScan",
        "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n",
        &[D_HEADER, D_TIME],
    ),
    (
        "nav_msgs/msg/Odometry",
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n",
        &[
            D_HEADER,
            D_TIME,
            ("geometry_msgs/PoseWithCovariance", POSE_WITH_COVARIANCE),
            D_POSE,
            D_POINT,
            D_QUAT,
            ("geometry_msgs/TwistWithCovariance", TWIST_WITH_COVARIANCE),
            ("geometry_msgs/Twist", TWIST),
            D_VEC3,
        ],
    ),
    (
        "tf2_msgs/msg/TFMessage",
        "geometry_msgs/TransformStamped[] transforms\n",
        &[
            ("geometry_msgs/TransformStamped", TRANSFORM_STAMPED),
            D_HEADER,
            D_TIME,
            ("geometry_msgs/Transform", TRANSFORM),
            D_VEC3,
            D_QUAT,
        ],
    ),
    (
        "nav_msgs/msg/OccupancyGrid",
        "std_msgs/Header header\nMapMetaData info\nint8[] data\n",
        &[
            D_HEADER,
            D_TIME,
            ("nav_msgs/MapMetaData", MAP_META_DATA),
            D_POSE,
            D_POINT,
            D_QUAT,
        ],
    ),
    (
        "geometry_msgs/msg/PoseStamped",
        "std_msgs/Header header\nPose pose\n",
        &[D_HEADER, D_TIME, D_POSE, D_POINT, D_QUAT],
    ),
    (
        "geometry_msgs/msg/PoseWithCovarianceStamped",
        "std_msgs/Header header\nPoseWithCovariance pose\n",
        &[
            D_HEADER,
            D_TIME,
            ("geometry_msgs/PoseWithCovariance", POSE_WITH_COVARIANCE),
            D_POSE,
            D_POINT,
            D_QUAT,
        ],
    ),
    (
        "geometry_msgs/msg/PoseArray",
        "std_msgs/Header header\ngeometry_msgs/Pose[] poses\n",
        &[D_HEADER, D_TIME, D_POSE, D_POINT, D_QUAT],
    ),
    (
        "visualization_msgs/msg/MarkerArray",
        "Marker[] markers\n",
        &[
            ("visualization_msgs/Marker", MARKER),
            D_HEADER,
            D_TIME,
            D_POSE,
            D_POINT,
            D_QUAT,
            D_VEC3,
            ("std_msgs/ColorRGBA", COLOR_RGBA),
            ("builtin_interfaces/Duration", DURATION),
            ("sensor_msgs/CompressedImage", COMPRESSED_IMAGE),
            ("visualization_msgs/UVCoordinate", UV_COORDINATE),
            ("visualization_msgs/MeshFile", MESH_FILE),
        ],
    ),
];

/// The schema name (`pkg/msg/Name`) and its full `ros2msg` text, for each message type.
pub fn schema(type_name: &str) -> Option<String> {
    SCHEMAS
        .iter()
        .find(|(name, _, _)| *name == type_name)
        .map(|(_, top, deps)| join(top, deps))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dependencies_follow_separator_lines() {
        let s = schema("geometry_msgs/msg/PoseStamped").unwrap();
        assert!(s.starts_with("std_msgs/Header header\nPose pose\n"));
        assert_eq!(s.matches(SEP).count(), 5);
        assert!(s.contains("\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\n"));
        assert!(schema("std_msgs/msg/String").is_none());
    }
}
