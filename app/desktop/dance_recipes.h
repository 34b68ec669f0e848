#pragma once
// Which settings made each dance of the session: the graph panel's settings at the moment a
// dance was generated, regenerated or changed by an alternative, so that after an undo the panel
// can say what the dance on the timeline was made with. An undo goes back in the dance; only the
// undo of a slider change (whose dance was composed again) takes the sliders back with it (see
// DanceController::sliders_moved).

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/synthesis/composition.h"
#include "ui/panel_settings.h"

namespace ks::desktop {

/// The settings each dance of the session was made with, newest last.
class DanceRecipes {
 public:
  /// Keeps at most `limit` dances (the oldest go first); the undo history's length is enough.
  explicit DanceRecipes(size_t limit = 201) : limit_(limit) {}
  /// Remembers that `dance` was made with `settings`.
  void remember(const Composition& dance, const ui::GraphSettings& settings);
  /// The settings `dance` was made with (the newest record of an equal dance), or nullptr for a
  /// dance made before this session (opened from a project).
  const ui::GraphSettings* find(const Composition& dance) const;
  /// Forgets every dance (a new library).
  void clear() { made_.clear(); }

 private:
  size_t limit_;
  std::vector<std::pair<Composition, ui::GraphSettings>> made_;
};

/// What the graph panel says of the dance on the timeline when the settings that made it differ
/// from the settings now: e.g. "The dance on the timeline was made with 60 cuts, seed 4." (only
/// the settings that differ). For a dance of unknown making (`made_with` null), only its number
/// of cuts, which the dance itself shows. Empty when nothing differs or there is no dance.
std::string made_with_text(const Composition& dance, const ui::GraphSettings* made_with,
                           const ui::GraphSettings& now);

}  // namespace ks::desktop
