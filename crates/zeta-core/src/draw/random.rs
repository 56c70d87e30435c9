//! The stable randomness of the per-student draw: a hash and a generator
//! whose every output is fixed by their published definitions, so that a
//! student's numbers never change with a build, a platform or a crate
//! upgrade (Rust's default hasher and `fastrand` promise no such thing).
//!
//! - [`fnv1a`]: the 64-bit FNV-1a hash (offset basis 0xcbf29ce484222325,
//!   prime 0x100000001b3), over the bytes of [`Stream::new`]'s key.
//! - [`Stream`]: SplitMix64 (Steele, Lea and Flood, 2014; the constants of
//!   Vigna's reference `splitmix64.c`), seeded with that hash: the state
//!   advances by 0x9E3779B97F4A7C15 and each output is the state mixed by
//!   `z ^= z >> 30; z *= 0xBF58476D1CE4E5B9; z ^= z >> 27;
//!   z *= 0x94D049BB133111EB; z ^= z >> 31`.
//!
//! docs/assignments.md writes both down with the byte layout of the key;
//! the tests pin them to their published test vectors.

/// The 64-bit FNV-1a hash of `bytes`.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// What a draw is keyed by, written in front of the key's fields so that
/// no other use of FNV-1a in zeta can produce the same stream.
const DOMAIN: &[u8] = b"zeta draw v1";

/// A SplitMix64 stream.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Stream {
    state: u64,
}

impl Stream {
    /// The stream of `fields` (the seed, the student, the lesson, …):
    /// SplitMix64 seeded with FNV-1a of [`DOMAIN`] followed, for each
    /// field, by its length in bytes as a little-endian u64 and its UTF-8
    /// bytes (the lengths keep `("ab", "c")` apart from `("a", "bc")`).
    pub fn new(fields: &[&str]) -> Stream {
        let mut bytes = DOMAIN.to_vec();
        for field in fields {
            bytes.extend_from_slice(&(field.len() as u64).to_le_bytes());
            bytes.extend_from_slice(field.as_bytes());
        }
        Stream::seeded(fnv1a(&bytes))
    }

    /// The stream whose state starts at `seed`.
    pub fn seeded(seed: u64) -> Stream {
        Stream { state: seed }
    }

    /// The next 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in [0, 1): the top 53 bits of [`Stream::next_u64`] times 2⁻⁵³.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A whole number in `0..n` (`n > 0`): the high 64 bits of
    /// [`Stream::next_u64`] · n (Lemire's multiply-shift, without rejection:
    /// the bias is below n/2⁶⁴).
    pub fn below(&mut self, n: u64) -> u64 {
        ((u128::from(self.next_u64()) * u128::from(n)) >> 64) as u64
    }

    /// A number from [low, high), uniform.
    pub fn between(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_matches_its_published_test_vectors() {
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn splitmix64_matches_its_published_test_vectors() {
        let mut zero = Stream::seeded(0);
        assert_eq!(zero.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(zero.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let mut stream = Stream::seeded(1_234_567);
        let first: Vec<u64> = (0..3).map(|_| stream.next_u64()).collect();
        assert_eq!(
            first,
            [
                6457827717110365317,
                3203168211198807973,
                9817491932198370423
            ]
        );
    }

    #[test]
    fn keys_with_the_same_bytes_in_other_fields_give_other_streams() {
        let mut a = Stream::new(&["ab", "c"]);
        let mut b = Stream::new(&["a", "bc"]);
        assert_ne!(a.next_u64(), b.next_u64());
        assert_eq!(Stream::new(&["x"]), Stream::new(&["x"]));
    }

    #[test]
    fn units_and_whole_numbers_stay_in_their_ranges() {
        let mut stream = Stream::new(&["range"]);
        for _ in 0..1000 {
            let u = stream.unit();
            assert!((0.0..1.0).contains(&u));
            assert!(stream.below(7) < 7);
            let x = stream.between(2.0, 3.0);
            assert!((2.0..3.0).contains(&x));
        }
        assert_eq!(stream.below(1), 0);
    }
}
