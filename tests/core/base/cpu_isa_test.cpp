// Tests of core/base/cpu_isa: level names and the KS_ISA override's checks.

#include "core/base/cpu_isa.h"

#include <doctest/doctest.h>

#include <string>

TEST_CASE("KS_ISA values are checked against the names and this CPU") {
  CHECK(ks::choose_isa(nullptr).ok());
  CHECK(*ks::choose_isa("") == ks::best_supported_isa());
  CHECK(*ks::choose_isa("baseline") == ks::Isa::baseline);
  const auto unknown = ks::choose_isa("sse9");
  REQUIRE_FALSE(unknown.ok());
  CHECK(unknown.error().message ==
        "KS_ISA=sse9: unknown instruction set (baseline, avx2 or avx512)");
  for (ks::Isa isa : ks::kAllIsas) {
    CHECK(ks::parse_isa(ks::isa_name(isa)) == isa);
    CHECK(ks::choose_isa(std::string(ks::isa_name(isa)).c_str()).ok() == ks::cpu_supports(isa));
  }
}
