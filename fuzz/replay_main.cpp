// Replays inputs through a fuzz target without libFuzzer (the normal gcc build): runs
// LLVMFuzzerTestOneInput once on every file of the folders given, in sorted order, printing each
// name first so a failure names its input. Used by the fuzz_replay_<target> tests.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FOLDER...\n", argv[0]);
    return 2;
  }
  std::size_t n_inputs = 0;
  for (int a = 1; a < argc; ++a) {
    const std::filesystem::path folder(argv[a]);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
      std::fprintf(stderr, "replay: '%s' is not a folder\n", argv[a]);
      return 2;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      std::printf("replay: %s\n", file.c_str());
      std::fflush(stdout);
      std::ifstream stream(file, std::ios::binary);
      std::ostringstream contents;
      if (stream.is_open()) contents << stream.rdbuf();
      if (!stream.is_open() || stream.bad()) {
        std::fprintf(stderr, "replay: cannot read '%s'\n", file.c_str());
        return 2;
      }
      const std::string bytes = contents.str();
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++n_inputs;
    }
  }
  if (n_inputs == 0) {
    std::fprintf(stderr, "replay: no input files found\n");
    return 2;
  }
  std::printf("replay: %zu inputs, no failure\n", n_inputs);
  return 0;
}
