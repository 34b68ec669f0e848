// Tests of core/base/escaped_exception: what the mains and job threads make of an exception
// nothing else caught (one line on stderr and exit code 1, whatever was thrown).

#include "core/base/escaped_exception.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <new>
#include <stdexcept>
#include <string>

namespace {

// What run_catching_escapes prints and returns for `body`.
std::pair<int, std::string> run_printing(const std::function<int()>& body) {
  std::FILE* err = std::tmpfile();
  REQUIRE(err != nullptr);
  const int code = ks::run_catching_escapes("prog", body, err);
  std::rewind(err);
  std::string text;
  for (int c; (c = std::fgetc(err)) != EOF;) text += static_cast<char>(c);
  std::fclose(err);
  return {code, text};
}

}  // namespace

TEST_CASE("a main body that returns keeps its exit code and prints nothing") {
  CHECK(run_printing([] { return 0; }) == std::pair<int, std::string>(0, ""));
  CHECK(run_printing([] { return 2; }) == std::pair<int, std::string>(2, ""));
}

TEST_CASE("an exception escaping a main body is one line on stderr and exit code 1") {
  CHECK(run_printing([]() -> int { throw std::out_of_range("seed: 400 digits\nand more"); }) ==
        std::pair<int, std::string>(
            1, "prog: stopped by an unexpected error: seed: 400 digits and more\n"));
  CHECK(run_printing([]() -> int { throw std::bad_alloc(); }) ==
        std::pair<int, std::string>(1, "prog: stopped by an unexpected error: out of memory\n"));
  CHECK(run_printing([]() -> int { throw 7; }) ==
        std::pair<int, std::string>(
            1, "prog: stopped by an unexpected error: an unknown exception\n"));
}
