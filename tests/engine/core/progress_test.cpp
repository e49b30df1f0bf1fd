#include "engine/core/progress.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/core/error.h"

namespace headscan {
namespace {

class RecordingSink : public ProgressSink {
 public:
  void report(double fraction, std::string_view) override { seen.push_back(fraction); }
  bool cancelled() const override { return cancel; }
  std::vector<double> seen;
  bool cancel = false;
};

TEST(Progress, SubRangesMapOntoTheParent) {
  RecordingSink sink;
  Progress p(&sink);
  const Progress second = p.sub(0.5, 1.0);
  second.report(0.0, "x");
  second.report(0.5, "x");
  second.sub(0.0, 0.5).report(1.0, "x");
  ASSERT_EQ(sink.seen.size(), 3u);
  EXPECT_DOUBLE_EQ(sink.seen[0], 0.5);
  EXPECT_DOUBLE_EQ(sink.seen[1], 0.75);
  EXPECT_DOUBLE_EQ(sink.seen[2], 0.75);
}

TEST(Progress, CancelThrows) {
  RecordingSink sink;
  Progress p(&sink);
  EXPECT_NO_THROW(p.checkCancelled());
  sink.cancel = true;
  EXPECT_THROW(p.checkCancelled(), Cancelled);
  EXPECT_NO_THROW(Progress().checkCancelled());
}

TEST(InputError, MessageNamesTheSource) {
  const InputError e(std::filesystem::path("/tmp/a.ply"), "truncated body");
  EXPECT_STREQ(e.what(), "/tmp/a.ply: truncated body");
  EXPECT_EQ(e.reason(), "truncated body");
}

}  // namespace
}  // namespace headscan
