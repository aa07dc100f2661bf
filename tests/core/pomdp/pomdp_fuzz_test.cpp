// Seeded mutation fuzzing of the .pomdp reader: thousands of corrupted variants of real
// files must each be read or refused with a FormatError — never another exception, never a
// crash — and whatever is read must write and read back to the same model.
// ASPECTLAB_FUZZ_ITERATIONS scales the run (default 20000 per seed file, about a second).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "../../support/pomdp_files.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "core/pomdp/pomdpx_format.hpp"

namespace aspectlab::pomdp {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::vector<std::string> kPomdpPieces = {":",         "*",        "#",        "\n",      " ",        "-",
                                               "1e308",     "0",        "1",        "-1",      "nan",      "inf",
                                               "999999999", "T:",       "O:",       "R:",      "start:",   "uniform",
                                               "identity",  "include:", "exclude:", "states:", "actions:", "0.5"};
const std::vector<std::string> kPomdpxPieces = {"<",
                                                ">",
                                                "</Entry>",
                                                "<Entry>",
                                                "*",
                                                "-",
                                                "identity",
                                                "uniform",
                                                "1e308",
                                                "0",
                                                "nan",
                                                "999999999",
                                                "<Parent>",
                                                "null",
                                                "</CondProb>",
                                                "\"",
                                                "&amp;",
                                                "<![CDATA[",
                                                "<NumValues>100000</NumValues>",
                                                "type=\"DD\"",
                                                "0.5",
                                                " "};

std::string mutate(std::string text, std::mt19937_64& rng, const std::vector<std::string>& pieces = kPomdpPieces) {
  const int edits = 1 + int(rng() % 4);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = rng() % text.size();
    switch (rng() % 6) {
      case 0:
        text.erase(at, 1 + rng() % 8);
        break;  // delete
      case 1:
        text.insert(at, pieces[rng() % pieces.size()]);
        break;  // insert a token
      case 2:
        text[at] = char(32 + rng() % 95);
        break;  // replace a byte
      case 3:
        text.resize(at);
        break;   // truncate
      case 4: {  // duplicate a line
        const auto b = text.rfind('\n', at), f = text.find('\n', at);
        const std::size_t start = b == std::string::npos ? 0 : b + 1;
        text.insert(start, text.substr(start, (f == std::string::npos ? text.size() : f) - start) + "\n");
        break;
      }
      default:
        text[at] = char(rng() % 256);
        break;  // any byte
    }
  }
  return text;
}

// Feeds `iterations` mutations of each seed to `read` (which checks what it accepts): each is
// read or refused with a FormatError that names `source`, never anything else, and both happen.
template <class Read>
void fuzz(const std::vector<std::string>& seeds, const std::vector<std::string>& pieces, int iterations,
          std::uint64_t rng_seed, const std::string& source, const char* what, Read read) {
  std::mt19937_64 rng(rng_seed);
  int accepted = 0, refused = 0;
  for (const std::string& seed : seeds)
    for (int i = 0; i < iterations; ++i) {
      const std::string text = mutate(seed, rng, pieces);
      try {
        read(text);
        if (::testing::Test::HasFatalFailure()) return;
        ++accepted;
      } catch (const FormatError& e) {
        ++refused;
        ASSERT_EQ(std::string(e.what()).rfind(source + ":", 0), 0u) << e.what();
      } catch (const std::exception& e) {
        FAIL() << "unexpected " << typeid(e).name() << ": " << e.what() << "\non input:\n" << text;
      }
    }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(refused, 0);
  std::printf("fuzz: %d %s variants read, %d refused\n", accepted, what, refused);
}

int iterations(int fallback, int divisor) {
  const char* env = std::getenv("ASPECTLAB_FUZZ_ITERATIONS");
  return env ? std::max(1, std::atoi(env) / divisor) : fallback;
}

TEST(PomdpFuzz, CorruptedFilesAreReadOrRefusedNeverCrash) {
  const fs::path dir = testing::pomdp_benchmarks();
  std::vector<std::string> seeds = {
      "discount: 0.9\nvalues: cost\nstates: a b c\nactions: 2\nobservations: x y\nstart include: a c\n"
      "T: * identity\nT: 1 : a\n0.2 0.3 0.5\nO: * uniform\nO: 0 : * : x 0.7\nO: 0 : * : y 0.3\n"
      "R: 0 : * : b : * 4\nR: 1 : c : a\n1 2\n",
      testing::kTigerPomdp};
  if (testing::have_pomdp_benchmarks())
    for (const char* f : {"cassandra_4x3.95.POMDP", "cassandra_parr95.95.POMDP", "nova_paint_95.pomdp"})
      seeds.push_back(read(dir / f));
  fuzz(seeds, kPomdpPieces, iterations(20000, 1), 20261213, "fuzz.pomdp", ".pomdp", [](const std::string& text) {
    const Pomdp m = parse_pomdp(text, "fuzz.pomdp");
    // Written with legal names, it reads back as the same model.
    const std::string written = format_pomdp(m);
    ASSERT_TRUE(testing::unnamed(parse_pomdp(written, "fuzz-written.pomdp")) == testing::unnamed(m)) << text;
  });
}

// The same for POMDPX: corrupted XML, tables and variables are read or refused with a
// FormatError naming the file, never anything else.
TEST(PomdpFuzz, CorruptedPomdpxFilesAreReadOrRefusedNeverCrash) {
  std::vector<std::string> seeds = {
      testing::pomdpx_document(testing::kDoorLightVariables, testing::kDoorLightFunctions)};
  if (testing::have_pomdp_benchmarks()) seeds.push_back(read(testing::pomdpx_benchmarks() / "Tiger.pomdpx"));
  fuzz(seeds, kPomdpxPieces, iterations(5000, 4), 20261218, "fuzz.pomdpx", "POMDPX",
       [](const std::string& text) { ASSERT_GT(parse_pomdpx(text, "fuzz.pomdpx").pomdp.num_states, 0); });
}

}  // namespace
}  // namespace aspectlab::pomdp
