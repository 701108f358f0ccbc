// Shared by the libFuzzer harnesses (tools/fuzz.sh): the input as a file for
// the readers that take a path, and the one rule every harness checks: an
// input either parses or throws the reader's documented error; anything else
// (another exception, a crash, a sanitizer report, a hang) is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace kinegen::fuzz {

// The input written to a per-process file with the given extension.
inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* extension) {
  const std::string path = "/tmp/kinegen_fuzz_" + std::to_string(getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "kinegen fuzz finding: %s\n", what.c_str());
  std::abort();
}

}  // namespace kinegen::fuzz
