#include "numerics/numerics.h"

#include <cpuid.h>
#include <cstdlib>
#include <cstring>

namespace fgl::numerics {

namespace {

// Mirrors util_cpu_detect: FMA counts only when AVX is usable, i.e. the CPU
// has it and the OS saves YMM state (OSXSAVE + XCR0 bits 1 and 2).
bool detect_fma() {
  unsigned eax, ebx, ecx, edx;
  if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return false;
  const bool has_fma = ecx & (1u << 12);
  const bool has_osxsave = ecx & (1u << 27);
  const bool has_avx_bit = ecx & (1u << 28);
  if (!(has_fma && has_osxsave && has_avx_bit)) return false;
  unsigned xcr0_lo, xcr0_hi;
  __asm__("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
  return (xcr0_lo & 0x6) == 0x6;
}

// GALLIUM_OVERRIDE_CPU_CAPS turns llvmpipe's AVX/FMA off; honour the same
// variable so both libraries stay comparable under it. FIXEDGL_FMA=0/1 forces.
bool decide_fma() {
  if (const char* force = std::getenv("FIXEDGL_FMA")) return std::strcmp(force, "0") != 0;
  if (const char* caps = std::getenv("GALLIUM_OVERRIDE_CPU_CAPS")) {
    if (std::strcmp(caps, "nosse") == 0 || std::strncmp(caps, "sse", 3) == 0) return false;
  }
  return detect_fma();
}

// AVX-512 F, DQ, BW and VL (CPUID leaf 7 EBX bits 16, 17, 30, 31), with
// XCR0 saving YMM, the opmask registers and both halves of the ZMM state.
bool detect_avx512() {
  if (!detect_fma()) return false;
  unsigned eax, ebx, ecx, edx;
  if (!__get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx)) return false;
  constexpr unsigned kNeeded = (1u << 16) | (1u << 17) | (1u << 30) | (1u << 31);
  if ((ebx & kNeeded) != kNeeded) return false;
  unsigned xcr0_lo, xcr0_hi;
  __asm__("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
  return (xcr0_lo & 0xe6) == 0xe6;
}

bool decide_avx512() {
  if (!cpu_has_fma()) return false;  // the wide kernels are the fused ones
  if (const char* force = std::getenv("FIXEDGL_AVX512")) {
    if (std::strcmp(force, "0") == 0) return false;
  }
  return detect_avx512();
}

}  // namespace

bool cpu_has_avx512() {
  static const bool avx512 = decide_avx512();
  return avx512;
}

bool cpu_has_fma() {
  static const bool fma = decide_fma();
  return fma;
}

Precision precision() {
  static const Precision mode = [] {
    const char* name = std::getenv("FIXEDGL_PRECISION");
    return name && std::strcmp(name, "fast") == 0 ? Precision::kFast : Precision::kExact;
  }();
  return mode;
}

}  // namespace fgl::numerics
