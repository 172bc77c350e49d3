//! A fast hasher for integer cell keys (the multiply–rotate step of rustc's FxHash):
//! the cell lists of the contact check and the FMM's cache of translation operators
//! need speed, not resistance to adversarial keys.

use std::hash::{BuildHasherDefault, Hasher};

/// The hasher state.
#[derive(Default)]
pub struct CellHasher(u64);

/// `HashMap<K, V, CellHash>`: a map with [`CellHasher`].
pub type CellHash = BuildHasherDefault<CellHasher>;

impl Hasher for CellHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_i64(&mut self, v: i64) {
        self.write_u64(v as u64);
    }
    fn write_usize(&mut self, v: usize) {
        self.write_u64(v as u64);
    }
}
