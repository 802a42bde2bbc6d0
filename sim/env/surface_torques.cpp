// GRO surface-model torques (aero, SRP, residual dipole). See surface_torques.hpp.
#include "env/surface_torques.hpp"
#include "core/data_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) {
    return std::string();
  }
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream ss(line);
  while (std::getline(ss, field, ',')) {
    out.push_back(trim(field));
  }
  if (!line.empty() && line.back() == ',') {
    out.emplace_back();  // trailing empty field (getline drops it)
  }
  return out;
}

double parse_number(const std::string& s, const std::string& column, int line_no) {
  const char* begin = s.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (s.empty() || end != begin + s.size() || !std::isfinite(v)) {
    throw std::runtime_error("app_b_surfaces: line " + std::to_string(line_no) + ": column " + column +
                             ": not a number: '" + s + "'");
  }
  return v;
}

SurfaceShape parse_shape(const std::string& s, int line_no) {
  if (s == "plate") return SurfaceShape::kPlate;
  if (s == "cylinder") return SurfaceShape::kCylinder;
  if (s == "sphere") return SurfaceShape::kSphere;
  throw std::runtime_error("app_b_surfaces: line " + std::to_string(line_no) + ": unknown type '" + s + "'");
}

SurfaceJoint parse_joint(const std::string& s, int line_no) {
  if (s == "fixed") return SurfaceJoint::kFixed;
  if (s == "sa1") return SurfaceJoint::kSolarArray1;
  if (s == "sa2") return SurfaceJoint::kSolarArray2;
  if (s == "hga") return SurfaceJoint::kHgaBoom;
  throw std::runtime_error("app_b_surfaces: line " + std::to_string(line_no) + ": unknown joint '" + s + "'");
}

Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

// Vallado, Fundamentals of Astrodynamics and Applications, Table 8-4: base altitude (km), density (kg/m^3),
// scale height (km).
struct ExpBand {
  double h0_km;
  double rho0;
  double scale_km;
};
constexpr std::array<ExpBand, 28> kExpTable = {{
    {0.0, 1.225, 7.249},        {25.0, 3.899e-2, 6.349},   {30.0, 1.774e-2, 6.682},   {40.0, 3.972e-3, 7.554},
    {50.0, 1.057e-3, 8.382},    {60.0, 3.206e-4, 7.714},   {70.0, 8.770e-5, 6.549},   {80.0, 1.905e-5, 5.799},
    {90.0, 3.396e-6, 5.382},    {100.0, 5.297e-7, 5.877},  {110.0, 9.661e-8, 7.263},  {120.0, 2.438e-8, 9.473},
    {130.0, 8.484e-9, 12.636},  {140.0, 3.845e-9, 16.149}, {150.0, 2.070e-9, 22.523}, {180.0, 5.464e-10, 29.740},
    {200.0, 2.789e-10, 37.105}, {250.0, 7.248e-11, 45.546}, {300.0, 2.418e-11, 53.628}, {350.0, 9.518e-12, 53.298},
    {400.0, 3.725e-12, 58.515}, {450.0, 1.585e-12, 60.828}, {500.0, 6.967e-13, 63.822}, {600.0, 1.454e-13, 71.835},
    {700.0, 3.614e-14, 88.667}, {800.0, 1.170e-14, 124.64}, {900.0, 5.245e-15, 181.05}, {1000.0, 3.019e-15, 268.00},
}};

}  // namespace

// ------------------------------------------------------------------------------------------------ model

double GroArticulation::angle(SurfaceJoint joint) const {
  switch (joint) {
    case SurfaceJoint::kSolarArray1:
      return sa1_rad;
    case SurfaceJoint::kSolarArray2:
      return sa2_rad;
    case SurfaceJoint::kHgaBoom:
      return hga_boom_rad;
    case SurfaceJoint::kFixed:
      break;
  }
  return 0.0;
}

SurfaceModel::SurfaceModel(std::vector<SurfaceElement> elements) : elements_(std::move(elements)) {
  std::set<int> ids;
  for (auto& e : elements_) {
    const std::string who = "surface element " + std::to_string(e.id) + " (" + e.name + "): ";
    if (!ids.insert(e.id).second) {
      throw std::invalid_argument(who + "duplicate id");
    }
    if (!(e.area_m2 > 0.0) || !(e.area_listed_m2 > 0.0)) {
      throw std::invalid_argument(who + "area must be > 0");
    }
    if (e.shape != SurfaceShape::kSphere) {
      const double n = e.normal_ref_b.norm();
      if (!(std::fabs(n - 1.0) <= 0.01)) {
        throw std::invalid_argument(who + "normal is not unit within 1 %");
      }
      e.normal_ref_b /= n;
    }
    if (e.joint != SurfaceJoint::kFixed) {
      const double n = e.joint_axis_b.norm();
      if (!(std::fabs(n - 1.0) <= 1e-6)) {
        throw std::invalid_argument(who + "joint axis is not unit");
      }
      e.joint_axis_b /= n;
    }
    if (!(e.spec_refl >= 0.0) || !(e.diff_refl >= 0.0) || !(e.spec_refl + e.diff_refl <= 1.0 + 1e-12)) {
      throw std::invalid_argument(who + "need C_s >= 0, C_d >= 0, C_s + C_d <= 1");
    }
    if (!(e.drag_coeff >= 0.0)) {
      throw std::invalid_argument(who + "CD must be >= 0");
    }
    if (!e.centroid_ref_sc_m.allFinite() || !e.hinge_sc_m.allFinite()) {
      throw std::invalid_argument(who + "non-finite position");
    }
  }
}

const SurfaceElement& SurfaceModel::element(int id) const {
  for (const auto& e : elements_) {
    if (e.id == id) {
      return e;
    }
  }
  throw std::out_of_range("surface element " + std::to_string(id) + " not in the model");
}

PosedSurface SurfaceModel::pose(const SurfaceElement& e, const GroArticulation& art, const Eigen::Vector3d& cm_sc_m) {
  PosedSurface p;
  if (e.joint == SurfaceJoint::kFixed) {
    p.normal_b = e.normal_ref_b;
    p.r_cp_b_m = e.centroid_ref_sc_m - cm_sc_m;
    return p;
  }
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(art.angle(e.joint), e.joint_axis_b).toRotationMatrix();
  p.normal_b = rot * e.normal_ref_b;
  p.r_cp_b_m = e.hinge_sc_m + rot * (e.centroid_ref_sc_m - e.hinge_sc_m) - cm_sc_m;
  return p;
}

SurfaceModel SurfaceModel::load_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("app_b_surfaces: cannot open '" + path + "'");
  }
  static const std::array<const char*, 24> kColumns = {
      "id",    "name",      "type",      "area_listed_m2", "area_m2", "nx",      "ny",     "nz",
      "cx_m",  "cy_m",      "cz_m",      "joint",          "hx_m",    "hy_m",    "hz_m",   "ax",
      "ay",    "az",        "spec_refl", "diff_refl",      "absorb",  "cd",      "surface_class", "corrected"};
  std::map<std::string, std::size_t> col;
  std::vector<SurfaceElement> elements;
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') {
      continue;
    }
    const auto f = split_csv(t);
    if (!have_header) {
      for (std::size_t i = 0; i < f.size(); ++i) {
        col[f[i]] = i;
      }
      for (const char* c : kColumns) {
        if (col.find(c) == col.end()) {
          throw std::runtime_error("app_b_surfaces: header lacks column '" + std::string(c) + "'");
        }
      }
      if (f.size() != kColumns.size()) {
        throw std::runtime_error("app_b_surfaces: header has " + std::to_string(f.size()) + " columns, expected " +
                                 std::to_string(kColumns.size()));
      }
      have_header = true;
      continue;
    }
    if (f.size() != kColumns.size()) {
      throw std::runtime_error("app_b_surfaces: line " + std::to_string(line_no) + ": " + std::to_string(f.size()) +
                               " fields, expected " + std::to_string(kColumns.size()));
    }
    auto s = [&](const char* c) { return f[col.at(c)]; };
    auto num = [&](const char* c) { return parse_number(s(c), c, line_no); };
    SurfaceElement e;
    const double id = num("id");
    if (id != std::floor(id) || id < 0.0 || id > 1e6) {
      throw std::runtime_error("app_b_surfaces: line " + std::to_string(line_no) + ": bad id");
    }
    e.id = static_cast<int>(id);
    e.name = s("name");
    e.shape = parse_shape(s("type"), line_no);
    e.area_listed_m2 = num("area_listed_m2");
    e.area_m2 = num("area_m2");
    e.normal_ref_b = Eigen::Vector3d(num("nx"), num("ny"), num("nz"));
    e.centroid_ref_sc_m = Eigen::Vector3d(num("cx_m"), num("cy_m"), num("cz_m"));
    e.joint = parse_joint(s("joint"), line_no);
    e.hinge_sc_m = Eigen::Vector3d(num("hx_m"), num("hy_m"), num("hz_m"));
    e.joint_axis_b = Eigen::Vector3d(num("ax"), num("ay"), num("az"));
    e.spec_refl = num("spec_refl");
    e.diff_refl = num("diff_refl");
    const double absorb = num("absorb");
    if (std::fabs(absorb - (1.0 - e.spec_refl - e.diff_refl)) > 1e-9) {
      throw std::runtime_error("app_b_surfaces: line " + std::to_string(line_no) +
                               ": absorb != 1 - spec_refl - diff_refl");
    }
    e.drag_coeff = num("cd");
    e.surface_class = s("surface_class");
    e.corrected = s("corrected");
    elements.push_back(std::move(e));
  }
  if (!have_header) {
    throw std::runtime_error("app_b_surfaces: no header in '" + path + "'");
  }
  return SurfaceModel(std::move(elements));
}

std::string default_gro_surfaces_path() { return find_data_file("PIL_GRO_SURFACES", "data/gro/app_b_surfaces.csv"); }

// ------------------------------------------------------------------------------------------------ per element

ForceTorque element_aero(const SurfaceElement& e, const PosedSurface& p, double density_kg_m3,
                         const Eigen::Vector3d& v_rel_b) {
  ForceTorque out;
  const double v = v_rel_b.norm();
  if (!(v > 0.0) || !(density_kg_m3 > 0.0)) {
    return out;
  }
  const Eigen::Vector3d v_hat = v_rel_b / v;
  const double qoc = 0.5 * density_kg_m3 * v * v;                       // Eq 2-24
  const double c = std::clamp(p.normal_b.dot(v_hat), -1.0, 1.0);       // cos(ANGATK), Eq 2-25
  double parea = 0.0;
  switch (e.shape) {
    case SurfaceShape::kPlate:
      parea = c > 0.0 ? e.area_m2 * c : 0.0;                            // Eq 2-28
      break;
    case SurfaceShape::kCylinder:
      parea = e.area_m2 * std::sqrt(std::max(0.0, 1.0 - c * c));        // Eq 2-27
      break;
    case SurfaceShape::kSphere:
      parea = 0.25 * e.area_m2;                                         // Eq 2-26
      break;
  }
  out.force_b_N = -(e.drag_coeff * qoc * parea) * v_hat;                // Eq 2-29, along WIND = -v_hat
  out.torque_b_Nm = p.r_cp_b_m.cross(out.force_b_N);                    // Eq 2-30
  return out;
}

ForceTorque element_srp(const SurfaceElement& e, const PosedSurface& p, double pressure_N_m2,
                        const Eigen::Vector3d& sun_b) {
  ForceTorque out;
  const Eigen::Vector3d s = unit_or_zero(sun_b);
  if (!(pressure_N_m2 > 0.0) || s.isZero(0.0)) {
    return out;
  }
  const double cs = e.spec_refl;
  const double cd3 = e.diff_refl / 3.0;  // SOLC3
  const Eigen::Vector3d& n = p.normal_b;
  switch (e.shape) {
    case SurfaceShape::kPlate: {
      const double c = n.dot(s);  // cos(Theta), Eq 2-32
      if (c > 0.0) {
        out.force_b_N = -pressure_N_m2 * c * e.area_m2 * ((1.0 - cs) * s + 2.0 * (cs * c + cd3) * n);  // Eq 2-33
      }
      break;
    }
    case SurfaceShape::kCylinder: {
      const double c = std::clamp(n.dot(s), -1.0, 1.0);
      const double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
      out.force_b_N = -pressure_N_m2 * e.area_m2 *
                      (((1.0 + cs / 3.0) * sn + 0.5 * kPi * cd3) * s -
                       c * ((4.0 / 3.0) * cs * sn + 0.5 * kPi * cd3) * n);  // Eq 2-34
      break;
    }
    case SurfaceShape::kSphere:
      out.force_b_N = -pressure_N_m2 * e.area_m2 * (0.25 + cd3 / 3.0) * s;  // Eq 2-35
      break;
  }
  out.torque_b_Nm = p.r_cp_b_m.cross(out.force_b_N);  // Eq 2-36
  return out;
}

// ------------------------------------------------------------------------------------------------ whole model

ForceTorque aero_force_torque(const SurfaceModel& model, const GroArticulation& art, const Eigen::Vector3d& cm_sc_m,
                              double density_kg_m3, const Eigen::Vector3d& v_rel_b) {
  ForceTorque total;
  for (const auto& e : model.elements()) {
    const ForceTorque ft = element_aero(e, SurfaceModel::pose(e, art, cm_sc_m), density_kg_m3, v_rel_b);
    total.force_b_N += ft.force_b_N;
    total.torque_b_Nm += ft.torque_b_Nm;
  }
  return total;
}

ForceTorque srp_force_torque(const SurfaceModel& model, const GroArticulation& art, const Eigen::Vector3d& cm_sc_m,
                             const Eigen::Vector3d& sun_dir_b, double sun_distance_m, double sunlit_fraction,
                             double p_1au_N_m2) {
  ForceTorque total;
  const double f = std::clamp(sunlit_fraction, 0.0, 1.0);
  if (!(f > 0.0) || !(sun_distance_m > 0.0)) {
    return total;
  }
  const double au = kAstronomicalUnit / sun_distance_m;
  const double pressure = f * p_1au_N_m2 * au * au;
  for (const auto& e : model.elements()) {
    const ForceTorque ft = element_srp(e, SurfaceModel::pose(e, art, cm_sc_m), pressure, sun_dir_b);
    total.force_b_N += ft.force_b_N;
    total.torque_b_Nm += ft.torque_b_Nm;
  }
  return total;
}

Eigen::Vector3d residual_dipole_torque_body(const Eigen::Vector3d& m_b_Am2, const Eigen::Vector3d& b_b_T) {
  return m_b_Am2.cross(b_b_T);
}

double gro_shadow_function(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_dir_eci,
                           double earth_radius_m) {
  const double r = r_eci_m.norm();
  const Eigen::Vector3d s = unit_or_zero(sun_dir_eci);
  if (!(r > earth_radius_m) || s.isZero(0.0)) {
    return 1.0;  // inside the Earth or no Sun: no solar pressure
  }
  const Eigen::Vector3d to_earth = -r_eci_m / r;
  const double k = earth_radius_m / r;
  return to_earth.dot(s) - std::sqrt(1.0 - k * k);  // Eq 2-31
}

// ------------------------------------------------------------------------------------------------ atmosphere

double exponential_density_kg_m3(double altitude_m) {
  if (std::isnan(altitude_m)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double h_km = altitude_m * 1e-3;
  if (h_km <= 0.0) {
    return kExpTable[0].rho0;
  }
  std::size_t i = kExpTable.size() - 1;
  while (i > 0 && h_km < kExpTable[i].h0_km) {
    --i;
  }
  const ExpBand& b = kExpTable[i];
  if (i + 1 == kExpTable.size()) {
    return b.rho0 * std::exp(-(h_km - b.h0_km) / b.scale_km);  // above the last node: its scale height
  }
  // Between nodes: log-linear through the two node densities, so the density is continuous at every
  // node. The table's own scale heights leave jumps of up to a few 1e-5 there (rounded rho0), and an orbit
  // sitting on a node (350 km) flips bands on round-off, which made the AMB step control flap (D-058).
  const ExpBand& u = kExpTable[i + 1];
  const double f = (h_km - b.h0_km) / (u.h0_km - b.h0_km);
  return b.rho0 * std::pow(u.rho0 / b.rho0, f);
}

double atmosphere_density_kg_m3(const AtmosphereConfig& config, double altitude_m) {
  if (config.density_override_kg_m3.has_value()) {
    return *config.density_override_kg_m3;
  }
  return config.density_scale * exponential_density_kg_m3(altitude_m);
}

// ------------------------------------------------------------------------------------------------ all together

GroSurfaceTorques gro_surface_torques(const SurfaceModel& model, const GroSurfaceTorqueConfig& config,
                                      const GroSurfaceInputs& in) {
  GroSurfaceTorques out;
  const Eigen::Quaterniond q = in.q_ib.normalized();
  const Eigen::Quaterniond q_bi = q.conjugate();

  Eigen::Vector3d v_air_eci = in.v_eci_m_s;
  if (config.corotating_atmosphere) {
    v_air_eci -= Eigen::Vector3d(0.0, 0.0, kEarthRotationRadPerS).cross(in.r_eci_m);
  }
  const Eigen::Vector3d v_b = q_bi * v_air_eci;
  out.density_kg_m3 = atmosphere_density_kg_m3(config.atmosphere, in.r_eci_m.norm() - config.earth_radius_m);
  out.dynamic_pressure_Pa = 0.5 * out.density_kg_m3 * v_b.squaredNorm();
  const ForceTorque aero = aero_force_torque(model, in.articulation, config.cm_sc_m, out.density_kg_m3, v_b);
  out.aero_force_b_N = aero.force_b_N;
  out.aero_Nm = aero.torque_b_Nm;

  const Eigen::Vector3d sun_b = q_bi * in.sun_dir_eci;
  const ForceTorque srp = srp_force_torque(model, in.articulation, config.cm_sc_m, sun_b, in.sun_distance_m,
                                           in.sunlit_fraction, config.p_1au_N_m2);
  out.srp_force_b_N = srp.force_b_N;
  out.srp_Nm = srp.torque_b_Nm;

  out.residual_dipole_Nm = residual_dipole_torque_body(config.residual_dipole_b_Am2, q_bi * in.b_eci_T);
  return out;
}

}  // namespace sim
