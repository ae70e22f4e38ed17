// libFuzzer target: the sweep reader (io::ParseSweep) on arbitrary bytes; it also parses each
// case's scenario (io::ParseScenario), never runs one. sweep.base and the cases' files
// resolve in an empty directory.
#include "fuzz_target.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/sweep_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tirewear;
  try {
    (void)io::ParseSweep(fuzz::Text(data, size), fuzz::EmptyDir() + "/fuzz_sweep.toml");
  } catch (const io::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
