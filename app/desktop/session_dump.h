#pragma once
// The session as JSON, written at exit with `kinesphere --dump-state FILE` for tests and
// scripts: each dancer (two while compared side by side or in the A/B study) with the graph it
// walks, its rule, the plan it follows and its segments by clip name, and the sliders.
//
//   {"dancers": [{"method": "lmamg", "policy": "compose", "seed": 1, "plan": {...} | null,
//                 "plan_followed": true, "blend": 10, "frames": 912,
//                 "segments": [{"clip": "01_01", "first": 40, "last": 140}, ...]}],
//    "sliders": {"t_mg": 0.9, "t_lma": 0.8, "body": 0.25, "effort": 0.25, "shape": 0.25,
//                "space": 0.25, "cuts": 12}}
//
// "plan" is the plan file's own JSON (core/io/plan_file.h), so it reads back with
// `synth --plan`. Frames are dance frames at 30 fps; segment frames are the clip's.

#include <string>

#include "app/desktop/compare_session.h"
#include "app/desktop/dance_controller.h"
#include "core/base/result.h"

namespace ks::desktop {

/// The session of `dance` as one JSON object (see the header comment), ending with a newline;
/// while `compare` is given and ready, its two dancers instead of the dance.
std::string session_json(const DanceController& dance, const CompareSession* compare = nullptr);

/// Writes session_json atomically to `path`; errors name it.
Status write_session(const DanceController& dance, const std::string& path,
                     const CompareSession* compare = nullptr);

}  // namespace ks::desktop
