//! Serialized messages of chosen topics, as a bag stores them, before decoding.

use super::error::Location;

/// One stored message.
#[derive(Debug, Clone, PartialEq)]
pub struct RawMessage {
    /// Its topic.
    pub topic: String,
    /// Where it is stored (an MCAP record's byte offset, or a sqlite row).
    pub location: Location,
    /// The CDR payload, encapsulation header included.
    pub data: Vec<u8>,
}

/// The topics of a bag (name, type) and the messages of the wanted ones, in storage order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RawBag {
    /// Every topic with its message type (`pkg/msg/Name`).
    pub topics: Vec<(String, String)>,
    /// Messages of the wanted topics.
    pub messages: Vec<RawMessage>,
}

impl RawBag {
    /// The type of `topic`, if the bag has it.
    pub fn type_of(&self, topic: &str) -> Option<&str> {
        self.topics
            .iter()
            .find(|(t, _)| t == topic)
            .map(|(_, ty)| ty.as_str())
    }

    /// Adds `other`'s topics (once each) and messages (a multi-file bag).
    pub fn extend(&mut self, other: RawBag) {
        for t in other.topics {
            if !self.topics.contains(&t) {
                self.topics.push(t);
            }
        }
        self.messages.extend(other.messages);
    }
}
