// Internal: hot loops compiled also for AVX2 and AVX-512 (4 or 8 doubles a vector instead of
// x86-64's SSE2 2), chosen at run time by the CPU (GCC's target_clones), and at -O3 inside the
// default -O2 build. No FMA contraction (AVX-512F and AVX2+FMA would contract a·b + c) and no
// -ffast-math: every operation rounds as on plain x86-64, so a loop whose lanes are independent
// gives the same results on every CPU and in every clone. A reduction must fix its order of
// summation itself (e.g. 8 partial sums in an array), or its result depends on the vector width.
// Off (plain functions) without GCC on x86-64 ELF and with the CMake option
// CHAINLAB_LANE_CLONES=OFF (the sanitizer presets).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(CHAINLAB_NO_LANE_CLONES)
#define CHAINLAB_CLONES(...)                            \
    __attribute__((target_clones(__VA_ARGS__), flatten, \
                   optimize("O3", "fp-contract=off", "no-tree-loop-distribute-patterns")))
// One ISA at -O3, inlined whole (the short chains' stepper, whose step is a few hundred
// operations: calls and -O2's scheduling dominate it).
#define CHAINLAB_O3 __attribute__((flatten, optimize("O3", "fp-contract=off")))
#elif defined(__GNUC__) && !defined(__clang__) && !defined(CHAINLAB_NO_LANE_CLONES)
#define CHAINLAB_CLONES(...) __attribute__((flatten, optimize("no-tree-loop-distribute-patterns")))
#define CHAINLAB_O3
#else
// Plain functions: the sanitizer builds, where flattening the stepper into every caller would
// cost most of simulate.cpp's compile time and check nothing more.
#define CHAINLAB_CLONES(...)
#define CHAINLAB_O3
#endif
