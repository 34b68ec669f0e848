#include "core/base/read_file.h"

#include <filesystem>
#include <fstream>

#include "core/base/huge_pages.h"

namespace ks {

Result<std::string> read_file(const std::string& path, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return Error{path + ": no such file"};
  if (fs::is_directory(status)) return Error{path + ": is a folder, not a file"};
  if (!fs::is_regular_file(status)) return Error{path + ": not a regular file"};
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return Error{path + ": cannot read its size: " + ec.message()};
  if (size > max_bytes)
    return Error{path + ": file of " + std::to_string(size >> 20) +
                 " MiB is larger than the limit of " + std::to_string(max_bytes >> 20) + " MiB"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open file"};
  std::string bytes;
  resize_on_huge_pages(bytes, size);
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) return Error{path + ": read error"};
  return bytes;
}

}  // namespace ks
