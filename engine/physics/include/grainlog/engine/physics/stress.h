// Symmetric 2D stress tensor, compression positive.
#pragma once

namespace grainlog {

struct StressTensor {
  double xx = 0.0, yy = 0.0, xy = 0.0;

  StressTensor& operator+=(const StressTensor& o) {
    xx += o.xx;
    yy += o.yy;
    xy += o.xy;
    return *this;
  }
  StressTensor scaled(double factor) const { return {xx * factor, yy * factor, xy * factor}; }
  double component(int axis) const { return axis == 0 ? xx : yy; }
};

}  // namespace grainlog
