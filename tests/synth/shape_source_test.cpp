#include "synth/shape_source.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace supple {
namespace {

// Each share option names one field of the options, snake case, with its own help; setting it
// through the list sets that field.
TEST(ShapeShares, EachNamesOneFieldOfTheOptions) {
  ShapeSourceOptions o;
  const std::vector<ShapeShare> shares = shape_shares(o);
  ASSERT_EQ(shares.size(), 13u);
  std::set<std::string> names;
  std::set<const double*> fields;
  for (std::size_t k = 0; k < shares.size(); ++k) {
    const std::string name = shares[k].name;
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_TRUE(fields.insert(shares[k].value).second) << name;
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos) << name;
    EXPECT_EQ(name.substr(name.size() - 6), "_share") << name;
    EXPECT_GT(std::string(shares[k].help).size(), 20u) << name;
    *shares[k].value = 0.01 * double(k + 1);
  }
  EXPECT_DOUBLE_EQ(o.humans.stylised_share, 0.01);
  EXPECT_DOUBLE_EQ(o.humans.chibi_share, 0.02);
  EXPECT_DOUBLE_EQ(o.humans.blocky_share, 0.03);
  EXPECT_DOUBLE_EQ(o.humans.clothed_share, 0.04);
  EXPECT_DOUBLE_EQ(o.humans.hair_share, 0.05);
  EXPECT_DOUBLE_EQ(o.humans.splayed_share, 0.06);
  EXPECT_DOUBLE_EQ(o.quadrupeds.bushy_tail_share, 0.07);
  EXPECT_DOUBLE_EQ(o.quadrupeds.stocky_share, 0.08);
  EXPECT_DOUBLE_EQ(o.varied_share, 0.09);
  EXPECT_DOUBLE_EQ(o.quadrupeds.tail_carriage_share, 0.10);
  EXPECT_DOUBLE_EQ(o.humans.long_limbed_share, 0.11);
  EXPECT_DOUBLE_EQ(o.humans.symmetric_share, 0.12);
  EXPECT_DOUBLE_EQ(o.humans.arms_down_share, 0.13);
}

// The source hands its quadrupeds the options' pose strength and varied share: a rest-pose,
// all-varied source draws what the generator draws with those options.
TEST(ShapeSource, PassesPoseStrengthAndVariedShareToTheGenerator) {
  ShapeSourceOptions o;
  o.pose_strength = 0;
  o.varied_share = 1;
  o.quadrupeds.stocky_share = 1;
  const ShapeSource source(Category::quadruped, "", o);
  QuadrupedGeneratorOptions g;
  g.pose_strength = 0;
  g.varied_share = 1;
  g.stocky_share = 1;
  const GeneratedShape a = source(7), b = generate_quadruped(7, g);
  ASSERT_EQ(a.skeleton.joints.size(), b.skeleton.joints.size());
  for (std::size_t j = 0; j < a.skeleton.joints.size(); ++j) EXPECT_EQ(a.skeleton.joints[j].pos, b.skeleton.joints[j].pos);
  EXPECT_NE(generate_quadruped(7).skeleton.joints.back().pos, a.skeleton.joints.back().pos);
}

}  // namespace
}  // namespace supple
