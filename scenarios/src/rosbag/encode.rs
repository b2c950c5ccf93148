//! The MCAP side of a bag: one schema (`ros2msg`) and one channel (`cdr`) per topic, messages
//! CDR-encoded little-endian behind the 4-byte encapsulation header `00 01 00 00` that ROS 2
//! middlewares put in front of every payload, profile `ros2`, zstd-compressed chunks (what
//! `ros2 bag record --storage mcap` writes by default since Iron; Humble's plugin reads it).

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::error::RosbagError;
use super::messages::schema;
use super::metadata::{Durability, TopicInfo, offered_qos_profiles};

/// CDR little-endian encapsulation (representation id 0x0001, no options).
pub const CDR_LE_HEADER: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// A message CDR-encoded as a ROS 2 middleware would put it on the wire.
pub fn to_cdr<T: Serialize>(msg: &T) -> Result<Vec<u8>, cdr_encoding::Error> {
    let body = cdr_encoding::to_vec::<T, byteorder::LittleEndian>(msg)?;
    let mut out = Vec::with_capacity(body.len() + 4);
    out.extend_from_slice(&CDR_LE_HEADER);
    out.extend_from_slice(&body);
    Ok(out)
}

/// A handle to a topic of a [`BagFile`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TopicId(usize);

struct Topic {
    info: TopicInfo,
    channel: u16,
}

/// An MCAP file being written, with per-topic counts for `metadata.yaml`.
pub struct BagFile {
    path: PathBuf,
    writer: mcap::Writer<BufWriter<File>>,
    topics: Vec<Topic>,
    first_ns: Option<i64>,
    last_ns: i64,
}

impl BagFile {
    /// Creates `path`.
    pub fn create(path: &Path) -> Result<BagFile, RosbagError> {
        let file = File::create(path).map_err(|source| RosbagError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let writer = mcap::WriteOptions::new()
            .profile("ros2")
            .library("locbench")
            .compression(Some(mcap::Compression::Zstd))
            .create(BufWriter::new(file))
            .map_err(|source| RosbagError::Mcap {
                path: path.to_path_buf(),
                source,
            })?;
        Ok(BagFile {
            path: path.to_path_buf(),
            writer,
            topics: Vec::new(),
            first_ns: None,
            last_ns: 0,
        })
    }

    fn mcap_err(&self) -> impl FnOnce(mcap::McapError) -> RosbagError + '_ {
        move |source| RosbagError::Mcap {
            path: self.path.clone(),
            source,
        }
    }

    /// Adds a topic of message type `type_name` (`pkg/msg/Name`, one of
    /// [`super::messages::schema`]'s).
    pub fn topic(
        &mut self,
        name: &str,
        type_name: &str,
        durability: Durability,
    ) -> Result<TopicId, RosbagError> {
        let text = schema(type_name).ok_or_else(|| RosbagError::Cdr {
            path: self.path.clone(),
            topic: name.to_string(),
            message: format!("no schema for {type_name}"),
        })?;
        let path = self.path.clone();
        let err = |source| RosbagError::Mcap { path, source };
        let schema_id = self
            .writer
            .add_schema(type_name, "ros2msg", text.as_bytes())
            .map_err(err.clone())?;
        let mut meta = BTreeMap::new();
        meta.insert(
            "offered_qos_profiles".to_string(),
            offered_qos_profiles(durability),
        );
        let channel = self
            .writer
            .add_channel(schema_id, name, "cdr", &meta)
            .map_err(err)?;
        self.topics.push(Topic {
            info: TopicInfo {
                name: name.to_string(),
                type_name: type_name.to_string(),
                durability,
                message_count: 0,
            },
            channel,
        });
        Ok(TopicId(self.topics.len() - 1))
    }

    /// Writes `msg` on `topic` at `t_ns` (log and publish time, nanoseconds).
    pub fn write<T: Serialize>(
        &mut self,
        topic: TopicId,
        t_ns: i64,
        msg: &T,
    ) -> Result<(), RosbagError> {
        let t = &mut self.topics[topic.0];
        let data = to_cdr(msg).map_err(|e| RosbagError::Cdr {
            path: self.path.clone(),
            topic: t.info.name.clone(),
            message: e.to_string(),
        })?;
        let header = mcap::records::MessageHeader {
            channel_id: t.channel,
            sequence: t.info.message_count as u32,
            log_time: t_ns.max(0) as u64,
            publish_time: t_ns.max(0) as u64,
        };
        t.info.message_count += 1;
        self.first_ns = Some(self.first_ns.map_or(t_ns, |f| f.min(t_ns)));
        self.last_ns = self.last_ns.max(t_ns);
        let path = self.path.clone();
        self.writer
            .write_to_known_channel(&header, &data)
            .map_err(|source| RosbagError::Mcap { path, source })
    }

    /// Finishes the file; returns the topics and the time span `[first, last]` in ns.
    pub fn finish(mut self) -> Result<(Vec<TopicInfo>, i64, i64), RosbagError> {
        self.writer.finish().map_err(self.mcap_err())?;
        let first = self.first_ns.unwrap_or(0);
        Ok((
            self.topics.into_iter().map(|t| t.info).collect(),
            first,
            self.last_ns.max(first),
        ))
    }
}
