// Fifth-order variable-step Adams-Bashforth predictor / Adams-Moulton corrector (PECE), generic over a state vector.
//
// Seed 000 Sec 4.2.1 (digest B_sec4_truth.md sec 2). Requirements GRO-4.1.1-R6, GRO-4.2.1.1-R1..R4,
// GRO-4.2.1.3-R1, GRO-4.2.1.4-R1, GRO-4.2.1.5-R1..R6.
//
// Method (backward differences of the derivative y', difference table D = [y'_n, grad y'_n, ..., grad^4 y'_n]):
//   P  y_p  = y_n + h (1 + 1/2 grad + 5/12 grad^2 + 3/8 grad^3 + 251/720 grad^4) y'_n          (4-2)
//   E  y'_p = f(t_n + h, y_p)                                                                 (4-4)
//   C  y_c  = y_p + 251/720 h (y'_p - sum_{i=0..4} grad^i y'_n)                               (4-5)
//   E  y'_{n+1} = f(t_n + h, y_c), then the table is rolled (PECE; the seed leaves PEC/PECE open, digest 2.5).
// Local error estimate (Milne; not in the seed, digest 2.6): LTE = -27/502 (y_c - y_p). With the weighted max
// norm err = max_i |LTE_i| / (abs_tol_i + rel_tol max(|y_n,i|, |y_c,i|)):
//   err > 1               -> the step is rejected, the interval is halved with matrix (4-27), and the step retried;
//   err < double_threshold -> after the step the interval is doubled with matrix (4-28), if the frame rules allow.
//
// Step-size rules (4.2.1.5): h = H / 2^K with H the minor frame (the control-torque update period, 1 s for GRO),
// K = k_min..k_max (k_min >= 0: the maximum step is H or the user's smaller maximum; k_max <= 30). Position inside
// a frame is an integer count of H / 2^30 ticks, so every frame ends exactly on a step and times do not drift.
// Doubling needs an even number of steps left in the frame, and min_steps_before_double accepted steps at the
// current h. At K = k_max halving stops, the step is accepted anyway (counted in halvings_refused) and the run
// continues (GRO-4.2.1.5-R4). Not implemented: K < 0 (the seed's "no maximum step" case, steps spanning several
// frames), since GRO has a maximum step equal to H (GRO-4.2.1.5-R1).
//
// Startup and restart (not in the seed, digest 2.10): restart(t, y) rebuilds the difference table from scratch
// at the current K. Default: the history y'(t - h), ..., y'(t - 4h) is obtained by integrating the (new) derivative
// function BACKWARD from (t, y) with RK4; the state y(t) itself is kept exactly and the integrator stays at t, so
// a restart costs no simulated time and the table describes the smooth continuation of the new dynamics (a
// torque step at a frame boundary is then integrated without the 0.5 h dN error of an unreset table, digest
// 2.11). Option Startup::kForward (for derivatives that cannot be evaluated before t, e.g. profile data that
// start at t): 4 RK4 intervals forward at K' = max(K, 2), which stay inside the first frame; the step then grows
// again by doubling (with variable_step off it stays at K'). Each RK4 interval is computed with m and 2m substeps (m = startup_substeps first) and m is
// doubled until the Richardson estimate (y_2m - y_m)/15 meets the step tolerance.
// rebase_derivative() is the cheap alternative (1 or 2 evaluations): y'_n is re-evaluated with the changed
// derivative and the history is shifted by the jump d; with first_order (default) grad y'_n also gains h J d
// (J d by a directional difference), which is the backward continuation of the new dynamics to first order.
// It is meant for inputs that change by a constant at the boundary (held torques); what remains is a kink
// error of second order in h J (O(h^3 J^2 d) in y), against 0.5 h d for doing nothing. The error test also catches an unhandled jump: it
// then halves, possibly down to k_max, which is accurate but expensive.
// Partial steps (4.2.1.4): state_at(t) evaluates (4-26) with c0..c4 (c5 needs grad^5, which a 5-entry table does
// not hold) for t in [t_n, t_n + h]; integrate_to(t_out) steps the grid to the last grid point <= t_out and returns
// y(t_out) from a partial step, so any output time is hit exactly without disturbing the step sequence.
//
// Units: whatever the derivative function uses (the GRO model: s, SI). Time is passed to f as
// t_origin + H (frame + ticks / 2^30); keep t_origin small (seconds since a scenario epoch) for precision.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>

namespace sim {

/// Derivative callback y' = f(t, y); must return a vector of the size of y.
using OdeFunction = std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& y)>;

struct AmbConfig {
  enum class Startup { kBackward, kForward };

  double frame_s = 1.0;         ///< H, the minor frame (s); GRO-4.2.1.5-R1/R3: 1 s
  double max_step_s = 0.0;      ///< user maximum step (s); <= 0 means H. Gives k_min = ceil(log2(H / max_step))
  int k_initial = 0;            ///< K at the first start (h = H / 2^K)
  int k_max = 30;               ///< halving stops here (GRO-4.2.1.5-R4: 2^K < 2^31 - 1); clamped to 0..30
  bool variable_step = true;    ///< false: fixed h = H / 2^k_initial, no halving or doubling
  double rel_tol = 1e-12;       ///< local error tolerance, relative part
  double abs_tol = 1e-12;       ///< local error tolerance, absolute part (all components)
  Eigen::VectorXd abs_tol_vec;  ///< per-component absolute tolerance; used instead of abs_tol when sized like y
  double double_threshold = 1.0 / 128.0;  ///< double when err < this (local error ~ h^6: doubling multiplies by 64)
  int min_steps_before_double = 5;  ///< accepted steps at the current h (or since restart) before doubling
  Startup startup = Startup::kBackward;
  int startup_substeps = 1;     ///< initial RK4 substeps per startup interval (refined until the error meets tol)
};

struct AmbCounters {
  std::uint64_t steps = 0;             ///< accepted AMB steps
  std::uint64_t rejected = 0;          ///< steps rejected on the error test (each followed by a halving)
  std::uint64_t halvings = 0;          ///< interval halvings (matrix 4-27)
  std::uint64_t doublings = 0;         ///< interval doublings (matrix 4-28)
  std::uint64_t halvings_refused = 0;  ///< error test failed at K = k_max; step accepted anyway
  std::uint64_t restarts = 0;          ///< full restarts (difference table rebuilt, incl. the first start)
  std::uint64_t rebases = 0;           ///< rebase_derivative() calls
  std::uint64_t partial_steps = 0;     ///< partial-step evaluations (4-26)
  std::uint64_t evaluations = 0;       ///< derivative function calls (all: startup, P-E, C-E, rebases)
  std::uint64_t startup_evaluations = 0;  ///< of which spent in restarts
};

class AmbIntegrator {
 public:
  /// Coefficients of the seed, exposed for verification (V-INT-1).
  static constexpr double kAb[5] = {1.0, 1.0 / 2.0, 5.0 / 12.0, 3.0 / 8.0, 251.0 / 720.0};  ///< (4-2)
  static constexpr double kAmLast = 251.0 / 720.0;                                        ///< (4-5)
  static constexpr double kMilne = 27.0 / 502.0;  ///< |C_AM| / (C_AB - C_AM), C_AB = 95/288, C_AM = -3/160
  static constexpr int kKLimit = 30;              ///< largest K (2^30 steps per frame)

  /// (4-27): d_new = M_half d for d = [grad, grad^2, grad^3, grad^4]^T.
  static Eigen::Matrix4d halving_matrix();
  /// (4-28): d_new = M_2 d.
  static Eigen::Matrix4d doubling_matrix();
  /// (4-26) coefficients c0..c4 of the partial step for fraction p of the step.
  static Eigen::Matrix<double, 5, 1> partial_step_coefficients(double p);

  AmbIntegrator(OdeFunction f, const AmbConfig& config = AmbConfig{});

  /// Replace the derivative function (e.g. new control torques). Call restart() or rebase_derivative() after it.
  void set_function(OdeFunction f) { f_ = std::move(f); }
  /// Replace the per-component absolute tolerance (e.g. before a restart with a state that grew).
  void set_abs_tol_vec(const Eigen::VectorXd& abs_tol) { config_.abs_tol_vec = abs_tol; }

  /// (Re)start at (t, y): new frame origin t, difference table rebuilt at the current K (k_initial the first
  /// time; `k >= 0` forces K). Throws std::invalid_argument on a bad y or K.
  void restart(double t, const Eigen::VectorXd& y, int k = -1);
  /// Re-evaluate y'_n with the current function and shift the history by the jump; with `first_order` also
  /// correct grad y'_n by h J jump (one more evaluation; see header).
  void rebase_derivative(bool first_order = true);

  /// One accepted step (with any halvings it needs); the frame origin must have been set by restart().
  void step();
  /// Steps until the next frame boundary (at least one step; from a boundary: one whole frame).
  void advance_frame();
  /// Steps the grid to the last grid point <= t_out and returns y(t_out) (partial step when not on the grid).
  /// Throws std::invalid_argument when t_out < t().
  Eigen::VectorXd integrate_to(double t_out);
  /// y at t in [t(), t() + h()] from the partial-step formula (4-26); y() at t == t().
  Eigen::VectorXd state_at(double t);

  double t() const;                    ///< time of the current grid point (s)
  const Eigen::VectorXd& y() const { return y_; }
  Eigen::VectorXd derivative() const;  ///< y'_n (first column of the table)
  const Eigen::MatrixXd& difference_table() const { return table_; }  ///< n x 5: y'_n, grad y'_n .. grad^4 y'_n
  double h() const;                    ///< current step (s)
  int k() const { return k_; }
  int k_min() const { return k_min_; }
  std::int64_t frame() const { return frame_; }          ///< whole frames since the last restart
  std::int64_t steps_left_in_frame() const;               ///< integer, at the current h
  double frame_start() const;                             ///< start time of the current frame (s)
  bool started() const { return started_; }
  double last_error() const { return last_err_; }         ///< weighted error of the last accepted step
  const AmbCounters& counters() const { return counters_; }
  const AmbConfig& config() const { return config_; }

 private:
  static constexpr std::int64_t kTicksPerFrame = std::int64_t{1} << kKLimit;

  Eigen::VectorXd eval(double t, const Eigen::VectorXd& y, bool startup);
  Eigen::VectorXd rk4(double t, const Eigen::VectorXd& y, double dt, int substeps);
  Eigen::VectorXd rk4_checked(double t, const Eigen::VectorXd& y, double dt);
  void build_table(const Eigen::VectorXd* f_history);  // f_history[0] = y'_n ... f_history[4] = y'_{n-4}
  void halve();
  void do_double();
  double error_norm(const Eigen::VectorXd& lte, const Eigen::VectorXd& y0, const Eigen::VectorXd& y1) const;
  std::int64_t step_ticks() const { return std::int64_t{1} << (kKLimit - k_); }
  double time_at(std::int64_t frame, std::int64_t ticks) const;

  OdeFunction f_;
  AmbConfig config_;
  int k_min_ = 0;
  int k_max_ = kKLimit;
  int k_ = 0;
  bool started_ = false;
  double t_origin_ = 0.0;
  std::int64_t frame_ = 0;
  std::int64_t ticks_ = 0;
  int steps_at_h_ = 0;
  double last_err_ = 0.0;
  Eigen::VectorXd y_;
  Eigen::MatrixXd table_;  // n x 5
  AmbCounters counters_;
};

}  // namespace sim
