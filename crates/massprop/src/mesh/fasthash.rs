//! A fast hash for keys built from coordinates, for welding.

/// A folded-multiply hash for coordinate keys: the keys are not chosen by
/// an adversary, and SipHash would cost more than the rest of welding. The weld does
/// not depend on the hash, only its speed does.
#[derive(Clone, Copy, Default)]
pub(crate) struct FastHash;

impl std::hash::BuildHasher for FastHash {
    type Hasher = FastHasher;
    fn build_hasher(&self) -> FastHasher {
        FastHasher(0)
    }
}

/// One round of the hash: every input bit reaches the low bits a table indexes by
/// (coordinates read from f32 have their low 29 bits zero, which a plain multiply would
/// never mix upwards).
///
/// On 64-bit targets a folded 64×64→128 multiply: both halves of the product. wasm32
/// has no wide multiply (it becomes a call to `__multi3`, 14 % of a 2 M-triangle STL's
/// time in the browser), so there a 64-bit multiply folded by a shift, which mixes the
/// high bits down as well. Welding does not depend on the hash, only its speed does.
#[inline(always)]
pub(crate) fn mix(x: u64) -> u64 {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let p = (x as u128).wrapping_mul(0x9e37_79b9_7f4a_7c15_u128 | 1 << 64);
        (p as u64) ^ ((p >> 64) as u64)
    }
    #[cfg(target_arch = "wasm32")]
    {
        let p = x.wrapping_mul(0x9e37_79b9_7f4a_7c15);
        p ^ (p >> 29) ^ (x >> 32)
    }
}

/// The running state of [`FastHash`].
pub(crate) struct FastHasher(u64);

impl std::hash::Hasher for FastHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        // integer slices ([u32; 3] keys) arrive here as their bytes: 8 at a time
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }
    #[inline]
    fn write_u32(&mut self, x: u32) {
        self.write_u64(x as u64);
    }
    #[inline]
    fn write_u64(&mut self, x: u64) {
        self.0 = mix(self.0 ^ x);
    }
    #[inline]
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }
    #[inline]
    fn write_i64(&mut self, x: i64) {
        self.write_u64(x as u64);
    }
    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
}
