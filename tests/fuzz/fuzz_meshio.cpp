// Fuzz entries of meshio's readers: .inp decks, CalculiX .frd mode files, CSV mode files.
#include "fuzz_harness.hpp"
#include "meshio/inp_reader.hpp"
#include "meshio/mode_set.hpp"

namespace wvbi::fuzz {

void fuzz_inp(const std::uint8_t* data, std::size_t size) {
  guarded("inp", [&] { (void)meshio::parse_inp_string(as_text(data, size), "fuzz.inp"); });
}

void fuzz_frd(const std::uint8_t* data, std::size_t size) {
  guarded("frd", [&] { (void)meshio::parse_frd_modes(as_text(data, size), "fuzz.frd"); });
}

void fuzz_csv_modes(const std::uint8_t* data, std::size_t size) {
  guarded("csv_modes", [&] { (void)meshio::parse_csv_modes(as_text(data, size), "fuzz.csv"); });
}

}  // namespace wvbi::fuzz
