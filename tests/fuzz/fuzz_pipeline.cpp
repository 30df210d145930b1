// Fuzz entry of the pipeline loader with the builtin stages: top-level keys, includes,
// defaults, the matrix, expansion into tasks and every stage's parse() (the YAML config reader).
#include "fuzz_harness.hpp"
#include "workflows/pipeline/pipeline.hpp"
#include "workflows/pipeline/stage_registry.hpp"

namespace wvbi::fuzz {

void fuzz_pipeline(const std::uint8_t* data, std::size_t size) {
  const auto file = scratch() / "pipeline.yaml";
  write_file(file, data, size);
  guarded("pipeline", [&] {
    Diagnostics diag;
    (void)workflows::pipeline::load_pipeline(file, workflows::pipeline::StageRegistry::builtin(),
                                             diag);
  });
}

}  // namespace wvbi::fuzz
