// libFuzzer target: the Magic Formula .tir reader (io::ParseTir) on arbitrary bytes.
#include "fuzz_target.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/tir_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tirewear;
  try {
    (void)io::ParseTir(fuzz::Text(data, size), "fuzz.tir");
  } catch (const io::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
