//! Runtime dispatch of hot loops to AVX2 code.

/// `with_avx2!({ … })` runs the block compiled for AVX2 where the CPU has it (runtime
/// detection), else as built for the baseline x86-64 (or any other target): its loops
/// then take four lanes where the baseline has two, with three-operand instructions.
///
/// The block is expanded twice: as a closure called from a function compiled for
/// AVX2, which has that one call site, so that the compiler inlines it there, and as
/// itself for the baseline (a closure called from both paths stays a function of its
/// own, compiled without AVX2). FMA is not enabled: Rust never contracts `a * b + c` into a fused
/// operation anyway, and without it both versions perform the same operations in
/// the same order and give the same bits (each user tests it).
macro_rules! with_avx2 {
    ($body:block) => {{
        #[cfg(target_arch = "x86_64")]
        let avx2 = std::is_x86_feature_detected!("avx2");
        #[cfg(not(target_arch = "x86_64"))]
        let avx2 = false;
        if avx2 {
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            unsafe fn avx2<R>(f: impl FnOnce() -> R) -> R {
                f()
            }
            #[cfg(not(target_arch = "x86_64"))]
            unsafe fn avx2<R>(f: impl FnOnce() -> R) -> R {
                f()
            }
            // SAFETY: the CPU has AVX2.
            unsafe { avx2(|| $body) }
        } else {
            $body
        }
    }};
}

pub(crate) use with_avx2;
