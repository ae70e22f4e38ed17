// libFuzzer target: the vehicle reader (io::ParseVehicle) on arbitrary bytes.
#include "fuzz_target.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/vehicle_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tirewear;
  try {
    (void)io::ParseVehicle(fuzz::Text(data, size), "fuzz_vehicle.toml");
  } catch (const io::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
