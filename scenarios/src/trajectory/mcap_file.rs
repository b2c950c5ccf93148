//! Reading the messages of chosen topics from an MCAP file. The record framing
//! (`opcode:u8 length:u64 body`) is walked here, so that a malformed file is reported at the
//! byte offset of the record that is wrong; the `mcap` crate parses each record and
//! decompresses chunks (zstd). A message inside a chunk is located at its chunk's offset.

use std::collections::HashMap;
use std::path::Path;

use super::error::{Location, TrajectoryError};
use super::raw::{RawBag, RawMessage};

/// Record opcodes the walk needs to know.
const OP_FOOTER: u8 = 0x02;

#[derive(Default)]
struct Index {
    schemas: HashMap<u16, String>,
    channels: HashMap<u16, (String, u16)>,
    pending: Vec<(u64, u16, Vec<u8>)>,
}

impl Index {
    fn take(
        &mut self,
        rec: mcap::records::Record<'_>,
        offset: u64,
        file: &Path,
    ) -> Result<(), TrajectoryError> {
        use mcap::records::Record;
        match rec {
            Record::Schema { header, .. } => {
                self.schemas.insert(header.id, header.name);
            }
            Record::Channel(c) => {
                if c.message_encoding != "cdr" {
                    return Err(TrajectoryError::at(
                        file,
                        Location::Offset(offset),
                        format!(
                            "channel {}: message encoding `{}`, expected `cdr`",
                            c.topic, c.message_encoding
                        ),
                    ));
                }
                self.channels.insert(c.id, (c.topic, c.schema_id));
            }
            Record::Message { header, data } => {
                self.pending
                    .push((offset, header.channel_id, data.into_owned()));
            }
            _ => {}
        }
        Ok(())
    }
}

/// Reads `bytes` (the contents of `file`) keeping the messages of `wanted` topics.
pub fn parse_mcap(bytes: &[u8], file: &Path, wanted: &[&str]) -> Result<RawBag, TrajectoryError> {
    let err =
        |off: usize, what: String| TrajectoryError::at(file, Location::Offset(off as u64), what);
    if !bytes.starts_with(mcap::MAGIC) {
        return Err(err(
            0,
            "not an MCAP file: expected the magic bytes 89 4D 43 41 50 30 0D 0A".into(),
        ));
    }
    let mut ix = Index::default();
    let mut pos = mcap::MAGIC.len();
    loop {
        if pos + 9 > bytes.len() {
            return Err(err(
                pos,
                format!(
                    "truncated: expected a record header (9 bytes) or the footer, {} bytes remain",
                    bytes.len() - pos
                ),
            ));
        }
        let op = bytes[pos];
        let len = u64::from_le_bytes(bytes[pos + 1..pos + 9].try_into().unwrap_or_default());
        let body_start = pos + 9;
        let remain = (bytes.len() - body_start) as u64;
        if len > remain {
            return Err(err(
                pos,
                format!("record opcode 0x{op:02x} claims {len} bytes, {remain} remain"),
            ));
        }
        let body = &bytes[body_start..body_start + len as usize];
        let rec = mcap::parse_record(op, body)
            .map_err(|e| err(pos, format!("record opcode 0x{op:02x}: {e}")))?;
        if let mcap::records::Record::Chunk { header, data } = rec {
            let reader = mcap::read::ChunkReader::new(header, &data)
                .map_err(|e| err(pos, format!("chunk: {e}")))?;
            for inner in reader {
                let inner = inner.map_err(|e| err(pos, format!("inside chunk: {e}")))?;
                ix.take(inner, pos as u64, file)?;
            }
        } else {
            ix.take(rec, pos as u64, file)?;
        }
        pos = body_start + len as usize;
        if op == OP_FOOTER {
            break;
        }
    }
    if !bytes[pos..].starts_with(mcap::MAGIC) {
        return Err(err(
            pos,
            "expected the closing magic bytes after the footer".into(),
        ));
    }
    ix.into_bag(file, wanted)
}

impl Index {
    /// The bag the index describes: each topic once with its schema's type (channels in id
    /// order), and the messages of `wanted` topics in file order.
    fn into_bag(self, file: &Path, wanted: &[&str]) -> Result<RawBag, TrajectoryError> {
        let mut topics: Vec<(String, String)> = Vec::new();
        let mut ids: Vec<&u16> = self.channels.keys().collect();
        ids.sort();
        for id in ids {
            let (topic, schema) = &self.channels[id];
            // A channel may name schema 0 (none): its type is then empty.
            let ty = self.schemas.get(schema).cloned().unwrap_or_default();
            if !topics.iter().any(|(t, _)| t == topic) {
                topics.push((topic.clone(), ty));
            }
        }
        let mut messages = Vec::new();
        for (offset, channel, data) in self.pending {
            let Some((topic, _)) = self.channels.get(&channel) else {
                return Err(TrajectoryError::at(
                    file,
                    Location::Offset(offset),
                    format!("message on unknown channel {channel}"),
                ));
            };
            if wanted.contains(&topic.as_str()) {
                messages.push(RawMessage {
                    topic: topic.clone(),
                    location: Location::Offset(offset),
                    data,
                });
            }
        }
        Ok(RawBag { topics, messages })
    }
}

/// Reads an MCAP file keeping the messages of `wanted` topics.
pub fn read_mcap(file: &Path, wanted: &[&str]) -> Result<RawBag, TrajectoryError> {
    let bytes = std::fs::read(file)
        .map_err(|e| TrajectoryError::at(file, Location::File, format!("cannot read: {e}")))?;
    parse_mcap(&bytes, file, wanted)
}
