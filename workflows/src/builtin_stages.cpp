#include "builtin_stages.hpp"

// The registration list: one line X(<kind>) per stage kind, whose stages/<kind>_stage.cpp
// defines `std::unique_ptr<Stage> make_<kind>_stage()`. Only kinds that really work are listed.
// The order is the order of their subcommands in `wvbi --help`.
#define WVBI_BUILTIN_STAGES(X) \
  X(wind)                      \
  X(modal)                     \
  X(buffeting)                 \
  X(vehicle)                   \
  X(aero)                      \
  X(vbi)                       \
  X(road)                      \
  X(aggregate)                 \
  X(report)                    \
  /* end of the list: add X(<kind>) \ lines above */

namespace wvbi::workflows {

#define WVBI_DECLARE_STAGE(kind) std::unique_ptr<Stage> make_##kind##_stage();
WVBI_BUILTIN_STAGES(WVBI_DECLARE_STAGE)
#undef WVBI_DECLARE_STAGE

std::vector<std::unique_ptr<Stage>> make_builtin_stages() {
  std::vector<std::unique_ptr<Stage>> stages;
#define WVBI_ADD_STAGE(kind) stages.push_back(make_##kind##_stage());
  WVBI_BUILTIN_STAGES(WVBI_ADD_STAGE)
#undef WVBI_ADD_STAGE
  return stages;
}

}  // namespace wvbi::workflows
