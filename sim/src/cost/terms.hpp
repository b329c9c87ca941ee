#pragma once
// The cost terms of paper III, one file each; each takes the candidate's predicted points
// (`own`, at t + (i+1) dt) and returns its weighted contribution, and total.cpp sums the
// same per-point functions (`add_...`) for the planner. None allocates.
//   III.A overlap.hpp, III.B collision.hpp (both summed by pair_terms.hpp),
//   III.C importance.hpp, III.D jerk.hpp and forward_accel.hpp, III.E jerk.hpp,
//   III.F progress.hpp (speed_deficit.hpp extends it), III.G lane_keeping.hpp,
//   III.H road_keeping.hpp, III.I constraints.hpp; IV.C.2's stickiness.hpp.
#include "collision.hpp"
#include "constraints.hpp"
#include "forward_accel.hpp"
#include "importance.hpp"
#include "jerk.hpp"
#include "lane_keeping.hpp"
#include "overlap.hpp"
#include "own_sums.hpp"
#include "pair_terms.hpp"
#include "progress.hpp"
#include "road_keeping.hpp"
#include "speed_deficit.hpp"
#include "stickiness.hpp"
