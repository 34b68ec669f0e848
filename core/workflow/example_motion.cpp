#include "core/workflow/example_motion.h"

#include "core/motion/clip_loader.h"

namespace ks {

Result<CanonicalMotion> load_example(const AnalysisRecipe& recipe, const ExampleOptions& options) {
  LoadOptions load = recipe_options(recipe).load;
  load.fps = 30.0;  // the library's clips are analysed at 30 fps
  Result<LoadedClip> clip = load_clip(options.path, load);
  if (!clip) return clip.error();
  return canonical_motion(clip->clip, clip->map);
}

}  // namespace ks
