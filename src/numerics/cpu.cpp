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

}  // namespace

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
