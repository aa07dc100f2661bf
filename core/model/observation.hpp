// The observation z (Eq. 3.2): the program states γ read after an action, one reading
// for each program the robot ran.
#pragma once
#include <cstddef>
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
  bool operator==(const Observation&) const = default;
};

}  // namespace aspectlab
