#include "core/base/cpu_isa.h"

#include <cstdlib>
#include <string>

namespace ks {

std::string_view isa_name(Isa isa) {
  switch (isa) {
    case Isa::baseline:
      return "baseline";
    case Isa::avx2:
      return "avx2";
    case Isa::avx512:
      return "avx512";
  }
  return "baseline";
}

std::optional<Isa> parse_isa(std::string_view name) {
  for (Isa isa : kAllIsas)
    if (isa_name(isa) == name) return isa;
  return std::nullopt;
}

bool cpu_supports(Isa isa) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  // __builtin_cpu_supports also checks that the OS saves the wider registers (XGETBV).
  switch (isa) {
    case Isa::baseline:
      return true;
    case Isa::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi2");
    case Isa::avx512:
      return cpu_supports(Isa::avx2) && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512cd") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  }
  return false;
#else
  return isa == Isa::baseline;
#endif
}

Isa best_supported_isa() {
  if (cpu_supports(Isa::avx512)) return Isa::avx512;
  if (cpu_supports(Isa::avx2)) return Isa::avx2;
  return Isa::baseline;
}

Result<Isa> choose_isa(const char* value) {
  if (value == nullptr || *value == '\0') return best_supported_isa();
  const std::optional<Isa> isa = parse_isa(value);
  if (!isa) {
    return Error{"KS_ISA=" + std::string(value) +
                 ": unknown instruction set (baseline, avx2 or avx512)"};
  }
  if (!cpu_supports(*isa)) {
    return Error{"KS_ISA=" + std::string(value) + ": this CPU cannot run it (best: " +
                 std::string(isa_name(best_supported_isa())) + ")"};
  }
  return *isa;
}

Isa default_isa() {
  static const Isa isa = [] {
    Result<Isa> chosen = choose_isa(std::getenv("KS_ISA"));
    return chosen ? *chosen : best_supported_isa();
  }();
  return isa;
}

Status check_isa_environment() {
  Result<Isa> chosen = choose_isa(std::getenv("KS_ISA"));
  if (!chosen) return chosen.error();
  return Ok{};
}

}  // namespace ks
