#include "app/model_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/experiments.hpp"
#include "app/model_source.hpp"
#include "core/model/atg.hpp"
#include "core/model/model_json.hpp"
#include "db/store.hpp"

namespace aspectlab::app {
namespace {

ObjectModel resolve(const ModelShowOptions& o) {
  const std::unique_ptr<db::Store> store = open_store(o.db);
  return *resolve_model(o.model, o.data_dir, store.get()).model;
}

}  // namespace

int run_model_show(const ModelShowOptions& o) {
  const ObjectModel m = resolve(o);
  std::printf("%s: %s\n\nprograms\n", m.name.c_str(), m.description.c_str());
  for (const auto& p : m.programs) std::printf("  %-12s %s\n", p.name.c_str(), std::string(to_string(p.kind)).c_str());
  std::printf("\naspects (programs reading + with p >= 0.5; p for each)\n");
  for (std::size_t x = 0; x < m.num_aspects(); ++x) {
    std::printf("  %-20s", m.aspects[x].name.c_str());
    for (std::size_t j = 0; j < m.num_programs(); ++j)
      if (m.aspects[x].p_plus[j] >= 0.5) std::printf(" %s+(%.2f)", m.programs[j].name.c_str(), m.aspects[x].p_plus[j]);
    std::printf("\n");
  }
  for (const auto& obj : m.objects) {
    std::printf("\nobject %s\n  prior:", obj.name.c_str());
    for (std::size_t x = 0; x < m.num_aspects(); ++x)
      if (obj.prior[x] > 0) std::printf(" %s %.3f", m.aspects[x].name.c_str(), obj.prior[x]);
    std::printf("\n  transitions P(x' | x, a) that change the aspect:\n");
    for (std::size_t a = 0; a < m.num_actions(); ++a)
      for (std::size_t x = 0; x < m.num_aspects(); ++x)
        for (const Successor& s : obj.transition[a][x])
          if (s.aspect != x && s.p > 0)
            std::printf("    %-20s -%s-> %-20s %.3f\n", m.aspects[x].name.c_str(), m.programs[a].name.c_str(),
                        m.aspects[s.aspect].name.c_str(), s.p);
  }
  return 0;
}

int run_model_atg(const ModelShowOptions& o) {
  const ObjectModel m = resolve(o);
  std::size_t object = 0;
  if (o.object) {
    const auto found = m.find_object(*o.object);
    if (!found) throw std::invalid_argument("--object: model '" + m.name + "' has no object '" + *o.object + "'");
    object = *found;
  }
  const Atg g = build_atg(m, object, o.min_probability);
  if (o.format == "json")
    std::cout << atg_to_json(m, g).dump(2) << '\n';
  else
    std::cout << atg_to_dot(m, g);
  return 0;
}

}  // namespace aspectlab::app
