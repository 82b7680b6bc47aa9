//! The model's identity: its GUID and the tag that binds a saved FMU state to it, both hashed
//! from its interface, so that they change whenever the interface does.

use crate::model::Model;

/// 64-bit FNV-1a, the one hash of this crate: the GUID, the state tag and the state checksum.
/// Its values are interface (committed GUIDs, saved states): they must not change.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fnv1a(u64);

impl Fnv1a {
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// The standard offset basis, XORed with `seed` so one input gives independent hashes.
    pub(crate) const fn new(seed: u64) -> Self {
        Fnv1a(0xcbf2_9ce4_8422_2325 ^ seed)
    }
    pub(crate) fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(Self::PRIME);
        }
    }
    pub(crate) const fn finish(self) -> u64 {
        self.0
    }
    pub(crate) fn of(bytes: &[u8]) -> u64 {
        let mut h = Fnv1a::new(0);
        h.write(bytes);
        h.finish()
    }
}

/// A 64-bit FNV-1a hash of the model's interface, the seed of its GUID.
pub fn interface_hash<M: Model>(salt: u64) -> u64 {
    let mut h = Fnv1a::new(salt);
    // A 0xff, which UTF-8 never contains, ends each field: text fields cannot run together.
    let mut eat = |bytes: &[u8]| {
        h.write(bytes);
        h.write(&[0xff]);
    };
    eat(M::INFO.model_identifier.as_bytes());
    eat(M::INFO.version.as_bytes());
    for v in M::variables() {
        eat(v.name.as_bytes());
        eat(&v.vr.0.to_le_bytes());
        eat(v.ty.xml_name().as_bytes());
        eat(v.causality.xml_name().as_bytes());
        eat(v.variability.xml_name().as_bytes());
        eat(v.unit.unwrap_or("").as_bytes());
        eat(format!("{:?}{:?}{:?}", v.start, v.min, v.max).as_bytes());
    }
    h.finish()
}

/// The tag a serialized FMU state carries: a state of another model or version is rejected.
pub(crate) fn guid_tag<M: Model>() -> u64 {
    interface_hash::<M>(0)
}

/// The model's GUID: a function of its interface, so that it changes whenever the interface does.
pub fn guid<M: Model>() -> String {
    let a = interface_hash::<M>(0);
    let b = interface_hash::<M>(0x9e37_79b9_7f4a_7c15);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::Fnv1a;

    #[test]
    fn fnv1a_is_the_standard_one() {
        // Test vectors of the FNV reference (isthe.com/chongo/tech/comp/fnv).
        assert_eq!(Fnv1a::of(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(Fnv1a::of(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(Fnv1a::of(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn writes_in_pieces_hash_as_one() {
        let mut h = Fnv1a::new(7);
        h.write(b"foo");
        h.write(b"bar");
        let mut whole = Fnv1a::new(7);
        whole.write(b"foobar");
        assert_eq!(h.finish(), whole.finish());
    }
}
