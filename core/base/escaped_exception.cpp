#include "core/base/escaped_exception.h"

#include <exception>
#include <new>

namespace ks {

std::string escaped_exception_message() {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return "out of memory";
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an unknown exception";
  }
}

int run_catching_escapes(const char* program, const std::function<int()>& body, std::FILE* err) {
  try {
    return body();
  } catch (...) {
    std::string what = escaped_exception_message();
    for (char& c : what) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    std::fprintf(err, "%s: stopped by an unexpected error: %s\n", program, what.c_str());
    std::fflush(err);
    return 1;
  }
}

}  // namespace ks
