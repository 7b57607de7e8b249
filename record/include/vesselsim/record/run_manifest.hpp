#pragma once
// What summary.json says about the folder it closes (issue #11): the run's unique id and every other
// file of the run with its size and SHA-256, so that a reader can check that a folder is one whole set.
#include <string>

#include <nlohmann/json.hpp>

namespace vesselsim::record {

// "20261215T221530Z-12345-9f3a0c1e": the UTC start, the pid and 32 random bits.
std::string NewRunId();

// The SHA-256 of a file as 64 lowercase hex digits (OpenSSL's EVP digest). Throws
// std::runtime_error naming the file when it cannot be read.
std::string Sha256OfFile(const std::string& path);

// {relative path: {size_bytes, sha256}} of every regular file under `dir` (in subfolders too, with '/'
// separators) except `except` (summary.json, which carries the list), in name order.
nlohmann::json FileManifest(const std::string& dir, const std::string& except);

}  // namespace vesselsim::record
