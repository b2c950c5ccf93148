//! The ROS 2 messages of a locbench bag (serde structs with ROS 2 field names, for CDR) and
//! their `ros2msg` schema texts.

pub mod geometry;
pub mod robot;
pub mod schemas;

pub use geometry::{
    Covariance6, Header, Pose, PoseArray, PoseStamped, PoseWithCovariance,
    PoseWithCovarianceStamped, Quaternion, Time, Vector3,
};
pub use robot::{
    Clock, ColorRgba, CompressedImage, LaserScan, MapMetaData, Marker, MarkerArray, MeshFile,
    OccupancyGrid, Odometry, TfMessage, Transform, TransformStamped, Twist, TwistWithCovariance,
    UvCoordinate,
};
pub use schemas::schema;
