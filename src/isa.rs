//! Which vector unit a hand-written kernel runs on (the MLP's f32 kernel, the large
//! reservoir's update). Every kernel computes the same per-element FMA chains on every
//! path, so the choice sets the speed and never a result.

/// Which vector unit a kernel runs on. All give the same bits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Isa {
    /// AVX-512F with FMA.
    Avx512,
    /// AVX2 with FMA.
    Avx2,
    /// Whatever the compiler makes of plain Rust (FMA in software if need be).
    Portable,
}

impl Isa {
    /// The best the CPU offers.
    pub(crate) fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("fma") {
                return Isa::Avx512;
            }
            if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
                return Isa::Avx2;
            }
        }
        Isa::Portable
    }
}
