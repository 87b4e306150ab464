//! Serialized FMU states that are not what `fmi2SerializeFMUstate` wrote (FMI 2.0 §2.1.8): every
//! corrupted, truncated, crafted or fuzzed buffer is refused with fmi2Error, naming its reason,
//! and never crashes.

use std::cell::Cell;
use std::ptr;
use std::sync::Once;

use super::driver::{edited, length_fields, running, with_checksum, Fmu, MODELS};
use crate::fmi::exports::*;
use crate::fmi::types::{fmi2FMUstate, fmi2Status};

// ---- panics caught by the exports are counted per thread -----------------------------------

thread_local! {
    static PANICS: Cell<usize> = const { Cell::new(0) };
}

fn count_panics() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|count| count.set(count.get() + 1));
            previous(info);
        }));
    });
}

fn panics() -> usize {
    PANICS.with(Cell::get)
}

// ---- a small deterministic PRNG (SplitMix64) -----------------------------------------------

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
}

// ---- corrupted buffers ---------------------------------------------------------------------

#[test]
fn every_single_byte_corruption_and_truncation_is_refused() {
    let fmu = running("VehicleTrack", 10);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let mut refused = 0;
    for position in 0..bytes.len() {
        for mask in [1u8 << (position % 8), 0xff] {
            let mut corrupted = bytes.clone();
            corrupted[position] ^= mask;
            let (status, out) = fmu.deserialize(&corrupted);
            assert_eq!(status, fmi2Status::Error, "byte {position} ^ {mask:#x}");
            assert!(out.is_null());
            refused += 1;
        }
    }
    for length in 0..bytes.len() {
        let (status, out) = fmu.deserialize(&bytes[..length]);
        assert_eq!(status, fmi2Status::Error, "truncated to {length}");
        assert!(out.is_null());
        // With a valid checksum over the truncated body, the structure check refuses it.
        let (status, _) = fmu.deserialize(&with_checksum(bytes[..length].to_vec()));
        assert_eq!(
            status,
            fmi2Status::Error,
            "truncated to {length}, checksum fixed"
        );
        refused += 2;
    }
    let mut longer = bytes.clone();
    longer.extend_from_slice(&[0; 9]);
    assert_eq!(fmu.deserialize(&longer).0, fmi2Status::Error);
    assert_eq!(fmu.deserialize(&with_checksum(longer)).0, fmi2Status::Error);
    // Crafted lengths with a valid checksum: nothing is allocated for them.
    for (at, width) in length_fields(&bytes) {
        for huge in [1u64 << 60, u64::MAX, u64::from(u32::MAX), 1 << 31] {
            let mut crafted = bytes.clone();
            crafted[at..at + width].copy_from_slice(&huge.to_le_bytes()[..width]);
            assert_eq!(
                fmu.deserialize(&with_checksum(crafted)).0,
                fmi2Status::Error,
                "length at {at} = {huge}"
            );
        }
    }
    assert!(refused > 2 * bytes.len());
    // The original still works.
    let (status, copy) = fmu.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok);
    fmu.free_state(copy);
    fmu.free_state(state);
}

#[test]
fn structural_checks_name_their_reason() {
    let fmu = running("Track", 5);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let guid_length = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let state_at = 16 + guid_length;
    let fields = length_fields(&bytes);
    let values_at = fields[1].0 + 4;
    let refused = |buffer: Vec<u8>, what: &str| {
        let (status, out) = fmu.deserialize(&buffer);
        assert_eq!(status, fmi2Status::Error, "{what}");
        assert!(out.is_null(), "{what}");
    };
    refused(edited(&bytes, |b| b[0] = b'X'), "magic");
    refused(edited(&bytes, |b| b[8] = 2), "version");
    refused(edited(&bytes, |b| b[16] ^= 1), "GUID");
    for code in [3u8, 8, 9, 255] {
        refused(edited(&bytes, |b| b[state_at] = code), "state code");
    }
    // stepComplete without a simulation, instantiated with one.
    refused(
        edited(&bytes, |b| b[state_at] = 0),
        "instantiated with a simulation",
    );
    refused(
        edited(&bytes, |b| {
            b[state_at + 1..state_at + 9].copy_from_slice(&f64::NAN.to_le_bytes())
        }),
        "time NaN",
    );
    refused(edited(&bytes, |b| b[state_at + 17] = 2), "stop-time flag");
    // The first value: track.railMassPerLength, a Real parameter.
    refused(edited(&bytes, |b| b[values_at] = 2), "type tag");
    for bad in [f64::NAN, f64::INFINITY, -1.0] {
        refused(
            edited(&bytes, |b| {
                b[values_at + 1..values_at + 9].copy_from_slice(&bad.to_le_bytes())
            }),
            "parameter value",
        );
    }
    // track.sleeperCount (vr 13, after 13 Reals): out of its declared range.
    let sleepers_at = values_at + 13 * 9;
    assert_eq!(bytes[sleepers_at], 2);
    for bad in [0i32, -5, 1_000_000] {
        refused(
            edited(&bytes, |b| {
                b[sleepers_at + 1..sleepers_at + 5].copy_from_slice(&bad.to_le_bytes())
            }),
            "integer range",
        );
    }
    // In range but not matching the dynamic state's length: refused by restore.
    refused(
        edited(&bytes, |b| {
            b[sleepers_at + 1..sleepers_at + 5].copy_from_slice(&31i32.to_le_bytes())
        }),
        "dynamic state length",
    );
    fmu.free_state(state);
}

// ---- fuzzing -----------------------------------------------------------------------------------

fn mutate(rng: &mut Rng, base: &[u8], other: &[u8]) -> Vec<u8> {
    let mut bytes = base.to_vec();
    let rounds = 1 + rng.below(3);
    for _ in 0..rounds {
        let len = bytes.len();
        match rng.below(9) {
            0 | 1 => {
                for _ in 0..1 + rng.below(4) {
                    if len > 0 {
                        let at = rng.below(len);
                        bytes[at] ^= 1 << rng.below(8);
                    }
                }
            }
            2 => {
                // A huge or random number over a length field or anywhere.
                let fields = length_fields(base);
                let (at, width) = if rng.below(2) == 0 && !fields.is_empty() {
                    fields[rng.below(fields.len())]
                } else {
                    (rng.below(len.max(1)), 4 + 4 * rng.below(2))
                };
                let value = match rng.below(5) {
                    0 => 1u64 << 60,
                    1 => u64::MAX,
                    2 => u64::from(u32::MAX),
                    3 => rng.below(64) as u64,
                    _ => rng.next(),
                };
                for (k, byte) in value.to_le_bytes().iter().take(width).enumerate() {
                    if let Some(slot) = bytes.get_mut(at + k) {
                        *slot = *byte;
                    }
                }
            }
            3 => bytes.truncate(rng.below(len + 1)),
            4 => {
                // Splice: a prefix of one buffer and a suffix of another.
                let cut = rng.below(len + 1);
                let from = rng.below(other.len() + 1);
                bytes.truncate(cut);
                bytes.extend_from_slice(&other[from..]);
            }
            5 => {
                let at = rng.below(len + 1);
                let extra: Vec<u8> = (0..1 + rng.below(16)).map(|_| rng.next() as u8).collect();
                bytes.splice(at..at, extra);
            }
            6 => {
                if len > 0 {
                    let at = rng.below(len);
                    let end = (at + 1 + rng.below(16)).min(len);
                    bytes.drain(at..end);
                }
            }
            7 => {
                // A random f64 (NaN, infinity, huge, tiny) at an 8-byte window.
                let value = [f64::NAN, f64::INFINITY, -1e308, 1e-300, -0.0, 1e9][rng.below(6)]
                    .to_le_bytes();
                if len >= 8 {
                    let at = rng.below(len - 7);
                    bytes[at..at + 8].copy_from_slice(&value);
                }
            }
            _ => {
                // Random bytes after a valid header.
                let keep = 12.min(len);
                bytes.truncate(keep);
                let extra = rng.below(256);
                bytes.extend((0..extra).map(|_| rng.next() as u8));
            }
        }
    }
    if rng.below(2) == 0 {
        with_checksum(bytes)
    } else {
        bytes
    }
}

/// What the scratch instance does with an accepted state: set it, read everything, step.
fn exercise(fmu: &Fmu, state: fmi2FMUstate) {
    unsafe {
        if fmi2SetFMUstate(fmu.c, state) != fmi2Status::Ok {
            return;
        }
        let vrs = fmu.real_vrs();
        let mut values = vec![0.0; vrs.len()];
        fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr());
        // A bounded number of solver substeps, whatever solver.maxStep was decoded.
        let mut h = fmu.step_size();
        if fmu.has("solver.maxStep") {
            let mut max_step = 0.0;
            fmi2GetReal(fmu.c, &fmu.vr("solver.maxStep"), 1, &mut max_step);
            if max_step.is_finite() && max_step > 0.0 {
                h = h.min(20.0 * max_step);
            }
        }
        let mut time = 0.0;
        fmi2GetRealStatus(fmu.c, 2, &mut time);
        fmi2DoStep(fmu.c, time, h, 1);
        let mut again = ptr::null_mut();
        if fmi2GetFMUstate(fmu.c, &mut again) == fmi2Status::Ok {
            let mut size = 0;
            fmi2SerializedFMUstateSize(fmu.c, again, &mut size);
            fmi2FreeFMUstate(fmu.c, &mut again);
        }
    }
}

#[test]
fn fuzzed_buffers_never_crash() {
    count_panics();
    let start = std::time::Instant::now();
    // Well-formed buffers of every model in several states.
    let mut bases: Vec<(&str, Vec<u8>)> = Vec::new();
    for model in MODELS {
        let fresh = Fmu::new(model);
        fresh.small();
        let s = fresh.get_state();
        bases.push((model, fresh.serialize(s)));
        fresh.free_state(s);
        let fmu = running(model, 4);
        let s = fmu.get_state();
        bases.push((model, fmu.serialize(s)));
        fmu.free_state(s);
    }
    let decoders: Vec<Fmu> = MODELS.iter().map(|m| Fmu::new(m)).collect();
    let scratch: Vec<Fmu> = MODELS.iter().map(|m| Fmu::new(m)).collect();
    let mut rng = Rng(0x5eed_f00d_1234_5678);
    let (mut accepted, mut total) = (0usize, 0usize);
    let panics_before = panics();
    while total < 250_000 {
        let (model, base) = &bases[rng.below(bases.len())];
        let (_, other) = &bases[rng.below(bases.len())];
        let buffer = mutate(&mut rng, base, other);
        let target = MODELS.iter().position(|m| m == model).unwrap();
        // Now and then the buffer goes to another model's instance.
        let target = if rng.below(8) == 0 {
            rng.below(MODELS.len())
        } else {
            target
        };
        let (status, state) = decoders[target].deserialize(&buffer);
        total += 1;
        if status == fmi2Status::Ok {
            accepted += 1;
            exercise(&scratch[target], state);
            decoders[target].free_state(state);
        } else {
            assert!(state.is_null());
        }
    }
    assert_eq!(panics(), panics_before, "a call panicked");
    let elapsed = start.elapsed();
    eprintln!(
        "fuzz: {total} buffers, {accepted} accepted and exercised, {:.1} s",
        elapsed.as_secs_f64()
    );
    assert!(accepted > 0);
}
