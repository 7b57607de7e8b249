#pragma once
// A suffix no other writer uses, for temporary names (issue #11: two runs into one folder used the same
// fixed temporary name for their plots): ".<pid>.<count>.<random>", the pid so that a leftover can be
// traced to its process, the count for the threads of one process, the random part for pid reuse.
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

namespace vesselsim::base {

inline std::string UniqueSuffix() {
  static std::atomic<std::uint64_t> count{0};
  std::random_device random;  // per call: temporary names are rare, and nothing here is thread_local
  char text[64];
  std::snprintf(text, sizeof text, ".%ld.%llu.%08llx", static_cast<long>(::getpid()),
                static_cast<unsigned long long>(count.fetch_add(1)), static_cast<unsigned long long>(random()));
  return text;
}

}  // namespace vesselsim::base
