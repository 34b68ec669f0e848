#pragma once
// The analysis job as the rest of the program sees it: what the analysis panel shows of it, and
// the line the program writes when a run ends.

#include <string>

#include "app/desktop/analysis_job.h"
#include "ui/analysis_panel.h"

namespace ks::desktop {

/// What the analysis panel shows of `job` this frame; valid until the job is next changed.
ui::AnalysisView analysis_view(const AnalysisJob& job);

/// How the last run of `job` ended, as lines starting "kinesphere: " and ending in a newline:
/// a note about the saved analysis when there is one, then the outcome (clips and candidates
/// and where they were loaded from or saved to, the failure, or the cancellation). Empty while
/// a run is going or before the first.
std::string analysis_report(const AnalysisJob& job);

}  // namespace ks::desktop
