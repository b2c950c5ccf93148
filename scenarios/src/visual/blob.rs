//! A binary buffer of little-endian typed arrays, gzip-compressed and base64-encoded, with a
//! JSON index (name -> type, byte offset, length): how a replay page carries its frames. The
//! page decodes it with the browser's own `DecompressionStream`, so it stays one file that
//! needs nothing at view time, and centimetres and milliradians as integers keep it small.

use std::io::Write;

use base64::Engine;
use serde_json::{Map, Value, json};

/// Arrays appended one after another, each starting at a multiple of 4 bytes so that the page
/// can view them in place as typed arrays.
#[derive(Debug, Default)]
pub struct Blob {
    bytes: Vec<u8>,
    index: Map<String, Value>,
}

/// `NO_ESTIMATE` in an `i32` x coordinate: this frame has no estimate.
pub const NO_ESTIMATE: i32 = i32::MIN;
/// A beam with no return (infinite, NaN or beyond what `u16` centimetres hold).
pub const NO_RETURN: u16 = u16::MAX;

/// Metres to centimetres, saturating at the `i32` range but for [`NO_ESTIMATE`], which a
/// far-off estimate must not turn into (NaN becomes 0).
pub fn cm(m: f64) -> i32 {
    ((m * 100.0).round() as i32).max(NO_ESTIMATE + 1)
}

/// Radians to milliradians, saturating at the `i32` range (NaN becomes 0).
pub fn mrad(rad: f64) -> i32 {
    (rad * 1000.0).round() as i32
}

impl Blob {
    /// An empty buffer.
    pub fn new() -> Blob {
        Blob::default()
    }

    fn push(&mut self, name: &str, ty: &str, len: usize, data: impl IntoIterator<Item = u8>) {
        while !self.bytes.len().is_multiple_of(4) {
            self.bytes.push(0);
        }
        let offset = self.bytes.len();
        self.bytes.extend(data);
        self.index.insert(
            name.to_string(),
            json!({"type": ty, "offset": offset, "length": len}),
        );
    }

    /// Appends `u8` values.
    pub fn u8(&mut self, name: &str, v: &[u8]) {
        self.push(name, "u8", v.len(), v.iter().copied());
    }

    /// Appends `u16` values.
    pub fn u16(&mut self, name: &str, v: &[u16]) {
        self.push(name, "u16", v.len(), v.iter().flat_map(|x| x.to_le_bytes()));
    }

    /// Appends `i16` values.
    pub fn i16(&mut self, name: &str, v: &[i16]) {
        self.push(name, "i16", v.len(), v.iter().flat_map(|x| x.to_le_bytes()));
    }

    /// Appends `i32` values.
    pub fn i32(&mut self, name: &str, v: &[i32]) {
        self.push(name, "i32", v.len(), v.iter().flat_map(|x| x.to_le_bytes()));
    }

    /// Appends `u32` values.
    pub fn u32(&mut self, name: &str, v: &[u32]) {
        self.push(name, "u32", v.len(), v.iter().flat_map(|x| x.to_le_bytes()));
    }

    /// Appends `f32` values.
    pub fn f32(&mut self, name: &str, v: &[f32]) {
        self.push(name, "f32", v.len(), v.iter().flat_map(|x| x.to_le_bytes()));
    }

    /// The index: for each array its type, byte offset and element count.
    pub fn index(&self) -> Value {
        Value::Object(self.index.clone())
    }

    /// The uncompressed buffer.
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// The buffer gzip-compressed and base64-encoded (standard alphabet, padded).
    pub fn encode(&self) -> String {
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        // Writing into a Vec cannot fail.
        let _ = gz.write_all(&self.bytes);
        let packed = gz.finish().unwrap_or_default();
        base64::engine::general_purpose::STANDARD.encode(packed)
    }
}

/// Decodes what [`Blob::encode`] wrote (tests, and readers of replay pages).
pub fn decode(text: &str) -> Option<Vec<u8>> {
    use std::io::Read;
    let packed = base64::engine::general_purpose::STANDARD
        .decode(text.trim())
        .ok()?;
    let mut out = Vec::new();
    flate2::read::GzDecoder::new(&packed[..])
        .read_to_end(&mut out)
        .ok()?;
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_are_aligned_and_round_trip() {
        let mut b = Blob::new();
        b.u8("a", &[1, 2, 3]);
        b.i32("b", &[-5, NO_ESTIMATE]);
        b.u16("c", &[NO_RETURN]);
        let idx = b.index();
        assert_eq!(idx["a"]["offset"], 0);
        assert_eq!(idx["b"]["offset"], 4, "padded to 4 bytes");
        assert_eq!(idx["b"]["length"], 2);
        assert_eq!(idx["c"]["offset"], 12);
        let back = decode(&b.encode()).expect("decodes");
        assert_eq!(back, b.bytes());
        assert_eq!(
            i32::from_le_bytes(back[8..12].try_into().unwrap()),
            i32::MIN
        );
        assert_eq!(cm(1.234), 123);
        assert_eq!(mrad(-0.0015), -2);
        assert_eq!(cm(f64::INFINITY), i32::MAX, "saturates, never wraps");
        assert_eq!(cm(-1e12), NO_ESTIMATE + 1, "far off is not 'no estimate'");
    }
}
