#include "core/world/model_world.hpp"

#include <stdexcept>

namespace aspectlab {
namespace {

template <class Weights>
std::size_t draw(Rng& rng, const Weights& w) {
  return std::discrete_distribution<std::size_t>(w.begin(), w.end())(rng);
}

}  // namespace

void ModelWorld::reset(const Presentation& p, std::uint64_t seed) {
  rng_ = make_rng(seed, Stream::World);
  Rng presentation = make_rng(seed, Stream::Presentation);
  object_ =
      p.object ? *p.object : std::uniform_int_distribution<std::size_t>(0, model_.num_objects() - 1)(presentation);
  if (object_ >= model_.num_objects()) throw std::out_of_range("presentation: object index out of range");
  aspect_ = p.aspect ? *p.aspect : draw(presentation, model_.objects[object_].prior);
  if (aspect_ >= model_.num_aspects()) throw std::out_of_range("presentation: aspect index out of range");
}

Observation ModelWorld::execute(std::size_t action) {
  const TransitionRow& row = model_.successors(object_, action, aspect_);
  std::vector<double> w;
  for (const Successor& s : row) w.push_back(s.p);
  aspect_ = row[draw(rng_, w)].aspect;
  return sample(model_.observed_programs(action));
}

Observation ModelWorld::sample(const std::vector<std::size_t>& programs) {
  Observation z;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t j : programs)
    z.readings.push_back({j, u(rng_) < model_.aspects[aspect_].p_plus[j] ? Gamma::Plus : Gamma::Minus});
  return z;
}

}  // namespace aspectlab
