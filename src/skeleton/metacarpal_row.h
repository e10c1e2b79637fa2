#pragma once
// A hand's metacarpal bases from its wrist and knuckles. The four bases (index0 .. pinky0) lie
// close together inside the palm, where its surface shows little of them: on 120 validation-seed
// hands (`supple eval --joints-csv`) the joint maps put them 5.4-8.6 from the truth on average
// (the outer two pulled toward the middle of the row), against 1.8-2.3 for the wrist and the
// outer knuckles; laid as this row, 2.5-2.9. The training hands
// (synth/human_generator.h) lay the bases as a row that copies the knuckles' row at about half
// its width, at a steady place between the wrist and the knuckles. This rebuilds that row from
// the wrist and the knuckles the maps find well; of the maps' own bases it keeps only how far
// they lie out of the palm's plane. Canonical frame (1 = the bounding radius).
#include "core/skeleton.h"

namespace supple {

/// The row's shape, measured by scripts/metacarpal_row.py on 100 hands of the training seed
/// (`supple generate --category hand --count 100 --seed 1`; standard deviations over the hands
/// 0.008, 0.006, 0.010). With u = the knuckles' centre - the wrist and v = the pinky's knuckle -
/// the index finger's:
struct MetacarpalRowOptions {
  double along = 0.3862;   ///< the bases' centre lies at the wrist + along * u ...
  double across = 0.0977;  ///< ... + across * v (+ the maps' bases' mean offset out of the palm)
  double spread = 0.4955;  ///< each base: the centre + spread * (its knuckle - the knuckles' centre)
};

/// For `skeleton.category` "hand" with the layout's wrist, index0 .. pinky0 and index1 .. pinky1
/// (found by name): lays the four bases as the row above. Returns false, moving nothing, for
/// other skeletons and where the wrist and knuckles span no palm (u and v parallel).
bool lay_metacarpal_row(Skeleton& skeleton, const MetacarpalRowOptions& options = {});

}  // namespace supple
