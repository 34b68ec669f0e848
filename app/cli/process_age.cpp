#include "app/cli/process_age.h"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace ks::cli {

double process_age_seconds() {
  std::ifstream uptime_file("/proc/uptime");
  double uptime = 0.0;
  if (!(uptime_file >> uptime)) return -1.0;
  std::ifstream stat_file("/proc/self/stat");
  std::string stat;
  if (!std::getline(stat_file, stat)) return -1.0;
  // Field 2 (the command name) may hold spaces and parentheses: count from the last ')'.
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream fields(stat.substr(close + 2));
  std::string field;
  for (int k = 3; k < 22 && fields >> field; ++k) {
  }
  unsigned long long start_ticks = 0;
  if (!(fields >> start_ticks)) return -1.0;
  const long ticks_per_second = ::sysconf(_SC_CLK_TCK);
  if (ticks_per_second <= 0) return -1.0;
  return uptime - static_cast<double>(start_ticks) / static_cast<double>(ticks_per_second);
}

}  // namespace ks::cli
