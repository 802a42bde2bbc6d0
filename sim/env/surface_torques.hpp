// GRO external torques from the App. B surface model: aerodynamic, solar radiation pressure, residual dipole.
//
// Seed 000 Sec 2.2.5.1 (aerodynamic torque, Eqs 2-24..2-30), Sec 2.2.5.2 (solar pressure torque, shadow test 2-31,
// Eqs 2-32..2-36), Sec 2.2.5.4 (residual dipole, Eq 2-38), Sec 2.2.5.5 (each torque output separately) and
// App. B, Table B-1 (the 21-element surface model, data/gro/app_b_surfaces.csv, corrections in data/gro/README.md).
// Requirements: GRO-2.1.1-R2, GRO-2.1.2-R3, GRO-2.2.5.1-R1, GRO-2.2.5.2-R1, GRO-2.2.5.4-R1, GRO-2.2.5.5-R1, GRO-B-R1.
// Gravity gradient (Eq 2-37) is env/gravity_gradient.hpp and is not repeated here.
//
// Element model (Sec 2.2.5.1): plates (one-sided, outward normal n), cylinders (n = axis of symmetry, entered
// area = D * L), spheres (no normal, entered area = 4 pi r^2). For each element, R = centroid - CM (body, m).
//
// Aerodynamic (free-molecular, force along the wind, no lift), v = velocity relative to the atmosphere (body), v_hat
// its direction, WIND = -v_hat, q = 1/2 rho |v|^2 (Eq 2-24), c = n . v_hat = cos(ANGATK) (Eq 2-25):
//   plate     PAREA = A c if c > 0, else the element contributes nothing          (2-28)
//   cylinder  PAREA = A sqrt(1 - c^2)                                             (2-27)
//   sphere    PAREA = A / 4                                                       (2-26)
//   F = -CD q PAREA v_hat  (2-29),   T = R x F  (2-30),   T_aero = sum over elements.
// Velocity: the seed uses the inertial spacecraft velocity (atmosphere co-rotation not modelled); an option
// subtracts omega_E x r (GroSurfaceTorqueConfig::corotating_atmosphere, default off = the seed).
//
// Atmosphere (the seed's Jacchia model with 95th-percentile MSFC 1977 F10.7 / Ap is NOT implemented): piecewise
// exponential rho(h) = rho0 exp(-(h - h0) / H) with (h0, rho0, H) from Vallado, Fundamentals of Astrodynamics and
// Applications, 4th ed., Table 8-4, p. 567 (CIRA-72 based, mean solar activity), 0..1000 km, band chosen by h0 <= h < next h0; above
// 1000 km the last band is extrapolated, below 0 km the sea-level value 1.225 kg/m^3 is returned. 350 km: 9.518e-12,
// 450 km: 1.585e-12 kg/m^3. A user override (fixed density) and a multiplier stand in for solar-activity levels.
//
// Solar radiation pressure (Eqs 2-32..2-36), s = unit spacecraft-to-Sun vector (body), c = n . s = cos(Theta),
// P = SOLC1 = P_1AU (1 AU / d)^2 with P_1AU = 4.56e-6 N/m^2 (Wertz), C_s = SOLC2 (specular), C_d = 3 SOLC3 (diffuse),
// C_a = 1 - C_s - C_d (absorbed):
//   plate     c > 0:  F = -P A c { (1 - C_s) s + 2 (C_s c + C_d / 3) n }          (2-33), else 0
//   cylinder  F = -P A { [(1 + C_s/3) sin(Theta) + (pi/2)(C_d/3)] s
//                        - c [(4/3) C_s sin(Theta) + (pi/2)(C_d/3)] n }           (2-34)
//   sphere    F = -P A (1/4 + C_d/9) s                                            (2-35)
//   T = R x F (2-36), multiplied by the sunlit fraction f (0 = umbra, 1 = full Sun; the seed's test 2-31 is binary:
//   gro_shadow_function() below, f = 0 when it is > 0).
// NOT modelled (say so): self-shadowing of one element by another (the seed: "shadowing by the solar panels is not
// addressed"), for both the flow and the sunlight; multiple reflections; Earth albedo / infrared pressure; lift and
// specular molecular reflection in the aerodynamic model.
//
// Residual dipole (Eq 2-38): T = m x B_body, m in A m^2 (BCS), B in tesla, T in N m.
//
// Moving parts (GRO-B-R1): each element has a joint (fixed, sa1, sa2, hga). With angle a the element is rotated
// about the joint axis u through the hinge h:  n = R(u, a) n_ref,  c = h + R(u, a) (c_ref - h). The table uses
// u = -Y_B for all three joints, which gives Table B-1's (cos w, 0, sin w) for the arrays and (sin @, 0, -cos @)
// for the HGA boom with the centroids on the boom line. The HGA dish elements follow the boom angle @ only, as in
// Table B-1 (the az/el gimbal angles do not turn them).
//
// Frames: body = BCS (App. A.2.1), axes parallel to the S/C coordinates (App. A.2.2) in which the table is given.
// Attitude: q_ib (sim/core/attitude.hpp), v_b = conj(q_ib) * v_eci, i.e. the seed's [A] (GCI -> BCS) is
// q_ib.toRotationMatrix().transpose(). Units: SI (m, m^2, m/s, kg/m^3, N, N m, T, A m^2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "env/orbit.hpp"
#include "env/sun.hpp"

namespace sim {

constexpr double kSolarPressure1AuNm2 = 4.56e-6;  ///< N/m^2, absorbing surface normal to the Sun at 1 AU
/// @ default: the 49.7423 deg HGA reference rotation about Y_B (App. A.10); gives the boom (0.76315, 0, -0.64623).
constexpr double kGroHgaBoomDefaultRad = 49.7423 * 0.017453292519943295;
constexpr double kEarthRotationRadPerS = 7.292115e-5;  ///< rad/s (for the optional co-rotating atmosphere)

enum class SurfaceShape { kPlate, kCylinder, kSphere };
enum class SurfaceJoint { kFixed, kSolarArray1, kSolarArray2, kHgaBoom };

/// One element of the surface model, at joint angle 0 (see the file comment).
struct SurfaceElement {
  int id = 0;
  std::string name;
  SurfaceShape shape = SurfaceShape::kPlate;
  double area_listed_m2 = 0.0;  ///< Table B-1 as printed
  double area_m2 = 0.0;         ///< used by the equations (cylinder: D * L)
  Eigen::Vector3d normal_ref_b = Eigen::Vector3d::UnitX();    ///< unit (plate normal / cylinder axis; sphere: unused)
  Eigen::Vector3d centroid_ref_sc_m = Eigen::Vector3d::Zero(); ///< S/C coordinates
  SurfaceJoint joint = SurfaceJoint::kFixed;
  Eigen::Vector3d hinge_sc_m = Eigen::Vector3d::Zero();       ///< point on the joint axis (S/C coordinates)
  Eigen::Vector3d joint_axis_b = -Eigen::Vector3d::UnitY();   ///< unit; positive angle = right hand about it
  double spec_refl = 0.0;   ///< C_s = SOLC2
  double diff_refl = 0.0;   ///< C_d = 3 SOLC3
  double drag_coeff = 2.2;  ///< CD
  std::string surface_class;
  std::string corrected;    ///< OCR corrections applied to this row (data/gro/README.md), empty if none
  double absorb() const { return 1.0 - spec_refl - diff_refl; }
};

/// Joint angles of the moving parts (rad).
struct GroArticulation {
  double sa1_rad = 0.0;                          ///< omega1: SA1 active normal from +X_B toward +Z_B
  double sa2_rad = 0.0;                          ///< omega2
  double hga_boom_rad = kGroHgaBoomDefaultRad;   ///< @: HGA boom from -Z_B toward +X_B
  double angle(SurfaceJoint joint) const;
};

/// An element placed for given joint angles and CM: unit normal (body) and R = centroid - CM (body, m).
struct PosedSurface {
  Eigen::Vector3d normal_b = Eigen::Vector3d::UnitX();
  Eigen::Vector3d r_cp_b_m = Eigen::Vector3d::Zero();
};

struct ForceTorque {
  Eigen::Vector3d force_b_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_b_Nm = Eigen::Vector3d::Zero();
};

class SurfaceModel {
 public:
  SurfaceModel() = default;
  /// Validates and normalizes: unique ids, area > 0, |normal| within 1 % of 1 (then normalized), unit joint axis for
  /// moving elements, 0 <= C_s, C_d, C_s + C_d <= 1, CD >= 0. Throws std::invalid_argument.
  explicit SurfaceModel(std::vector<SurfaceElement> elements);

  /// Loads the CSV of data/gro/app_b_surfaces.csv (format in data/gro/README.md). Throws std::runtime_error on a
  /// missing file or malformed row (with the line number), std::invalid_argument on invalid values.
  static SurfaceModel load_csv(const std::string& path);

  const std::vector<SurfaceElement>& elements() const { return elements_; }
  /// Element by id; throws std::out_of_range.
  const SurfaceElement& element(int id) const;

  /// Normal and moment arm of one element for the joint angles and the CM (S/C coordinates, m).
  static PosedSurface pose(const SurfaceElement& e, const GroArticulation& art, const Eigen::Vector3d& cm_sc_m);

 private:
  std::vector<SurfaceElement> elements_;
};

/// Path of the shipped table: $PIL_GRO_SURFACES if set and non-empty; else <source tree>/data/gro/app_b_surfaces.csv
/// located from this file's compile-time path; else the first data/gro/app_b_surfaces.csv walking up from the
/// working directory. Throws std::runtime_error if none exists.
std::string default_gro_surfaces_path();

// ------------------------------------------------------------------------------------------------ per element

/// Aerodynamic force and torque of one element (Eqs 2-25..2-30). v_rel_b: velocity relative to the air (body, m/s).
ForceTorque element_aero(const SurfaceElement& e, const PosedSurface& p, double density_kg_m3,
                         const Eigen::Vector3d& v_rel_b);

/// SRP force and torque of one element (Eqs 2-32..2-36), lit (no shadow factor). sun_b: unit S/C-to-Sun (body).
ForceTorque element_srp(const SurfaceElement& e, const PosedSurface& p, double pressure_N_m2,
                        const Eigen::Vector3d& sun_b);

// ------------------------------------------------------------------------------------------------ whole model

/// Sum over the elements (Eq 2-30). A zero velocity or density gives zero.
ForceTorque aero_force_torque(const SurfaceModel& model, const GroArticulation& art, const Eigen::Vector3d& cm_sc_m,
                              double density_kg_m3, const Eigen::Vector3d& v_rel_b);

/// Sum over the elements (Eq 2-36), P = p_1au (1 AU / sun_distance)^2, times sunlit_fraction (clamped to 0..1).
/// sun_dir_b need not be unit (zero -> no force).
ForceTorque srp_force_torque(const SurfaceModel& model, const GroArticulation& art, const Eigen::Vector3d& cm_sc_m,
                             const Eigen::Vector3d& sun_dir_b, double sun_distance_m = kAstronomicalUnit,
                             double sunlit_fraction = 1.0, double p_1au_N_m2 = kSolarPressure1AuNm2);

/// Eq 2-38 with the field already in body axes: T = m x B (N m; m in A m^2, B in T).
Eigen::Vector3d residual_dipole_torque_body(const Eigen::Vector3d& m_b_Am2, const Eigen::Vector3d& b_b_T);

/// Seed shadow test, Eq 2-31: SHADOW = (R_hat . PSUN_hat) - sqrt(1 - (Re / |SCTE|)^2), R_hat = S/C-to-Earth unit,
/// PSUN_hat = S/C-to-Sun unit (taken parallel to sun_dir_eci), |SCTE| = |r|. > 0: in shadow (no SRP); < 0: sunlit.
double gro_shadow_function(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_dir_eci,
                           double earth_radius_m = kEarthRadius);

// ------------------------------------------------------------------------------------------------ atmosphere

/// Vallado Table 8-4 density (kg/m^3) at geometric altitude altitude_m: the node values, log-linear between
/// nodes (continuous, D-058), the last scale height above 1000 km. NaN -> NaN.
double exponential_density_kg_m3(double altitude_m);

struct AtmosphereConfig {
  std::optional<double> density_override_kg_m3;  ///< if set: this density at every altitude
  double density_scale = 1.0;                     ///< multiplies the table (e.g. for high solar activity)
};

/// Density from the configuration: the override if set, else scale * exponential_density_kg_m3(h).
double atmosphere_density_kg_m3(const AtmosphereConfig& config, double altitude_m);

// ------------------------------------------------------------------------------------------------ all together

struct GroSurfaceTorqueConfig {
  Eigen::Vector3d cm_sc_m = Eigen::Vector3d::Zero();             ///< CM in S/C coordinates (seed: not given)
  AtmosphereConfig atmosphere;
  double p_1au_N_m2 = kSolarPressure1AuNm2;                      ///< SOLC1 at 1 AU
  bool corotating_atmosphere = false;                            ///< false = seed (inertial velocity)
  Eigen::Vector3d residual_dipole_b_Am2 = Eigen::Vector3d::Zero(); ///< m of Eq 2-38 (BCS)
  double earth_radius_m = kEarthRadius;                          ///< for the altitude |r| - Re (spherical Earth)
};

struct GroSurfaceInputs {
  Eigen::Quaterniond q_ib = Eigen::Quaterniond::Identity();  ///< v_i = q_ib * v_b
  Eigen::Vector3d r_eci_m = Eigen::Vector3d::Zero();          ///< Earth-to-S/C position (GCI)
  Eigen::Vector3d v_eci_m_s = Eigen::Vector3d::Zero();        ///< inertial velocity (GCI)
  Eigen::Vector3d sun_dir_eci = Eigen::Vector3d::UnitX();     ///< S/C-to-Sun direction (GCI; need not be unit)
  double sun_distance_m = kAstronomicalUnit;                  ///< S/C-to-Sun distance
  double sunlit_fraction = 1.0;                               ///< 0 umbra .. 1 full Sun (e.g. sim::Eclipse)
  Eigen::Vector3d b_eci_T = Eigen::Vector3d::Zero();          ///< geomagnetic field (GCI, tesla)
  GroArticulation articulation;
};

/// Each torque separately (GRO-2.2.5.5-R1), body axes.
struct GroSurfaceTorques {
  Eigen::Vector3d aero_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d srp_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d residual_dipole_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero_force_b_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d srp_force_b_N = Eigen::Vector3d::Zero();
  double density_kg_m3 = 0.0;
  double dynamic_pressure_Pa = 0.0;  ///< QOC, Eq 2-24
};

GroSurfaceTorques gro_surface_torques(const SurfaceModel& model, const GroSurfaceTorqueConfig& config,
                                      const GroSurfaceInputs& in);

}  // namespace sim
