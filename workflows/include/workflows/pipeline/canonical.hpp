#pragma once
// Canonical text of YAML values and SHA-256 digests: the building blocks of task keys.
// Canonical form: mappings with keys sorted, numbers normalised (1, 1.0 and 1e0 are the same
// number and print as 1; other numbers print in the shortest form that reads back exactly),
// quoted scalars stay strings, everything in one line of JSON-like text.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace wvbi::workflows::pipeline {

std::string canonical_text(const YAML::Node& node);

// The pieces of canonical_text, for writing a canonical mapping without building its YAML node
// (the task keys of make_plan): a plain scalar (number, boolean, null or string) and a string
// (always quoted), appended to `out`.
void append_canonical_scalar(std::string& out, const std::string& plain_scalar);
void append_canonical_string(std::string& out, const std::string& s);

// A plain (unquoted) scalar that reads as a finite number, normalised; "" if it is not a number.
std::string normalised_number(const std::string& scalar);

// A deep copy with every plain numeric scalar in normalised form (for readable lock files:
// 0.2 rather than 0.20000000000000001).
YAML::Node normalised_copy(const YAML::Node& node);

// Lower-case hex SHA-256 (OpenSSL EVP).
std::string sha256_hex(const std::string& data);
// Of a file's bytes, streamed; throws std::runtime_error naming the file if it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace wvbi::workflows::pipeline
