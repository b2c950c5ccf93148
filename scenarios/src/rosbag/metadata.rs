//! rosbag2's `metadata.yaml` (version 5, what ROS 2 Humble writes and every later release
//! reads) for a one-file MCAP bag, and the QoS profiles the topics were "offered" with:
//! `/map` and `/tf_static` are transient local, as map_server and static_transform_publisher
//! offer them, so `ros2 bag play` republishes them to late subscribers.

use std::fmt::Write as _;

/// The QoS a topic is recorded with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    /// Ordinary topics.
    Volatile,
    /// Latched topics (`/map`, `/tf_static`).
    TransientLocal,
}

/// One topic of the bag, with its message count.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicInfo {
    /// Topic name (`/scan`).
    pub name: String,
    /// Message type (`sensor_msgs/msg/LaserScan`).
    pub type_name: String,
    /// Its durability.
    pub durability: Durability,
    /// Messages written.
    pub message_count: u64,
}

/// rclcpp's "infinite" duration as rosbag2 prints it.
const INFINITE: &str = "sec: 9223372036\n    nsec: 854775807";

/// The `offered_qos_profiles` YAML text (a one-element list) rosbag2 stores per topic, both
/// in `metadata.yaml` and in the MCAP channel's metadata. Reliability 1 = reliable;
/// durability 1 = transient local, 2 = volatile; history 3 = unknown (as recorded).
pub fn offered_qos_profiles(d: Durability) -> String {
    let durability = match d {
        Durability::TransientLocal => 1,
        Durability::Volatile => 2,
    };
    format!(
        "- history: 3\n  depth: 0\n  reliability: 1\n  durability: {durability}\n  deadline:\n    {INFINITE}\n  lifespan:\n    {INFINITE}\n  liveliness: 1\n  liveliness_lease_duration:\n    {INFINITE}\n  avoid_ros_namespace_conventions: false"
    )
}

/// A YAML double-quoted scalar.
fn quoted(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

/// The `metadata.yaml` of a bag made of the single file `file` (relative to the bag
/// directory), whose messages span `[start_ns, end_ns]`.
pub fn metadata_yaml(file: &str, start_ns: i64, end_ns: i64, topics: &[TopicInfo]) -> String {
    let total: u64 = topics.iter().map(|t| t.message_count).sum();
    let duration = (end_ns - start_ns).max(0);
    let mut y = String::new();
    let _ = writeln!(y, "rosbag2_bagfile_information:");
    let _ = writeln!(y, "  version: 5");
    let _ = writeln!(y, "  storage_identifier: mcap");
    let _ = writeln!(y, "  duration:\n    nanoseconds: {duration}");
    let _ = writeln!(
        y,
        "  starting_time:\n    nanoseconds_since_epoch: {start_ns}"
    );
    let _ = writeln!(y, "  message_count: {total}");
    let _ = writeln!(y, "  topics_with_message_count:");
    for t in topics {
        let _ = writeln!(y, "    - topic_metadata:");
        let _ = writeln!(y, "        name: {}", t.name);
        let _ = writeln!(y, "        type: {}", t.type_name);
        let _ = writeln!(y, "        serialization_format: cdr");
        let _ = writeln!(
            y,
            "        offered_qos_profiles: {}",
            quoted(&offered_qos_profiles(t.durability))
        );
        let _ = writeln!(y, "      message_count: {}", t.message_count);
    }
    let _ = writeln!(y, "  compression_format: \"\"");
    let _ = writeln!(y, "  compression_mode: \"\"");
    let _ = writeln!(y, "  relative_file_paths:\n    - {file}");
    let _ = writeln!(y, "  files:");
    let _ = writeln!(y, "    - path: {file}");
    let _ = writeln!(
        y,
        "      starting_time:\n        nanoseconds_since_epoch: {start_ns}"
    );
    let _ = writeln!(y, "      duration:\n        nanoseconds: {duration}");
    let _ = writeln!(y, "      message_count: {total}");
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metadata_lists_topics_with_counts_and_qos() {
        let topics = [
            TopicInfo {
                name: "/map".into(),
                type_name: "nav_msgs/msg/OccupancyGrid".into(),
                durability: Durability::TransientLocal,
                message_count: 1,
            },
            TopicInfo {
                name: "/scan".into(),
                type_name: "sensor_msgs/msg/LaserScan".into(),
                durability: Durability::Volatile,
                message_count: 20,
            },
        ];
        let y = metadata_yaml("bag_0.mcap", 100_000_000, 2_000_000_000, &topics);
        assert!(y.contains("  message_count: 21\n"), "{y}");
        assert!(y.contains("    nanoseconds: 1900000000\n"), "{y}");
        assert!(y.contains("        name: /map\n        type: nav_msgs/msg/OccupancyGrid\n"));
        assert!(y.contains("offered_qos_profiles: \"- history: 3\\n  depth: 0\\n  reliability: 1\\n  durability: 1\\n"));
        assert!(y.contains("durability: 2\\n"));
        assert!(y.contains("relative_file_paths:\n    - bag_0.mcap\n"));
    }
}
