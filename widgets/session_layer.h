#pragma once
// A session (engine/session) as a layer: the camera path (ground truth, or
// the poses `reconstruct` estimated) drawn as points, with the session's
// directory as its source.

#include <QString>

#include "engine/core/progress.h"
#include "widgets/document.h"

namespace headscan::studio {

/// Opens the session in `dir` (runs on a worker). The layer's cloud holds the
/// camera positions (estimated poses when present, else ground truth, else
/// empty). @throws InputError from Session::open.
Layer loadSessionLayer(const QString& dir, const Progress& progress);

}  // namespace headscan::studio
