#include "category/bone_lengths.h"

namespace supple {

std::vector<BoneLength> bone_lengths(Category category) {
  switch (category) {
    case Category::body:
      return {
      {0, 0},  // pelvis (root)
      {0.1124, 0.0192},  // left_hip
      {0.1124, 0.0192},  // right_hip
      {0.1077, 0.0164},  // spine1
      {0.3696, 0.0971},  // left_knee
      {0.3696, 0.0971},  // right_knee
      {0.0890, 0.0146},  // spine2
      {0.3359, 0.0803},  // left_ankle
      {0.3359, 0.0803},  // right_ankle
      {0.1414, 0.0235},  // spine3
      {0.1393, 0.0242},  // left_foot
      {0.1393, 0.0242},  // right_foot
      {0.1513, 0.0267},  // neck
      {0.1131, 0.0184},  // left_collar
      {0.1131, 0.0184},  // right_collar
      {0.1015, 0.0190},  // head
      {0.1402, 0.0258},  // left_shoulder
      {0.1402, 0.0258},  // right_shoulder
      {0.1991, 0.0548},  // left_elbow
      {0.1991, 0.0548},  // right_elbow
      {0.2002, 0.0343},  // left_wrist
      {0.2002, 0.0343},  // right_wrist
      {0.0874, 0.0159},  // left_hand
      {0.0874, 0.0159},  // right_hand
      };
    case Category::quadruped:
      return {
      {0, 0},  // pelvis (root)
      {0.1517, 0.0190},  // spine1
      {0.1516, 0.0190},  // spine2
      {0.1516, 0.0190},  // spine3
      {0.1516, 0.0190},  // spine4
      {0.1516, 0.0190},  // spine5
      {0.1517, 0.0190},  // spine6
      {0.1426, 0.0445},  // neck1
      {0.1426, 0.0445},  // neck2
      {0.0820, 0.0120},  // head
      {0.1386, 0.0312},  // front_left_upper
      {0.2644, 0.0615},  // front_left_lower
      {0.2779, 0.0646},  // front_left_ankle
      {0.1272, 0.0359},  // front_left_paw
      {0.1386, 0.0312},  // front_right_upper
      {0.2644, 0.0615},  // front_right_lower
      {0.2779, 0.0646},  // front_right_ankle
      {0.1272, 0.0359},  // front_right_paw
      {0.1364, 0.0313},  // hind_left_upper
      {0.2723, 0.0633},  // hind_left_lower
      {0.2894, 0.0673},  // hind_left_ankle
      {0.1257, 0.0355},  // hind_left_paw
      {0.1364, 0.0313},  // hind_right_upper
      {0.2723, 0.0633},  // hind_right_lower
      {0.2894, 0.0673},  // hind_right_ankle
      {0.1257, 0.0355},  // hind_right_paw
      {0.0285, 0.0038},  // tail1
      {0.1022, 0.0556},  // tail2
      {0.1022, 0.0556},  // tail3
      {0.1022, 0.0556},  // tail4
      {0.1022, 0.0556},  // tail5
      {0.1022, 0.0556},  // tail6
      {0.0894, 0.0240},  // left_ear1
      {0.0313, 0.0092},  // left_ear2
      {0.0208, 0.0061},  // left_ear3
      {0.0894, 0.0240},  // right_ear1
      {0.0313, 0.0092},  // right_ear2
      {0.0208, 0.0061},  // right_ear3
      };
    case Category::hand:
      return {
      {0, 0},  // wrist (root)
      {0.3558, 0.0746},  // thumb1
      {0.2177, 0.0508},  // thumb2
      {0.2971, 0.0687},  // thumb3
      {0.1390, 0.0364},  // thumb4
      {0.2948, 0.0624},  // index0
      {0.4492, 0.1026},  // index1
      {0.3118, 0.0745},  // index2
      {0.1853, 0.0426},  // index3
      {0.1375, 0.0405},  // index4
      {0.3017, 0.0640},  // middle0
      {0.4487, 0.1009},  // middle1
      {0.3448, 0.0807},  // middle2
      {0.2087, 0.0467},  // middle3
      {0.1648, 0.0486},  // middle4
      {0.2885, 0.0605},  // ring0
      {0.4171, 0.0962},  // ring1
      {0.3327, 0.0741},  // ring2
      {0.1962, 0.0458},  // ring3
      {0.1637, 0.0456},  // ring4
      {0.3319, 0.0699},  // pinky0
      {0.4307, 0.0939},  // pinky1
      {0.1991, 0.0430},  // pinky2
      {0.1168, 0.0264},  // pinky3
      {0.1137, 0.0370},  // pinky4
      };
  }
  return {};
}

std::vector<BoneLength> pair_separations(Category category) {
  switch (category) {
    case Category::body:
      return {
      {0, 0},  // pelvis
      {0.2197, 0.0374},  // left_hip
      {0.2197, 0.0374},  // right_hip
      {0, 0},  // spine1
      {0, 0},  // left_knee
      {0, 0},  // right_knee
      {0, 0},  // spine2
      {0, 0},  // left_ankle
      {0, 0},  // right_ankle
      {0, 0},  // spine3
      {0, 0},  // left_foot
      {0, 0},  // right_foot
      {0, 0},  // neck
      {0.0502, 0.0083},  // left_collar
      {0.0502, 0.0083},  // right_collar
      {0, 0},  // head
      {0, 0},  // left_shoulder
      {0, 0},  // right_shoulder
      {0, 0},  // left_elbow
      {0, 0},  // right_elbow
      {0, 0},  // left_wrist
      {0, 0},  // right_wrist
      {0, 0},  // left_hand
      {0, 0},  // right_hand
      };
    case Category::quadruped:
      return {
      {0, 0},  // pelvis
      {0, 0},  // spine1
      {0, 0},  // spine2
      {0, 0},  // spine3
      {0, 0},  // spine4
      {0, 0},  // spine5
      {0, 0},  // spine6
      {0, 0},  // neck1
      {0, 0},  // neck2
      {0, 0},  // head
      {0.1749, 0.0432},  // front_left_upper
      {0, 0},  // front_left_lower
      {0, 0},  // front_left_ankle
      {0, 0},  // front_left_paw
      {0.1749, 0.0432},  // front_right_upper
      {0, 0},  // front_right_lower
      {0, 0},  // front_right_ankle
      {0, 0},  // front_right_paw
      {0.1784, 0.0429},  // hind_left_upper
      {0, 0},  // hind_left_lower
      {0, 0},  // hind_left_ankle
      {0, 0},  // hind_left_paw
      {0.1784, 0.0429},  // hind_right_upper
      {0, 0},  // hind_right_lower
      {0, 0},  // hind_right_ankle
      {0, 0},  // hind_right_paw
      {0, 0},  // tail1
      {0, 0},  // tail2
      {0, 0},  // tail3
      {0, 0},  // tail4
      {0, 0},  // tail5
      {0, 0},  // tail6
      {0.1104, 0.0297},  // left_ear1
      {0, 0},  // left_ear2
      {0, 0},  // left_ear3
      {0.1104, 0.0297},  // right_ear1
      {0, 0},  // right_ear2
      {0, 0},  // right_ear3
      };
    case Category::hand:
      return std::vector<BoneLength>(category_layout(category).num_joints());
  }
  return {};
}

std::vector<double> bend_limits(Category category) {
  switch (category) {
    case Category::body:
      return {
      -1,  // pelvis (no parent bone)
      -1,  // left_hip (no parent bone)
      -1,  // right_hip (no parent bone)
      -1,  // spine1 (no parent bone)
      -0.2005,  // left_knee
      -0.2005,  // right_knee
      0.8765,  // spine2
      -0.7199,  // left_ankle
      -0.7199,  // right_ankle
      0.8532,  // spine3
      -0.5020,  // left_foot
      -0.5020,  // right_foot
      0.7738,  // neck
      0.2400,  // left_collar
      0.2400,  // right_collar
      0.8572,  // head
      -0.2283,  // left_shoulder
      -0.2283,  // right_shoulder
      -0.5960,  // left_elbow
      -0.5960,  // right_elbow
      -0.7168,  // left_wrist
      -0.7168,  // right_wrist
      0.3987,  // left_hand
      0.3987,  // right_hand
      };
    case Category::quadruped:
      return {
      -1,  // pelvis (no parent bone)
      -1,  // spine1 (no parent bone)
      0.9932,  // spine2
      0.9927,  // spine3
      0.9920,  // spine4
      0.9913,  // spine5
      0.9929,  // spine6
      0.2519,  // neck1
      0.8464,  // neck2
      0.6950,  // head
      -0.5195,  // front_left_upper
      -0.3719,  // front_left_lower
      0.2396,  // front_left_ankle
      0.2788,  // front_left_paw
      -0.5195,  // front_right_upper
      -0.3719,  // front_right_lower
      0.2396,  // front_right_ankle
      0.2788,  // front_right_paw
      -1,  // hind_left_upper (no parent bone)
      -0.1530,  // hind_left_lower
      -0.8778,  // hind_left_ankle
      -0.2885,  // hind_left_paw
      -1,  // hind_right_upper (no parent bone)
      -0.1530,  // hind_right_lower
      -0.8778,  // hind_right_ankle
      -0.2885,  // hind_right_paw
      -1,  // tail1 (no parent bone)
      0.1911,  // tail2
      0.5812,  // tail3
      0.5704,  // tail4
      0.5691,  // tail5
      0.5691,  // tail6
      0.0457,  // left_ear1
      0.8200,  // left_ear2
      1.0000,  // left_ear3
      0.0457,  // right_ear1
      0.8200,  // right_ear2
      1.0000,  // right_ear3
      };
    case Category::hand:
      return {
      -1,  // wrist (no parent bone)
      -1,  // thumb1 (no parent bone)
      -0.3575,  // thumb2
      -0.0580,  // thumb3
      -0.1485,  // thumb4
      -1,  // index0 (no parent bone)
      0.7411,  // index1
      -0.5076,  // index2
      -0.3702,  // index3
      -0.1366,  // index4
      -1,  // middle0 (no parent bone)
      0.7183,  // middle1
      -0.4938,  // middle2
      -0.2928,  // middle3
      -0.1799,  // middle4
      -1,  // ring0 (no parent bone)
      0.6705,  // ring1
      -0.5347,  // ring2
      -0.3067,  // ring3
      -0.1766,  // ring4
      -1,  // pinky0 (no parent bone)
      0.6995,  // pinky1
      -0.5703,  // pinky2
      -0.3044,  // pinky3
      -0.1879,  // pinky4
      };
  }
  return {};
}

std::vector<BendLead> bend_leads(Category category) {
  // python3 scripts/bend_leads.py DIR JOINT... on the shapes of bone_lengths, JOINT the axial
  // joints (skeleton/limb_centring.h) of the left side that have one child
  switch (category) {
    case Category::quadruped:
      return {
      {0, 0},  // pelvis
      {0, 0},  // spine1
      {0, 0},  // spine2
      {0, 0},  // spine3
      {0, 0},  // spine4
      {0, 0},  // spine5
      {0, 0},  // spine6
      {0, 0},  // neck1
      {0, 0},  // neck2
      {0, 0},  // head
      {0, 0},  // front_left_upper
      {-0.0001, 0.0049},  // front_left_lower
      {-0.0014, 0.0067},  // front_left_ankle
      {0, 0},  // front_left_paw
      {0, 0},  // front_right_upper
      {-0.0001, 0.0049},  // front_right_lower
      {-0.0014, 0.0067},  // front_right_ankle
      {0, 0},  // front_right_paw
      {0, 0},  // hind_left_upper
      {0.0003, 0.0019},  // hind_left_lower
      {-0.0019, 0.0081},  // hind_left_ankle
      {0, 0},  // hind_left_paw
      {0, 0},  // hind_right_upper
      {0.0003, 0.0019},  // hind_right_lower
      {-0.0019, 0.0081},  // hind_right_ankle
      {0, 0},  // hind_right_paw
      {0, 0},  // tail1
      {-0.0021, 0.0247},  // tail2
      {0.0005, 0.0084},  // tail3
      {-0.0003, 0.0083},  // tail4
      {-0.0017, 0.0099},  // tail5
      {0, 0},  // tail6
      {0, 0},  // left_ear1
      {0, 0},  // left_ear2
      {0, 0},  // left_ear3
      {0, 0},  // right_ear1
      {0, 0},  // right_ear2
      {0, 0},  // right_ear3
      };
    case Category::hand:
      return {
      {0, 0},  // wrist
      {0, 0},  // thumb1
      {0, 0},  // thumb2
      {0.0025, 0.0015},  // thumb3
      {0, 0},  // thumb4
      {0, 0},  // index0
      {0, 0},  // index1
      {-0.0020, 0.0127},  // index2
      {0.0006, 0.0028},  // index3
      {0, 0},  // index4
      {0, 0},  // middle0
      {0, 0},  // middle1
      {-0.0053, 0.0047},  // middle2
      {0.0003, -0.0040},  // middle3
      {0, 0},  // middle4
      {0, 0},  // ring0
      {0, 0},  // ring1
      {-0.0019, -0.0008},  // ring2
      {0.0008, -0.0003},  // ring3
      {0, 0},  // ring4
      {0, 0},  // pinky0
      {0, 0},  // pinky1
      {-0.0019, 0.0020},  // pinky2
      {0.0001, -0.0009},  // pinky3
      {0, 0},  // pinky4
      };
    case Category::body:
      return {
      {0, 0},  // pelvis
      {0, 0},  // left_hip
      {0, 0},  // right_hip
      {0, 0},  // spine1
      {0.0055, 0.0038},  // left_knee
      {0.0055, 0.0038},  // right_knee
      {0, 0},  // spine2
      {-0.0160, 0.0130},  // left_ankle
      {-0.0160, 0.0130},  // right_ankle
      {0, 0},  // spine3
      {0, 0},  // left_foot
      {0, 0},  // right_foot
      {0, 0},  // neck
      {0, 0},  // left_collar
      {0, 0},  // right_collar
      {0, 0},  // head
      {0, 0},  // left_shoulder
      {0, 0},  // right_shoulder
      {0.0115, 0.0021},  // left_elbow
      {0.0115, 0.0021},  // right_elbow
      {0.0045, -0.0004},  // left_wrist
      {0.0045, -0.0004},  // right_wrist
      {0, 0},  // left_hand
      {0, 0},  // right_hand
      };
  }
  return {};
}

}  // namespace supple
