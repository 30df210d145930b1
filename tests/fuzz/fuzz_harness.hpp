// The libFuzzer entry points of wvbi's input readers (issue 10), shared by the fuzz executables
// (built with clang and -fsanitize=fuzzer, WVBI_FUZZ=ON) and by the ordinary unit test
// test_fuzz_regressions, which replays every kept input (seeds and fixed crashes) through the
// same functions with any compiler.
//
// The contract a harness checks: any byte string is either read or refused with a
// wvbi::SourceError / a Diagnostics error (`file:line:col: error: ...`). A crash, a sanitizer
// report, a hang, or an exception of any other type (std::out_of_range, YAML::Exception,
// std::bad_alloc, ...) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "meshio/diagnostics.hpp"

namespace wvbi::fuzz {

// One entry per target; fuzz_<name> runs it, tests/data/fuzz/<name>/ keeps its inputs.
void fuzz_inp(const std::uint8_t* data, std::size_t size);        // fuzz_meshio.cpp
void fuzz_frd(const std::uint8_t* data, std::size_t size);        // fuzz_meshio.cpp
void fuzz_csv_modes(const std::uint8_t* data, std::size_t size);  // fuzz_meshio.cpp
void fuzz_aero_csv(const std::uint8_t* data, std::size_t size);   // fuzz_aero.cpp
void fuzz_openfoam(const std::uint8_t* data, std::size_t size);   // fuzz_aero.cpp
void fuzz_pipeline(const std::uint8_t* data, std::size_t size);   // fuzz_pipeline.cpp

// Once per process, before the first input: a private scratch directory (files the readers open
// by path are written there; it holds deck.inp and wind-defaults.yaml from examples/ for the
// pipeline inputs that refer to them), logging silenced. Removed at exit.
void initialize();
const std::filesystem::path& scratch();
void write_file(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size);
inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A contract violation that is not a crash by itself: abort() in the fuzz executables (libFuzzer
// keeps the input; their LLVMFuzzerInitialize calls abort_on_findings()), an exception in
// test_fuzz_regressions (a Boost.Test failure naming the input), even when both are built in one
// tree (preset ci-asan).
[[noreturn]] void finding(const std::string& what);
void abort_on_findings();

// Runs one reader: a SourceError is the documented refusal; anything else escaping is a finding,
// named with its dynamic type so that the report says what leaked.
template <class F>
void guarded(const char* target, F&& read) {
  try {
    read();
  } catch (const SourceError&) {
    // refused cleanly
  } catch (const std::exception& e) {
    finding(std::string(target) + ": an exception other than SourceError escaped (" +
            typeid(e).name() + "): " + e.what());
  } catch (...) {
    finding(std::string(target) + ": a non-std exception escaped");
  }
}

}  // namespace wvbi::fuzz
