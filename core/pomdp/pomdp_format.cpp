#include "core/pomdp/pomdp_format.hpp"

#include "core/pomdp/pomdpx_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

namespace aspectlab::pomdp {
namespace {

constexpr double kRowTolerance = 1e-5;
// A dense construct (uniform T, a full matrix) on more entries than this is refused.
constexpr std::size_t kMaxDenseEntries = 50'000'000;

struct Token {
  enum Kind { Word, Colon, Star, End } kind = End;
  std::string_view text;
  int line = 1, col = 1;
};

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  const Token& peek(std::size_t k = 0) {
    while (ahead_.size() <= k) ahead_.push_back(scan());
    return ahead_[k];
  }
  Token next() {
    Token t = peek();
    ahead_.pop_front();
    last_ = t;
    return t;
  }
  [[noreturn]] void fail(const Token& t, const std::string& msg) const {
    throw FormatError(source_, t.line, t.col, msg);
  }
  const Token& last() const { return last_; }
  void push_front(const Token& t) { ahead_.push_front(t); }

 private:
  Token scan() {
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) advance();
      if (pos_ < text_.size() && text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
        continue;
      }
      break;
    }
    Token t;
    t.line = line_;
    t.col = col_;
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    if (c == ':' || c == '*') {
      t.kind = c == ':' ? Token::Colon : Token::Star;
      t.text = text_.substr(pos_, 1);
      advance();
      return t;
    }
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != ':' &&
           text_[pos_] != '#')
      advance();
    t.kind = Token::Word;
    t.text = text_.substr(begin, pos_ - begin);
    return t;
  }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  std::deque<Token> ahead_;
  Token last_;
};

std::optional<double> to_number(std::string_view s) {
  double v;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) return std::nullopt;
  return v;
}
std::optional<long> to_integer(std::string_view s) {
  long v;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

// One sparse row under construction: later writes override earlier ones; zeros erase.
struct RowBuild {
  std::vector<std::pair<int, double>> entries;  // sorted by index
  int line = 0, col = 0;                        // where it was last written
  void set(int i, double p) {
    auto it = std::lower_bound(entries.begin(), entries.end(), i, [](auto& e, int k) { return e.first < k; });
    if (it != entries.end() && it->first == i) {
      if (p == 0.0)
        entries.erase(it);
      else
        it->second = p;
    } else if (p != 0.0) {
      entries.insert(it, {i, p});
    }
  }
  void clear() { entries.clear(); }
};

// R entries as given, each with '*' (-1) in any position; the value of R(a,s,s',o) is the
// latest entry that matches. Entries are kept in one map per wildcard pattern (16 of them),
// keyed by their given positions, so a lookup is at most 16 hash probes and a wildcard never
// has to be broadcast over every state.
class RewardRules {
 public:
  void set_sizes(int S, int O) {
    S_ = S;
    O_ = O;
  }
  void add(int a, int s, int sp, int o, double v) {
    const int pattern = (a < 0) | (s < 0) << 1 | (sp < 0) << 2 | (o < 0) << 3;
    maps_[pattern][key(a, s, sp, o)] = {order_++, v};
    if (sp >= 0 || o >= 0) needs_fold_ = true;
  }
  bool empty() const { return order_ == 0; }
  // True if some entry names a next state or an observation (R must then be folded).
  bool needs_fold() const { return needs_fold_; }
  double value(int a, int s, int sp, int o) const {
    long best = -1;
    double v = 0;
    for (int pattern = 0; pattern < 16; ++pattern) {
      const auto& m = maps_[pattern];
      if (m.empty()) continue;
      auto it = m.find(key(pattern & 1 ? -1 : a, pattern & 2 ? -1 : s, pattern & 4 ? -1 : sp, pattern & 8 ? -1 : o));
      if (it != m.end() && it->second.first > best) {
        best = it->second.first;
        v = it->second.second;
      }
    }
    return v;
  }

 private:
  using Key = unsigned __int128;
  struct Hash {
    std::size_t operator()(Key k) const {
      return std::hash<std::uint64_t>()(std::uint64_t(k) ^ std::uint64_t(k >> 64) * 0x9e3779b97f4a7c15ULL);
    }
  };
  Key key(int a, int s, int sp, int o) const {
    // Mixed radix with one extra digit per position for '*'.
    Key k = Key(a + 1);
    k = k * Key(S_ + 1) + Key(s + 1);
    k = k * Key(S_ + 1) + Key(sp + 1);
    return k * Key(O_ + 1) + Key(o + 1);
  }
  std::unordered_map<Key, std::pair<long, double>, Hash> maps_[16];
  long order_ = 0;
  int S_ = 0, O_ = 0;
  bool needs_fold_ = false;
};

enum class Dimension { States, Actions, Observations };

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : source_(source), lex_(text, source_) {}

  Pomdp run() {
    while (lex_.peek().kind != Token::End) section();
    return finish();
  }

 private:
  static bool is_keyword(std::string_view w) {
    return w == "discount" || w == "values" || w == "states" || w == "actions" || w == "observations" || w == "start" ||
           w == "T" || w == "O" || w == "R";
  }
  // A new section starts at "keyword :" (or "start include:" / "start exclude:").
  bool at_section() {
    const Token& t = lex_.peek();
    if (t.kind == Token::End) return true;
    if (t.kind != Token::Word || !is_keyword(t.text)) return false;
    const Token& u = lex_.peek(1);
    return u.kind == Token::Colon ||
           (t.text == "start" && u.kind == Token::Word && (u.text == "include" || u.text == "exclude"));
  }
  void colon() {
    const std::string after(lex_.last().text);
    Token t = lex_.next();
    if (t.kind != Token::Colon) lex_.fail(t, "expected ':' after '" + after + "'");
  }
  Token word(const char* what) {
    Token t = lex_.next();
    if (t.kind != Token::Word) lex_.fail(t, std::string("expected ") + what);
    return t;
  }
  double number(const char* what) {
    Token t = lex_.next();
    if (t.kind != Token::Word) lex_.fail(t, std::string("expected ") + what);
    auto v = to_number(t.text);
    if (!v) lex_.fail(t, std::string("expected ") + what + ", got '" + std::string(t.text) + "'");
    last_number_ = t;
    return *v;
  }
  double probability() {
    const double p = number("a probability");
    if (p < 0.0) lex_.fail(last_number_, "negative probability " + std::string(last_number_.text));
    if (p > 1.0 + kRowTolerance)
      lex_.fail(last_number_, "probability " + std::string(last_number_.text) + " is above 1");
    return p;
  }

  void section() {
    Token k = lex_.next();
    if (k.kind != Token::Word || !is_keyword(k.text))
      lex_.fail(k, "expected a section (discount, values, states, actions, observations, start, T, O, R), got '" +
                       std::string(k.text) + "'");
    const std::string_view w = k.text;
    if (w == "start" && lex_.peek().kind == Token::Word) return start_set(k);
    colon();
    if (w == "discount") {
      discount_ = number("a discount factor");
      if (*discount_ < 0.0 || *discount_ > 1.0) lex_.fail(last_number_, "discount must be in [0, 1]");
    } else if (w == "values") {
      Token v = word("'reward' or 'cost'");
      if (v.text == "reward")
        cost_ = false;
      else if (v.text == "cost")
        cost_ = true;
      else
        lex_.fail(v, "expected 'reward' or 'cost' after 'values:', got '" + std::string(v.text) + "'");
    } else if (w == "states") {
      declare(Dimension::States, k);
    } else if (w == "actions") {
      declare(Dimension::Actions, k);
    } else if (w == "observations") {
      declare(Dimension::Observations, k);
    } else if (w == "start") {
      start(k);
    } else {
      entry(w[0], k);
    }
  }

  void declare(Dimension d, const Token& k) {
    auto& names = names_of(d);
    int& count = count_of(d);
    if (count > 0) lex_.fail(k, "'" + std::string(k.text) + "' declared twice");
    const Token& first = lex_.peek();
    if (first.kind == Token::Word && to_integer(first.text) &&
        (lex_.peek(1).kind == Token::End || next_is_section(1))) {
      Token n = lex_.next();
      const long c = *to_integer(n.text);
      if (c <= 0) lex_.fail(n, "expected a positive count");
      if (c > 10'000'000) lex_.fail(n, "count " + std::string(n.text) + " is too large");
      count = int(c);
      return;
    }
    auto& index = index_of(d);
    while (!at_section()) {
      Token n = word("a name");
      if (!index.emplace(std::string(n.text), int(names.size())).second)
        lex_.fail(n, "duplicate name '" + std::string(n.text) + "'");
      names.emplace_back(n.text);
    }
    if (names.empty()) lex_.fail(lex_.peek(), "expected a count or names after '" + std::string(k.text) + ":'");
    count = int(names.size());
  }
  bool next_is_section(std::size_t at) {
    const Token& t = lex_.peek(at);
    if (t.kind != Token::Word || !is_keyword(t.text)) return false;
    const Token& u = lex_.peek(at + 1);
    return u.kind == Token::Colon ||
           (t.text == "start" && u.kind == Token::Word && (u.text == "include" || u.text == "exclude"));
  }

  std::vector<std::string>& names_of(Dimension d) {
    return d == Dimension::States ? m_.state_names : d == Dimension::Actions ? m_.action_names : m_.observation_names;
  }
  int& count_of(Dimension d) {
    return d == Dimension::States ? m_.num_states : d == Dimension::Actions ? m_.num_actions : m_.num_observations;
  }
  std::unordered_map<std::string, int>& index_of(Dimension d) {
    return d == Dimension::States ? states_ : d == Dimension::Actions ? actions_ : observations_;
  }
  static const char* noun(Dimension d) {
    return d == Dimension::States ? "state" : d == Dimension::Actions ? "action" : "observation";
  }

  void need_dimensions(const Token& at) {
    if (m_.num_states == 0) lex_.fail(at, "'states:' must come before '" + std::string(at.text) + "'");
    if (m_.num_actions == 0) lex_.fail(at, "'actions:' must come before '" + std::string(at.text) + "'");
    if (m_.num_observations == 0) lex_.fail(at, "'observations:' must come before '" + std::string(at.text) + "'");
    if (t_.empty()) {
      const std::size_t rows = std::size_t(m_.num_actions) * std::size_t(m_.num_states);
      if (rows > 200'000'000)
        lex_.fail(at, std::to_string(m_.num_actions) + " actions x " + std::to_string(m_.num_states) +
                          " states is too large");
      t_.resize(rows);
      z_.resize(rows);
      r_.set_sizes(m_.num_states, m_.num_observations);
    }
  }

  // An index, a name, or '*' (-1).
  int element(Dimension d) {
    Token t = lex_.next();
    if (t.kind == Token::Star) return -1;
    if (t.kind != Token::Word) lex_.fail(t, std::string("expected a ") + noun(d) + ", a number or '*'");
    const int n = count_of(d);
    auto& idx = index_of(d);
    if (auto it = idx.find(std::string(t.text)); it != idx.end()) return it->second;
    if (auto i = to_integer(t.text)) {
      if (*i < 0 || *i >= n)
        lex_.fail(t, std::string(noun(d)) + " index " + std::string(t.text) + " is out of range [0, " +
                         std::to_string(n - 1) + "]");
      return int(*i);
    }
    lex_.fail(t, std::string("unknown ") + noun(d) + " '" + std::string(t.text) + "'");
  }
  template <class F>
  static void each(int spec, int n, F f) {
    if (spec >= 0)
      f(spec);
    else
      for (int i = 0; i < n; ++i) f(i);
  }
  void check_dense(std::size_t n, const Token& at) {
    if (n > kMaxDenseEntries)
      lex_.fail(at, "this dense form would need " + std::to_string(n) + " entries; give the entries one by one");
  }

  RowBuild& trow(int a, int s) { return t_[std::size_t(a) * std::size_t(m_.num_states) + std::size_t(s)]; }
  RowBuild& zrow(int a, int s) { return z_[std::size_t(a) * std::size_t(m_.num_states) + std::size_t(s)]; }
  static void touch(RowBuild& r, const Token& t) {
    r.line = t.line;
    r.col = t.col;
  }

  void entry(char which, const Token& k) {
    need_dimensions(k);
    const int S = m_.num_states, O = m_.num_observations;
    const int a = element(Dimension::Actions);
    if (which == 'T' || which == 'O') {
      const int cols = which == 'T' ? S : O;
      auto row = [&](int aa, int s) -> RowBuild& { return which == 'T' ? trow(aa, s) : zrow(aa, s); };
      if (lex_.peek().kind != Token::Colon) {  // matrix form
        const Token& v = lex_.peek();
        if (v.kind == Token::Word && (v.text == "uniform" || v.text == "identity")) {
          Token f = lex_.next();
          if (f.text == "identity" && cols != S) lex_.fail(f, "'identity' needs as many observations as states");
          if (f.text == "uniform") check_dense(std::size_t(S) * std::size_t(cols), f);
          each(a, m_.num_actions, [&](int aa) {
            for (int s = 0; s < S; ++s) {
              RowBuild& r = row(aa, s);
              r.clear();
              touch(r, f);
              if (f.text == "identity")
                r.set(s, 1.0);
              else
                for (int c = 0; c < cols; ++c) r.set(c, 1.0 / cols);
            }
          });
          return;
        }
        check_dense(std::size_t(S) * std::size_t(cols), k);
        std::vector<double> values(std::size_t(S) * std::size_t(cols));
        for (double& x : values) x = probability();
        each(a, m_.num_actions, [&](int aa) {
          for (int s = 0; s < S; ++s) {
            RowBuild& r = row(aa, s);
            r.clear();
            touch(r, k);
            for (int c = 0; c < cols; ++c) r.set(c, values[std::size_t(s) * std::size_t(cols) + std::size_t(c)]);
          }
        });
        return;
      }
      colon();
      const int s = element(Dimension::States);
      if (lex_.peek().kind != Token::Colon) {  // row form
        const Token& v = lex_.peek();
        std::vector<double> values(static_cast<std::size_t>(cols));
        Token at = v;
        if (v.kind == Token::Word && v.text == "uniform") {
          lex_.next();
          std::fill(values.begin(), values.end(), 1.0 / cols);
        } else {
          for (double& x : values) x = probability();
        }
        each(a, m_.num_actions, [&](int aa) {
          each(s, S, [&](int ss) {
            RowBuild& r = row(aa, ss);
            r.clear();
            touch(r, at);
            for (int c = 0; c < cols; ++c) r.set(c, values[std::size_t(c)]);
          });
        });
        return;
      }
      colon();
      const int c = element(which == 'T' ? Dimension::States : Dimension::Observations);
      const Token at = lex_.peek();
      const double p = probability();
      each(a, m_.num_actions, [&](int aa) {
        each(s, S, [&](int ss) {
          RowBuild& r = row(aa, ss);
          touch(r, at);
          each(c, cols, [&](int cc) { r.set(cc, p); });
        });
      });
      return;
    }
    // R: a : s : s' : o value | R: a : s : s' <O values> | R: a : s <S x O values>
    colon();
    const int s = element(Dimension::States);
    auto add = [&](int sp, int o, double v) { r_.add(a, s, sp, o, v); };
    if (lex_.peek().kind != Token::Colon) {
      check_dense(std::size_t(S) * std::size_t(O), k);
      for (int sp = 0; sp < S; ++sp)
        for (int o = 0; o < O; ++o) add(sp, o, number("a reward"));
      return;
    }
    colon();
    const int sp = element(Dimension::States);
    if (lex_.peek().kind != Token::Colon) {
      for (int o = 0; o < O; ++o) add(sp, o, number("a reward"));
      return;
    }
    colon();
    const int o = element(Dimension::Observations);
    add(sp, o, number("a reward"));
  }

  void start(const Token& k) {
    if (m_.num_states == 0) lex_.fail(k, "'states:' must come before 'start:'");
    const int S = m_.num_states;
    start_ = Eigen::VectorXd::Zero(S);
    start_token_ = k;
    const Token& first = lex_.peek();
    if (first.kind == Token::Word && first.text == "uniform") {
      lex_.next();
      start_->setConstant(1.0 / S);
      return;
    }
    // A single state by name, or by index when the list is not a whole distribution.
    std::vector<Token> items;
    while (!at_section()) items.push_back(lex_.next());
    if (items.size() == 1 && (states_.count(std::string(items[0].text)) || (S > 1 && to_integer(items[0].text)))) {
      lex_.push_front(items[0]);
      (*start_)[element(Dimension::States)] = 1.0;
      return;
    }
    if (int(items.size()) != S)
      lex_.fail(items.empty() ? k : items.back(),
                "'start:' needs " + std::to_string(S) + " probabilities, got " + std::to_string(items.size()));
    for (int i = 0; i < S; ++i) {
      auto v = to_number(items[std::size_t(i)].text);
      if (!v)
        lex_.fail(items[std::size_t(i)],
                  "expected a probability, got '" + std::string(items[std::size_t(i)].text) + "'");
      if (*v < 0) lex_.fail(items[std::size_t(i)], "negative probability " + std::string(items[std::size_t(i)].text));
      (*start_)[i] = *v;
    }
  }

  void start_set(const Token& k) {
    if (m_.num_states == 0) lex_.fail(k, "'states:' must come before 'start'");
    Token mode = lex_.next();
    if (mode.text != "include" && mode.text != "exclude")
      lex_.fail(mode, "expected ':', 'include:' or 'exclude:' after 'start', got '" + std::string(mode.text) + "'");
    colon();
    std::vector<bool> in(std::size_t(m_.num_states), mode.text == "exclude");
    int listed = 0;
    while (!at_section()) {
      const int s = element(Dimension::States);
      each(s, m_.num_states, [&](int x) { in[std::size_t(x)] = mode.text == "include"; });
      ++listed;
    }
    if (listed == 0) lex_.fail(lex_.peek(), "expected states after 'start " + std::string(mode.text) + ":'");
    const int n = int(std::count(in.begin(), in.end(), true));
    if (n == 0) lex_.fail(mode, "'start " + std::string(mode.text) + ":' leaves no state");
    start_ = Eigen::VectorXd::Zero(m_.num_states);
    for (int s = 0; s < m_.num_states; ++s)
      if (in[std::size_t(s)]) (*start_)[s] = 1.0 / n;
    start_token_ = k;
  }

  SparseMatrix build(std::vector<RowBuild>& rows, int a, int cols, char which) {
    SparseMatrix m;
    m.rows = m_.num_states;
    m.cols = cols;
    for (int s = 0; s < m_.num_states; ++s) {
      RowBuild& r = rows[std::size_t(a) * std::size_t(m_.num_states) + std::size_t(s)];
      double sum = 0;
      for (auto& [c, p] : r.entries) sum += p;
      if (std::abs(sum - 1.0) > kRowTolerance) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.6g", sum);
        const std::string what = which == 'T' ? "T(. | " + m_.state_name(s) + ", " + m_.action_name(a) + ")"
                                              : "O(. | " + m_.state_name(s) + ", " + m_.action_name(a) + ")";
        if (r.line == 0)
          throw FormatError(lex_source(), lex_.last().line, lex_.last().col,
                            what + " is never given (it sums to 0, expected 1)");
        throw FormatError(lex_source(), r.line, r.col, what + " sums to " + buf + ", expected 1 (within 1e-5)");
      }
      for (auto& [c, p] : r.entries) {
        m.index.push_back(c);
        m.value.push_back(p);
      }
      m.start.push_back(int(m.index.size()));
      r.entries = {};
    }
    return m;
  }
  const std::string& lex_source() const { return source_; }

  Pomdp finish() {
    const Token end = lex_.peek();
    auto missing = [&](const char* what) {
      throw FormatError(source_, end.line, end.col, std::string("missing '") + what + ":' section");
    };
    if (!discount_) missing("discount");
    if (m_.num_states == 0) missing("states");
    if (m_.num_actions == 0) missing("actions");
    if (m_.num_observations == 0) missing("observations");
    need_dimensions(end);
    m_.discount = *discount_;
    const int S = m_.num_states, A = m_.num_actions;
    for (int a = 0; a < A; ++a) m_.T.push_back(build(t_, a, S, 'T'));
    for (int a = 0; a < A; ++a) m_.Z.push_back(build(z_, a, m_.num_observations, 'O'));

    m_.R = Eigen::MatrixXd::Zero(S, A);
    if (!r_.empty())
      for (int a = 0; a < A; ++a)
        for (int s = 0; s < S; ++s) {
          if (!r_.needs_fold()) {
            m_.R(s, a) = r_.value(a, s, -1, -1);
            continue;
          }
          // R(s,a) = Σ_s' T(s'|s,a) Σ_o O(o|s',a) R(a,s,s',o)
          const SparseMatrix& T = m_.T[std::size_t(a)];
          const SparseMatrix& Z = m_.Z[std::size_t(a)];
          double r = 0;
          for (int k = T.row_begin(s); k < T.row_end(s); ++k) {
            const int sp = T.index[std::size_t(k)];
            double inner = 0;
            for (int j = Z.row_begin(sp); j < Z.row_end(sp); ++j)
              inner += Z.value[std::size_t(j)] * r_.value(a, s, sp, Z.index[std::size_t(j)]);
            r += T.value[std::size_t(k)] * inner;
          }
          m_.R(s, a) = r;
        }
    if (cost_) m_.R = -m_.R;

    if (start_) {
      const double sum = start_->sum();
      if (std::abs(sum - 1.0) > kRowTolerance)
        throw FormatError(source_, start_token_.line, start_token_.col,
                          "'start:' sums to " + std::to_string(sum) + ", expected 1 (within 1e-5)");
      m_.initial = *start_;
    } else {
      m_.initial = Eigen::VectorXd::Constant(S, 1.0 / S);
    }
    return std::move(m_);
  }

  std::string source_;
  Lexer lex_;
  Pomdp m_;
  std::optional<double> discount_;
  bool cost_ = false;
  std::unordered_map<std::string, int> states_, actions_, observations_;
  std::vector<RowBuild> t_, z_;
  RewardRules r_;
  std::optional<Eigen::VectorXd> start_;
  Token start_token_, last_number_;
};

}  // namespace

Pomdp parse_pomdp(std::string_view text, const std::string& source) {
  try {
    return Parser(text, source).run();
  } catch (const std::bad_alloc&) { throw FormatError(source, 1, 1, "the model is too large for memory"); }
}

Pomdp load_pomdp(const std::filesystem::path& file, std::vector<std::string>* notes) {
  if (file.extension() == ".pomdpx") {
    FactoredPomdp f = load_pomdpx(file);
    if (notes) *notes = std::move(f.notes);
    return std::move(f.pomdp);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FormatError(file.string(), 0, 0, "cannot open for reading");
  std::string text;
  in.seekg(0, std::ios::end);
  text.resize(std::size_t(in.tellg()));
  in.seekg(0);
  in.read(text.data(), std::streamsize(text.size()));
  return parse_pomdp(text, file.string());
}

namespace {

void put_number(std::string& out, double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back exactly
  out.append(buf, p);
}

void put_names(std::string& out, const char* key, int count, const std::vector<std::string>& names) {
  out += key;
  out += ':';
  if (names.empty()) {
    out += ' ' + std::to_string(count);
  } else {
    for (const auto& n : names) out += ' ' + n;
  }
  out += '\n';
}

}  // namespace

namespace {

bool name_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool name_char(char c) { return name_letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '-'; }

}  // namespace

bool is_cassandra_name(std::string_view n) {
  return !n.empty() && name_letter(n.front()) && std::all_of(n.begin(), n.end(), name_char);
}

std::string format_pomdp(const Pomdp& m) {
  // Legal and unique names, the changed ones listed with what they were.
  std::set<std::string> used;
  std::string renamed;
  const auto legal = [&](const std::vector<std::string>& names, const char* kind, const char* prefix) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < names.size(); ++i) {
      std::string n = names[i];
      for (char& c : n)
        if (!name_char(c)) c = '_';
      if (!is_cassandra_name(n)) n = prefix + n;
      const std::string base = n;
      for (int k = 2; !used.insert(n).second; ++k) n = base + "_" + std::to_string(k);
      if (n != names[i])
        renamed += std::string("# ") + kind + " " + std::to_string(i) + " '" + names[i] + "' is " + n + "\n";
      out.push_back(std::move(n));
    }
    return out;
  };
  const std::vector<std::string> states = legal(m.state_names, "state", "s_"),
                                 actions = legal(m.action_names, "action", "a_"),
                                 observations = legal(m.observation_names, "observation", "o_");
  const auto name = [](const std::vector<std::string>& v, int i) {
    return v.empty() ? std::to_string(i) : v[std::size_t(i)];
  };
  std::string out;
  out.reserve(64 * (m.T.empty() ? 1 : m.T[0].nonzeros() * std::size_t(m.num_actions) * 2));
  out += "# written by aspectlab\n";
  out += renamed;
  out += "discount: ";
  put_number(out, m.discount);
  out += "\nvalues: reward\n";
  put_names(out, "states", m.num_states, states);
  put_names(out, "actions", m.num_actions, actions);
  put_names(out, "observations", m.num_observations, observations);
  out += "start:";
  for (int s = 0; s < m.num_states; ++s) {
    out += ' ';
    put_number(out, m.initial[s]);
  }
  out += "\n\n";
  for (int a = 0; a < m.num_actions; ++a) {
    const std::string an = name(actions, a);
    const SparseMatrix& T = m.T[std::size_t(a)];
    for (int s = 0; s < m.num_states; ++s)
      for (int k = T.row_begin(s); k < T.row_end(s); ++k) {
        out += "T: " + an + " : " + name(states, s) + " : " + name(states, T.index[std::size_t(k)]) + ' ';
        put_number(out, T.value[std::size_t(k)]);
        out += '\n';
      }
    const SparseMatrix& Z = m.Z[std::size_t(a)];
    for (int s = 0; s < m.num_states; ++s)
      for (int k = Z.row_begin(s); k < Z.row_end(s); ++k) {
        out += "O: " + an + " : " + name(states, s) + " : " + name(observations, Z.index[std::size_t(k)]) + ' ';
        put_number(out, Z.value[std::size_t(k)]);
        out += '\n';
      }
    for (int s = 0; s < m.num_states; ++s)
      if (m.R(s, a) != 0.0) {
        out += "R: " + an + " : " + name(states, s) + " : * : * ";
        put_number(out, m.R(s, a));
        out += '\n';
      }
  }
  return out;
}

void save_pomdp(const Pomdp& m, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw FormatError(file.string(), 0, 0, "cannot open for writing");
  out << format_pomdp(m);
}

}  // namespace aspectlab::pomdp
