// Fuzz entry of the pipeline loader with the builtin stages: top-level keys, includes,
// defaults, the matrix, expansion into tasks and every stage's parse() (the YAML config reader).
#include "fuzz_harness.hpp"
#include "workflows/pipeline/pipeline.hpp"
#include "workflows/pipeline/stage_registry.hpp"

namespace wvbi::fuzz {

constexpr std::size_t kMaxFuzzTasks = 200;

void fuzz_pipeline(const std::uint8_t* data, std::size_t size) {
  const auto file = scratch() / "pipeline.yaml";
  write_file(file, data, size);
  guarded("pipeline", [&] {
    Diagnostics diag;
    // At most 200 tasks per input: the loader's full limit (10⁶ tasks, ~50 KB each) lets one
    // input take seconds and gigabytes, which stalled campaigns at ~50 executions/s and would
    // trip the 2 GB RSS limit; the expansion code is the same below that bound.
    (void)workflows::pipeline::load_pipeline(file, workflows::pipeline::StageRegistry::builtin(),
                                             diag, kMaxFuzzTasks);
  });
}

}  // namespace wvbi::fuzz
