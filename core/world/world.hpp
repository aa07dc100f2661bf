// The World seam (docs/architecture.md, "The one loop"): something the robot acts in. A ModelWorld
// samples from an object model; the simulated world (sim/) runs physics and perception.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/model/observation.hpp"

namespace aspectlab {

// What is put in front of the robot at reset, and where; unset fields are drawn from the seed.
// A world without space (ModelWorld) has no placement and ignores region and orientation.
struct Presentation {
  std::optional<std::size_t> object;
  std::optional<std::size_t> aspect;
  std::optional<std::string> region;       // a placement region of the scene
  std::optional<std::size_t> orientation;  // an index into the scene's stable orientations
};

class World {
 public:
  virtual ~World() = default;
  virtual void reset(const Presentation& p, std::uint64_t seed) = 0;
  virtual Observation observe() = 0;                    // the visual programs' states now
  virtual Observation execute(std::size_t action) = 0;  // run a program; the states read after it
  virtual std::size_t true_object() const = 0;          // ground truth, for scoring only
  virtual std::string true_aspect() const = 0;          // ground truth, for traces only
  // The ground-truth state of a program now (e.g. is tag k really facing the camera), for
  // scoring only; nullopt where the world cannot say.
  virtual std::optional<Gamma> true_state(std::size_t program) const = 0;
  // The world's own clock, in simulated seconds since reset; nullopt for a world without time
  // (ModelWorld). Stored with each step, so a replay is timed as the trial was.
  virtual std::optional<double> clock_s() const { return std::nullopt; }
};

}  // namespace aspectlab
