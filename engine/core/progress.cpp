#include "engine/core/progress.h"

#include "engine/core/error.h"

namespace headscan {

void Progress::checkCancelled() const {
  if (cancelled()) throw Cancelled();
}

}  // namespace headscan
