// libFuzzer target: the road profile CSV reader (io::ParseRoadCsv) on arbitrary bytes.
#include "fuzz_target.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/road_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tirewear;
  try {
    (void)io::ParseRoadCsv(fuzz::Text(data, size), "fuzz_road.csv");
  } catch (const io::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
