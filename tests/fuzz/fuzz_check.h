#ifndef DYNDERIV_TESTS_FUZZ_FUZZ_CHECK_H_
#define DYNDERIV_TESTS_FUZZ_FUZZ_CHECK_H_

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace dynderiv::fuzz {

// A broken invariant is a finding: abort, so that libFuzzer saves the input
// (and the replay crashes).
#define FUZZ_CHECK(condition, what)                                          \
  do {                                                                       \
    if (!(condition)) {                                                      \
      std::fprintf(stderr, "FUZZ_CHECK failed: %s: %s\n", #condition, what); \
      std::abort();                                                          \
    }                                                                        \
  } while (0)

// For readers that take a path: the input written to a file of this
// process's own (libFuzzer's -fork/-jobs run several processes).
inline std::string WriteInputFile(const char* stem, const uint8_t* data,
                                  size_t size) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       (std::string(stem) + "." + std::to_string(::getpid())))
          .string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data),
             static_cast<std::streamsize>(size));
  return path;
}

}  // namespace dynderiv::fuzz

#endif  // DYNDERIV_TESTS_FUZZ_FUZZ_CHECK_H_
