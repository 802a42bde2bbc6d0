// Earth albedo seen by a Sun sensor: a simple, deterministic, documented model for the CSS.
//
// Spec: HESSI-4.2-R2 (albedo "can reach 37 % of full Sun at 38 deg inclination"; the CSS threshold suppresses it),
// digest P-11 ("up to 0.37 of full Sun, times the visible sunlit-Earth fraction, times cos(n_i, nadir)"), §7 CSS,
// scenario S-10, OCR-14 (0.37 < 0.385 = CSS_THRESH / sf keeps albedo below the 0.5 mA threshold).
//
// Model: the albedo signal of a sensor with unit boresight n (any frame), as a fraction of its full-Sun signal, is
//   f = E * max(0, n . nadir),         E = peak * disc * max(0, r_hat . s)        (0 <= f <= E <= peak)
// with
//   peak = 0.37                the spec's maximum (Sun at the zenith of the sub-satellite point, sensor facing
//                              nadir, at the design altitude); it lumps the Earth's reflectance and the geometric
//                              view factor of the Earth's disc at 600 km ((R_E/r)^2 = 0.835) into one number;
//   max(0, r_hat . s)          the visible sunlit-Earth fraction, simplified to the cosine of the solar zenith angle
//                              at the sub-satellite point (r_hat = unit position, s = unit Earth -> Sun), clipped
//                              at 0: no albedo once the sub-satellite point is past the terminator, hence none in
//                              the Earth's shadow;
//   disc = min(1, (r_ref / |r|)^2)  the factor of the Earth's disc seen: the view factor (R_E/|r|)^2 of the disc for a
//                              nadir-facing plate, normalised to 1 at the reference radius r_ref (600 km orbit), so
//                              that the spec's 37 % applies there; clipped at 1 so the peak is never exceeded;
//   max(0, n . nadir)          the sensor's cosine response to the Earth, treated as a source at nadir.
// Simplifications: the Earth is a uniform Lambertian reflector (no clouds, oceans, seasons); the partly lit disc near
// the terminator gives no albedo; a sensor whose boresight is > 90 deg from nadir sees none although the 66-deg-radius
// disc is partly in its hemisphere. The last two underestimate the albedo at the margins only; the 37 % peak that
// the CSS threshold must reject (S-10) is unaffected. Pure function of geometry: no state, no noise.
#pragma once

#include <Eigen/Core>

#include "env/orbit.hpp"

namespace sim {

constexpr double kAlbedoPeakFraction = 0.37;  ///< HESSI-4.2-R2: 37 % of full Sun

struct AlbedoConfig {
  bool enabled = true;
  double peak_fraction = kAlbedoPeakFraction;          ///< of the full-Sun sensor signal
  double reference_radius_m = kEarthRadius + 600.0e3;  ///< where the peak applies (P-11 orbit)
};

class AlbedoModel {
 public:
  /// Throws std::invalid_argument if peak_fraction is outside [0, 1] or reference_radius_m is not positive.
  explicit AlbedoModel(const AlbedoConfig& config = AlbedoConfig{});

  const AlbedoConfig& config() const { return config_; }

  /// Earth factor E = peak * disc * max(0, r_hat . s), in [0, peak]; 0 when disabled. `sun_dir_eci` need not be
  /// unit; r and s in the same (inertial) frame.
  double earth_factor(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_dir_eci) const;

  /// Albedo signal of one sensor as a fraction of its full-Sun signal: E * max(0, n . nadir). `boresight` and
  /// `nadir` (unit, spacecraft -> Earth centre) in the same frame, e.g. body.
  static double sensor_fraction(double earth_factor, const Eigen::Vector3d& boresight, const Eigen::Vector3d& nadir);

 private:
  AlbedoConfig config_;
};

}  // namespace sim
