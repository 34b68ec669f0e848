#include "app/cli/bvh_units_option.h"

namespace ks::cli {

std::set<std::string> bvh_unit_option_names() {
  return {"--units", "--units-per-metre"};
}

Status read_bvh_units(const ParsedArgs& parsed, bool bvh, double& units_per_metre) {
  const auto units = parsed.get("--units");
  const auto per_metre = parsed.get("--units-per-metre");
  if (!units && !per_metre) return Ok{};
  const std::string option = units ? "--units" : "--units-per-metre";
  if (!bvh) return Error{option + " is for .bvh"};
  if (units && per_metre) return Error{"give --units or --units-per-metre, not both"};
  if (units) {
    if (*units == "source") {
      units_per_metre = 0.0;
    } else if (*units == "metres") {
      units_per_metre = 1.0;
    } else {
      return Error{"--units expects source or metres, got '" + *units + "'"};
    }
    return Ok{};
  }
  Result<double> number = read_number("--units-per-metre", *per_metre);
  if (!number) return number.error();
  if (!(*number > 0)) return Error{"--units-per-metre must be positive"};
  units_per_metre = *number;
  return Ok{};
}

}  // namespace ks::cli
