// Replays a fuzz target's corpus without libFuzzer: every file under the
// directories (or the files) given goes once through LLVMFuzzerTestOneInput,
// in name order, the way `target CORPUS_DIR -runs=0` would. The ordinary
// build links this into each target so that ctest checks the seeds and every
// past finding on every run; a finding crashes, as under libFuzzer.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path root(argv[i]);
    if (!fs::exists(root)) {
      std::cerr << root << ": no such file or directory\n";
      return 2;
    }
    if (!fs::is_directory(root)) {
      inputs.push_back(root);
      continue;
    }
    for (const fs::directory_entry& e :
         fs::recursive_directory_iterator(root)) {
      if (e.is_regular_file()) inputs.push_back(e.path());
    }
  }
  std::sort(inputs.begin(), inputs.end());
  if (inputs.empty()) {
    std::cerr << "no inputs to replay\n";
    return 2;
  }
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)),
                            std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()),
                           bytes.size());
  }
  std::cout << "replayed " << inputs.size() << " inputs\n";
  return 0;
}
