// libFuzzer target: the CSV trace reader (io::ParseTraceCsv) on arbitrary bytes; a trace that
// reads is also sampled at its ends and midpoint (common::Trace::Sample).
#include "fuzz_target.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tirewear;
  try {
    const io::Trace t = io::ParseTraceCsv(fuzz::Text(data, size), "fuzz.csv");
    for (int c = 0; c < static_cast<int>(t.names().size()); ++c) {
      (void)t.Sample(c, t.start_time());
      (void)t.Sample(c, 0.5 * (t.start_time() + t.end_time()));
      (void)t.Sample(c, t.end_time());
    }
  } catch (const io::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
