//! The one CPU dispatch of the model: which vector instructions this CPU has, detected once per
//! process, and the builds of a routine for each of them.
//!
//! A routine that runs on several code paths is written once, as a [`Kernel`] whose `run` is
//! `#[inline(always)]`: [`avx2`] and [`avx2_fma`] inline it into a function compiled for those
//! instructions (and everything it inlines with it), or run it as it is on the baseline path.
//! Each build does the same floating-point operations in the same order (no build contracts a
//! product and a sum into a fused multiply–add of its own accord), so every path gives the same
//! bits: only the speed differs.
//!
//! Whoever owns a vectorised routine holds the [`CodePath`] it was given and hands it down; a
//! `CodePath` other than the baseline exists only where [`CodePath::detected`] found its
//! instructions, which is what makes the dispatch safe.

use std::sync::OnceLock;

/// The vector instructions a code path may use. Made only by [`CodePath::detected`] (what this
/// CPU has) and [`CodePath::baseline`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CodePath(Instructions);

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Instructions {
    /// Baseline x86-64 (SSE2) or any other architecture.
    Baseline,
    /// AVX2 without FMA.
    #[cfg(target_arch = "x86_64")]
    Avx2,
    /// AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    Avx2Fma,
}

impl CodePath {
    /// The widest path this CPU runs, detected on the first call and remembered.
    pub fn detected() -> CodePath {
        static DETECTED: OnceLock<CodePath> = OnceLock::new();
        *DETECTED.get_or_init(detect)
    }

    /// The baseline path (to check that every path gives the same bits).
    pub const fn baseline() -> CodePath {
        CodePath(Instructions::Baseline)
    }

    /// Whether the path may use AVX2.
    pub fn has_avx2(self) -> bool {
        match self.0 {
            Instructions::Baseline => false,
            #[cfg(target_arch = "x86_64")]
            Instructions::Avx2 | Instructions::Avx2Fma => true,
        }
    }

    /// Whether the path may use AVX2 and FMA.
    pub fn has_avx2_fma(self) -> bool {
        match self.0 {
            #[cfg(target_arch = "x86_64")]
            Instructions::Avx2Fma => true,
            _ => false,
        }
    }
}

impl Default for CodePath {
    fn default() -> Self {
        CodePath::baseline()
    }
}

/// The only feature detection of the model.
fn detect() -> CodePath {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        return CodePath(if std::is_x86_feature_detected!("fma") {
            Instructions::Avx2Fma
        } else {
            Instructions::Avx2
        });
    }
    CodePath::baseline()
}

/// A routine built once per code path. Implementations mark `run` `#[inline(always)]`, so that
/// it is compiled into the build of each path.
pub trait Kernel {
    type Output;
    fn run(self) -> Self::Output;
}

/// Runs `kernel` built for AVX2 where `path` has it, else the baseline build. No FMA is
/// enabled: the build rounds every product and sum as the baseline does.
#[inline]
pub fn avx2<K: Kernel>(path: CodePath, kernel: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    if path.has_avx2() {
        // SAFETY: a path with AVX2 is made only where the CPU was found to have it.
        #[allow(unsafe_code)] // SIMD: the AVX2 build of the same kernel
        return unsafe { run_avx2(kernel) };
    }
    let _ = path;
    kernel.run()
}

/// Runs `kernel` built for AVX2 and FMA where `path` has both, else the baseline build. The
/// kernel's fused multiply–adds are `f64::mul_add` (one rounding, exactly defined by IEEE 754):
/// done in hardware here, in software on the baseline path, with the same bits.
#[inline]
pub fn avx2_fma<K: Kernel>(path: CodePath, kernel: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    if path.has_avx2_fma() {
        // SAFETY: a path with AVX2 and FMA is made only where the CPU was found to have both.
        #[allow(unsafe_code)] // SIMD: the AVX2 and FMA build of the same kernel
        return unsafe { run_avx2_fma(kernel) };
    }
    let _ = path;
    kernel.run()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
unsafe fn run_avx2<K: Kernel>(kernel: K) -> K::Output {
    kernel.run()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2 and FMA
unsafe fn run_avx2_fma<K: Kernel>(kernel: K) -> K::Output {
    kernel.run()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_baseline_path_has_no_vector_instructions() {
        let baseline = CodePath::baseline();
        assert!(!baseline.has_avx2() && !baseline.has_avx2_fma());
        assert_eq!(CodePath::default(), baseline);
        // FMA is used only together with AVX2.
        let detected = CodePath::detected();
        assert!(!detected.has_avx2_fma() || detected.has_avx2());
        assert_eq!(detected, CodePath::detected());
    }
}
