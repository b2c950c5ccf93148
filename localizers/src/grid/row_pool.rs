//! Scratch heading rows addressed by dense (x, y) cell but stored only for the cells a pass
//! touches: the prediction's two passes write rows across walls and outside the free space,
//! and a dense array of them would cost the map's whole bounding box.

/// Marks a dense cell without a row.
const NO_SLOT: u32 = u32::MAX;

/// Rows per storage chunk: storage grows a chunk at a time, so it never holds more than one
/// chunk beyond the high-water mark (a doubling vector could hold twice it).
const CHUNK_ROWS: usize = 64;

/// A pool of `bins`-long f32 rows, one per touched dense cell, grown on demand and reused:
/// after [`RowPool::clear`] every row is zero and the storage is kept for the next pass.
#[derive(Debug, Clone, Default)]
pub(crate) struct RowPool {
    bins: usize,
    /// Dense cell -> its slot, or [`NO_SLOT`].
    slot_of: Vec<u32>,
    /// Slot -> dense cell, in the order the cells were first touched.
    dense: Vec<u32>,
    /// Row of slot `s` at `(s % CHUNK_ROWS) * bins` of chunk `s / CHUNK_ROWS`; zero in every
    /// slot not in use.
    chunks: Vec<Box<[f32]>>,
}

impl RowPool {
    /// A pool for `dense_cells` planar cells of `bins` headings; no row is allocated yet.
    pub fn new(dense_cells: usize, bins: usize) -> Self {
        Self {
            bins,
            slot_of: vec![NO_SLOT; dense_cells],
            dense: Vec::new(),
            chunks: Vec::new(),
        }
    }

    /// The row of dense cell `d`, zero when first touched since the last clear.
    #[inline]
    pub fn row_mut(&mut self, d: usize) -> &mut [f32] {
        let mut s = self.slot_of[d];
        if s == NO_SLOT {
            s = self.dense.len() as u32;
            self.slot_of[d] = s;
            self.dense.push(d as u32);
            if s as usize / CHUNK_ROWS == self.chunks.len() {
                self.chunks
                    .push(vec![0.0; CHUNK_ROWS * self.bins].into_boxed_slice());
            }
        }
        let (c, o) = (s as usize / CHUNK_ROWS, s as usize % CHUNK_ROWS);
        &mut self.chunks[c][o * self.bins..(o + 1) * self.bins]
    }

    /// Rows in use.
    pub fn len(&self) -> usize {
        self.dense.len()
    }

    /// The dense cell of slot `s`.
    #[inline]
    pub fn dense_of(&self, s: usize) -> usize {
        self.dense[s] as usize
    }

    /// The row of slot `s`.
    #[inline]
    pub fn slot_row(&self, s: usize) -> &[f32] {
        let (c, o) = (s / CHUNK_ROWS, s % CHUNK_ROWS);
        &self.chunks[c][o * self.bins..(o + 1) * self.bins]
    }

    /// The slots in use, sorted by dense cell, into `out`.
    pub fn sorted_slots(&self, out: &mut Vec<u32>) {
        out.clear();
        out.extend(0..self.dense.len() as u32);
        out.sort_unstable_by_key(|&s| self.dense[s as usize]);
    }

    /// Zeroes the rows in use and releases their slots (the storage stays allocated).
    pub fn clear(&mut self) {
        for (s, &d) in self.dense.iter().enumerate() {
            let (c, o) = (s / CHUNK_ROWS, s % CHUNK_ROWS);
            self.chunks[c][o * self.bins..(o + 1) * self.bins].fill(0.0);
            self.slot_of[d as usize] = NO_SLOT;
        }
        self.dense.clear();
    }

    /// True when no slot is in use and every stored row is zero (the state between passes).
    #[cfg(test)]
    pub fn is_clean(&self) -> bool {
        self.dense.is_empty()
            && self.slot_of.iter().all(|&s| s == NO_SLOT)
            && self.chunks.iter().all(|c| c.iter().all(|&v| v == 0.0))
    }

    /// Heap bytes held.
    pub fn memory_bytes(&self) -> usize {
        (self.slot_of.capacity() + self.dense.capacity()) * 4
            + self.chunks.len() * CHUNK_ROWS * self.bins * 4
            + self.chunks.capacity() * std::mem::size_of::<Box<[f32]>>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_per_touched_cell_zeroed_and_reused() {
        let mut p = RowPool::new(1_000_000, 4);
        p.row_mut(999_999)[1] = 2.0;
        p.row_mut(7)[0] = 1.0;
        p.row_mut(999_999)[1] += 0.5;
        assert_eq!(p.len(), 2);
        assert_eq!(p.slot_row(0), &[0.0, 2.5, 0.0, 0.0]);
        let mut order = Vec::new();
        p.sorted_slots(&mut order);
        assert_eq!(order, vec![1, 0]);
        assert_eq!(p.dense_of(1), 7);
        // One chunk of storage for a million dense cells, plus 4 bytes of slot per cell.
        assert_eq!(p.chunks.len(), 1);
        p.clear();
        assert_eq!(p.len(), 0);
        assert_eq!(p.row_mut(3), &[0.0; 4]);
        assert_eq!(p.chunks.len(), 1, "storage is reused, not grown");
        for d in 0..CHUNK_ROWS + 1 {
            p.row_mut(d * 10)[3] = 1.0;
        }
        assert_eq!(p.chunks.len(), 2);
        p.clear();
        assert!(p.is_clean());
    }
}
