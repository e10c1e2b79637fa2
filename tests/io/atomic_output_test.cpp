#include "io/atomic_output.h"

#include <gtest/gtest.h>

#include "../test_files.h"
#include "core/errors.h"

namespace supple {
namespace {

TEST(AtomicOutput, WritesEverythingOnCommitAndNothingBefore) {
  test::TempDir d;
  AtomicOutput out;
  out.add(d.path() / "sub" / "a.txt", "alpha");
  out.add(d.path() / "sub" / "b.txt", "beta");
  EXPECT_FALSE(std::filesystem::exists(d.path() / "sub" / "a.txt"));
  out.commit();
  EXPECT_EQ(test::read_file(d.path() / "sub" / "a.txt"), "alpha");
  EXPECT_EQ(test::read_file(d.path() / "sub" / "b.txt"), "beta");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(d.path() / "sub")) files += e.is_regular_file();
  EXPECT_EQ(files, 2);  // no temporaries left behind
}

TEST(AtomicOutput, FailureLeavesOldFilesAndNoTemporaries) {
  test::TempDir d;
  const auto keep = d.write("keep.txt", "old");
  d.write("blocker", "a file where a directory is needed");
  AtomicOutput out;
  out.add(keep, "new");
  out.add(d.path() / "blocker" / "x.txt", "x");
  EXPECT_THROW(out.commit(), OutputError);
  EXPECT_EQ(test::read_file(keep), "old");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(d.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

}  // namespace
}  // namespace supple
