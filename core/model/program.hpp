// A control program (Sec. 2.3.3, Ch. 3) and its program state γ ∈ {-,+} (Eq. 3.1):
// '+' when the program has a defined reference (controller state p ∈ {0,1}), '-' when not.
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace aspectlab {

enum class Gamma : unsigned char { Minus, Plus };  // Eq. 3.1

constexpr char to_char(Gamma g) { return g == Gamma::Plus ? '+' : '-'; }
inline std::optional<Gamma> parse_gamma(std::string_view s) {
  if (s == "+") return Gamma::Plus;
  if (s == "-") return Gamma::Minus;
  return std::nullopt;
}

// Visual programs run with the camera alone and are observed after every action;
// manual programs move the robot's arms and are observed only when executed.
enum class ProgramKind { Visual, Manual };

inline std::string_view to_string(ProgramKind k) { return k == ProgramKind::Visual ? "visual" : "manual"; }

struct Program {
  std::string name;
  ProgramKind kind = ProgramKind::Visual;
};

}  // namespace aspectlab
