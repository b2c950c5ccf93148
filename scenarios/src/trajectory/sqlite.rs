//! Reading the messages of chosen topics from a rosbag2 sqlite3 file (`.db3`: tables `topics`
//! and `messages`, as rosbag2's default storage before Iron writes them).

use std::path::Path;

use rusqlite::{Connection, OpenFlags};

use super::error::{Location, TrajectoryError};
use super::raw::{RawBag, RawMessage};

/// Reads `file` keeping the messages of `wanted` topics, in timestamp order.
pub fn read_db3(file: &Path, wanted: &[&str]) -> Result<RawBag, TrajectoryError> {
    let whole = |what: String| TrajectoryError::at(file, Location::File, what);
    if !file.is_file() {
        return Err(whole("no such file".into()));
    }
    let db = Connection::open_with_flags(file, OpenFlags::SQLITE_OPEN_READ_ONLY)
        .map_err(|e| whole(format!("cannot open as sqlite3: {e}")))?;
    let sql = |e: rusqlite::Error| {
        whole(format!(
            "not a rosbag2 sqlite3 bag (tables `topics`, `messages`): {e}"
        ))
    };
    let mut stmt = db
        .prepare("SELECT id, name, type FROM topics ORDER BY id")
        .map_err(sql)?;
    let rows = stmt
        .query_map([], |r| {
            Ok((
                r.get::<_, i64>(0)?,
                r.get::<_, String>(1)?,
                r.get::<_, String>(2)?,
            ))
        })
        .map_err(sql)?;
    let mut ids = Vec::new();
    let mut topics = Vec::new();
    for r in rows {
        let (id, name, ty) = r.map_err(sql)?;
        if wanted.contains(&name.as_str()) {
            ids.push(id);
        }
        topics.push((name, ty));
    }
    let mut messages = Vec::new();
    let mut stmt = db
        .prepare(
            "SELECT m.id, t.name, m.data FROM messages m JOIN topics t ON t.id = m.topic_id \
             ORDER BY m.timestamp, m.id",
        )
        .map_err(sql)?;
    let rows = stmt
        .query_map([], |r| {
            Ok((
                r.get::<_, i64>(0)?,
                r.get::<_, String>(1)?,
                r.get::<_, Vec<u8>>(2)?,
            ))
        })
        .map_err(sql)?;
    for r in rows {
        let (id, topic, data) = r.map_err(sql)?;
        if wanted.contains(&topic.as_str()) {
            messages.push(RawMessage {
                topic,
                location: Location::Row(id),
                data,
            });
        }
    }
    Ok(RawBag { topics, messages })
}
