#include "synth/shape_source.h"

namespace supple {

std::vector<ShapeShare> shape_shares(ShapeSourceOptions& o) {
  return {
      {"stylised_share", "bodies: share of stylised game characters (large head, short limbs)", &o.humans.stylised_share},
      {"chibi_share", "bodies: share of chibi characters (bind pose, very large head, short thick limbs)",
       &o.humans.chibi_share},
      {"blocky_share", "bodies: share of the chibi characters drawn blocky (a box head on a very short neck)",
       &o.humans.blocky_share},
      {"clothed_share", "bodies: share wearing MakeHuman clothes (suit, shoes, hat)", &o.humans.clothed_share},
      {"hair_share", "bodies: share with hair (a cap over the head; long hair, a ponytail or buns)", &o.humans.hair_share},
      {"splayed_share", "hands: share drawn open with the fingers splayed wide (8-15 degrees apart)",
       &o.humans.splayed_share},
      {"bushy_tail_share", "quadrupeds: share of animals with a bushy tail (a fox's brush)", &o.quadrupeds.bushy_tail_share},
      {"stocky_share", "quadrupeds: share of stocky animals (short thick legs, thick torso, large head)",
       &o.quadrupeds.stocky_share},
      {"varied_share",
       "quadrupeds: share with proportions beyond the breeds (each up to 1.45 times larger or smaller); "
       "hands: share with fingers 0.9-1.3 times as long against the palm",
       &o.varied_share},
      {"tail_carriage_share",
       "quadrupeds: share whose tail hangs (a horse's) or curls up over the back (a Shiba's), half each",
       &o.quadrupeds.tail_carriage_share},
      {"long_limbed_share",
       "bodies: share of the chibi characters drawn long-limbed (the large head on slim limbs 0.7-1 times as long)",
       &o.humans.long_limbed_share},
      {"symmetric_share", "bodies: share drawn mirror-symmetric in the bind pose (the left side's angles and lengths mirrored)",
       &o.humans.symmetric_share},
      {"arms_down_share", "bodies: share whose arms hang against the trunk, the elbows straight to folded, in any pose",
       &o.humans.arms_down_share},
  };
}

}  // namespace supple
