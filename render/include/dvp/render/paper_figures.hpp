#pragma once
// The paper's Fig. 1-5 (II.A, IV.C.1-2): which use-case each one shows, which steps go
// in its panels (chosen from the run record by a stated rule), and its caption.
#include <string>
#include <string_view>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/render/compose.hpp"

namespace dvp::render {

struct PaperFigure {
  int number = 0;             // 1..5
  std::string scenario_file;  // under scenarios/, e.g. "fig1_two_mevs.toml"
  std::string caption;        // the paper's caption text
};

// The five figures in order.
const std::vector<PaperFigure>& paper_figures();
// The figure drawn from `scenario_file` (a file name under scenarios/), or nullptr.
const PaperFigure* paper_figure_for(std::string_view scenario_file);

// Panels and caption for figure `number` drawn from `run`:
//  Fig. 1: steps 0, 1, 2, 3 (II.A walks through them one by one).
//  Fig. 2: step 6 ("after 6 iterations").
//  Fig. 3: the first step at which M1's acceleration is <= -6 m/s^2 (braking hard);
//          if it never is, the step of M1's strongest braking.
//  Fig. 4: four panels evenly spaced from step 0 to the first step at which every MEV
//          is past the obstacle or has halted (< 0.5 m/s), else the last step.
//  Fig. 5: four consecutive steps, the first window in which M1's planned lateral
//          end-point flips direction most often (the alternation of IV.C.2).
// The window is the scenario's [view] when it has one, else fitted to the panels.
// Throws InputError if the run is too short for the figure or lacks M1.
FigureSpec paper_figure_spec(int number, const record::RunRecord& run);

// Fig. 3's rule on its own (exposed for tests): -1 when M1 is absent.
int first_hard_braking_step(const record::RunRecord& run, const std::string& id = "M1",
                            double accel_mps2 = -6.0);

}  // namespace dvp::render
