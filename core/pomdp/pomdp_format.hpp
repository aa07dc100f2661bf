// Cassandra's .pomdp text format, read and written completely: discount, values
// (reward|cost), states/actions/observations as a count or as names, start as a distribution,
// `uniform`, `include:`/`exclude:` or a single state, T/O/R entries with `*` wildcards by
// index or by name, row and matrix forms, `identity` and `uniform`, and comments.
// Semantics as the reference parser has them: unspecified entries are 0, later entries
// override earlier ones, rows of T and O must sum to 1 within 1e-5, `values: cost` is negated
// into rewards, and R(a,s,s',o) is folded to R(s,a) = Σ T(s'|s,a) O(o|s',a) R(a,s,s',o).
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

// what() reads "FILE:LINE:COL: message".
class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& source, int line, int col, const std::string& message)
      : std::runtime_error(source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + message),
        line_(line),
        col_(col) {}
  // "FILE:LINE: message", for formats without columns (POMDPX: the line of an XML element).
  FormatError(const std::string& source, int line, const std::string& message)
      : std::runtime_error(source + ":" + std::to_string(line) + ": " + message), line_(line), col_(0) {}
  int line() const { return line_; }
  int col() const { return col_; }

 private:
  int line_, col_;
};

Pomdp parse_pomdp(std::string_view text, const std::string& source);
// A .pomdpx file is read as POMDPX (pomdpx_format.hpp); where its flat model differs from it,
// `notes` (if given) says how.
Pomdp load_pomdp(const std::filesystem::path& file, std::vector<std::string>* notes = nullptr);

// A name as Cassandra's grammar has it, which SARSOP and pomdp-solve enforce: a letter, then
// letters, digits, '_' and '-'.
bool is_cassandra_name(std::string_view name);

// Writes every entry explicitly (sparse T and O entries, R(s,a) with wildcards over s' and o),
// with enough digits that reading it back gives the same model. Names are written legal and
// unique across states, actions and observations (SARSOP refuses a name used twice): an illegal
// character becomes '_', a name that starts otherwise than with a letter gets "s_", "a_" or
// "o_" before it, a repeat gets "_2", "_3", ...; each name so changed is listed in a comment
// with the original.
std::string format_pomdp(const Pomdp& m);
void save_pomdp(const Pomdp& m, const std::filesystem::path& file);

}  // namespace aspectlab::pomdp
