#pragma once
// What the importer reads from a CommonRoad file (commonroad_xml.cpp): the lanelets,
// obstacles and planning problems, in the file's own coordinates. Plain values.
#include <optional>
#include <string>
#include <vector>

namespace dvp::record::commonroad {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Neighbour {
  std::string id;
  bool same_direction = true;
};

struct Lanelet {
  std::string id;
  std::vector<Vec2> left, right;  // boundaries, in driving direction
  std::vector<std::string> predecessors, successors;
  std::optional<Neighbour> left_of, right_of;  // adjacentLeft, adjacentRight
};

struct State {
  int step = 0;  // time step (t = step * timeStepSize)
  Vec2 position;
  double heading = 0.0;
  double speed = 0.0;
  bool has_speed =
      false;  // false: no <velocity> (the reader then takes the speed its positions imply)
};

struct Obstacle {
  std::string id;
  std::string type;  // car, truck, ..., roadBoundary
  bool dynamic = false;
  double length_m = 0.0;
  double width_m = 0.0;
  std::vector<State> states;  // the initial state, then the trajectory
};

struct PlanningProblem {
  std::string id;
  State initial;
};

struct File {
  std::string version;
  std::string benchmark_id;
  double time_step_s = 0.0;
  std::vector<Lanelet> lanelets;
  std::vector<Obstacle> obstacles;
  std::vector<PlanningProblem> problems;
};

// Parses CommonRoad XML with pugixml; InputError naming `where` on any problem.
File parse_xml(const std::string& xml_text, const std::string& where);

}  // namespace dvp::record::commonroad
