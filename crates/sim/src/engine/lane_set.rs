//! The set of lanes that hold vehicles: the step phases visit only those, still in lane
//! order, so a run is bit for bit what visiting every lane gave.

/// A set of lanes, one bit each, visited in order.
#[derive(Debug, Clone)]
pub(super) struct LaneSet {
    words: Vec<u64>,
}

impl LaneSet {
    pub(super) fn new(n: usize) -> Self {
        Self {
            words: vec![0; n.div_ceil(64)],
        }
    }

    #[inline]
    pub(super) fn insert(&mut self, l: usize) {
        self.words[l / 64] |= 1 << (l % 64);
    }

    #[inline]
    pub(super) fn remove(&mut self, l: usize) {
        self.words[l / 64] &= !(1 << (l % 64));
    }

    /// The smallest member ≥ `from`.
    #[inline]
    pub(super) fn next_from(&self, from: usize) -> Option<usize> {
        let mut w = from / 64;
        if w >= self.words.len() {
            return None;
        }
        let mut bits = self.words[w] & (!0u64 << (from % 64));
        loop {
            if bits != 0 {
                return Some(w * 64 + bits.trailing_zeros() as usize);
            }
            w += 1;
            if w >= self.words.len() {
                return None;
            }
            bits = self.words[w];
        }
    }
}
