// Fuzzes the plan file reader (synth --plan, the desktop program's Plan panel): any text gives a
// PlanSpec or an Error, never a crash, a hang or an exception; a plan that reads must encode, and
// its text must read back the same plan.

#include <cstdlib>

#include "core/io/plan_file.h"
#include "tests/fuzz/fuzz_target.h"

void ks::fuzz::plan(const std::uint8_t* data, std::size_t size) {
  const std::string path = "/fuzz/plan/plan.json";
  ks::Result<ks::PlanSpec> plan = ks::parse_plan(ks::fuzz::text_of(data, size), path);
  if (!plan) return;
  if (!ks::validate_plan(*plan)) std::abort();  // reading and validating check the same things
  ks::Result<std::string> text = ks::encode_plan(*plan);
  if (!text) std::abort();
  ks::Result<ks::PlanSpec> again = ks::parse_plan(*text, path);
  if (!again || !(*again == *plan)) std::abort();  // what Kinesphere writes reads back the same
}

KS_FUZZ_ENTRY(plan)
