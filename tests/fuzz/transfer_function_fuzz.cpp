// Fuzz target: transfer-function JSON; a parsed function must classify any value to an RGBA in 0..1.
#include <cmath>
#include <limits>

#include "fuzz_checks.h"
#include "model/transfer_function.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const tc::TransferFunction tf = tc::parseTransferFunction(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    for (const double v : {-1e300, -1.0, 0.0, 0.5, 100.0, 1e300, std::numeric_limits<double>::quiet_NaN()})
      for (const double g : {0.0, 10.0, 1e9}) {
        const tc::Rgba c = tf.classify(v, g);
        for (const float x : {c.r, c.g, c.b, c.a}) tc::fuzz::expect(x >= 0 && x <= 1, "classification in 0..1");
      }
    const tc::TransferFunction again = tc::parseTransferFunction(tc::transferFunctionToJson(tf), "again.json");
    tc::fuzz::expect(again.points.size() == tf.points.size() && again.widgets.size() == tf.widgets.size(), "round trip");
  } catch (const tc::InputError&) {
  }
  return 0;
}
