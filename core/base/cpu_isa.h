#pragma once
// Which instruction set the hot kernels run with. The default build compiles each hot kernel
// three times (baseline x86-64, x86-64-v3 with AVX2 and FMA, and x86-64-v4 with AVX-512), each
// in its own translation unit and namespace, and picks one at run time: the best this CPU
// supports, or the one named by the environment variable KS_ISA (for tests and benchmarks).

#include <optional>
#include <string_view>

#include "core/base/result.h"

namespace ks {

/// An instruction-set level of the dispatched kernels, from the lowest.
enum class Isa {
  /// x86-64 as every 64-bit x86 CPU runs it (SSE2).
  baseline,
  /// x86-64-v3: AVX2, FMA, BMI2.
  avx2,
  /// x86-64-v4: AVX-512 F, BW, CD, DQ and VL.
  avx512,
};

/// Every level, lowest first.
inline constexpr Isa kAllIsas[] = {Isa::baseline, Isa::avx2, Isa::avx512};

/// The level's name as KS_ISA and the JSON reports spell it: "baseline", "avx2", "avx512".
std::string_view isa_name(Isa isa);

/// The level named `name`, or nullopt.
std::optional<Isa> parse_isa(std::string_view name);

/// Whether this CPU (and its operating system) can run kernels of level `isa`.
bool cpu_supports(Isa isa);

/// The highest level this CPU supports.
Isa best_supported_isa();

/// The level chosen by an override value such as KS_ISA's: the best supported one when `value`
/// is null or empty, else the named level; an error names the value when it is unknown or the
/// CPU cannot run it.
Result<Isa> choose_isa(const char* value);

/// The level the kernels use by default: choose_isa(getenv("KS_ISA")), read once. An invalid
/// KS_ISA falls back to the best supported level here; front ends call check_isa_environment()
/// first so that the user sees why.
Isa default_isa();

/// The error of an invalid KS_ISA, for a front end to print before it starts work.
Status check_isa_environment();

}  // namespace ks
