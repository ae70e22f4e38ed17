// libFuzzer target: the scenario reader (io::ParseScenario) on arbitrary bytes. The scenario
// is parsed, checked and its files loaded (they resolve in an empty directory), never run.
#include "fuzz_target.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tirewear;
  try {
    const std::string& dir = fuzz::EmptyDir();
    (void)io::ParseScenario(fuzz::Text(data, size), dir + "/fuzz.toml", dir);
  } catch (const io::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
