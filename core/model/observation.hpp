// The observation z (Eq. 3.2): the program states γ read after an action, one reading
// for each program the robot ran; and, where the world measures it, where the object is.
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/model/program.hpp"

namespace aspectlab {

struct Reading {
  std::size_t program = 0;
  Gamma gamma = Gamma::Minus;
  bool operator==(const Reading&) const = default;
};

struct Observation {
  std::vector<Reading> readings;
  // Where perception puts the object on the table (m, world x and y); the sim world measures it
  // from the fiducials it detects, the model world has no pose.
  std::optional<std::array<double, 2>> object_xy;
  bool operator==(const Observation&) const = default;
};

}  // namespace aspectlab
