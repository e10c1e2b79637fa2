#include "train/training_log.h"

#include <gtest/gtest.h>

#include "../test_files.h"

namespace supple {
namespace {

const std::string kHeader = "step,loss,aux_loss,samples_per_s,val_loss,val_joint_error,val_count_accuracy\n";

// An interrupted run logged steps 60 and 80 past its checkpoint at 40: they go, the rest stays
// as it was, and a second call finds nothing to drop.
TEST(TrainingLog, DropsTheRowsPastTheCheckpoint) {
  const test::TempDir dir;
  const std::string kept = kHeader + "20,0.5,0.4,20.1,,,\n40,0.45,0.35,20.3,0.4,15.2,0\n";
  const auto log = dir.write("joints_log.csv", kept + "60,0.44,0.34,20.2,,,\n80,0.43,0.33,19.9,,,\n");
  drop_log_rows_after(log, 40);
  EXPECT_EQ(test::read_file(log), kept);
  drop_log_rows_after(log, 40);
  EXPECT_EQ(test::read_file(log), kept);
}

// Nothing past the step: the file is not rewritten (its bytes, a missing final newline
// included, stay as they were); a header alone stays too.
TEST(TrainingLog, LeavesALogWithNothingPastTheStepAlone) {
  const test::TempDir dir;
  const std::string bytes = kHeader + "20,0.5,0.4,20.1,,,\n40,0.45,0.35,20.3,,,";
  const auto log = dir.write("a_log.csv", bytes);
  drop_log_rows_after(log, 40);
  EXPECT_EQ(test::read_file(log), bytes);
  const auto header = dir.write("b_log.csv", kHeader);
  drop_log_rows_after(header, 0);
  EXPECT_EQ(test::read_file(header), kHeader);
}

// A missing log and a row that does not start with a step number are errors naming the file;
// the broken log is left as it was.
TEST(TrainingLog, RejectsMissingAndBrokenLogs) {
  const test::TempDir dir;
  const auto missing = dir.path() / "missing_log.csv";
  test::expect_input_error([&] { drop_log_rows_after(missing, 10); }, missing.string(), "cannot read");
  const std::string broken = kHeader + "20,0.5,0.4,20.1,,,\nabc,0.4,0.3,20,,,\n60,0.4,0.3,20,,,\n";
  const auto log = dir.write("broken_log.csv", broken);
  test::expect_input_error([&] { drop_log_rows_after(log, 40); }, log.string(), "row 3");
  EXPECT_EQ(test::read_file(log), broken);
  const auto no_comma = dir.write("short_log.csv", kHeader + "20\n");
  test::expect_input_error([&] { drop_log_rows_after(no_comma, 40); }, no_comma.string(), "step number");
}

}  // namespace
}  // namespace supple
