// Tests core/io/case_relations.h: the sample case breaks no relation; each relation, broken
// alone, is named with its field and values; a body given directly skips its 1974 items.
#include "core/io/case_relations.h"

#include <string>

#include <gtest/gtest.h>

#include "core/io/case_fields.h"
#include "core/io/read_case.h"

using drogue::core::models::Case;
using drogue::core::models::DeceleratorData;

namespace drogue::core::io {
namespace {

constexpr OptionSpelling kSpelling{"true", "false"};

/// The sample case in boundary units, as the readers hold it when they check relations.
Case Sample() {
  Case c = ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml").at(0);
  ConvertCase(c, c.units, Direction::kFromSi);
  return c;
}

std::string Said(const std::optional<BrokenRelation>& broken) {
  return broken ? broken->field + " " + broken->what : "(none)";
}

TEST(CaseRelations, SampleBreaksNone) { EXPECT_EQ(Said(FirstBrokenRelation(Sample(), kSpelling)), "(none)"); }

TEST(CaseRelations, EndTimeMustFollowTheStart) {
  Case c = Sample();
  c.control.t0 = 2;
  c.control.ttt = 2;  // equal: no time to run
  EXPECT_EQ(Said(FirstBrokenRelation(c, kSpelling)), "TTT = 2 must be greater than TO = 2");
  c.control.ttt = 2.5;
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
}

// Issue 22 item 9: the 1974 inertia items, as a sweep's sample or Case.override changes them,
// get the checks of a tensor given directly (core/models/inertia_check.h).
TEST(CaseRelations, InertiaItemsMustBeAPhysicalTensor) {
  Case c = Sample();
  c.forebody.izb = 8700000.0;  // 8.7e6 ≤ 171149 + 8539000 = 8.71e6: a mass distribution exists
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
  c.forebody.izb = 8800000.0;
  c.forebody.ixb = 300000.0;
  c.forebody.iyb = 8400000.0;  // 8.8e6 > 8.7e6
  const std::string said = Said(FirstBrokenRelation(c, kSpelling));
  EXPECT_EQ(said.rfind("IZB = 8800000: the forebody's inertia (IXB = 300000, IYB = 8400000, IZB = 8800000", 0), 0u)
      << said;
  EXPECT_NE(said.find("the largest exceeds the sum of the others"), std::string::npos) << said;
  c = Sample();
  c.forebody.ixyb = 2000000.0;  // 171149·8539000 < 2e6²
  EXPECT_NE(Said(FirstBrokenRelation(c, kSpelling)).find("IXYB = 2000000: the forebody's inertia"), std::string::npos);
  EXPECT_NE(Said(FirstBrokenRelation(c, kSpelling)).find("is not positive definite"), std::string::npos);
}

TEST(CaseRelations, SimplifiedForebodyNeedsZeroOffsets) {
  Case c = Sample();
  c.forebody.general = false;
  c.forebody.p_BoBcm_B = {0, 0, 0};
  c.forebody.ixyb = c.forebody.ixzb = c.forebody.iyzb = 0;
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
  c.forebody.ixzb = 3;
  EXPECT_EQ(Said(FirstBrokenRelation(c, {"1", "0"})),
            "OPOS = 0 but IXZB = 3; the simplified equations (OPOS = 0) need zero c.g. offsets "
            "and products of inertia");
  c.forebody.general = true;
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
}

TEST(CaseRelations, LinesMustBeLongEnoughForTheDiameter) {
  Case c = Sample();
  Case::Decelerator& d = *c.decelerator;
  d.body.dp = 10;
  d.body.ls = 3.19;  // LS² = 10.1761 > 0.10176 DP² = 10.176
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
  d.body.ls = 3.18;  // 10.1124
  EXPECT_EQ(Said(FirstBrokenRelation(c, kSpelling)),
            "LS = 3.18 is too short for DP = 10 (the listing's LSCLO = sqrt(LS² − 0.10176 DP²))");
  c.bodies.decelerator.emplace();  // given directly: its 1974 items are unused
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
}

TEST(CaseRelations, AddedMassFitNeedsPositiveDistinctPoints) {
  Case c = Sample();
  DeceleratorData& b = c.decelerator->body;
  b.added_mass = true;
  b.amax1 = 1, b.amax2 = 2, b.dsx1 = 3, b.dsx2 = 4, b.amay1 = 5, b.amay2 = 6, b.dsy1 = 7,
  b.dsy2 = 8;
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
  b.amay2 = 0;
  EXPECT_EQ(Said(FirstBrokenRelation(c, kSpelling)),
            "AMAY2 = 0 must be positive with OPAM = true (log–log added-mass fit)");
  b.amay2 = 6;
  b.dsy2 = 7;
  EXPECT_EQ(Said(FirstBrokenRelation(c, kSpelling)),
            "DSX1 and DSX2 (DSY1 and DSY2) must differ with OPAM = true (log–log added-mass fit)");
  b.added_mass = false;  // the fit is unused
  EXPECT_FALSE(FirstBrokenRelation(c, kSpelling));
}

}  // namespace
}  // namespace drogue::core::io
