// Tests core/sweep/case_overlay.h: a sweep's value lands where its key says, and a value
// that would make a case no case file could hold is refused (issue 9: the sweep-spec fuzzer
// found samples with tether loads of 1e15 lbf, beyond the readers' cap of 1e10).
#include "core/sweep/case_overlay.h"

#include <string>

#include <gtest/gtest.h>

#include "core/io/case_fields.h"
#include "core/io/read_case.h"
#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "core/sweep/sweep_setup.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

const Case& Sample() {
  static const Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  return c;
}

/// The message of the InputError that applying `value` to `key` raises ("" if none).
std::string ApplyError(const std::string& key, double value) {
  Case c = Sample();
  try {
    CaseOverlayTarget::Resolve(key, c).Apply(c, value);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Whether the case reader accepts `c` written out (the sweep's samples must be such cases).
bool Readable(const Case& c) {
  try {
    io::ParseTomlCase(io::WriteTomlCase(c).toml, "", "sample.toml");
  } catch (const InputError&) {
    return false;
  }
  return true;
}

TEST(CaseOverlay, ScalarBeyondTheCaseMagnitudeIsRefused) {
  EXPECT_NE(ApplyError("forebody.WT", 2 * io::kMaxCaseMagnitude).find("is beyond"), std::string::npos);
  EXPECT_NE(ApplyError("control.TTT", 1e300).find("control.TTT = 1e+300: is beyond"),
            std::string::npos)
      << ApplyError("control.TTT", 1e300);
  EXPECT_EQ(ApplyError("forebody.WT", io::kMaxCaseMagnitude), "");
}

TEST(CaseOverlay, ScaleThatMakesAnEntryBeyondTheCaseMagnitudeIsRefused) {
  // The sample's tether loads PT reach ~1e5 lbf: a factor of 1e6 puts them past 1e10.
  for (const char* key : {"scale.tether.load", "scale.tether.spring", "scale.lines.load"}) {
    const std::string why = ApplyError(key, 1e6);
    EXPECT_NE(why.find(std::string(key) + " = 1000000: makes an entry"), std::string::npos) << why;
    EXPECT_NE(why.find("is beyond"), std::string::npos) << why;
  }
  EXPECT_NE(ApplyError("scale.forebody.CCA", 1e300).find("is beyond"), std::string::npos);
}

TEST(CaseOverlay, FractionalLineCountIsRefused) {
  // NS and NT are counts: both readers refuse 56.5 lines; a sweep drawing NS from a
  // continuous distribution ran such a case.
  EXPECT_EQ(ApplyError("decelerator.NS", 56.5), "decelerator.NS = 56.5: must be a whole number");
  EXPECT_EQ(ApplyError("tether.NT", 2.5), "tether.NT = 2.5: must be a whole number");
  EXPECT_EQ(ApplyError("decelerator.NS", 56.0), "");
}

TEST(CaseOverlay, AcceptedValuesMakeReadableCases) {
  Case c = Sample();
  const CaseOverlayTarget load = CaseOverlayTarget::Resolve("scale.tether.load", c);
  load.Apply(c, 2.0);
  EXPECT_EQ(c.decelerator->tether.pt[1], 2.0 * Sample().decelerator->tether.pt[1]);
  CaseOverlayTarget::Resolve("forebody.WT", c).Apply(c, 1e9);
  EXPECT_TRUE(Readable(c));
}

TEST(CaseOverlay, SetThatBreaksARelationOfTheCaseIsRefused) {
  // Found by the sweep-spec fuzzer: [sweep.set] "control.TTT" = 0 passed its own checks and
  // made a base with TTT = TO, which neither case reader accepts.
  io::SweepSpec spec;
  spec.source = "spec.toml";
  spec.settings = {{"control.TTT", 0.0}};
  spec.parameters.push_back({"forebody.WT", {}, {}});
  spec.parameters[0].distribution.min = 1;
  spec.parameters[0].distribution.max = 2;
  spec.samples = 1;
  std::string message;
  try {
    PrepareSweep(spec, Sample());
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("spec.toml: sweep.set: the base case with these values is not a valid case"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("TTT = 0 must be greater than TO"), std::string::npos) << message;
}

}  // namespace
}  // namespace drogue::core::sweep
