// libFuzzer target: arbitrary bytes as the speed log of `import` (read_speed_log); an accepted
// log is interpolated across and beyond its range.
#include <cmath>

#include "app/recording/speed_log.h"
#include "fuzz_file.h"
#include "nets/dataset/types.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = sp::fuzz::write_input("fuzz_speed_log", data, size);
  try {
    const auto log = sp::rec::read_speed_log(path);
    const double t0 = log.front().t_s, t1 = log.back().t_s;
    for (int k = -1; k <= 11; ++k) {
      const double v = sp::rec::speed_at(log, t0 + (t1 - t0) * k / 10.0);
      if (!std::isfinite(v) || v < 0.0) __builtin_trap();
    }
  } catch (const sp::data::DatasetError&) {
  }
  return 0;
}
