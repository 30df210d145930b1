// Fuzz entries of the deck coefficient-table readers (wvbi_aero): CSV tables and OpenFOAM
// forceCoeffs histories. Both read files, so the input is written to the scratch directory.
#include "fuzz_harness.hpp"
#include "wvbi/aero/openfoam_coeffs.hpp"
#include "wvbi/aero/table_sources.hpp"

namespace wvbi::fuzz {
namespace fs = std::filesystem;

// The parity of the size picks body or wind axes (the seeds' first bytes are all alike, their
// sizes are not).
void fuzz_aero_csv(const std::uint8_t* data, std::size_t size) {
  const bool body = size % 2 == 1;
  const fs::path file = scratch() / "table.csv";
  write_file(file, data, size);
  guarded("aero_csv", [&] {
    Diagnostics diag;
    (void)aero::read_table_csv(file, body, {"fuzz.yaml", 1, 1}, diag);
  });
}

// The parity of the size picks the v1912+ name (coefficient.dat) or the legacy one.
void fuzz_openfoam(const std::uint8_t* data, std::size_t size) {
  const bool legacy = size % 2 == 1;
  const fs::path case_dir = scratch() / "case";
  const fs::path time_dir = case_dir / "postProcessing" / "forceCoeffs1" / "0";
  fs::create_directories(time_dir);
  fs::remove(time_dir / "coefficient.dat");
  fs::remove(time_dir / "forceCoeffs.dat");
  write_file(time_dir / (legacy ? "forceCoeffs.dat" : "coefficient.dat"), data, size);
  guarded("openfoam", [&] {
    Diagnostics diag;
    const auto h = aero::read_force_coeffs(case_dir, "forceCoeffs1", {"fuzz.yaml", 1, 1}, diag);
    if (!diag.has_errors())
      for (const auto& column : h.values) (void)aero::mser_start(column);
  });
}

}  // namespace wvbi::fuzz
