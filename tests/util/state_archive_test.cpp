// StateArchive: one persist function saves and restores a class's members with their exact bits,
// and a restore names the member it cannot read.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "util/state_archive.h"

namespace shaker {
namespace {

struct Accumulators {
  double t = 0;
  long n = 0;
  std::vector<double> sums;
  std::vector<double> fixed;
  void persist(StateArchive& a) { a("t", t), a("n", n), a("sums", sums), a.sized("fixed", fixed); }
};

TEST(StateArchive, ARestoreGivesBackTheSavedBits) {
  Accumulators a{0.1 + 0.2, 7, {1.0 / 3, -0.0, std::nextafter(1.0, 2.0)}, {2.5, 3.5}};
  StateArchive out;
  a.persist(out);
  Accumulators b;
  b.fixed.resize(2);
  StateArchive in(out.take(), "test");
  b.persist(in);
  EXPECT_EQ(b.t, a.t);
  EXPECT_EQ(b.n, 7);
  ASSERT_EQ(b.sums.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(std::signbit(b.sums[k]), std::signbit(a.sums[k]));
    EXPECT_EQ(b.sums[k], a.sums[k]);
  }
  EXPECT_EQ(b.fixed, a.fixed);
}

TEST(StateArchive, AVectorOfAnotherLengthThanTheRestoringSideSizedIsRefused) {
  Accumulators a{1, 1, {}, {1, 2, 3}};
  StateArchive out;
  a.persist(out);
  Accumulators b;
  b.fixed.resize(2);  // begin() sized it for another geometry
  StateArchive in(out.take(), "checkpoint");
  try {
    b.persist(in);
    FAIL() << "restored a vector of the wrong length";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("'fixed' holds 3 values, not 2"), std::string::npos) << e.what();
  }
}

TEST(StateArchive, AMissingOrMistypedMemberIsNamed) {
  StateArchive in(nlohmann::json{{"t", "text"}}, "state x");
  Accumulators b;
  try {
    b.persist(in);
    FAIL();
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("state x: member 't' is not a number"), std::string::npos) << e.what();
  }
  StateArchive none(nlohmann::json::object(), "state y");
  EXPECT_THROW(b.persist(none), StateError);
}

}  // namespace
}  // namespace shaker
