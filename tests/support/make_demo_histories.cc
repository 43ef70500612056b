// Writes the histories bundled in cases/histories/ (run by hand; the files
// are committed). They stand in for CFD output until the solver lands:
// exact linear-theory responses with measurement-like imperfections.
//
//   make_demo_histories OUT_DIR
#include <cmath>
#include <fstream>
#include <iostream>

#include "absl/strings/str_format.h"
#include "solver/ident/history_csv.h"
#include "tests/support/synthetic_history.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_demo_histories OUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  using dynderiv::testing::ForcedSignal;
  using dynderiv::testing::FreeSignal;

  // Flat plate at Mach 2 pitching about the quarter chord, k = 0.1: the
  // linearized supersonic theory derivatives of DESIGN.md rung 5 (per c/V).
  const double beta = std::sqrt(3.0), h = 0.25;
  ForcedSignal plate;
  plate.k = 0.1;
  plate.mean_deg = 0.0;
  plate.amplitude_deg = 1.0;
  plate.cm0 = 0.0;
  plate.cm_static = -(4 / beta) * (0.5 - h);
  plate.cm_rate = -(4 / beta) * (1.0 / 3 - h + h * h) +
                  (4 / (beta * beta * beta)) * (1.0 / 3 - h / 2);
  plate.cn0 = 0.0;
  plate.cn_static = 4 / beta;
  plate.cn_rate = (4 / beta) * (0.5 - h) - 2 / (beta * beta * beta);
  plate.cycles = 6;
  plate.samples_per_cycle = 120;
  plate.noise = 0.005;
  plate.second_harmonic = 0.02;
  plate.transient = 0.3;
  plate.transient_cycles = 0.2;
  {
    std::ofstream out(dir + "/flat_plate_m2_pitch.csv");
    auto s = dynderiv::ident::WriteHistoryCsv(
        dynderiv::testing::MakeForcedHistory(plate),
        {"Flat plate, M = 2, pitching about x/c = 0.25, k = 0.1, 1 deg.",
         "Synthetic: linearized supersonic theory plus 0.5 % noise, a 2 %",
         "second harmonic and a start-up transient (tests/support).",
         absl::StrFormat("Theory: Cm_alpha = %.6f, Cm_q_plus_alphadot = %.6f, "
                         "CN_alpha = %.6f, CN_q_plus_alphadot = %.6f per c/V",
                         plate.cm_static, plate.cm_rate, plate.cn_static,
                         plate.cn_rate)},
        out);
    if (!s.ok()) return 1;
  }

  // Free pitch vibration of a blunt cone with I* = 40, c* = 0.
  FreeSignal cone;
  cone.inertia = 40.0;
  cone.damping = 0.0;
  cone.cm_alpha = -0.6;
  cone.cm_damping = -3.0;
  cone.theta0_deg = 3.0;
  cone.duration = 200.0;
  cone.samples = 2000;
  cone.noise = 0.005;
  {
    std::ofstream out(dir + "/blunt_cone_free.csv");
    auto s = dynderiv::ident::WriteHistoryCsv(
        dynderiv::testing::MakeFreeHistory(cone),
        {"Free pitch vibration released from 3 deg, I* = 40, c* = 0.",
         "Synthetic: exact SDF response plus 0.5 % noise (tests/support).",
         "Truth: Cm_alpha = -0.6, Cm_q_plus_alphadot = -3 per d/V"},
        out);
    if (!s.ok()) return 1;
  }
  return 0;
}
