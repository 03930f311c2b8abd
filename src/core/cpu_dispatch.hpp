#pragma once
// Hot loops are compiled twice, for AVX2 and for any x86-64, and the loader
// picks one when the program starts (an ifunc; both give the same bytes).
// ThreadSanitizer cannot run an ifunc's resolver (the loader calls it before
// TSan is set up, and it is instrumented: the program crashes on start), so
// its builds get the one version.
#if defined(__SANITIZE_THREAD__)
#define CGEM_AVX2_CLONES
#else
#define CGEM_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif
