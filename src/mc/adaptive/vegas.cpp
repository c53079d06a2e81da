#include "mc/adaptive/vegas.h"

namespace ruleta::mc::vegas_detail {
namespace {

Workspace& cached_workspace() {
  static thread_local Workspace w;
  return w;
}

}  // namespace

WorkspaceLease::WorkspaceLease()
    : workspace(cached_workspace().busy ? fresh_ : cached_workspace()) {
  workspace.busy = true;
}

WorkspaceLease::~WorkspaceLease() { workspace.busy = false; }

}  // namespace ruleta::mc::vegas_detail
