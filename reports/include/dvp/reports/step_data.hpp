#pragma once
// The data behind a use-case page's step scrubber: every step's vehicle
// states, planned and desired costs and importance, as compact JSON embedded in the
// page (<script type="application/json">), so the page needs no other file to show
// them. Shape (numbers rounded for the table: metres to mm, costs to 4 significant
// digits):
//   {"dt":0.04,"ids":["M1",...],"mev":[1,0,...],
//    "steps":[[t,[[x,y,speed,accel,planned_cost,desired_cost,K,same,collided],...]],...]}
// `same` is render::plan_equals_desire (1/0); costs are null for HDVs. Text that ends
// up in the page is made safe for a <script> element ("<" as \u003c).
#include <string>

#include "dvp/record/record.hpp"

namespace dvp::reports {

std::string step_data_json(const record::RunRecord& run);

}  // namespace dvp::reports
