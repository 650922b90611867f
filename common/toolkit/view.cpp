#include "toolkit/view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "backends/gl.h"

namespace cglab {

namespace {

void use_ortho(double left, double right, double bottom, double top) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(left, right, bottom, top, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

}  // namespace

void use_aspect_ortho(int width, int height) {
  const double aspect = double(width) / double(height);
  use_ortho(-aspect, aspect, -1, 1);
}

void use_pixel_ortho(int width, int height) { use_ortho(0, width, 0, height); }

std::string frustum_error(double l, double r, double b, double t, double n, double f) {
  const float fl = float(l), fr = float(r), fb = float(b), ft = float(t), fn = float(n), ff = float(f);
  const auto as_float = [](double v) {
    std::ostringstream out;
    out << v;
    if (float(v) == 0) {
      out << " is 0 as a float";
    } else if (!std::isfinite(float(v))) {
      out << " is infinite as a float";
    } else if (!std::isnormal(float(v))) {
      out << " is below the smallest normal float, " << std::numeric_limits<float>::min();
    }
    return out.str();
  };
  if (!std::isnormal(fn) || fn < 0) return "near must be a positive float for glFrustum (" + as_float(n) + ")";
  if (!std::isfinite(ff)) return "far must be finite as a float for glFrustum (" + as_float(f) + ")";
  if (ff <= fn) {
    std::ostringstream out;
    out << "near " << n << " and far " << f << " are the same float (" << fn << "): glFrustum needs far > near";
    return out.str();
  }
  if (!std::isnormal(fr - fl) || !std::isnormal(ft - fb)) {
    return "the frustum's width or height at the near plane is too small for a float (" +
           as_float(std::min(r - l, t - b)) + "): raise near or the field of view";
  }
  // The matrix entries 2n/(r-l), 2n/(t-b), (f+n)/(f-n), 2fn/(f-n) as GL computes them.
  for (float entry : {2 * fn / (fr - fl), 2 * fn / (ft - fb), (ff + fn) / (ff - fn), 2 * ff * fn / (ff - fn)}) {
    if (!std::isfinite(entry)) return "far and near are too close or too extreme for a float projection matrix";
  }
  return "";
}

std::string perspective_error(double n, double f, double tan_half_fov_y) {
  for (double aspect : {1.0 / 8192, 8192.0}) {
    const double top = n * tan_half_fov_y;
    std::string error = frustum_error(-top * aspect, top * aspect, -top, top, n, f);
    if (!error.empty()) return error;
  }
  return "";
}

}  // namespace cglab
