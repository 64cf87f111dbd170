// Knot vectors: the uniform default, the full and the paper's short form, and what is rejected.
#include "nurbs/knots.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/reference.h"

namespace fcd {
namespace {

// The error thrown by clampedKnots, or a failure when none is thrown.
Error knotError(const std::vector<double>& knots, int count, int p) {
  try {
    clampedKnots(knots, count, p, "a.json: /channels/0/keys/0/curve/knots");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "knots accepted";
  return Error(ErrorKind::Usage, "", "");
}

TEST(Knots, UniformClampedHasEndsRepeatedAndEvenInterior) {
  EXPECT_EQ(uniformClampedKnots(4, 3, 0, 1), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(uniformClampedKnots(5, 2, 0, 1),
            (std::vector<double>{0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1}));
  EXPECT_EQ(uniformClampedKnots(3, 1, 2, 4), (std::vector<double>{2, 2, 3, 4, 4}));
  for (int p = 1; p <= 5; ++p)
    for (int count = p + 1; count < 12; ++count) {
      const auto k = uniformClampedKnots(count, p, 0, 1);
      ASSERT_EQ(k.size(), static_cast<size_t>(count + p + 1));
      const auto r = test::refUniformKnots(count, p);
      for (size_t i = 0; i < k.size(); ++i) EXPECT_NEAR(k[i], r[i], 1e-15);
    }
}

TEST(Knots, FullFormIsKeptAndShortFormGainsOneEndKnotEachSide) {
  const std::vector<double> full{0, 0, 0, 0.4, 0.6, 1, 1, 1};  // p = 2, 5 points
  EXPECT_EQ(clampedKnots(full, 5, 2, "w"), full);
  const std::vector<double> short_form{0, 0, 0.4, 0.6, 1, 1};
  EXPECT_EQ(clampedKnots(short_form, 5, 2, "w"), full);
  // Degree 1, short form: ends given once.
  EXPECT_EQ(clampedKnots({0, 0.5, 1}, 3, 1, "w"), (std::vector<double>{0, 0, 0.5, 1, 1}));
  // Interior multiplicity up to p is allowed.
  EXPECT_NO_THROW(clampedKnots({0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1}, 7, 3, "w"));
}

TEST(Knots, WrongCountIsRejectedSayingWhatIsExpected) {
  const Error e = knotError({0, 0, 1, 1}, 4, 2);
  EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  EXPECT_EQ(e.where(), "a.json: /channels/0/keys/0/curve/knots");
  EXPECT_NE(std::string(e.what()).find("expected 7 knots (or 5"), std::string::npos) << e.what();
}

TEST(Knots, NotClampedIsRejected) {
  const Error e = knotError({0, 0, 0.2, 0.5, 1, 1, 1}, 4, 2);
  EXPECT_EQ(e.where(), "a.json: /channels/0/keys/0/curve/knots");
  EXPECT_NE(std::string(e.what()).find("not clamped"), std::string::npos) << e.what();
  EXPECT_NE(std::string(knotError({0, 0, 0, 0.5, 0.9, 1, 1}, 4, 2).what()).find("not clamped"),
            std::string::npos);
}

TEST(Knots, DecreasingKnotIsRejectedNamingItsIndex) {
  const Error e = knotError({0, 0, 0, 0.6, 0.4, 1, 1, 1}, 5, 2);
  EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  EXPECT_EQ(e.where(), "a.json: /channels/0/keys/0/curve/knots/4");
  EXPECT_NE(std::string(e.what()).find("decrease"), std::string::npos);
}

TEST(Knots, CollapsedKnotVectorIsRejected) {
  const Error e = knotError({0.5, 0.5, 0.5, 0.5, 0.5, 0.5}, 3, 2);
  EXPECT_NE(std::string(e.what()).find("spans nothing"), std::string::npos) << e.what();
  // An interior knot on an end knot collapses the first span.
  EXPECT_NE(std::string(knotError({0, 0, 0, 0, 0.5, 1, 1, 1}, 5, 2).what()).find("strictly"),
            std::string::npos);
}

TEST(Knots, InteriorMultiplicityAboveDegreeIsRejected) {
  const Error e = knotError({0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, 6, 2);
  EXPECT_EQ(e.where(), "a.json: /channels/0/keys/0/curve/knots");
  EXPECT_NE(std::string(e.what()).find("repeats more than 2"), std::string::npos) << e.what();
}

TEST(Knots, NonFiniteKnotIsRejected) {
  const Error e = knotError({0, 0, 0, NAN, 1, 1, 1}, 4, 2);
  EXPECT_EQ(e.where(), "a.json: /channels/0/keys/0/curve/knots/3");
}

}  // namespace
}  // namespace fcd
