#include "solver/time/newton_krylov_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/status/status_macros.h"
#include "solver/time/jacobian_perturbation.h"

namespace dynderiv::time {

using flow::kVars;

NewtonKrylovSolver::NewtonKrylovSolver(flow::ResidualEvaluator& residual,
                                       const NewtonKrylovOptions& options)
    : residual_(residual),
      block_(residual.block()),
      options_(options),
      line_(residual, options.line),
      fgmres_(kVars * residual.block().CellCount(), options.krylov_dimension),
      newton_(options.newton_switch <= 0.0),
      linear_tolerance_(options.linear_tolerance),
      starting_(options.newton_switch <= 0.0) {
  const int ci = block_.ci(), cj = block_.cj(), ck = block_.ck();
  stored_of_.reserve(block_.CellCount());
  volume_.reserve(block_.CellCount());
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        stored_of_.push_back(block_.Cell(i, j, k));
        volume_.push_back(block_.Volume(i, j, k));
      }
    }
  }
  diagonal_.assign(volume_.size(), 0.0);
  const size_t stored = size_t(kVars * block_.StoredCells());
  for (auto* v :
       {&r_, &u_perturbed_, &r_perturbed_, &stored_in_, &stored_out_}) {
    v->assign(stored, 0.0);
  }
  b_.assign(size_t(kVars * block_.CellCount()), 0.0);
  x_.assign(b_.size(), 0.0);
}

void NewtonKrylovSolver::Gather(const std::vector<double>& stored,
                                std::vector<double>& compact,
                                bool per_volume) const {
  const int64_t cells = static_cast<int64_t>(stored_of_.size());
#pragma omp parallel for schedule(dynamic, 1024)
  for (int64_t c = 0; c < cells; ++c) {
    const double w = per_volume ? 1.0 / volume_[c] : 1.0;
    for (int v = 0; v < kVars; ++v) {
      compact[kVars * c + v] = w * stored[kVars * stored_of_[c] + v];
    }
  }
}

void NewtonKrylovSolver::Scatter(const std::vector<double>& compact,
                                 std::vector<double>& stored,
                                 bool times_volume) const {
  const int64_t cells = static_cast<int64_t>(stored_of_.size());
#pragma omp parallel for schedule(dynamic, 1024)
  for (int64_t c = 0; c < cells; ++c) {
    const double w = times_volume ? volume_[c] : 1.0;
    for (int v = 0; v < kVars; ++v) {
      stored[kVars * stored_of_[c] + v] = w * compact[kVars * c + v];
    }
  }
}

void NewtonKrylovSolver::ApplyJacobian(const std::vector<double>& v,
                                       std::vector<double>& out) {
  const double v_rms = std::sqrt(ChunkedDot(v, v) / double(v.size()));
  if (!(v_rms > 0.0)) {
    std::fill(out.begin(), out.end(), 0.0);
    return;
  }
  // The step of Knoll & Keyes (2004, eq. 14 in RMS form): a relative
  // perturbation of √ε_machine, balancing truncation against round-off.
  // Shrunk where the step would empty a cell (jacobian_perturbation.h).
  const double eps = PerturbKeepingPositivity(
      residual_.gas(), *u_, v, stored_of_,
      std::sqrt(std::numeric_limits<double>::epsilon()) *
          std::max(1.0, u_rms_) / v_rms,
      u_perturbed_);
  const int64_t cells = static_cast<int64_t>(stored_of_.size());
  // The evaluator's wall pressures are this state's until the next
  // Evaluate; the load test reads them, 1e-8 off the iteration's own.
  residual_.Evaluate(u_perturbed_, r_perturbed_);
  AddPhysicalTimeTerms(block_, physical_, u_perturbed_, r_perturbed_);
#pragma omp parallel for schedule(dynamic, 1024)
  for (int64_t c = 0; c < cells; ++c) {
    const int64_t s = stored_of_[c];
    for (int m = 0; m < kVars; ++m) {
      out[kVars * c + m] = (r_perturbed_[kVars * s + m] - r_[kVars * s + m]) /
                               (eps * volume_[c]) +
                           diagonal_[c] * v[kVars * c + m];
    }
  }
}

absl::StatusOr<IterationReport> NewtonKrylovSolver::Iterate(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  last_was_start_ = starting_ && physical == nullptr;
  if (last_was_start_) return StartIterate(u, cfl);
  if (newton_) {
    ASSIGN_OR_RETURN(const double residual,
                     EvaluateDualTimeResidual(residual_, physical, u, r_));
    // Newton slower than the line iterations it replaced, and stalled as
    // they were when it took over (above the switch's factor), twice
    // running (the minmod limiter's kinks can hold a difference-quotient
    // Newton step at a floor the relaxation gets below): back to them for
    // the rest of the step. Judged per iteration, not per unit of work:
    // Newton speeds up as it converges, and where the switch came from the
    // goal the line iterations could not make the cap anyway. The line
    // iterations' mean rate alone was too strict a bar: their first
    // iterations are the fast ones, and on the blunt cone Newton at 0.72–0.8
    // an iteration went back to line iterations at 0.88, 5 steps capped.
    const double bar = std::max(line_rate_, options_.newton_switch);
    slow_newton_ = line_rate_ > 0.0 && newton_iterations_ >= 2 &&
                           residual > bar * last_residual_
                       ? slow_newton_ + 1
                       : 0;
    if (slow_newton_ < 2) {
      last_was_newton_ = true;
      return NewtonIterate(u, cfl, physical, residual);
    }
    RevertToLineIterations();
  }
  last_was_newton_ = false;
  ASSIGN_OR_RETURN(IterationReport report, line_.Iterate(u, cfl, physical));
  last_cfl_ = cfl;
  if (reverted_) return report;
  recent_.push_back(report.residual);
  const size_t n = recent_.size();
  // Too slow to reach the goal by the cap at the rate of the last three,
  // or stalled (less than the switch's factor per iteration) with more
  // line iterations to the goal than one Newton iteration costs: Newton
  // from the next iteration on, with a fresh preconditioner at its own
  // CFL. (The first step after a steady start is the usual slow one: no
  // extrapolated start, and a drop measured from its own first residual.)
  if (n >= 4 && report.residual > 0.0) {
    const double rate3 = report.residual / recent_[n - 4];
    const bool stalled = rate3 > std::pow(options_.newton_switch, 3);
    bool too_slow = stalled;
    if (target_residual_ > 0.0) {
      // Line iterations to the goal at that rate (none once it is met,
      // unbounded where the residual does not fall).
      double needed = 0.0;
      if (report.residual > target_residual_) {
        needed = rate3 >= 1.0
                     ? INFINITY
                     : 3.0 * std::log(report.residual / target_residual_) /
                           -std::log(rate3);
      }
      // A Newton iteration costs about 1 + krylov_dimension line
      // iterations (each Krylov vector a residual and a line solve): on the
      // 172k-cell ANSR grid 1.5 s against 0.14 s. Stalled at 0.9 but 9
      // line iterations from the goal, Newton took the step 1.4 orders
      // past it in 7 iterations (10 s where the line iterations needed
      // 1.3 s).
      const double newton_cost = 1.0 + options_.krylov_dimension;
      too_slow = needed > double(iterations_left_ - 1) ||
                 (stalled && needed > newton_cost);
    }
    if (too_slow) {
      newton_ = true;
      since_refresh_ = -1;
      // The bar Newton must clear: the line iterations' mean rate over the
      // step (not the last three, which a passing rise can put above 1).
      line_rate_ = std::min(1.0, std::pow(report.residual / recent_.front(),
                                          1.0 / double(n - 1)));
    }
  }
  return report;
}

absl::StatusOr<IterationReport> NewtonKrylovSolver::NewtonIterate(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical,
    double residual) {
  IterationReport report;
  report.residual = residual;
  ++newton_iterations_;
  if (first_residual_ <= 0.0) {
    // The evolution is measured from the step's first residual, the line
    // iterations' too: from its own first, Newton took over at the line
    // iterations' CFL, where a Newton step is one more pseudo-time step
    // (the demo's first step: 1.0 and 0.93 an iteration at CFL 20, back to
    // line iterations, the cap at 3.47 of 3.5 orders).
    // A steady solve measures from its largest residual (see
    // PseudoTimeControls): from a round-off first one the growth would
    // hold the CFL at its floor.
    first_residual_ = recent_.empty() ? report.residual : recent_.front();
    if (physical == nullptr) {
      for (double r : recent_) first_residual_ = std::max(first_residual_, r);
    }
    cfl_penalty_.Reset();
  } else {
    // A residual that rose: the Newton step overshot (a limiter switching
    // between two stencils makes a cycle of two states at a large CFL), so
    // the CFL halves and the pseudo-time term damps it (CflPenalty).
    cfl_penalty_.Observe(report.residual, last_residual_);
    // Steady: from the largest residual so far, as the drop is measured
    // (an aligned plate's first one is zero and its growth comes later).
    if (physical == nullptr) {
      first_residual_ = std::max(first_residual_, report.residual);
    }
  }
  last_residual_ = report.residual;
  if (report.residual < 0.5 * stall_mark_) {
    stall_mark_ = report.residual;
    since_mark_ = 0;
  } else if (++since_mark_ >= NewtonKrylovOptions::kStallWindow &&
             linear_tolerance_ > NewtonKrylovOptions::kTightestTolerance) {
    // Stalled: a tenth of the tolerance, and another window to show it.
    linear_tolerance_ = std::max(NewtonKrylovOptions::kTightestTolerance,
                                 0.1 * linear_tolerance_);
    since_mark_ = 0;
  }
  double grown = cfl;
  if (options_.cfl_growth > 0.0 && report.residual > 0.0) {
    grown =
        cfl * std::pow(first_residual_ / report.residual, options_.cfl_growth);
    grown = std::clamp(grown, cfl, std::max(cfl, options_.cfl_max));
    grown = std::max(0.1 * cfl, grown * cfl_penalty_.factor());
  }
  last_cfl_ = grown;
  // V/Δτ = Σλ/CFL, per unit volume like the Krylov vectors, from the
  // spectral radii of u (the perturbed evaluations replace them).
  const int64_t cells = static_cast<int64_t>(stored_of_.size());
  const int ci = block_.ci(), cj = block_.cj();
  for (int64_t c = 0; c < cells; ++c) {
    const int i = int(c % ci), j = int((c / ci) % cj), k = int(c / ci / cj);
    diagonal_[c] = SpectralRadiusSum(residual_, i, j, k) / (grown * volume_[c]);
  }
  // The preconditioner is rebuilt at each physical step, at the interval,
  // and when the CFL has moved by more than a factor of 2 from the one it
  // was factored with; in between it is a good enough approximation.
  if (since_refresh_ < 0 || since_refresh_ >= options_.line.refresh_interval ||
      grown > 2.0 * factored_cfl_ || grown < 0.5 * factored_cfl_) {
    line_.relaxation().Factor(u, grown, physical);
    since_refresh_ = 0;
    factored_cfl_ = grown;
  }
  ++since_refresh_;
  u_ = &u;
  physical_ = physical;
  Gather(u, b_, false);
  u_rms_ = std::sqrt(ChunkedDot(b_, b_) / double(b_.size()));
  Gather(r_, b_, true);
  for (double& b : b_) b = -b;
  const KrylovReport krylov = fgmres_.Solve(
      [this](const std::vector<double>& v, std::vector<double>& out) {
        ApplyJacobian(v, out);
      },
      [this](const std::vector<double>& v, std::vector<double>& out) {
        // M⁻¹ acts on integrated residuals: back from per unit volume.
        Scatter(v, stored_in_, true);
        line_.relaxation().Solve(stored_in_, stored_out_);
        Gather(stored_out_, out, false);
      },
      b_, linear_tolerance_, x_);
  report.linear_iterations = krylov.iterations;
  // stored_out_'s ghosts are zero: Solve zeroes it whole, Scatter writes
  // the interior only.
  Scatter(x_, stored_out_, false);
  report.limited_cells =
      ApplyLimitedUpdate(block_, residual_.gas(), stored_out_,
                         options_.line.max_relative_change, u);
  RETURN_IF_ERROR(CheckPositivity(block_, residual_.gas(), u));
  return report;
}

absl::StatusOr<IterationReport> NewtonKrylovSolver::StartIterate(
    std::vector<double>& u, double cfl) {
  if (!start_) start_ = std::make_unique<LuSgsSolver>(residual_);
  const double start_cfl = std::min(cfl, NewtonKrylovOptions::kStartCfl);
  before_ = u;
  ASSIGN_OR_RETURN(IterationReport report,
                   start_->Iterate(u, start_cfl, nullptr));
  ++start_iterations_;
  const bool large = CountLargeChanges(block_, residual_.gas(), before_, u,
                                       options_.line.max_relative_change) > 0;
  // Quiet only at the start's full CFL: under the ramp's first, small CFLs
  // no cell moves far even where a shock has yet to form.
  quiet_ = large || start_cfl < NewtonKrylovOptions::kStartCfl ? 0 : quiet_ + 1;
  last_cfl_ = start_cfl;
  last_was_newton_ = false;
  if (quiet_ >= NewtonKrylovOptions::kQuietIterations ||
      (target_residual_ > 0.0 && start_iterations_ >= iterations_left_)) {
    // Newton from the next iteration, its evolution measured from there.
    starting_ = false;
    start_.reset();
    std::vector<double>().swap(before_);
    BeginStep();
  }
  return report;
}

void NewtonKrylovSolver::RevertToLineIterations() {
  newton_ = false;
  reverted_ = true;
  line_.BeginStep();  // its operator, at its own CFL
}

size_t NewtonKrylovSolver::MemoryBytes() const {
  size_t doubles = 0;
  for (const auto* v : {&r_, &u_perturbed_, &r_perturbed_, &stored_in_,
                        &stored_out_, &b_, &x_, &volume_, &diagonal_}) {
    doubles += v->capacity();
  }
  return line_.MemoryBytes() + fgmres_.MemoryBytes() +
         doubles * sizeof(double) + stored_of_.capacity() * sizeof(int64_t);
}

}  // namespace dynderiv::time
