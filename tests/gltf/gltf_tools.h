#pragma once
// Test helpers that run the Node scripts beside this file: the Khronos glTF-Validator
// (validate.mjs) and three.js's GLTFLoader (sample_pose.mjs). Their npm packages are installed
// into tests/gltf/node_modules by scripts/setup.sh; tests skip with a message without them.

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace ks::test {

/// Folder of the Node scripts and their node_modules.
inline std::string gltf_tools_dir() {
  return std::string(KS_SOURCE_DIR) + "/tests/gltf";
}

/// Empty when Node and the npm packages are there, else why not.
inline std::string node_tools_missing() {
  if (run_program({"node", "--version"}).exit_code != 0) return "node is not installed";
  for (const char* package : {"gltf-validator", "three"}) {
    const std::string manifest = gltf_tools_dir() + "/node_modules/" + package + "/package.json";
    if (!exists(manifest)) return manifest + " is absent (run scripts/setup.sh)";
  }
  return "";
}

/// The validator's JSON summary of a file (errors, warnings, infos, hints, messages).
inline nlohmann::json validate_gltf(const std::string& path) {
  const CommandResult r = run_program({"node", gltf_tools_dir() + "/validate.mjs", path});
  INFO("validator messages:\n" << r.err);
  REQUIRE(r.exit_code <= 1);  // 0 clean, 1 has errors or warnings, 2 could not validate
  return nlohmann::json::parse(r.out);
}

/// Checks that the validator finds no error and no warning in a file, and logs what it says.
inline void check_valid_gltf(const std::string& path) {
  const nlohmann::json report = validate_gltf(path);
  for (const nlohmann::json& m : report["messages"])
    MESSAGE(m["severity"].get<std::string>()
            << " " << m["code"].get<std::string>() << " " << m["pointer"].get<std::string>() << ": "
            << m["message"].get<std::string>());
  MESSAGE(path << ": glTF-Validator " << report["validator"].get<std::string>() << ": "
               << report["errors"] << " errors, " << report["warnings"] << " warnings, "
               << report["infos"] << " infos, " << report["hints"] << " hints");
  CHECK(report["errors"] == 0);
  CHECK(report["warnings"] == 0);
}

/// What three.js computes from a file at the given times (see sample_pose.mjs for the shape).
inline nlohmann::json sample_with_three(const std::string& path, const std::vector<double>& times) {
  std::vector<std::string> argv = {"node", gltf_tools_dir() + "/sample_pose.mjs", path};
  for (double t : times) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", t);
    argv.push_back(text);
  }
  const CommandResult r = run_program(argv);
  INFO("three.js stderr:\n" << r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

}  // namespace ks::test

/// Skips the rest of a test case, with a message, when Node or the npm packages are absent.
#define KS_REQUIRE_NODE_TOOLS()                                  \
  do {                                                           \
    const std::string missing_ = ks::test::node_tools_missing(); \
    if (!missing_.empty()) {                                     \
      MESSAGE("skipped: " << missing_);                          \
      return;                                                    \
    }                                                            \
  } while (0)
