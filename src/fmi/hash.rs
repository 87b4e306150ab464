//! FNV-1a 64, the one hash of this layer: the GUID of a model description and the checksum of
//! a serialized FMU state.

/// The standard FNV-1a 64 offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a 64 of `bytes` from `seed` (`FNV_OFFSET` for the standard hash). Every step
/// `(h ^ b) · P` is a bijection of `h` for a fixed byte (P is odd), so any change of a single
/// byte changes the hash.
pub fn fnv1a64_from(seed: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(seed, |hash, &byte| {
        (hash ^ u64::from(byte)).wrapping_mul(FNV_PRIME)
    })
}

/// The standard FNV-1a 64 of `bytes`.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    fnv1a64_from(FNV_OFFSET, bytes)
}
