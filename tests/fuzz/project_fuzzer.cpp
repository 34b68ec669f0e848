// Fuzzes the project file reader: any text gives a Project or an Error, never a crash, a hang or
// an exception; a project that reads must encode, and its text must read back the same.

#include <cstdlib>

#include "core/io/project_file.h"
#include "tests/fuzz/fuzz_target.h"

void ks::fuzz::project(const std::uint8_t* data, std::size_t size) {
  const std::string path = "/fuzz/project/p.json";
  ks::Result<ks::Project> project = ks::parse_project(ks::fuzz::text_of(data, size), path);
  if (!project) return;
  ks::Result<std::string> text = ks::encode_project(*project, path);
  if (!text) std::abort();  // what was read is valid, so it can be written
  ks::Result<ks::Project> again = ks::parse_project(*text, path);
  if (!again) std::abort();  // what Kinesphere writes, it must read
  ks::Result<std::string> text_again = ks::encode_project(*again, path);
  if (!text_again || *text_again != *text) std::abort();  // and reading it changes nothing
}

KS_FUZZ_ENTRY(project)
