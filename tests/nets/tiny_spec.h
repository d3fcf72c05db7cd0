// Small network shapes for fast unit tests (the default shapes are exercised where it matters).
#pragma once

#include "nets/net_spec.h"

namespace sp::nets::testing {

inline NetSpec tiny_spec(Arch arch) {
  NetSpec s;
  s.arch = arch;
  s.input_h = 24;
  s.input_w = 30;
  s.convs = {{/*out_channels=*/4, /*kernel=*/3, /*stride=*/2}, {8, 3, 2}};
  if (is_speed(arch)) {
    s.fc = {16, 8};
    s.temporal = 8;
  } else {
    s.fc = {8};
    s.temporal = 0;
  }
  return s;
}

}  // namespace sp::nets::testing
