cmake_minimum_required(VERSION 3.25)
project(Kinesphere VERSION 0.1 LANGUAGES C CXX)

# Kinesphere: composing dances from motion capture (see docs/ and README.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KS_NATIVE "Optimise for this machine's CPU (-march=native); on for benchmarks" OFF)
option(KS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KS_BUILD_APP "Build the desktop app (needs GLFW, OpenGL, ImGui)" ON)
option(KS_BUILD_TESTS "Build the test suite" ON)
option(KS_BUILD_BENCHMARKS "Build the benchmark programs (see docs/PERFORMANCE.md)" OFF)
option(KS_WERROR "Treat warnings as errors (the CI builds)" OFF)
option(KS_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
option(KS_TSAN "Build with ThreadSanitizer; the test target is then tsan_tests (tests/CMakeLists)" OFF)

# Flags for project code only: third-party headers come in as SYSTEM includes.
add_library(ks_flags INTERFACE)
target_compile_options(ks_flags INTERFACE -Wall -Wextra -fno-math-errno)
if(KS_NATIVE)
  # GCC 12's own AVX-512 intrinsic headers, inlined through Eigen, trip -Wmaybe-uninitialized.
  target_compile_options(ks_flags INTERFACE -march=native
                                            $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
if(KS_WERROR)
  target_compile_options(ks_flags INTERFACE -Werror)
endif()
if(KS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KS_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  # Every library is instrumented for coverage; only the fuzzers themselves link libFuzzer.
  target_compile_options(ks_flags INTERFACE -g -O1 -fsanitize=fuzzer-no-link,address,undefined
                                            -fno-sanitize-recover=undefined)
  target_link_options(ks_flags INTERFACE -fsanitize=address,undefined)
endif()
if(KS_SANITIZE)
  # The sanitizers' instrumentation makes GCC 12 report "may be used uninitialized" inside
  # libstdc++ itself (std::function in <regex>): a known false positive, not our code.
  target_compile_options(ks_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined
                                            $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(ks_flags INTERFACE -fsanitize=address,undefined)
endif()

if(KS_TSAN)
  target_compile_options(ks_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(ks_flags INTERFACE -fsanitize=thread)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYGLTF REQUIRED IMPORTED_TARGET tinygltf)
# Audio: decoding (WAV, FLAC, OGG/Vorbis, MP3) and tempo and beat tracking, for core/audio.
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(AUBIO REQUIRED IMPORTED_TARGET aubio)

add_subdirectory(core)
if(KS_BUILD_APP)
  find_package(glm REQUIRED)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  # Audio output of the desktop program (docs/ARCHITECTURE.md, "Audio playback", says why PortAudio).
  pkg_check_modules(PORTAUDIO REQUIRED IMPORTED_TARGET portaudio-2.0)
  # Only to quiet the messages of their failed probes (app/desktop/audio_clock.cpp).
  pkg_check_modules(ALSA REQUIRED IMPORTED_TARGET alsa)
  pkg_check_modules(JACK REQUIRED IMPORTED_TARGET jack)
  find_package(OpenGL REQUIRED)
  add_subdirectory(third_party)
  add_subdirectory(shaders)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(KS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(KS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
